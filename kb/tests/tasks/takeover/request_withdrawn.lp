% A take-over request withdrawn while the automation still drives ends the task of
% building situation awareness in both views: nothing is projected after it.
now(2). step(1,2). clock(2,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
automation_state(true,2). takeover_request(false,2). audio(false,2). time_until_odd_boundary(6000,2).
was(world,automation,true,2). was(world,takeover_request,true,2). was(world,curr_task(build_sit_aware),true,2).
was(driver,automation,true,2). was(driver,takeover_request,true,2). was(driver,curr_task(build_sit_aware),true,2).
sensed("ego",-3,10000,-800,2500,2).
row_first(-3,r("ego",sensed),2).
% must: occurs_at(world,takeover_request_end,2)
% must: occurs_at(driver,takeover_request_end,2)
% must: holds_at(world,takeover_request,false,2)
% must_not: holds_at(world,curr_task(build_sit_aware),true,2)
% must_not: holds_at(driver,curr_task(build_sit_aware),true,2)
% must_not: lane_change_task(world,2)
% must_not: candidate(world,change_lane("ego",-3,-2,empty(-2)),2)
% must_not: possible(driver,change_lane("ego",-3,-2,empty(-2)),2)
