% A vehicle the driver has never seen splits a believed gap: the world's smaller gap is
% missed because of that vehicle (vehicle_absent), the believed gap is taken by it.
% Frame 60 at t = 6000 ms, after the take-over (curr_task(change_lane) in both views);
% the ego car is on -2 at station 10000, 25 m/s; the left lane is -1.
% The driver knows "x" (6000) and "c" (30000) on -1, fixated in the last frame; "b",
% never fixated (sensed since 2000 ms), drives between them at 20000.
% Projection: reach 16150..18400; clearance to a car at 2500 cm/s 3165; x is projected
% to 13500, b to 27500, c to 37500.
% - The world has gap(x,b): at least max(13500 + 3165, 16150) = 16665, at most
%   min(27500 - 3165, 18400) = 18400: possible (gap(b,c) is out of reach: b will be at
%   27500, ahead of 18400). The driver's view has no b: missed_lane_change, cause
%   vehicle_absent, vehicle = "b" (not location_taken by c, x's next in the driver's
%   mind).
% - The driver believes gap(x,c) possible: 16665..min(37500 - 3165, 18400) = 18400. In
%   the world b is x's next: impossible_lane_change, cause location_taken, vehicle =
%   "b".
% - The phantom gap(x,c): unseen_vehicle_in_gap, vehicle = "b".
% - b: never_fixated, since = ms(2000), in_range_for = ms(4000); rear bumper 19775 >=
%   the ego's front 10240: ahead, side left.
% The lane changes are from -2 to -1: direction left.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("x","car"). dimension("x",450,180).
entity("b","car"). dimension("b",450,180).
entity("c","car"). dimension("c",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("x",-1),true,60) :- view(W).
was(W,on_lane("c",-1),true,60) :- view(W).
was(world,on_lane("b",-1),true,60). was(world,sensed_since("b"),2000,60).
was(driver,known("x"),true,60). was(driver,perceived("x"),true,60).
was(driver,last_sensed("x"),5900,60). was(driver,last_fixation("x"),5900,60).
was(driver,known("c"),true,60). was(driver,perceived("c"),true,60).
was(driver,last_sensed("c"),5900,60). was(driver,last_fixation("c"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("x",-1,6000,-160,2500,60). fixation("x",0,60).
sensed("b",-1,20000,-160,2500,60). fixation("b",0,60).
sensed("c",-1,30000,-160,2500,60). fixation("c",0,60).
predicted("x",-1,6000,-160,2500,60). predicted("c",-1,30000,-160,2500,60).
row_first(-1,r("x",predicted),60). row_next(-1,r("x",predicted),r("x",sensed),60).
row_next(-1,r("x",sensed),r("b",sensed),60). row_next(-1,r("b",sensed),r("c",predicted),60).
row_next(-1,r("c",predicted),r("c",sensed),60).
row_first(-2,r("ego",sensed),60).
% must: possible(world,change_lane("ego",-2,-1,gap("x","b")),60)
% must: possible(driver,change_lane("ego",-2,-1,gap("x","c")),60)
% must: because(missed_lane_change,change_lane(-2,-1,gap("x","b")),vehicle_absent,60)
% must: because(impossible_lane_change,change_lane(-2,-1,gap("x","c")),location_taken,60)
% must: because(phantom_gap,gap("x","c"),unseen_vehicle_in_gap,60)
% must: because(unperceived_vehicle,"b",never_fixated,60)
% exact: because/4
% must: detail(missed_lane_change,change_lane(-2,-1,gap("x","b")),vehicle_absent,vehicle,"b",60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("x","b")),vehicle_absent,from_lane,-2,60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("x","b")),vehicle_absent,to_lane,-1,60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("x","b")),vehicle_absent,direction,left,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("x","c")),location_taken,vehicle,"b",60)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("x","c")),location_taken,from_lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("x","c")),location_taken,to_lane,-1,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("x","c")),location_taken,direction,left,60)
% must: detail(phantom_gap,gap("x","c"),unseen_vehicle_in_gap,vehicle,"b",60)
% must: detail(unperceived_vehicle,"b",never_fixated,since,ms(2000),60)
% must: detail(unperceived_vehicle,"b",never_fixated,in_range_for,ms(4000),60)
% must: detail(unperceived_vehicle,"b",never_fixated,type,"car",60)
% must: detail(unperceived_vehicle,"b",never_fixated,side,left,60)
% must: detail(unperceived_vehicle,"b",never_fixated,position,ahead,60)
% exact: detail/6
