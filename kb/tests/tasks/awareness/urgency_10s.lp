% Exactly urgency_horizon_ms = 10000 ms left is not yet urgent: the ego (centre 10000, front
% bumper 10240, 25 m/s) has 25000 cm to the end of its lane -2 at 35240, i.e.
% 25000 * 1000 / 2500 = 10000 ms. The driver did not hear the take-over request (no chime
% heard), so the change to the empty lane -1 is a missed lane change of
% prio_missed_lane_change = 30 + urgency 0 (80 x (10000 - 10000) / 10000 would be 0 too).
now(1). step(0,1). clock(1,1000).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(true,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,true,1). was(world,curr_task(build_sit_aware),true,1).
was(driver,takeover_request,false,1).
lane(-1). lane(-2). lane_end(-2,35240).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: time_left(10000,1)
% must: urgency(0,1)
% exact: urgency/2
% must: divergence(missed_lane_change,change_lane(-2,-1,empty(-1)),30,1)
% exact: divergence/4
