% A recording that starts during a take-over request: the status fluents and the task start as observed, without events.
now(0). clock(0,0).
automation_state(true,0). takeover_request(true,0). audio(true,0).
% must: holds_at(world,automation,true,0)
% must: holds_at(world,curr_task(build_sit_aware),true,0)
% must: holds_at(world,audio_signal,true,0)
% must_not: occurs_at(world,audio_signal_start,0)
% must_not: occurs_at(world,takeover_request_start,0)
