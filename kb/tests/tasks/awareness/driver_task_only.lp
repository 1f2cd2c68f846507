% The driver still believes a take-over is due (carried from before), the world has no
% task: the driver projects a lane change the world does not, so l3 applies and is 0.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(W,automation,true,1) :- view(W).
was(W,takeover_request,false,1) :- view(W).
was(driver,curr_task(build_sit_aware),true,1).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: projection_task(1)
% must: possible(driver,change_lane("ego",-2,-1,empty(-1)),1)
% must: score(l3,0,1)
% must: divergence(impossible_lane_change,change_lane(-2,-1,empty(-1)),_,1)
% must_not: score(l3,none,1)
% must_not: lane_change_task(world,1)
