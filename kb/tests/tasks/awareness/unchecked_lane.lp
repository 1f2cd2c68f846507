% The driver never looked at the left lane and so believes it empty: that
% impossible lane change ranks below the vehicle missed there (60 + 20 + 10).
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("a",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(W,automation,false,1) :- view(W).
was(W,takeover_request,true,1) :- view(W).
was(W,curr_task(change_lane),true,1) :- view(W).
sensed("ego",-2,10000,-480,2500,1).
sensed("a",-1,10000,-160,2500,1).
row_first(-2,r("ego",sensed),1). row_first(-1,r("a",sensed),1).
% must: possible(driver,change_lane("ego",-2,-1,empty(-1)),1)
% must: unchecked(change_lane("ego",-2,-1,empty(-1)),1)
% must: divergence(impossible_lane_change,change_lane(-2,-1,empty(-1)),58,1)
% must: divergence(unperceived_vehicle,"a",90,1)
% must_not: divergence(impossible_lane_change,change_lane(-2,-1,empty(-1)),100,1)
