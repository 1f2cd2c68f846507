% Without an audio channel (no audio/2) a request is taken as heard (chime_when_audio_unknown
% = 1) only while it is active. Expired (still flagged, time until the ODD boundary 0), it is
% over: not heard, the driver view observes takeover_request false and the request ends there.
now(2). step(1,2). clock(1,900). clock(2,1000).
automation_state(true,2). takeover_request(true,2). time_until_odd_boundary(0,2).
was(world,automation,true,2). was(world,takeover_request,true,2). was(world,curr_task(build_sit_aware),true,2).
was(driver,automation,true,2). was(driver,takeover_request,true,2). was(driver,curr_task(build_sit_aware),true,2).
% must: request_over(2)
% must_not: hears_request(2)
% must_not: obs(driver,takeover_request,true,2)
% must: occurs_at(driver,takeover_request_end,2)
% must_not: holds_at(driver,curr_task(build_sit_aware),true,2)
