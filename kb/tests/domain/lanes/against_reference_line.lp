% The ego car drives against the reference line (its lanes have positive ids): seen from the driver's
% seat the road is mirrored. Lane 1 is next to the reference line, which is on the driver's left, so
% lane 2 (farther from it) is to the right of lane 1, and across the reference line lane -1 is to the
% left of lane 1 and lane -2 left of -1. From right to left: 2, 1, -1, -2.
against_reference_line.
lane(-2). lane(-1). lane(1). lane(2).
% exact: lateral/2
% must: lateral(2,-2)
% must: lateral(1,-1)
% must: lateral(-1,0)
% must: lateral(-2,1)
% exact: left_of/2
% must: left_of(1,2)
% must: left_of(-1,1)
% must: left_of(-2,-1)
% exact: adjacent/2
% must: adjacent(1,2)
% must: adjacent(2,1)
% must: adjacent(-1,1)
% must: adjacent(1,-1)
% must: adjacent(-1,-2)
% must: adjacent(-2,-1)
