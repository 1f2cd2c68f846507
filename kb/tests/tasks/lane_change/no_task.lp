% Under automation without a take-over request there is no lane-change task: nothing is projected.
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(world,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
row_first(-3,r("ego",sensed),1).
% must: free(world,-2,empty(-2),1)
% must_not: candidate(world,change_lane("ego",-3,-2,empty(-2)),1)
% must_not: possible(world,change_lane("ego",-3,-2,empty(-2)),1)
% must_not: braking_travel(_,_,1)
% must_not: projected(_,_,_,1)
