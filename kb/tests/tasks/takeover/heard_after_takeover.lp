% The driver switched the automation off before hearing the request (the chime starts only
% now, the request was already on in the world): when they learn of the request they are
% driving, so their task is the lane change at once (as at a first frame with the request
% on and the automation off), not building situation awareness.
now(3). step(2,3). clock(3,1200).
automation_state(false,3). takeover_request(true,3). audio(true,3).
was(world,automation,false,3). was(world,takeover_request,true,3). was(world,audio_signal,false,3).
was(world,curr_task(change_lane),true,3).
was(driver,automation,false,3). was(driver,audio_signal,false,3). was(driver,takeover_request,false,3).
% must: occurs_at(driver,takeover_request_start,3)
% must: holds_at(driver,curr_task(change_lane),true,3)
% must: holds_at(world,curr_task(change_lane),true,3)
% must_not: holds_at(driver,curr_task(build_sit_aware),true,3)
% must_not: occurs_at(world,takeover_request_start,3)
