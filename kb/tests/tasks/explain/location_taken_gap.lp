% impossible_lane_change -> location_taken: a vehicle the driver has never seen is in
% the believed gap. Frame 60 at t = 6000 ms, after the take-over
% (curr_task(change_lane) in both views); the ego car is on -2 at station 10000,
% 25 m/s; the left lane is -1.
% The driver knows "a" (4000) and "b" (18000) on -1, fixated in the last frame; "c",
% never fixated (sensed since it appeared at 2000 ms), drives between them at 10000.
% Projection: reach 16150..18400 (17500 at constant speed, - 1350 braking, + 900
% accelerating); clearance to a car at 2500 cm/s 3165; a is projected to 11500, b to
% 25500, c to 17500.
% - The driver believes gap(a,b) possible: at least max(11500 + 3165, 16150) = 16150,
%   at most min(25500 - 3165, 18400) = 18400. In the world a and b are both on -1 and c
%   is a's next: impossible_lane_change, cause location_taken, vehicle = "c" (a world
%   cause: no believed detail); from_lane -2, to_lane -1, direction left. The world's
%   gaps a-c (at least 16150, at most 17500 - 3165 = 14335) and c-b (at least 17500 +
%   3165 = 20665, at most 18400) are too short, so no lane change is missed.
% - The phantom gap(a,b): unseen_vehicle_in_gap, vehicle = "c".
% - c: never_fixated, since = ms(2000), in_range_for = 6000 - 2000 = ms(4000); rear
%   bumper 9775 < the ego's front 10240, front bumper 10225 > its rear 9760:
%   overlapping, side left.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("b","car"). dimension("b",450,180).
entity("c","car"). dimension("c",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-1),true,60) :- view(W).
was(W,on_lane("b",-1),true,60) :- view(W).
was(world,on_lane("c",-1),true,60). was(world,sensed_since("c"),2000,60).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),5900,60). was(driver,last_fixation("a"),5900,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),5900,60). was(driver,last_fixation("b"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-1,4000,-160,2500,60). fixation("a",0,60).
sensed("c",-1,10000,-160,2500,60). fixation("c",0,60).
sensed("b",-1,18000,-160,2500,60). fixation("b",0,60).
predicted("a",-1,4000,-160,2500,60). predicted("b",-1,18000,-160,2500,60).
row_first(-1,r("a",predicted),60). row_next(-1,r("a",predicted),r("a",sensed),60).
row_next(-1,r("a",sensed),r("c",sensed),60). row_next(-1,r("c",sensed),r("b",predicted),60).
row_next(-1,r("b",predicted),r("b",sensed),60).
row_first(-2,r("ego",sensed),60).
% must: possible(driver,change_lane("ego",-2,-1,gap("a","b")),60)
% must: because(impossible_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,60)
% must: because(phantom_gap,gap("a","b"),unseen_vehicle_in_gap,60)
% must: because(unperceived_vehicle,"c",never_fixated,60)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,vehicle,"c",60)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,from_lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,to_lane,-1,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,direction,left,60)
% must: detail(phantom_gap,gap("a","b"),unseen_vehicle_in_gap,vehicle,"c",60)
% must: detail(unperceived_vehicle,"c",never_fixated,since,ms(2000),60)
% must: detail(unperceived_vehicle,"c",never_fixated,in_range_for,ms(4000),60)
% must: detail(unperceived_vehicle,"c",never_fixated,type,"car",60)
% must: detail(unperceived_vehicle,"c",never_fixated,side,left,60)
% must: detail(unperceived_vehicle,"c",never_fixated,position,overlapping,60)
% exact: detail/6
