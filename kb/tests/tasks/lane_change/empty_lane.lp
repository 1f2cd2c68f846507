% An empty target lane: possible at constant speed; no lane -4 exists to the right.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
was(world,on_lane("ego",-3),true,1).
sensed("ego",-3,10000,-800,2500,1).
row_first(-3,r("ego",sensed),1).
% must: candidate(world,change_lane("ego",-3,-2,empty(-2)),1)
% must: possible(world,change_lane("ego",-3,-2,empty(-2)),1)
% must_not: candidate(world,change_lane("ego",-3,-4,empty(-4)),1)
% must_not: candidate(world,change_lane("ego",-3,-1,empty(-1)),1)
% dl: target(world,change_lane("ego",-3,-2,empty(-2)),1) = 17500
