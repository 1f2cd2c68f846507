% A take-over request still flagged when the time until the ODD boundary has run out is
% over (expired): with the automation on, the task ends as if it were withdrawn. The
% same request one frame earlier (1 ms left) is still active: ODD time 0 is the boundary.
now(2). step(1,2). clock(2,1000).
automation_state(true,2). takeover_request(true,2). audio(false,2). time_until_odd_boundary(0,2).
was(world,automation,true,2). was(world,takeover_request,true,2). was(world,curr_task(build_sit_aware),true,2).
was(driver,automation,true,2). was(driver,takeover_request,true,2). was(driver,curr_task(build_sit_aware),true,2).
% must: request_over(2)
% must: occurs_at(world,takeover_request_end,2)
% must: occurs_at(driver,takeover_request_end,2)
% must_not: holds_at(world,curr_task(build_sit_aware),true,2)
% must_not: holds_at(driver,curr_task(build_sit_aware),true,2)
% must_not: obs(world,takeover_request,true,2)
