% Under automation without a take-over request neither view has a lane-change task:
% there is nothing to project, and l3 is none ("no task"), not a perfect 1000. L1 and
% L2 with nothing to know are full.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(W,automation,true,1) :- view(W).
was(W,takeover_request,false,1) :- view(W).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: score(l3,none,1)
% must: score(l1,1000,1)
% must: score(l2,1000,1)
% must_not: score(l3,1000,1)
% must_not: projection_task(1)
