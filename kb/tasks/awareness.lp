% ============================================================================
% tasks/awareness.lp -- the model comparison (SituMODEL): the driver view
% against the world view, the diverging elements and the L1-L3 scores.
%
% Input : vehicle/3, at/7, front/4, usable_to/2, time_until_odd_boundary/2,
%         rel_long/4, rel_lane/4, rel_order/4, gap/3,
%         gap_lane/4, possible/3, holds_at/4 (perceived(E), known(E)),
%         lane_change_task/2, ego/1.
% Output: relevant_in/3, relevant/2, weight/3, impossible/2, unchecked/2,
%         time_left/2, urgency/2,
%         divergence/4, attention_target/2, vehicle_status/3, score/3.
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

%*! relevant_in(W,E,T)
In view W vehicle E is in a place that matters for the take-over: on the ego lane or a lane next to it, within the relevance range.
*%
relevant_in(W, E, T) :- vehicle(W, E, T), rel_lane(W, E, _, T), ego(Ego),
                        at(W, E, _, X, _, _, T), at(W, Ego, _, XE, _, _, T),
                        X - XE <= relevance_ahead_cm, XE - X <= relevance_behind_cm.

%*! relevant(E,T)
Vehicle E matters for the take-over: it is sensed, and it is in a relevant place in the world view or the driver believes it in one (a car believed beside the ego car blocks that lane in the driver's mind, wherever it really is).
*%
relevant(E, T) :- relevant_in(world, E, T).
relevant(E, T) :- relevant_in(driver, E, T), vehicle(world, E, T).

% Weight of a relevant vehicle, in each view that holds it: 20 on a lane the
% ego may change to (during a lane-change task), 10 on the ego lane, plus 10
% for overlapping (alongside) down to 1 for the tenth in line. A vehicle weighs
% what it weighs in the view where it matters most.
lane_weight(W, E, 20, T) :- relevant(E, T), rel_lane(W, E, left, T), lane_change_task(world, T).
lane_weight(W, E, 20, T) :- relevant(E, T), rel_lane(W, E, right, T), lane_change_task(world, T).
lane_weight(W, E, 10, T) :- relevant(E, T), rel_lane(W, E, same, T).
lane_weight(W, E, 0, T)  :- relevant(E, T), vehicle(W, E, T), not lane_weight(W, E, 20, T), not lane_weight(W, E, 10, T).
near_weight(W, E, 10, T) :- relevant(E, T), rel_long(W, E, overlapping, T).
near_weight(W, E, 11 - N, T) :- relevant(E, T), rel_order(W, E, N, T), N <= 10.
near_weight(W, E, 0, T)      :- relevant(E, T), rel_order(W, E, N, T), N > 10.

%*! weight(E,N,T)
How much the relevant vehicle E matters for the task (the larger of its weights in the two views).
*%
weight(E, M, T) :- relevant(E, T), M = #max{ LW + NW : lane_weight(W, E, LW, T), near_weight(W, E, NW, T) }.

believed(E, T) :- vehicle(driver, E, T).
perceived_ever(E, T) :- now(T), holds_at(driver, perceived(E), true, T).

%*! divergence(Kind,Element,Priority,T)
The driver's picture differs from the sensed scene in Element (a vehicle id, gap(A,B), or change_lane(L1,L2,Loc) for a lane change of the ego car), of the given Kind, weighted by Priority (higher first). Kinds: unperceived_vehicle, forgotten_vehicle, position_error, wrong_lane, phantom_gap, impossible_lane_change, missed_lane_change.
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
% (Only while the world has the lane-change task too: without it, looking would not help.)
unchecked(change_lane(E,L1,L2,empty(L2)), T) :- impossible(change_lane(E,L1,L2,empty(L2)), T), lane_change_task(world, T).
% A lane change is named change_lane(L1,L2,Loc) in the divergences (the ego car is implied).
divergence(impossible_lane_change, change_lane(L1,L2,Loc), prio_impossible_lane_change + U, T) :-
    impossible(change_lane(E,L1,L2,Loc), T), not unchecked(change_lane(E,L1,L2,Loc), T), urgency(U, T).
divergence(impossible_lane_change, change_lane(L1,L2,Loc), prio_unchecked_lane_change + U, T) :-
    unchecked(change_lane(_,L1,L2,Loc), T), urgency(U, T).
divergence(missed_lane_change, change_lane(L1,L2,Loc), prio_missed_lane_change + U, T) :-
    possible(world, change_lane(E,L1,L2,Loc), T), not possible(driver, change_lane(E,L1,L2,Loc), T), urgency(U, T).

% ---------------------------------------------------------------------------
% Time-critical priorities: a lane-change divergence matters more the less time
% is left, until the ego's lane ends (at its current speed) or until the ODD
% boundary (the take-over budget), whichever comes first. Within the last
% urgency_horizon_ms its priority grows linearly up to prio_urgency_max more;
% with the defaults a missed lane change 4 s before the lane end (30 + 48)
% outranks an unseen car six places ahead on the ego lane (60 + 10 + 5).

%*! urgency_horizon_ms
Time left (ms) below which the lane-change divergences become more urgent.
*%
#const urgency_horizon_ms = 10000.

%*! prio_urgency_max
The most a lane-change divergence gains in priority when no time is left.
*%
#const prio_urgency_max = 80.

%*! time_left(Ms,T)
Time left for the lane change (ms): the smaller of the time until the ego's front bumper reaches the end of its lane at its current speed (a lane end more than 20 km ahead does not count: kept inside 32 bits) and the time until the ODD boundary. Absent when neither is known.
*%
time_budget(B, T) :- ego(E), lane_of(world, E, L, T), usable_to(L, S), front(world, E, F, T),
                     at(world, E, _, _, _, V, T), V > 0, S - F <= 2000000, B = (S - F) * 1000 / V.
time_budget(B, T) :- time_until_odd_boundary(B, T).
time_left(B, T) :- time_budget(B, T), not shorter_budget(B, T).
shorter_budget(B, T) :- time_budget(B, T), time_budget(B2, T), B2 < B.

%*! urgency(U,T)
What a lane-change divergence gains in priority at frame T: prio_urgency_max x (urgency_horizon_ms - time left) / urgency_horizon_ms within the horizon, prio_urgency_max when no time is left, else 0.
*%
urgency(prio_urgency_max * (urgency_horizon_ms - B) / urgency_horizon_ms, T) :-
    time_left(B, T), B < urgency_horizon_ms, B > 0.
urgency(prio_urgency_max, T) :- time_left(B, T), B <= 0.
urgency(0, T) :- now(T), not urgent(T).
urgent(T) :- time_left(B, T), B < urgency_horizon_ms.
urgent(T) :- time_left(B, T), B <= 0.

%*! attention_target(X,T)
The element an HMI should point the driver at: that of the divergence with the highest priority; among equal priorities the least (kind, element) in clingo's term order (the order the host lists the divergences in).
*%
top_priority(P, T) :- now(T), P = #max{ Q : divergence(_, _, Q, T) }, divergence(_, _, P, T).
first_divergence(M, T) :- top_priority(P, T), M = #min{ d(K,X) : divergence(K, X, P, T) }.
attention_target(X, T) :- first_divergence(d(_,X), T).

%*! vehicle_status(E,S,T)
What the driver makes of each sensed vehicle E, for an HMI or a report to colour it: known (relevant, believed on the right lane at about the right place), wrong (relevant, believed but on another lane or at another place), missed (relevant, not in the driver's mind) or not_relevant.
*%
wrong_belief(E, T) :- divergence(wrong_lane, E, _, T).
wrong_belief(E, T) :- divergence(position_error, E, _, T).
vehicle_status(E, known, T)        :- relevant(E, T), believed(E, T), not wrong_belief(E, T).
vehicle_status(E, wrong, T)        :- relevant(E, T), believed(E, T), wrong_belief(E, T).
vehicle_status(E, missed, T)       :- relevant(E, T), not believed(E, T).
vehicle_status(E, not_relevant, T) :- vehicle(world, E, T), not relevant(E, T).

% ---------------------------------------------------------------------------
% Scores in permille (the host prints them as 0..1).

n_relevant(N, T) :- now(T), N = #count{ E : relevant(E, T) }.
n_known(N, T)    :- now(T), N = #count{ E : relevant(E, T), believed(E, T) }.
n_correct(N, T)  :- now(T), N = #count{ E : relevant(E, T), believed(E, T),
                                         not wrong_belief(E, T) }.
relevant_lane(L, T) :- ego(Ego), lane_of(world, Ego, LE, T), lane(L), adjacent(L, LE).
relevant_lane(L, T) :- ego(Ego), lane_of(world, Ego, L, T).
% A gap counts for L2 where the take-over happens: on a relevant lane, next to a
% task-relevant vehicle (as phantom gaps do), not 300 m ahead.
relevant_gap(gap(A,B), T) :- gap_lane(world, gap(A,B), L, T), relevant_lane(L, T), relevant(A, T).
relevant_gap(gap(A,B), T) :- gap_lane(world, gap(A,B), L, T), relevant_lane(L, T), relevant(B, T).
n_world_gaps(N, T) :- now(T), N = #count{ G : relevant_gap(G, T) }.
n_seen_gaps(N, T)  :- now(T), N = #count{ G : relevant_gap(G, T), gap(driver, G, T) }.
n_phantom(N, T)    :- now(T), N = #count{ G : divergence(phantom_gap, G, _, T) }.
n_proj_union(N, T) :- now(T), N = #count{ C : possible(world, C, T) ; C : possible(driver, C, T) }.
n_proj_both(N, T)  :- now(T), N = #count{ C : possible(world, C, T), possible(driver, C, T) }.

ratio(0, 0, 1000).
ratio(A, B, 1000 * A / B) :- ratio_needed(A, B), B > 0.
ratio_needed(K, N) :- n_known(K, T), n_relevant(N, T).
ratio_needed(C + S, N + G + P) :- n_correct(C, T), n_seen_gaps(S, T), n_relevant(N, T), n_world_gaps(G, T), n_phantom(P, T).
ratio_needed(B, U) :- n_proj_both(B, T), n_proj_union(U, T).

%*! score(Level,Permille,T)
Awareness scores: l1 perception (the relevant vehicles the driver has in mind), l2 interpretation (the relevant vehicles believed on the right lane at about the right place, and the gaps next to relevant vehicles on the relevant lanes, against phantom gaps), l3 projection (agreement of the possible lane changes, Jaccard index). 1000 = fully aware; a level with nothing to know is 1000. l3 is `none` (null in the output: "no task") while neither view has a lane-change task: there is nothing to project, which is not perfect projection.
*%
score(l1, R, T) :- n_known(K, T), n_relevant(N, T), ratio(K, N, R).
score(l2, R, T) :- n_correct(C, T), n_seen_gaps(S, T), n_relevant(N, T), n_world_gaps(G, T), n_phantom(P, T),
                   ratio(C + S, N + G + P, R).
projection_task(T) :- lane_change_task(_, T).
score(l3, R, T) :- projection_task(T), n_proj_both(B, T), n_proj_union(U, T), ratio(B, U, R).
score(l3, none, T) :- now(T), not projection_task(T).
