% A standing ego car is not running out of time to its lane end: its speed reads -3 cm/s
% (sensor noise at standstill), 50 m before the end of its lane -2 (front bumper 10240, end
% 15240). Only a positive speed gives a time budget: none here, the urgency is 0, and the
% missed lane change to the empty lane -1 (the driver did not hear the take-over request)
% has priority prio_missed_lane_change = 30.
now(1). step(0,1). clock(1,1000).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(true,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,true,1). was(world,curr_task(build_sit_aware),true,1).
was(driver,takeover_request,false,1).
lane(-1). lane(-2). lane_end(-2,15240).
sensed("ego",-2,10000,-480,-3,1).
row_first(-2,r("ego",sensed),1).
% must_not: time_budget(_,1)
% must: urgency(0,1)
% exact: urgency/2
% must: divergence(missed_lane_change,change_lane(-2,-1,empty(-1)),30,1)
% exact: divergence/4
