% location_taken behind the rearmost vehicle the driver knows, and the world's gap the
% driver cannot see. Frame 60 at t = 6000 ms, after the take-over
% (curr_task(change_lane) in both views); the ego car is on -2 at station 10000,
% 25 m/s; the left lane is -1.
% The driver knows "b" on -1 at 16000 (fixated in the last frame). "x", never fixated
% (sensed since 1500 ms), is on -1 at 6000, 40 m behind the ego car.
% Projection: reach 16150..18400; clearance to a car at 2500 cm/s 3165; b is projected
% to 23500, x to 13500.
% - The driver believes behind(b) possible (b the rearmost on -1): at least 16150, at
%   most min(23500 - 3165, 18400) = 18400. In the world x is the rearmost on -1:
%   impossible_lane_change, cause location_taken, vehicle = "x".
% - The world has gap(x,b): at least max(13500 + 3165, 16150) = 16665, at most 18400,
%   possible (behind(x) is out of reach: x will be at 13500, behind the reach). The
%   driver's view has no x: missed_lane_change, cause vehicle_absent, vehicle = "x".
% - x: never_fixated, since = ms(1500), in_range_for = ms(4500); front bumper 6225 <=
%   the ego's rear 9760: behind, side left.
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
was(W,on_lane("b",-1),true,60) :- view(W).
was(world,on_lane("x",-1),true,60). was(world,sensed_since("x"),1500,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),5900,60). was(driver,last_fixation("b"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("x",-1,6000,-160,2500,60). fixation("x",0,60).
sensed("b",-1,16000,-160,2500,60). fixation("b",0,60).
predicted("b",-1,16000,-160,2500,60).
row_first(-1,r("x",sensed),60). row_next(-1,r("x",sensed),r("b",predicted),60).
row_next(-1,r("b",predicted),r("b",sensed),60).
row_first(-2,r("ego",sensed),60).
% must: possible(driver,change_lane("ego",-2,-1,behind("b")),60)
% must: possible(world,change_lane("ego",-2,-1,gap("x","b")),60)
% must: because(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,60)
% must: because(missed_lane_change,change_lane(-2,-1,gap("x","b")),vehicle_absent,60)
% must: because(unperceived_vehicle,"x",never_fixated,60)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,vehicle,"x",60)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,from_lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,to_lane,-1,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,direction,left,60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("x","b")),vehicle_absent,vehicle,"x",60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("x","b")),vehicle_absent,from_lane,-2,60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("x","b")),vehicle_absent,to_lane,-1,60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("x","b")),vehicle_absent,direction,left,60)
% must: detail(unperceived_vehicle,"x",never_fixated,since,ms(1500),60)
% must: detail(unperceived_vehicle,"x",never_fixated,in_range_for,ms(4500),60)
% must: detail(unperceived_vehicle,"x",never_fixated,type,"car",60)
% must: detail(unperceived_vehicle,"x",never_fixated,side,left,60)
% must: detail(unperceived_vehicle,"x",never_fixated,position,behind,60)
% exact: detail/6
