% The driver takes over: automation was true and the sensed state is false.
% takeover_manual initiates curr_task(change_lane) and terminates automation
% and curr_task(build_sit_aware); the chime ends at the same frame.
now(5). step(4,5). clock(5,3500).
automation_state(false,5). takeover_request(true,5). audio(false,5).
was(world,automation,true,5). was(world,takeover_request,true,5).
was(world,audio_signal,true,5). was(world,curr_task(build_sit_aware),true,5).
% must: occurs_at(world,takeover_manual,5)
% must: occurs_at(world,audio_signal_end,5)
% must: holds_at(world,automation,false,5)
% must: holds_at(world,curr_task(change_lane),true,5)
% must: holds_at(world,audio_signal,false,5)
% must: holds_at(world,takeover_request,true,5)
% must_not: holds_at(world,automation,true,5)
% must_not: holds_at(world,curr_task(build_sit_aware),true,5)
% must_not: occurs_at(world,takeover_automation,5)
