% Hearing the chime is sensing: the driver learns of the take-over request from it.
now(1). step(0,1). clock(1,1000).
automation_state(true,1). takeover_request(true,1). audio(true,1).
was(world,automation,true,1). was(world,audio_signal,false,1). was(world,takeover_request,false,1).
was(driver,automation,true,1). was(driver,audio_signal,false,1). was(driver,takeover_request,false,1).
% must: obs(driver,audio_signal,true,1)
% must: obs(driver,takeover_request,true,1)
% must: occurs_at(driver,audio_signal_start,1)
% must: holds_at(driver,curr_task(build_sit_aware),true,1)
