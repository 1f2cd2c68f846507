% Under automation in a jam (the ego car at 500 cm/s, slow enough to stop within the
% horizon) without a take-over request there is no lane-change task: no braking travel,
% no reach and no projected position are computed, for the ego car or the car beside it.
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(world,takeover_request,false,1).
sensed("ego",-3,10000,-800,500,1). sensed("a",-2,9000,-480,600,1).
row_first(-3,r("ego",sensed),1). row_first(-2,r("a",sensed),1).
% must: free(world,-2,ahead("a"),1)
% must_not: lane_change_task(_,1)
% must_not: braking_travel(_,_,1)
% must_not: reach(_,_,_,1)
% must_not: projected(_,_,_,1)
% must_not: candidate(_,_,1)
