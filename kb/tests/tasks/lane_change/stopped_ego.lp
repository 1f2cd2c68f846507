% Braking never takes the ego car backwards. Stopped (V = 0) its reach starts where it
% stands: 0 + 200 cm/s^2 x (3 s)^2 / 2 = 900 cm ahead at most. The free space behind the
% car "b" beside and behind it (front bumper at 9775) is out of reach; the old formula
% (X + V T - decel T^2 / 2 = 10000 - 1350) projected the car into it.
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("b",450,180).
automation_state(false,1). takeover_request(true,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
sensed("ego",-3,10000,-800,0,1).
sensed("b",-2,9550,-480,0,1).
row_first(-3,r("ego",sensed),1). row_first(-2,r("b",sensed),1).
% must: braking_travel(world,0,1)
% must: reach(world,10000,10900,1)
% must: candidate(world,change_lane("ego",-3,-2,ahead("b")),1)
% must: possible(world,change_lane("ego",-3,-2,ahead("b")),1)
% must_not: candidate(world,change_lane("ego",-3,-2,behind("b")),1)
% must_not: possible(world,change_lane("ego",-3,-2,behind("b")),1)
