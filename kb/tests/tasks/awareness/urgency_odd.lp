% The take-over budget counts too: the lane end is 300 m (12 s) ahead, but only 2.5 s
% remain until the ODD boundary: time left 2500 ms, urgency 80 x 7500 / 10000 = 60, so
% the missed lane change has priority 30 + 60 = 90.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane_end(-2,40240).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(true,1). audio(false,1). time_until_odd_boundary(2500,1).
was(W,automation,true,1) :- view(W).
was(world,takeover_request,true,1). was(world,curr_task(build_sit_aware),true,1).
was(driver,takeover_request,false,1).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: time_budget(12000,1)
% must: time_left(2500,1)
% must: urgency(60,1)
% must: divergence(missed_lane_change,change_lane(-2,-1,empty(-1)),90,1)
% must_not: time_left(12000,1)
