% The request ends when the driver takes over: the driver's lane-change task starts and
% the end of the request does not end it (the lane still closes ahead). The request was
% active at the previous frame (carried), so the take-over answers it although the vehicle
% withdraws it in this very frame; no lane-change task is carried in (it starts now).
now(2). step(1,2). clock(2,1000).
automation_state(false,2). takeover_request(false,2). audio(false,2).
was(world,automation,true,2). was(world,takeover_request,true,2). was(world,curr_task(build_sit_aware),true,2).
% must: occurs_at(world,takeover_request_end,2)
% must: occurs_at(world,takeover_manual,2)
% must: holds_at(world,curr_task(change_lane),true,2)
% must_not: holds_at(world,curr_task(build_sit_aware),true,2)
