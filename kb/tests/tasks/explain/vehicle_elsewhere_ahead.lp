% The frontmost vehicle the driver knows on the target lane has moved, unseen, to the
% ego lane: the place ahead of it is gone with it (vehicle_elsewhere), and the vehicle
% now ahead of it on its new lane (the ego car) is not "in" that place.
% Frame 60 at t = 6000 ms, after the take-over (curr_task(change_lane) in both views);
% the ego car is on -2 at station 10000, 25 m/s; the left lane is -1.
% "a", last fixated at 3000 ms on -1 and believed there at 4000, changed to -2 at
% 4000 ms (carried last_lane_change(a) = lc(-1,-2,4000)); it is 60 m behind the ego car.
% Projection: reach 16150..18400; clearance 3165; a is projected to 11500.
% - The driver believes ahead(a) possible (a the frontmost on -1): at least
%   max(11500 + 3165, 16150) = 16150, at most 18400. In the world a, the vehicle that
%   bounds it, is on -2: impossible_lane_change, cause vehicle_elsewhere with vehicle =
%   "a", lane = -2; not location_taken (the ego car directly ahead of a on -2 is not on -1).
% The lane changes are from -2 to -1: direction left.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(world,on_lane("a",-2),true,60). was(world,last_lane_change("a"),lc(-1,-2,4000),60).
was(driver,on_lane("a",-1),true,60).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),3000,60). was(driver,last_fixation("a"),3000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-2,4000,-480,2500,60). fixation("a",0,60).
predicted("a",-1,4000,-160,2500,60).
row_first(-1,r("a",predicted),60).
row_first(-2,r("a",sensed),60). row_next(-2,r("a",sensed),r("ego",sensed),60).
% must: possible(driver,change_lane("ego",-2,-1,ahead("a")),60)
% must_not: possible(world,change_lane("ego",-2,-1,ahead("a")),60)
% must: because(impossible_lane_change,change_lane(-2,-1,ahead("a")),vehicle_elsewhere,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),vehicle_elsewhere,vehicle,"a",60)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),vehicle_elsewhere,lane,-2,60)
% must_not: because(impossible_lane_change,change_lane(-2,-1,ahead("a")),location_taken,60)
% must_not: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),location_taken,vehicle,_,60)
