% ============================================================================
% domain/lanes.lp -- road and lanes (paper §3.1, O_lanes; OpenDRIVE ids).
%
% Input : lane/1, lane_end/2, against_reference_line/0.
% Output: adjacent/2, left_of/2, lateral/2, usable_to/2.
%
% OpenDRIVE numbers lanes outward from the reference line: -1,-2,... on its
% right, 1,2,... on its left, 0 is the reference line itself and never a lane.
% The road-aligned frame has x in the driving direction. Driving along the
% reference line, the lane to the left of L is L+1, and across the reference
% line -1 is next to 1. Driving against it (against_reference_line), left and
% right swap: from the driver's seat lane 1 is next to the reference line on
% the left, lane 2 right of lane 1, and lane -1 left of lane 1 across it.
% ============================================================================

%*! lateral(L,I)
I orders the lanes from right to left as the driver sees them, without the hole at 0. Driving along the reference line: -2 -> -2, -1 -> -1, 1 -> 0, 2 -> 1. Driving against it (against_reference_line), mirrored: 2 -> -2, 1 -> -1, -1 -> 0, -2 -> 1.
*%
lateral(L, L)    :- lane(L), L < 0, not against_reference_line.
lateral(L, L-1)  :- lane(L), L > 0, not against_reference_line.
lateral(L, -L)   :- lane(L), L > 0, against_reference_line.
lateral(L, -L-1) :- lane(L), L < 0, against_reference_line.

%*! left_of(L2,L1)
Lane L2 is the lane directly to the left of lane L1 (from the driver's seat).
*%
left_of(L2, L1) :- lateral(L1, I), lateral(L2, I+1).

%*! adjacent(L1,L2)
Lanes L1 and L2 are next to each other (consecutive ids on one side, or -1 and 1 across the reference line, in either driving direction); symmetric.
*%
adjacent(L1, L2) :- left_of(L1, L2).
adjacent(L1, L2) :- left_of(L2, L1).

%*! usable_to(L,S)
Lane L can be driven on up to station S (cm): the nearest end of the lane. Lanes without usable_to do not end.
*%
usable_to(L, S) :- lane(L), S = #min{ S1 : lane_end(L, S1) }, lane_end(L, _).
