% Time-critical priority of a missed lane change: the ego (front bumper at 10240, 25 m/s)
% has 300 m to the end of its lane -2, i.e. 12000 ms left (no ODD time given). The
% driver did not hear the take-over request, so the lane change to the empty lane -1
% is missed: priority prio_missed_lane_change (30) + urgency, where urgency = 80 x
% (10000 - time left) / 10000 within the last 10 s, 0 before, 80 once the time is up.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane_end(-2,40240).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(true,1). audio(false,1).
was(W,automation,true,1) :- view(W).
was(world,takeover_request,true,1). was(world,curr_task(build_sit_aware),true,1).
was(driver,takeover_request,false,1).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: time_left(12000,1)
% must: divergence(missed_lane_change,change_lane(-2,-1,empty(-1)),30,1)
% exact: divergence/4
