% A take-over request with 1 ms left before the ODD boundary is still active; the
% task of building situation awareness goes on by inertia.
now(2). step(1,2). clock(2,1000).
automation_state(true,2). takeover_request(true,2). audio(false,2). time_until_odd_boundary(1,2).
was(world,automation,true,2). was(world,takeover_request,true,2). was(world,curr_task(build_sit_aware),true,2).
% must: obs(world,takeover_request,true,2)
% must: holds_at(world,curr_task(build_sit_aware),true,2)
% must: holds_at(world,takeover_request,true,2)
% must_not: request_over(2)
% must_not: occurs_at(world,takeover_request_end,2)
