% Only a lane that ends has usable_to: lane -3 ends at a construction site at 120 m,
% lanes -1 and -2 do not end, so they have no usable_to at all (not an infinite one).
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2). lane(-3). lane_end(-3,12000).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,3000,1).
row_first(-2,r("ego",sensed),1).
automation_state(true,1). takeover_request(false,1).
% exact: usable_to/2
% must: usable_to(-3,12000)
