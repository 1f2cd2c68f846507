% A carriageway of three lanes driven against the reference line (the left-hand lanes 1..3 of an
% OpenDRIVE road, the reference line at the median on the driver's left): lane 1 is the fast lane
% next to the median, 3 the slow lane on the right. The ego car on the middle lane 2 has lane 1 on
% its left and lane 3 on its right; a lane that ends still ends where it does.
against_reference_line.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(1). lane(2). lane(3). lane_end(3,90000).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("l","car"). dimension("l",450,180). entity("r","car"). dimension("r",450,180).
sensed("ego",2,10000,-480,3000,1).
sensed("l",1,13000,-160,3000,1).
sensed("r",3,8000,-800,3000,1).
row_first(2,r("ego",sensed),1). row_first(1,r("l",sensed),1). row_first(3,r("r",sensed),1).
automation_state(true,1). takeover_request(false,1).
% must: left_of(1,2)
% must: left_of(2,3)
% must_not: left_of(2,1)
% must_not: left_of(3,2)
% must_not: adjacent(1,3)
% must: rel_lane(world,"l",left,1)
% must: rel_lane(world,"r",right,1)
% must_not: rel_lane(world,"l",right,1)
% must_not: rel_lane(world,"r",left,1)
% must: usable_to(3,90000)
