% ============================================================================
% domain/gaps.lp -- gaps between vehicles (paper §3.1, O_gaps; §3.2 scene artefacts).
%
% Input : next/4, front/4, rear/4, lane_of/4, ego/1.
% Output: gap/3, gap_size/4, gap_lane/4.
%
% There is a gap between A and B when they are on the same lane, A behind B,
% and no other entity (the ego vehicle included) between them: B is next ahead
% of A in that view. Vehicles that touch or overlap leave no gap.
% ============================================================================

gap_extent(W, A, B, FA, RB, T) :- next(W, A, B, T), not ego(A), not ego(B),
                                  front(W, A, FA, T), rear(W, B, RB, T).

%*! gap(W,G,T)
G = gap(A,B) is a gap in view W at frame T: A directly behind B on one lane with free space between them.
*%
gap(W, gap(A,B), T) :- gap_extent(W, A, B, FA, RB, T), RB > FA.

%*! gap_size(W,G,Size,T)
The gap G is Size cm long, bumper to bumper.
*%
gap_size(W, gap(A,B), RB - FA, T) :- gap_extent(W, A, B, FA, RB, T), RB > FA.

%*! gap_lane(W,G,L,T)
The gap G lies on lane L.
*%
gap_lane(W, gap(A,B), L, T) :- gap(W, gap(A,B), T), lane_of(W, A, L, T).
