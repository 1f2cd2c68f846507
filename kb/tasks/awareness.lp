% ============================================================================
% tasks/awareness.lp -- the model comparison (SituMODEL): the driver view
% against the world view, the diverging elements and the L1-L3 scores.
%
% Input : vehicle/3, at/7, rel_long/4, rel_lane/4, rel_order/4, gap/3,
%         gap_lane/4, possible/3, holds_at/4 (perceived(E), known(E)),
%         lane_change_task/2, ego/1.
% Output: relevant/2, impossible/2, unchecked/2, divergence/4, score/3.
%
% Priorities weight what matters for the current task: a lane change the
% driver believes possible but is not comes first (unless the driver merely
% has not looked at that lane: then the vehicles missed there come first);
% vehicles count more on the lanes the ego car may change to, and the closer
% they are (rel_order 1, or alongside) the more.
% ============================================================================

%*! relevance_ahead_cm
Vehicles up to this far ahead of the ego car (cm) are task relevant (on the ego lane and its neighbours).
*%
#const relevance_ahead_cm = 15000.

%*! relevance_behind_cm
Vehicles up to this far behind the ego car (cm) are task relevant.
*%
#const relevance_behind_cm = 10000.

%*! position_tolerance_cm
A believed position off by more than this (cm) along the road is a position error.
*%
#const position_tolerance_cm = 500.

% Base priorities of the divergence kinds (tuning knobs; keep impossible_lane_change highest).
#const prio_impossible_lane_change = 100.
#const prio_unchecked_lane_change = 58.
#const prio_phantom_gap = 80.
#const prio_unperceived_vehicle = 60.
#const prio_forgotten_vehicle = 55.
#const prio_wrong_lane = 50.
#const prio_position_error = 40.
#const prio_missed_lane_change = 30.

%*! relevant(E,T)
Vehicle E matters for the take-over: on the ego lane or a lane next to it, within the relevance range.
*%
relevant(E, T) :- vehicle(world, E, T), rel_lane(world, E, _, T), ego(Ego),
                  at(world, E, _, X, _, _, T), at(world, Ego, _, XE, _, _, T),
                  X - XE <= relevance_ahead_cm, XE - X <= relevance_behind_cm.

% Weight of a vehicle: 20 on a lane the ego may change to (during a lane-change
% task), 10 on the ego lane, plus 10 for overlapping (alongside) down to 1 for
% the tenth in line.
lane_weight(E, 20, T) :- relevant(E, T), rel_lane(world, E, left, T), lane_change_task(world, T).
lane_weight(E, 20, T) :- relevant(E, T), rel_lane(world, E, right, T), lane_change_task(world, T).
lane_weight(E, 10, T) :- relevant(E, T), rel_lane(world, E, same, T).
lane_weight(E, 0, T)  :- relevant(E, T), not lane_weight(E, 20, T), not lane_weight(E, 10, T).
near_weight(E, 10, T) :- relevant(E, T), rel_long(world, E, overlapping, T).
near_weight(E, 11 - N, T) :- relevant(E, T), rel_order(world, E, N, T), N <= 10.
near_weight(E, 0, T)      :- relevant(E, T), rel_order(world, E, N, T), N > 10.
weight(E, LW + NW, T) :- lane_weight(E, LW, T), near_weight(E, NW, T).

believed(E, T) :- vehicle(driver, E, T).
perceived_ever(E, T) :- now(T), holds_at(driver, perceived(E), true, T).

%*! divergence(Kind,Element,Priority,T)
The driver's picture differs from the sensed scene in Element, of the given Kind, weighted by Priority (higher first). Kinds: unperceived_vehicle, forgotten_vehicle, position_error, wrong_lane, phantom_gap, impossible_lane_change, missed_lane_change.
*%
divergence(unperceived_vehicle, E, prio_unperceived_vehicle + W, T) :-
    weight(E, W, T), not perceived_ever(E, T).
divergence(forgotten_vehicle, E, prio_forgotten_vehicle + W, T) :-
    weight(E, W, T), perceived_ever(E, T), not believed(E, T).
divergence(wrong_lane, E, prio_wrong_lane + W, T) :-
    weight(E, W, T), lane_of(driver, E, LD, T), lane_of(world, E, LW, T), LD != LW.
