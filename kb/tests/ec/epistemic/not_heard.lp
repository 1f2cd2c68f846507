% A take-over request without the chime (the driver has not noticed it yet):
% the world view starts building situation awareness, the driver view does not.
now(1). step(0,1). clock(1,1000).
automation_state(true,1). takeover_request(true,1). audio(false,1).
was(world,automation,true,1). was(world,takeover_request,false,1).
was(driver,automation,true,1). was(driver,takeover_request,false,1).
% must: occurs_at(world,takeover_request_start,1)
% must: holds_at(world,curr_task(build_sit_aware),true,1)
% must_not: occurs_at(driver,takeover_request_start,1)
% must_not: holds_at(driver,curr_task(build_sit_aware),true,1)
