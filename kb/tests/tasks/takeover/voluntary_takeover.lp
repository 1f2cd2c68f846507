% The driver takes over without any take-over request (switches the automation off on their
% own): takeover_manual happens and the automation fluent becomes false, but no lane-change
% task starts, since none was requested (tor_active: no request before or now).
now(7). step(6,7). clock(6,5900). clock(7,6000).
automation_state(false,7). takeover_request(false,7). audio(false,7). time_until_odd_boundary(60000,7).
was(world,automation,true,7). was(world,takeover_request,false,7). was(world,audio_signal,false,7).
was(driver,automation,true,7). was(driver,takeover_request,false,7). was(driver,audio_signal,false,7).
% must: occurs_at(world,takeover_manual,7)
% must: occurs_at(driver,takeover_manual,7)
% must: holds_at(world,automation,false,7)
% must_not: holds_at(_,curr_task(_),_,7)
