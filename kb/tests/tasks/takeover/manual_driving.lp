% After the take-over the driver keeps driving (automation was false and is observed false):
% nothing switches, so takeover_manual does not happen again; the lane-change task goes on by
% inertia, and there is no event at all in this scene.
now(40). step(39,40). clock(39,6900). clock(40,7000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
sensed("ego",-3,30000,-800,2400,40).
row_first(-3,r("ego",sensed),40).
automation_state(false,40). takeover_request(false,40). audio(false,40). time_until_odd_boundary(0,40).
was(world,automation,false,40). was(world,takeover_request,false,40). was(world,audio_signal,false,40).
was(world,curr_task(change_lane),true,40).
was(driver,automation,false,40). was(driver,takeover_request,false,40). was(driver,audio_signal,false,40).
was(driver,curr_task(change_lane),true,40).
was(world,on_lane("ego",-3),true,40). was(driver,on_lane("ego",-3),true,40).
% exact: occurs_at/3
% must: holds_at(world,curr_task(change_lane),true,40)
% must: holds_at(world,automation,false,40)
