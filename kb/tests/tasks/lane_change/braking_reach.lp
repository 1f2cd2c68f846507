% The reach when braking at lc_max_decel = 300 cm/s^2 over lc_horizon_ms = 3000
% (accelerating at lc_max_accel = 200: + 200 x 9 / 2 = 900 cm past the constant-speed
% position). At 500 cm/s (frame 1) the car stops within the horizon (500 x 1000 <=
% 300 x 3000) after 500^2 / (2 x 300) = 416 cm; the old formula gave 1500 - 1350 = 150.
% At 2500 cm/s (frame 2) it does not stop: 2500 x 3 - 300 x 9 / 2 = 6150 cm.
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
automation_state(false,1). takeover_request(true,1).
was(world,curr_task(change_lane),true,1). was(driver,curr_task(change_lane),true,1).
sensed("ego",-3,10000,-800,500,1).
row_first(-3,r("ego",sensed),1).
now(2). step(1,2). clock(2,2000).
automation_state(false,2). takeover_request(true,2).
was(world,curr_task(change_lane),true,2).
sensed("ego",-3,20000,-800,2500,2).
row_first(-3,r("ego",sensed),2).
% must: braking_travel(world,416,1)
% must: reach(world,10416,12400,1)
% must: braking_travel(world,6150,2)
% must: reach(world,26150,28400,2)
% must_not: braking_travel(world,150,1)
% must_not: braking_travel(world,10416,2)
