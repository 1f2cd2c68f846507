% No time left: the ego's front bumper (centre 10000 + 240) is exactly at the end of its
% lane -2 (10240), 0 ms at 25 m/s. Urgency = 80 x (10000 - 0) / 10000 = prio_urgency_max = 80,
% so the missed lane change to the empty lane -1 (the driver did not hear the take-over
% request) has priority 30 + 80 = 110.
now(1). step(0,1). clock(1,1000).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(true,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,true,1). was(world,curr_task(build_sit_aware),true,1).
was(driver,takeover_request,false,1).
lane(-1). lane(-2). lane_end(-2,10240).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: time_left(0,1)
% must: urgency(80,1)
% exact: urgency/2
% must: divergence(missed_lane_change,change_lane(-2,-1,empty(-1)),110,1)
% exact: divergence/4
