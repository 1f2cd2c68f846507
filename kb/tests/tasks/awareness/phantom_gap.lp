% The driver believes in the gap between a and b on the left lane, but c
% (never looked at) drives alongside in it: a phantom gap, and a lane change
% the driver thinks possible that is not, the highest priority. The empty
% right lane is possible in both views: l3 = 1/2.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180). dimension("c",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(W,automation,false,1) :- view(W).
was(W,takeover_request,true,1) :- view(W).
was(W,curr_task(change_lane),true,1) :- view(W).
sensed("ego",-2,10000,-480,2500,1).
sensed("a",-1,4000,-160,2500,1). sensed("c",-1,10000,-160,2500,1). sensed("b",-1,18000,-160,2500,1).
was(driver,known("a"),true,1). was(driver,perceived("a"),true,1). was(driver,last_sensed("a"),500,1).
was(driver,known("b"),true,1). was(driver,perceived("b"),true,1). was(driver,last_sensed("b"),500,1).
predicted("a",-1,4000,-160,2500,1). predicted("b",-1,18000,-160,2500,1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("a",predicted),1). row_next(-1,r("a",predicted),r("c",sensed),1).
row_next(-1,r("c",sensed),r("b",sensed),1). row_next(-1,r("b",sensed),r("b",predicted),1).
row_first(-2,r("ego",sensed),1).
% must: gap(driver,gap("a","b"),1)
% must: divergence(phantom_gap,gap("a","b"),80,1)
% must: possible(driver,change_lane("ego",-2,-1,gap("a","b")),1)
% must: divergence(impossible_lane_change,change_lane(-2,-1,gap("a","b")),100,1)
% must: possible(world,change_lane("ego",-2,-3,empty(-3)),1)
% must: possible(driver,change_lane("ego",-2,-3,empty(-3)),1)
% must: divergence(unperceived_vehicle,"c",90,1)
% must: score(l3,500,1)
% must_not: possible(world,change_lane("ego",-2,-1,gap("a","c")),1)
% must_not: possible(world,change_lane("ego",-2,-1,gap("c","b")),1)
% must_not: divergence(missed_lane_change,change_lane(-2,-3,empty(-3)),30,1)
