% A car that comes to a standstill exactly at the horizon. With the horizon tuned to
% 2.5 s, an ego car at 750 cm/s (27 km/h, a jam) braking at 300 cm/s^2 stops after
% 750 / 300 = 2.5 s: V x 1000 = 750000 = 300 x 2500, the boundary case, which belongs
% to the stopping formula (V <= lc_max_decel x horizon): 750^2 / (2 x 300) = 937.5,
% floored to 937 cm. (The constant-deceleration formula gives the same 937.5 but
% rounds its halves the other way: 750 x 2.5 - 300 x 6250 / 2000 = 1875 - 937 = 938.)
% reach: 10000 + 937 = 10937 to the constant-speed 10000 + 750 x 2.5 = 11875 plus
% 200 x 6250 / 2000 = 625: 12500.
% const: lc_horizon_ms=2500
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
was(world,on_lane("ego",-3),true,1).
sensed("ego",-3,10000,-800,750,1).
row_first(-3,r("ego",sensed),1).
% must: braking_travel(world,937,1)
% exact: braking_travel/3
% must: reach(world,10937,12500,1)
% exact: reach/4
