% Three frames grounded together (as on the command line, see ec/core.lp): the start values
% come from what is observed at the first frame (0) only. At 0 the automation drives without a
% request; at 1 the request and chime start (takeover_request_start, build_sit_aware); at 2 the
% driver takes over (takeover_manual: the lane-change task). Frame 0 must not take the values
% of the later frames: no request, no chime, no task, automation on. The carried was/4 of
% frames 1 and 2 are the holds_at/4 of frames 0 and 1.
now(0). clock(0,0).
now(1). step(0,1). clock(1,100).
now(2). step(1,2). clock(2,2500).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
sensed("ego",-3,10000,-800,2500,0). sensed("ego",-3,10250,-800,2500,1). sensed("ego",-3,16000,-800,2300,2).
row_first(-3,r("ego",sensed),0). row_first(-3,r("ego",sensed),1). row_first(-3,r("ego",sensed),2).
automation_state(true,0). takeover_request(false,0). audio(false,0). time_until_odd_boundary(20000,0).
automation_state(true,1). takeover_request(true,1). audio(true,1). time_until_odd_boundary(8000,1).
automation_state(false,2). takeover_request(true,2). audio(true,2). time_until_odd_boundary(5600,2).
was(world,automation,true,1). was(world,takeover_request,false,1). was(world,audio_signal,false,1).
was(driver,automation,true,1). was(driver,takeover_request,false,1). was(driver,audio_signal,false,1).
was(world,on_lane("ego",-3),true,1). was(driver,on_lane("ego",-3),true,1). was(world,sensed_since("ego"),0,1).
was(world,automation,true,2). was(world,takeover_request,true,2). was(world,audio_signal,true,2).
was(driver,automation,true,2). was(driver,takeover_request,true,2). was(driver,audio_signal,true,2).
was(world,curr_task(build_sit_aware),true,2). was(driver,curr_task(build_sit_aware),true,2).
was(world,on_lane("ego",-3),true,2). was(driver,on_lane("ego",-3),true,2). was(world,sensed_since("ego"),0,2).
% must: holds_at(world,automation,true,0)
% must: holds_at(world,takeover_request,false,0)
% must: holds_at(world,audio_signal,false,0)
% must_not: holds_at(_,automation,false,0)
% must_not: holds_at(_,takeover_request,true,0)
% must_not: holds_at(_,audio_signal,true,0)
% must_not: holds_at(_,curr_task(_),_,0)
% must: holds_at(world,curr_task(build_sit_aware),true,1)
% must: holds_at(driver,curr_task(build_sit_aware),true,1)
% must: holds_at(world,curr_task(change_lane),true,2)
% must: holds_at(driver,curr_task(change_lane),true,2)
