% A request that has expired (still flagged, but the time until the ODD boundary is 0: over,
% see request_over/1) is not "heard" even though the chime still sounds: the driver learns that
% it is over (obs takeover_request false, so takeover_request_end in the driver view), while
% the chime itself is still heard (audio_signal stays on, no audio_signal_end).
now(2). step(1,2). clock(1,900). clock(2,1000).
automation_state(true,2). takeover_request(true,2). audio(true,2). time_until_odd_boundary(0,2).
was(world,automation,true,2). was(world,takeover_request,true,2). was(world,audio_signal,true,2).
was(world,curr_task(build_sit_aware),true,2).
was(driver,automation,true,2). was(driver,takeover_request,true,2). was(driver,audio_signal,true,2).
was(driver,curr_task(build_sit_aware),true,2).
% must: request_over(2)
% must_not: hears_request(2)
% must: obs(driver,takeover_request,false,2)
% must_not: obs(driver,takeover_request,true,2)
% must: occurs_at(driver,takeover_request_end,2)
% must: holds_at(driver,audio_signal,true,2)
% must_not: occurs_at(driver,audio_signal_end,2)
