% takeover_request_start sets the fluent takeover_request to true (it was false): in the world
% view the request is on from frame 2. The chime does not sound yet (audio false), so the driver
% has not learned of it: the driver's takeover_request stays false by inertia.
now(2). step(1,2). clock(1,900). clock(2,1000).
automation_state(true,2). takeover_request(true,2). audio(false,2). time_until_odd_boundary(9000,2).
was(world,automation,true,2). was(world,takeover_request,false,2). was(world,audio_signal,false,2).
was(driver,automation,true,2). was(driver,takeover_request,false,2). was(driver,audio_signal,false,2).
% must: occurs_at(world,takeover_request_start,2)
% must: holds_at(world,takeover_request,true,2)
% must_not: holds_at(world,takeover_request,false,2)
% must: holds_at(driver,takeover_request,false,2)
% must_not: holds_at(driver,takeover_request,true,2)
