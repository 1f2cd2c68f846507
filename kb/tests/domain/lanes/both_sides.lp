% Lanes on both sides of the reference line: -1 and 1 are adjacent across it; 0 is no lane.
lane(-2). lane(-1). lane(1). lane(2).
% must: adjacent(-1,1)
% must: adjacent(1,-1)
% must: left_of(1,-1)
% must: left_of(2,1)
% must: adjacent(1,2)
% must: lateral(1,0)
% must_not: adjacent(-1,2)
% must_not: adjacent(-2,1)
% must_not: left_of(-1,1)
