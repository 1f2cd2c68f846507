% impossible_lane_change to an empty lane the driver never looked at: lane_never_checked
% and location_taken. Frame 60 at t = 6000 ms, after the take-over
% (curr_task(change_lane) in both views); the ego car is on -2 at station 10000,
% 25 m/s; the left lane is -1.
% "a" drives 60 m ahead on -1 (16000, 25 m/s), sensed since 2000 ms and never fixated;
% the driver has never perceived a vehicle on -1 (no last_look(-1)).
% Projection: reach 16150..18400 (17500 at constant speed, - 1350 braking at
% 300 cm/s^2, + 900 accelerating at 200 cm/s^2); clearance to a car at 2500 cm/s:
% 225 + 240 + 200 + 2500 = 3165; a is projected to 23500.
% - The driver believes -1 empty and the change possible (16150..18400). In the world
%   a is on it: impossible_lane_change (unchecked: empty(-1) believed only because not
%   looked at), causes lane_never_checked (no last_look(-1)) and location_taken with
%   vehicle = "a" (the first on -1).
% - The world has behind(a): at least 16150, at most min(23500 - 3165, 18400) = 18400,
%   possible (ahead(a) is out of reach: a's 23500 is ahead of 18400). The driver's view
%   has no a: missed_lane_change, cause vehicle_absent, vehicle = "a".
% - a: never_fixated, since = ms(2000), in_range_for = ms(4000); rear bumper 15775 >=
%   the ego's front 10240: ahead, side left.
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
was(world,on_lane("a",-1),true,60). was(world,sensed_since("a"),2000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-1,16000,-160,2500,60). fixation("a",0,60).
row_first(-2,r("ego",sensed),60). row_first(-1,r("a",sensed),60).
% must: possible(driver,change_lane("ego",-2,-1,empty(-1)),60)
% must: possible(world,change_lane("ego",-2,-1,behind("a")),60)
% must: unchecked(change_lane("ego",-2,-1,empty(-1)),60)
% must: because(impossible_lane_change,change_lane(-2,-1,empty(-1)),lane_never_checked,60)
% must: because(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,60)
% must: because(missed_lane_change,change_lane(-2,-1,behind("a")),vehicle_absent,60)
% must: because(unperceived_vehicle,"a",never_fixated,60)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,vehicle,"a",60)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,from_lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,to_lane,-1,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,direction,left,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),lane_never_checked,from_lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),lane_never_checked,to_lane,-1,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),lane_never_checked,direction,left,60)
% must: detail(missed_lane_change,change_lane(-2,-1,behind("a")),vehicle_absent,vehicle,"a",60)
% must: detail(missed_lane_change,change_lane(-2,-1,behind("a")),vehicle_absent,from_lane,-2,60)
% must: detail(missed_lane_change,change_lane(-2,-1,behind("a")),vehicle_absent,to_lane,-1,60)
% must: detail(missed_lane_change,change_lane(-2,-1,behind("a")),vehicle_absent,direction,left,60)
% must: detail(unperceived_vehicle,"a",never_fixated,since,ms(2000),60)
% must: detail(unperceived_vehicle,"a",never_fixated,in_range_for,ms(4000),60)
% must: detail(unperceived_vehicle,"a",never_fixated,type,"car",60)
% must: detail(unperceived_vehicle,"a",never_fixated,side,left,60)
% must: detail(unperceived_vehicle,"a",never_fixated,position,ahead,60)
% exact: detail/6
