% location_taken ahead(a) names, of the vehicles ahead of a, the one nearest to where the
% ego car will be, not the one directly ahead of a; two as near: the smaller id. Frame
% 60 at t = 6000 ms, after the take-over; the ego car is on -2 at station 10000, 25 m/s
% (at the horizon, 3000 ms at constant speed: 17500; reach 16150..18400).
% The driver knows only "a" on -3 at 2000 (projected 9500) and believes ahead(a)
% possible: at least max(9500 + 3165, 16150) = 16150, at most 18400. In the world three
% cars never fixated are ahead of a: "z" at 5000, directly ahead of it (projected 12500,
% 5000 from the ego's 17500), "v" at 9500 (projected 17000, 500 behind) and "w" at
% 10500 (projected 18000, 500 ahead): v and w are as near, v is named.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("z","car"). dimension("z",450,180).
entity("v","car"). dimension("v",450,180).
entity("w","car"). dimension("w",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-3),true,60) :- view(W).
was(world,on_lane("z",-3),true,60). was(world,sensed_since("z"),3000,60).
was(world,on_lane("v",-3),true,60). was(world,sensed_since("v"),3000,60).
was(world,on_lane("w",-3),true,60). was(world,sensed_since("w"),3000,60).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),5900,60). was(driver,last_fixation("a"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-3,2000,-800,2500,60). fixation("a",0,60).
sensed("z",-3,5000,-800,2500,60). fixation("z",0,60).
sensed("v",-3,9500,-800,2500,60). fixation("v",0,60).
sensed("w",-3,10500,-800,2500,60). fixation("w",0,60).
predicted("a",-3,2000,-800,2500,60).
row_first(-2,r("ego",sensed),60).
row_first(-3,r("a",predicted),60). row_next(-3,r("a",predicted),r("a",sensed),60).
row_next(-3,r("a",sensed),r("z",sensed),60). row_next(-3,r("z",sensed),r("v",sensed),60).
row_next(-3,r("v",sensed),r("w",sensed),60).
% must: possible(driver,change_lane("ego",-2,-3,ahead("a")),60)
% must: because(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,60)
% must: detail(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,vehicle,"v",60)
% must_not: detail(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,vehicle,"w",60)
% must_not: detail(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,vehicle,"z",60)
