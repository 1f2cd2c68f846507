% The driver has not noticed the take-over request (no chime heard): the world
% view projects the lane change to the empty left lane, the driver view does
% not: a missed lane change; l3 = 0. A full score when there is nothing to know.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(true,1). audio(false,1).
was(W,automation,true,1) :- view(W).
was(world,takeover_request,true,1). was(world,curr_task(build_sit_aware),true,1).
was(driver,takeover_request,false,1).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: possible(world,change_lane("ego",-2,-1,empty(-1)),1)
% must: divergence(missed_lane_change,change_lane(-2,-1,empty(-1)),30,1)
% must: score(l3,0,1)
% must: score(l1,1000,1)
% must: score(l2,1000,1)
% exact: score/3
% must_not: possible(driver,change_lane("ego",-2,-1,empty(-1)),1)
