% The request arrives in the same frame in which the driver takes over (the automation was on,
% now off; no request before, one now, with the chime). takeover_manual starts the lane-change
% task because a request is active now (it starts at this frame); the request's start does not
% start building situation awareness, since the driver already drives (automation observed
% false), and takeover_manual ends it anyway. Same in the driver view, which hears the chime.
now(4). step(3,4). clock(3,2900). clock(4,3000).
automation_state(false,4). takeover_request(true,4). audio(true,4). time_until_odd_boundary(7000,4).
was(world,automation,true,4). was(world,takeover_request,false,4). was(world,audio_signal,false,4).
was(driver,automation,true,4). was(driver,takeover_request,false,4). was(driver,audio_signal,false,4).
% must: occurs_at(world,takeover_request_start,4)
% must: occurs_at(world,takeover_manual,4)
% must: holds_at(world,curr_task(change_lane),true,4)
% must: holds_at(driver,curr_task(change_lane),true,4)
% must_not: holds_at(_,curr_task(build_sit_aware),_,4)
