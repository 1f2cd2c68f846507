% location_taken and the phantom gap name, of the vehicles in the believed gap, the one
% nearest to where the ego car will be (not the rearmost in the gap, not the first by
% id). As location_taken_gap.lp, but two cars the driver has never fixated drive
% between a (4000) and b (18000) on -1: "c" at 5000, directly ahead of a, and "d" at
% 10000, beside the ego car. Frame 60 at t = 6000 ms, after the take-over; the ego car
% is on -2 at station 10000, 25 m/s.
% At the horizon (3000 ms, constant speed) the ego car is at 10000 + 2500 x 3 = 17500,
% c at 5000 + 7500 = 12500 (5000 away), d at 17500 (0 away): d is the one in the way.
% The driver believes gap(a,b) possible (at least max(11500 + 3165, 16150) = 16150, at
% most min(25500 - 3165, 18400) = 18400): impossible_lane_change, location_taken,
% vehicle = "d"; the phantom gap(a,b): unseen_vehicle_in_gap, vehicle = "d".
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("b","car"). dimension("b",450,180).
entity("c","car"). dimension("c",450,180).
entity("d","car"). dimension("d",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-1),true,60) :- view(W).
was(W,on_lane("b",-1),true,60) :- view(W).
was(world,on_lane("c",-1),true,60). was(world,sensed_since("c"),2000,60).
was(world,on_lane("d",-1),true,60). was(world,sensed_since("d"),2000,60).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),5900,60). was(driver,last_fixation("a"),5900,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),5900,60). was(driver,last_fixation("b"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-1,4000,-160,2500,60). fixation("a",0,60).
sensed("c",-1,5000,-160,2500,60). fixation("c",0,60).
sensed("d",-1,10000,-160,2500,60). fixation("d",0,60).
sensed("b",-1,18000,-160,2500,60). fixation("b",0,60).
predicted("a",-1,4000,-160,2500,60). predicted("b",-1,18000,-160,2500,60).
row_first(-1,r("a",predicted),60). row_next(-1,r("a",predicted),r("a",sensed),60).
row_next(-1,r("a",sensed),r("c",sensed),60). row_next(-1,r("c",sensed),r("d",sensed),60).
row_next(-1,r("d",sensed),r("b",predicted),60). row_next(-1,r("b",predicted),r("b",sensed),60).
row_first(-2,r("ego",sensed),60).
% must: possible(driver,change_lane("ego",-2,-1,gap("a","b")),60)
% must: because(impossible_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,vehicle,"d",60)
% must_not: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,vehicle,"c",60)
% must: because(phantom_gap,gap("a","b"),unseen_vehicle_in_gap,60)
% must: detail(phantom_gap,gap("a","b"),unseen_vehicle_in_gap,vehicle,"d",60)
% must_not: detail(phantom_gap,gap("a","b"),unseen_vehicle_in_gap,vehicle,"c",60)
% must: space_vehicle(world,d(phantom_gap,gap("a","b")),"d",60)
% must: space_vehicle(world,d(impossible_lane_change,change_lane(-2,-1,gap("a","b"))),"d",60)
% exact: space_vehicle/4
