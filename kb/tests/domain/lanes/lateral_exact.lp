% The lateral order of the lanes on both sides of the reference line, exactly.
% OpenDRIVE lanes -2,-1 (right of the reference line) keep their id as lateral
% index, lanes 1,2 (left of it) shift down by one to close the hole at 0:
% -2 -> -2, -1 -> -1, 1 -> 0, 2 -> 1. So each lane has one lateral index, the lane
% to the left of L is the one whose index is one higher (-1 of -2, 1 of -1, 2 of 1),
% and adjacency is that relation both ways; no lane is left of or next to itself.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-2). lane(-1). lane(1). lane(2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-1,10000,-160,3000,1).
row_first(-1,r("ego",sensed),1).
automation_state(true,1). takeover_request(false,1).
% exact: lateral/2
% must: lateral(-2,-2)
% must: lateral(-1,-1)
% must: lateral(1,0)
% must: lateral(2,1)
% exact: left_of/2
% must: left_of(-1,-2)
% must: left_of(1,-1)
% must: left_of(2,1)
% exact: adjacent/2
% must: adjacent(-1,-2)
% must: adjacent(-2,-1)
% must: adjacent(1,-1)
% must: adjacent(-1,1)
% must: adjacent(2,1)
% must: adjacent(1,2)
