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
ahead_flag(W, E, 1, T) :- rel_long(W, E, ahead, T).
ahead_flag(W, E, 0, T) :- at(W, E, _, _, _, _, T), not rel_long(W, E, ahead, T).
behind_flag(W, E, 1, T) :- rel_long(W, E, behind, T).
behind_flag(W, E, 0, T) :- at(W, E, _, _, _, _, T), not rel_long(W, E, behind, T).

ahead_count(W, E, N, T)  :- first(W, _, E, T), ahead_flag(W, E, N, T).
ahead_count(W, B, N+K, T) :- ahead_count(W, A, N, T), next(W, A, B, T), ahead_flag(W, B, K, T).
behind_count(W, E, N, T)  :- last(W, _, E, T), behind_flag(W, E, N, T).
behind_count(W, A, N+K, T) :- behind_count(W, B, N, T), next(W, A, B, T), behind_flag(W, A, K, T).

%*! rel_order(W,E,N,T)
N = 1 + the number of vehicles between E and the ego vehicle on E's lane, counted on E's side (ahead or behind). Overlapping vehicles have no order.
*%
rel_order(W, E, N, T) :- rel_long(W, E, ahead, T), ahead_count(W, E, N, T).
rel_order(W, E, N, T) :- rel_long(W, E, behind, T), behind_count(W, E, N, T).
