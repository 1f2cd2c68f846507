% A request and its chime that go on (both carried true and still observed) start nothing:
% an event happens only when the observation differs from the fluent's value, so there is no
% audio_signal_start and no takeover_request_start again, in either view, and no event at all
% in this scene (everything else is carried unchanged).
now(130). step(129,130). clock(129,13000). clock(130,13100).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
sensed("ego",-3,108556,-800,2666,130).
row_first(-3,r("ego",sensed),130).
automation_state(true,130). takeover_request(true,130). audio(true,130). time_until_odd_boundary(5000,130).
was(world,automation,true,130). was(world,takeover_request,true,130). was(world,audio_signal,true,130).
was(world,curr_task(build_sit_aware),true,130).
was(driver,automation,true,130). was(driver,takeover_request,true,130). was(driver,audio_signal,true,130).
was(driver,curr_task(build_sit_aware),true,130).
was(world,on_lane("ego",-3),true,130). was(driver,on_lane("ego",-3),true,130).
% exact: occurs_at/3
% must: holds_at(world,audio_signal,true,130)
% must: holds_at(driver,curr_task(build_sit_aware),true,130)