divergence(position_error, E, prio_position_error + W, T) :-
    weight(E, W, T), at(driver, E, L, XD, _, _, T), at(world, E, L, XW, _, _, T),
    |XD - XW| > position_tolerance_cm.
% A phantom gap matters where the take-over happens: next to a task-relevant vehicle.
phantom(gap(A,B), T) :- gap(driver, gap(A,B), T), not gap(world, gap(A,B), T).
divergence(phantom_gap, gap(A,B), prio_phantom_gap, T) :- phantom(gap(A,B), T), relevant(A, T).
divergence(phantom_gap, gap(A,B), prio_phantom_gap, T) :- phantom(gap(A,B), T), relevant(B, T).
impossible(C, T) :- possible(driver, C, T), not possible(world, C, T).
% Believing a lane empty only because one has not looked at it: the vehicles
% missed there rank first (pointing at them is what helps), then this.
unchecked(change_lane(E,L1,L2,empty(L2)), T) :- impossible(change_lane(E,L1,L2,empty(L2)), T).
divergence(impossible_lane_change, C, prio_impossible_lane_change, T) :- impossible(C, T), not unchecked(C, T).
divergence(impossible_lane_change, C, prio_unchecked_lane_change, T) :- unchecked(C, T).
divergence(missed_lane_change, C, prio_missed_lane_change, T) :-
    possible(world, C, T), not possible(driver, C, T).

% ---------------------------------------------------------------------------
% Scores in permille (the host prints them as 0..1).

n_relevant(N, T) :- now(T), N = #count{ E : relevant(E, T) }.
n_known(N, T)    :- now(T), N = #count{ E : relevant(E, T), believed(E, T) }.
n_correct(N, T)  :- now(T), N = #count{ E : relevant(E, T), believed(E, T),
                                         not divergence(wrong_lane, E, _, T),
                                         not divergence(position_error, E, _, T) }.
relevant_lane(L, T) :- ego(Ego), lane_of(world, Ego, LE, T), lane(L), adjacent(L, LE).
relevant_lane(L, T) :- ego(Ego), lane_of(world, Ego, L, T).
n_world_gaps(N, T) :- now(T), N = #count{ G : gap(world, G, T), gap_lane(world, G, L, T), relevant_lane(L, T) }.
n_seen_gaps(N, T)  :- now(T), N = #count{ G : gap(world, G, T), gap_lane(world, G, L, T), relevant_lane(L, T), gap(driver, G, T) }.
n_phantom(N, T)    :- now(T), N = #count{ G : divergence(phantom_gap, G, _, T) }.
n_proj_union(N, T) :- now(T), N = #count{ C : possible(world, C, T) ; C : possible(driver, C, T) }.
n_proj_both(N, T)  :- now(T), N = #count{ C : possible(world, C, T), possible(driver, C, T) }.

ratio(0, 0, 1000).
ratio(A, B, 1000 * A / B) :- ratio_needed(A, B), B > 0.
ratio_needed(K, N) :- n_known(K, T), n_relevant(N, T).
ratio_needed(C + S, N + G + P) :- n_correct(C, T), n_seen_gaps(S, T), n_relevant(N, T), n_world_gaps(G, T), n_phantom(P, T).
ratio_needed(B, U) :- n_proj_both(B, T), n_proj_union(U, T).

%*! score(Level,Permille,T)
Awareness scores: l1 perception (the relevant vehicles the driver has in mind), l2 interpretation (the relevant vehicles believed on the right lane at about the right place, and the gaps on the relevant lanes, against phantom gaps), l3 projection (agreement of the possible lane changes, Jaccard index). 1000 = fully aware; a level with nothing to know is 1000.
*%
score(l1, R, T) :- n_known(K, T), n_relevant(N, T), ratio(K, N, R).
score(l2, R, T) :- n_correct(C, T), n_seen_gaps(S, T), n_relevant(N, T), n_world_gaps(G, T), n_phantom(P, T),
                   ratio(C + S, N + G + P, R).
score(l3, R, T) :- n_proj_both(B, T), n_proj_union(U, T), ratio(B, U, R).
