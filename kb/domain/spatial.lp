% ============================================================================
% domain/spatial.lp -- the egocentric spatial configuration R (paper §3.1).
%
% Input : at/7, front/4, rear/4, next/4, first/4, last/4, left_of/2, ego/1.
% Output: rel_long/4, rel_lane/4, rel_order/4.
% ============================================================================

%*! rel_long(W,E,D,T)
Relative longitudinal direction D of vehicle E to the ego vehicle, by the bumpers along the road: ahead (E's rear bumper at or beyond the ego's front bumper), behind (E's front bumper at or before the ego's rear bumper), otherwise overlapping (e.g. a truck alongside).
*%
rel_long(W, E, ahead, T)  :- vehicle(W, E, T), ego(Ego), rear(W, E, R, T), front(W, Ego, F, T), R >= F.
rel_long(W, E, behind, T) :- vehicle(W, E, T), ego(Ego), front(W, E, F, T), rear(W, Ego, R, T), F <= R.
rel_long(W, E, overlapping, T) :- vehicle(W, E, T), not rel_long(W, E, ahead, T), not rel_long(W, E, behind, T).

%*! rel_lane(W,E,D,T)
Relative lane D of vehicle E seen from the driver's seat: same, left (the lane directly to the left) or right. Farther lanes have no rel_lane.
*%
rel_lane(W, E, same, T)  :- vehicle(W, E, T), ego(Ego), lane_of(W, E, L, T), lane_of(W, Ego, L, T).
rel_lane(W, E, left, T)  :- vehicle(W, E, T), ego(Ego), lane_of(W, E, L, T), lane_of(W, Ego, LE, T), left_of(L, LE).
rel_lane(W, E, right, T) :- vehicle(W, E, T), ego(Ego), lane_of(W, E, L, T), lane_of(W, Ego, LE, T), left_of(LE, L).

% Counting along each lane, once forward (vehicles ahead of the ego) and once
% backward (vehicles behind it): linear in the vehicles of the lane.
% ahead_count(W,E,N,T): N vehicles ahead of the ego from the rear of E's lane up to E.
ahead_count(W, E, 1, T)   :- first(W, _, E, T), rel_long(W, E, ahead, T).
ahead_count(W, E, 0, T)   :- first(W, _, E, T), not rel_long(W, E, ahead, T).
ahead_count(W, B, N+1, T) :- ahead_count(W, A, N, T), next(W, A, B, T), rel_long(W, B, ahead, T).
ahead_count(W, B, N, T)   :- ahead_count(W, A, N, T), next(W, A, B, T), not rel_long(W, B, ahead, T).
% behind_count(W,E,N,T): N vehicles behind the ego from the front of E's lane back to E.
behind_count(W, E, 1, T)   :- last(W, _, E, T), rel_long(W, E, behind, T).
behind_count(W, E, 0, T)   :- last(W, _, E, T), not rel_long(W, E, behind, T).
behind_count(W, A, N+1, T) :- behind_count(W, B, N, T), next(W, A, B, T), rel_long(W, A, behind, T).
behind_count(W, A, N, T)   :- behind_count(W, B, N, T), next(W, A, B, T), not rel_long(W, A, behind, T).

%*! rel_order(W,E,N,T)
N = 1 + the number of vehicles between E and the ego vehicle on E's lane, counted on E's side (ahead or behind). Overlapping vehicles have no order.
*%
rel_order(W, E, N, T) :- rel_long(W, E, ahead, T), ahead_count(W, E, N, T).
rel_order(W, E, N, T) :- rel_long(W, E, behind, T), behind_count(W, E, N, T).
