% The vehicles in a gap are those between its two vehicles: its front vehicle b is not
% one of them, although it is nearer to where the ego car will be. Frame 60 at t =
% 6000 ms, after the take-over; the ego car is on -2 at station 10000, 25 m/s (at the
% horizon, 3000 ms at constant speed: 17500; reach 16150..18400).
% The driver knows "a" (2000, projected 9500) and "b" (14000, projected 21500) on -1 and
% believes gap(a,b) possible: at least max(9500 + 3165, 16150) = 16150, at most
% min(21500 - 3165, 18400) = 18335. In the world "c", never fixated, drives between
% them at 4000 (projected 11500, 6000 from the ego's 17500; b is 4000 from it):
% location_taken and the phantom gap name c, not b.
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
sensed("a",-1,2000,-160,2500,60). fixation("a",0,60).
sensed("c",-1,4000,-160,2500,60). fixation("c",0,60).
sensed("b",-1,14000,-160,2500,60). fixation("b",0,60).
predicted("a",-1,2000,-160,2500,60). predicted("b",-1,14000,-160,2500,60).
row_first(-1,r("a",predicted),60). row_next(-1,r("a",predicted),r("a",sensed),60).
row_next(-1,r("a",sensed),r("c",sensed),60). row_next(-1,r("c",sensed),r("b",predicted),60).
row_next(-1,r("b",predicted),r("b",sensed),60).
row_first(-2,r("ego",sensed),60).
% must: possible(driver,change_lane("ego",-2,-1,gap("a","b")),60)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,vehicle,"c",60)
% must_not: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,vehicle,"b",60)
% must: detail(phantom_gap,gap("a","b"),unseen_vehicle_in_gap,vehicle,"c",60)
% must_not: detail(phantom_gap,gap("a","b"),_,vehicle,"b",60)
