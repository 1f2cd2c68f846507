% A lane end more than 20 km ahead gives no time budget (the KB's arithmetic stays inside 32
% bits: 25 km x 1000 would not). The ego's front bumper is at 10240 (25 m/s), its lane -2
% ends at 2510240, 2500000 cm = 25 km ahead: no time left is known, the urgency is 0, and the
% missed lane change to the empty lane -1 (the driver did not hear the take-over request)
% has priority prio_missed_lane_change = 30.
now(1). step(0,1). clock(1,1000).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(true,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,true,1). was(world,curr_task(build_sit_aware),true,1).
was(driver,takeover_request,false,1).
lane(-1). lane(-2). lane_end(-2,2510240).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must_not: time_budget(_,1)
% must_not: time_left(_,1)
% must: urgency(0,1)
% exact: urgency/2
% must: divergence(missed_lane_change,change_lane(-2,-1,empty(-1)),30,1)
% exact: divergence/4
