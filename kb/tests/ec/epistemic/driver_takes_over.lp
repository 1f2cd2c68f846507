% The driver knows whether they or the automation drive (they switch it): the driver view
% observes automation_state like the world view. The driver, who heard the request, takes
% over at frame 5 (automation was true, now false): takeover_manual happens in the driver
% view too, the driver's automation fluent becomes false and, the request being active, the
% driver's task is now the lane change (build_sit_aware ends).
now(5). step(4,5). clock(4,3400). clock(5,3500).
automation_state(false,5). takeover_request(true,5). audio(true,5). time_until_odd_boundary(5000,5).
was(world,automation,true,5). was(world,takeover_request,true,5). was(world,audio_signal,true,5).
was(world,curr_task(build_sit_aware),true,5).
was(driver,automation,true,5). was(driver,takeover_request,true,5). was(driver,audio_signal,true,5).
was(driver,curr_task(build_sit_aware),true,5).
% must: obs(driver,automation,false,5)
% must: occurs_at(driver,takeover_manual,5)
% must: holds_at(driver,automation,false,5)
% must: holds_at(driver,curr_task(change_lane),true,5)
% must_not: holds_at(driver,automation,true,5)
% must_not: holds_at(driver,curr_task(build_sit_aware),true,5)
