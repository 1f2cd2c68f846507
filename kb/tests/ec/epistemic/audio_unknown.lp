% A recording without an audio channel (no audio/2): the chime is unknown, not "on".
% The world has no audio_signal value from it; the driver learns of the request
% (chime_when_audio_unknown = 1, the default).
now(1). step(0,1). clock(1,1000).
automation_state(true,1). takeover_request(true,1).
was(world,automation,true,1). was(world,takeover_request,false,1).
was(driver,automation,true,1). was(driver,takeover_request,false,1).
% must: hears_request(1)
% must: obs(driver,takeover_request,true,1)
% must: holds_at(driver,curr_task(build_sit_aware),true,1)
% must_not: obs(world,audio_signal,_,1)
% must_not: obs(driver,audio_signal,_,1)
% must_not: holds_at(world,audio_signal,_,1)
% must_not: occurs_at(world,audio_signal_start,1)
