% location_taken behind(b) names, of the vehicles behind b, the one nearest to where the
% ego car will be, not the one directly behind b. Frame 60 at t = 6000 ms, after the
% take-over; the ego car is on -2 at station 10000, 25 m/s (at the horizon, 3000 ms at
% constant speed: 17500; reach 16150..18400).
% The driver knows only "b" on -1 at 20000 (projected 27500) and believes behind(b)
% possible: at least 16150 (braking), at most min(27500 - (225 + 240 + 200 + 2500),
% 18400) = 18400. In the world two cars never fixated are behind b: "x" at 16000,
% directly behind it (projected 23500, 6000 from the ego's 17500), and "y" at 9500
% (projected 17000, 500 away): y is the one in the way.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("b","car"). dimension("b",450,180).
entity("x","car"). dimension("x",450,180).
entity("y","car"). dimension("y",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("b",-1),true,60) :- view(W).
was(world,on_lane("x",-1),true,60). was(world,sensed_since("x"),1500,60).
was(world,on_lane("y",-1),true,60). was(world,sensed_since("y"),1500,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),5900,60). was(driver,last_fixation("b"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("y",-1,9500,-160,2500,60). fixation("y",0,60).
sensed("x",-1,16000,-160,2500,60). fixation("x",0,60).
sensed("b",-1,20000,-160,2500,60). fixation("b",0,60).
predicted("b",-1,20000,-160,2500,60).
row_first(-1,r("y",sensed),60). row_next(-1,r("y",sensed),r("x",sensed),60). row_next(-1,r("x",sensed),r("b",predicted),60).
row_next(-1,r("b",predicted),r("b",sensed),60).
row_first(-2,r("ego",sensed),60).
% must: possible(driver,change_lane("ego",-2,-1,behind("b")),60)
% must: because(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,vehicle,"y",60)
% must_not: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,vehicle,"x",60)
