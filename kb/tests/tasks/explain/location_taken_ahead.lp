% location_taken ahead of the frontmost vehicle the driver knows. Frame 60 at t =
% 6000 ms, after the take-over (curr_task(change_lane) in both views); the ego car is on
% -2 at station 10000, 25 m/s; the right lane is -3.
% The driver knows "a" on -3 at 4000 (fixated in the last frame). "z", never fixated, is
% on -3 at 30000, 200 m ahead: beyond relevance_ahead_cm = 15000, so no divergence of
% its own.
% Projection: reach 16150..18400; clearance to a car at 2500 cm/s 3165; a is projected
% to 11500, z to 37500.
% - The driver believes ahead(a) possible: at least max(11500 + 3165, 16150) = 16150,
%   at most 18400. In the world z is the frontmost on -3: impossible_lane_change,
%   cause location_taken, vehicle = "z".
% - The world has gap(a,z): at least 16150, at most min(37500 - 3165, 18400) = 18400,
%   possible; the driver's view has no z: missed_lane_change, cause vehicle_absent,
%   vehicle = "z". (behind(a) and ahead(z) are out of reach in both views.)
% The lane changes are from -2 to -3: direction right.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("z","car"). dimension("z",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-3),true,60) :- view(W).
was(world,on_lane("z",-3),true,60). was(world,sensed_since("z"),3000,60).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),5900,60). was(driver,last_fixation("a"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-3,4000,-800,2500,60). fixation("a",0,60).
sensed("z",-3,30000,-800,2500,60). fixation("z",0,60).
predicted("a",-3,4000,-800,2500,60).
row_first(-2,r("ego",sensed),60).
row_first(-3,r("a",predicted),60). row_next(-3,r("a",predicted),r("a",sensed),60).
row_next(-3,r("a",sensed),r("z",sensed),60).
% must: possible(driver,change_lane("ego",-2,-3,ahead("a")),60)
% must: possible(world,change_lane("ego",-2,-3,gap("a","z")),60)
% must: because(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,60)
% must: because(missed_lane_change,change_lane(-2,-3,gap("a","z")),vehicle_absent,60)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,vehicle,"z",60)
% must: detail(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,from_lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,to_lane,-3,60)
% must: detail(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,direction,right,60)
% must: detail(missed_lane_change,change_lane(-2,-3,gap("a","z")),vehicle_absent,vehicle,"z",60)
% must: detail(missed_lane_change,change_lane(-2,-3,gap("a","z")),vehicle_absent,from_lane,-2,60)
% must: detail(missed_lane_change,change_lane(-2,-3,gap("a","z")),vehicle_absent,to_lane,-3,60)
% must: detail(missed_lane_change,change_lane(-2,-3,gap("a","z")),vehicle_absent,direction,right,60)
% exact: detail/6
