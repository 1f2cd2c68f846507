% impossible_lane_change behind a vehicle that has left the target lane: the cause is
% that vehicle (vehicle_elsewhere), not the other vehicle on the lane. Frame 60 at t =
% 6000 ms, after the take-over (curr_task(change_lane) in both views); the ego car is
% on -2 at station 10000, 25 m/s; the left lane is -1.
% "b" was last fixated at 3000 ms on -1 and cut in ahead of the ego car at 4000 ms
% (carried last_lane_change(b) = lc(-1,-2,4000)): it is at 16000 on -2, the driver
% believes it there on -1. "x", never fixated, is on -1 at 30000, 200 m ahead (beyond
% relevance_ahead_cm = 15000: no divergence of its own).
% Projection: reach 16150..18400; clearance to a car at 2500 cm/s 3165 (225 + 240 +
% 200 + 2500); b is projected to 23500, x to 37500.
% - The driver believes behind(b) possible (b the only car on -1 in mind): at least
%   16150, at most min(23500 - 3165, 18400) = 18400. In the world b, which bounds it,
%   is on -2: impossible_lane_change, cause vehicle_elsewhere, vehicle = "b", lane = -2
%   (not location_taken by x: the vehicle that bounds the location has gone).
% - The world has behind(x): at most min(37500 - 3165, 18400) = 18400, at least 16150:
%   possible; the driver does not know x: missed_lane_change, cause vehicle_absent,
%   vehicle = "x" (not location_taken by b, the first car on -1 in the driver's mind).
% - b: changed_lane_unseen from -1 to -2 at ms(4000), last_fixation = ms(3000); rear
%   bumper 15775 >= the ego's front 10240: ahead, side same.
% The lane changes are from -2 to -1: direction left.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("b","car"). dimension("b",450,180).
entity("x","car"). dimension("x",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(world,on_lane("b",-2),true,60). was(world,last_lane_change("b"),lc(-1,-2,4000),60).
was(driver,on_lane("b",-1),true,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),3000,60). was(driver,last_fixation("b"),3000,60).
was(world,on_lane("x",-1),true,60). was(world,sensed_since("x"),1000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("b",-2,16000,-480,2500,60). fixation("b",0,60).
sensed("x",-1,30000,-160,2500,60). fixation("x",0,60).
predicted("b",-1,16000,-160,2500,60).
row_first(-1,r("b",predicted),60). row_next(-1,r("b",predicted),r("x",sensed),60).
row_first(-2,r("ego",sensed),60). row_next(-2,r("ego",sensed),r("b",sensed),60).
% must: possible(driver,change_lane("ego",-2,-1,behind("b")),60)
% must: possible(world,change_lane("ego",-2,-1,behind("x")),60)
% must: because(impossible_lane_change,change_lane(-2,-1,behind("b")),vehicle_elsewhere,60)
% must: because(missed_lane_change,change_lane(-2,-1,behind("x")),vehicle_absent,60)
% must: because(wrong_lane,"b",changed_lane_unseen,60)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),vehicle_elsewhere,vehicle,"b",60)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),vehicle_elsewhere,lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),vehicle_elsewhere,from_lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),vehicle_elsewhere,to_lane,-1,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),vehicle_elsewhere,direction,left,60)
% must: detail(missed_lane_change,change_lane(-2,-1,behind("x")),vehicle_absent,vehicle,"x",60)
% must: detail(missed_lane_change,change_lane(-2,-1,behind("x")),vehicle_absent,from_lane,-2,60)
% must: detail(missed_lane_change,change_lane(-2,-1,behind("x")),vehicle_absent,to_lane,-1,60)
% must: detail(missed_lane_change,change_lane(-2,-1,behind("x")),vehicle_absent,direction,left,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,from,-1,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,to,-2,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,t,ms(4000),60)
% must: detail(wrong_lane,"b",changed_lane_unseen,last_fixation,ms(3000),60)
% must: detail(wrong_lane,"b",changed_lane_unseen,type,"car",60)
% must: detail(wrong_lane,"b",changed_lane_unseen,side,same,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,position,ahead,60)
% exact: detail/6
