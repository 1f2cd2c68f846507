% Only the end of the ego's own lane is a deadline. The right lane -3 ends 100 m ahead of the
% ego's front bumper (at 20240; 4 s at 25 m/s), the ego lane -2 and the left lane -1 go on: no
% time left is known, the urgency is 0. The driver did not hear the take-over request: the
% changes to the empty lanes -1 and -3 are both missed (at constant speed the ego's centre is
% at 17500 after the 3 s horizon, before 20240 - 240 - 200 = 19800, the last place on -3),
% prio_missed_lane_change = 30 each.
now(1). step(0,1). clock(1,1000).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(true,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,true,1). was(world,curr_task(build_sit_aware),true,1).
was(driver,takeover_request,false,1).
lane(-1). lane(-2). lane(-3). lane_end(-3,20240).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must_not: time_budget(_,1)
% must: urgency(0,1)
% exact: urgency/2
% must: divergence(missed_lane_change,change_lane(-2,-1,empty(-1)),30,1)
% must: divergence(missed_lane_change,change_lane(-2,-3,empty(-3)),30,1)
% exact: divergence/4
