% Past the lane end the urgency stays at prio_urgency_max = 80: it does not keep growing.
% The ego (centre 10000, front bumper 10240, 10 m/s) is 500 cm past the end of its lane -2
% (9740): -500 * 1000 / 1000 = -500 ms left. (The linear term would give
% 80 x 10500 / 10000 = 84, but it holds only while time is left.) The missed lane change to
% the empty lane -1 (the driver did not hear the take-over request) has priority 30 + 80 = 110.
now(1). step(0,1). clock(1,1000).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(true,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,true,1). was(world,curr_task(build_sit_aware),true,1).
was(driver,takeover_request,false,1).
lane(-1). lane(-2). lane_end(-2,9740).
sensed("ego",-2,10000,-480,1000,1).
row_first(-2,r("ego",sensed),1).
% must: time_left(-500,1)
% must: urgency(80,1)
% exact: urgency/2
% must: divergence(missed_lane_change,change_lane(-2,-1,empty(-1)),110,1)
% exact: divergence/4
