% The reach is the ego car's own: the other cars' speeds give no braking travel. A
% congested road: the ego car at 800 cm/s, its leader c (same lane, 30 m ahead) at
% 400 cm/s and a on the target lane at 1500 cm/s.
% Ego: 800 x 1000 <= 300 x 3000, so it stops within the horizon, after
% 800^2 / (2 x 300) = 1066 cm (1066.7 floored): from 10000 to 11066. Accelerating it gets
% to 10000 + 800 x 3 + 200 x 9 / 2 = 13300. (c would stop after 400^2 / 600 = 266 cm;
% a would brake 1500 x 3 - 300 x 9 / 2 = 3150 cm: neither is a braking travel of the ego.)
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("c",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
was(world,on_lane("ego",-3),true,1).
sensed("ego",-3,10000,-800,800,1). sensed("c",-3,13000,-800,400,1).
row_first(-3,r("ego",sensed),1). row_next(-3,r("ego",sensed),r("c",sensed),1).
sensed("a",-2,8000,-480,1500,1).
row_first(-2,r("a",sensed),1).
% must: braking_travel(world,1066,1)
% exact: braking_travel/3
% must: reach(world,11066,13300,1)
% exact: reach/4
