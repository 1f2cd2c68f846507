% Nothing diverges when both views agree: after taking over (the lane-change task in both
% views) the left lane -1 is empty in the world and in the driver's mind, so the change to
% it is possible in both views: neither an impossible nor a missed lane change, and no
% vehicle to miss. No divergence, so no top priority and no attention target.
% Scores: nothing to know for l1 and l2 (1000); l3 = 1000 * 1 both / 1 in either = 1000.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(driver,automation,false,1).
was(world,takeover_request,true,1). was(driver,takeover_request,true,1).
was(world,curr_task(change_lane),true,1). was(driver,curr_task(change_lane),true,1).
sensed("ego",-2,30000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: possible(world,change_lane("ego",-2,-1,empty(-1)),1)
% must: possible(driver,change_lane("ego",-2,-1,empty(-1)),1)
% must_not: impossible(_,1)
% must_not: divergence(_,_,_,1)
% must_not: top_priority(_,1)
% must_not: first_divergence(_,1)
% must_not: attention_target(_,1)
% must: score(l1,1000,1)
% must: score(l2,1000,1)
% must: score(l3,1000,1)
% exact: score/3
