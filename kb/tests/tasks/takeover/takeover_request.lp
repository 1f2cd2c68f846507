% A take-over request starts the task of building situation awareness.
now(2). step(1,2). clock(2,1000).
automation_state(true,2). takeover_request(true,2). audio(true,2).
time_until_odd_boundary(8500,2). criticality_level(2,2). takeover_reason("construction_site",2).
was(world,automation,true,2). was(world,takeover_request,false,2). was(world,audio_signal,false,2).
% must: occurs_at(world,takeover_request_start,2)
% must: occurs_at(world,audio_signal_start,2)
% must: holds_at(world,curr_task(build_sit_aware),true,2)
% must: holds_at(world,audio_signal,true,2)
% must_not: occurs_at(world,takeover_manual,2)
% must_not: holds_at(world,curr_task(change_lane),true,2)
