% A take-over request without the chime (the driver has not noticed it yet):
% the world view starts building situation awareness, the driver view does not.
now(1). step(0,1). clock(1,1000).
automation_state(true,1). takeover_request(true,1). audio(false,1).
holds_at(world,automation,true,0). holds_at(world,takeover_request,false,0).
holds_at(driver,automation,true,0). holds_at(driver,takeover_request,false,0).
% must: occurs_at(world,takeover_request_start,1)
% must: holds_at(world,curr_task(build_sit_aware),true,1)
% must_not: occurs_at(driver,takeover_request_start,1)
% must_not: holds_at(driver,curr_task(build_sit_aware),true,1)
