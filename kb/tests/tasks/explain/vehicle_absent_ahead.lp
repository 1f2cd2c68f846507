% missed_lane_change ahead of a vehicle the driver has never seen: vehicle_absent (not
% location_taken by the vehicle the driver believes the frontmost). Frame 60 at t =
% 6000 ms, after the take-over (curr_task(change_lane) in both views); the ego car is
% on -2 at station 10000, 25 m/s; the left lane is -1.
% On -1 the driver knows "y" (1000, fixated in the last frame); "a", never fixated
% (sensed since 2000 ms), drives ahead of it at 4000.
% Projection: reach 16150..18400; clearance to a car at 2500 cm/s 3165; y is projected
% to 8500, a to 11500.
% - The world has ahead(a) (a the frontmost on -1): at least max(11500 + 3165, 16150)
%   = 16150, at most 18400: possible (gap(y,a) is out of reach: a's 11500 is behind
%   16150). The driver's view has no a: missed_lane_change, cause vehicle_absent,
%   vehicle = "a".
% - The driver believes ahead(y) possible: at least max(8500 + 3165, 16150) = 16150, at
%   most 18400. In the world a is the frontmost on -1: impossible_lane_change, cause
%   location_taken, vehicle = "a".
% - a: never_fixated, since = ms(2000), in_range_for = ms(4000); front bumper 4225 <=
%   the ego's rear 9760: behind, side left.
% The lane changes are from -2 to -1: direction left.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("y","car"). dimension("y",450,180).
entity("a","car"). dimension("a",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("y",-1),true,60) :- view(W).
was(world,on_lane("a",-1),true,60). was(world,sensed_since("a"),2000,60).
was(driver,known("y"),true,60). was(driver,perceived("y"),true,60).
was(driver,last_sensed("y"),5900,60). was(driver,last_fixation("y"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("y",-1,1000,-160,2500,60). fixation("y",0,60).
sensed("a",-1,4000,-160,2500,60). fixation("a",0,60).
predicted("y",-1,1000,-160,2500,60).
row_first(-1,r("y",predicted),60). row_next(-1,r("y",predicted),r("y",sensed),60).
row_next(-1,r("y",sensed),r("a",sensed),60).
row_first(-2,r("ego",sensed),60).
% must: possible(world,change_lane("ego",-2,-1,ahead("a")),60)
% must: possible(driver,change_lane("ego",-2,-1,ahead("y")),60)
% must: because(missed_lane_change,change_lane(-2,-1,ahead("a")),vehicle_absent,60)
% must: because(impossible_lane_change,change_lane(-2,-1,ahead("y")),location_taken,60)
% must: because(unperceived_vehicle,"a",never_fixated,60)
% exact: because/4
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("a")),vehicle_absent,vehicle,"a",60)
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("a")),vehicle_absent,from_lane,-2,60)
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("a")),vehicle_absent,to_lane,-1,60)
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("a")),vehicle_absent,direction,left,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("y")),location_taken,vehicle,"a",60)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("y")),location_taken,from_lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("y")),location_taken,to_lane,-1,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("y")),location_taken,direction,left,60)
% must: detail(unperceived_vehicle,"a",never_fixated,since,ms(2000),60)
% must: detail(unperceived_vehicle,"a",never_fixated,in_range_for,ms(4000),60)
% must: detail(unperceived_vehicle,"a",never_fixated,type,"car",60)
% must: detail(unperceived_vehicle,"a",never_fixated,side,left,60)
% must: detail(unperceived_vehicle,"a",never_fixated,position,behind,60)
% exact: detail/6
