% With chime_when_audio_unknown = 0 only a recorded chime tells the driver of the request.
% const: chime_when_audio_unknown=0
now(1). step(0,1). clock(1,1000).
automation_state(true,1). takeover_request(true,1).
was(world,automation,true,1). was(world,takeover_request,false,1).
was(driver,automation,true,1). was(driver,takeover_request,false,1).
% must: holds_at(world,curr_task(build_sit_aware),true,1)
% must_not: hears_request(1)
% must_not: obs(driver,takeover_request,true,1)
% must_not: holds_at(driver,curr_task(build_sit_aware),true,1)
