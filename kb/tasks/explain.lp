% ============================================================================
% tasks/explain.lp -- why: the causes of every divergence.
%
% Input : divergence/4, unchecked/2 (tasks/awareness.lp), holds_at/4, occurs_at/3,
%         clock/2, at/7, lane_of/4, next/4, first/4, last/4, free/4, gap/3,
%         lane_change_task/2, candidate/3, possible/3, out_of_reach/3, lag_of/4,
%         lead_of/4, reach/4, lower_bound/5, upper_bound/5 (tasks/lane_change.lp),
%         sense/2, entity/2, vehicle/3, rel_lane/4, rel_long/4, left_of/2, lateral/2,
%         ego/1, checks_mirror/2, mirror_shows/3, blind_spot/3 (ec/mirrors.lp).
% Output: because/4, detail/6, space_vehicle/4; the history fluents sensed_since(E) (world),
%         last_lane_change(E) (world), last_fixation(E) (driver), last_look(L)
%         (driver), last_mirror_check(M) (driver).
%
% An HMI that points the driver at a car must be able to say why, and a study
% that sees L2 drop must see what the driver got wrong. Each divergence gets one
% or more causes because(Kind,Element,Cause,T), each with its details
% detail(Kind,Element,Cause,Key,Value,T). The causes are derived from the same
% atoms the divergence rests on; for the lane changes from the bounds that the
% projection's difference constraints are made of (tasks/lane_change.lp).
%
% Values carry their unit, so the host converts them to SI without knowing the
% vocabulary: ms(N) a time point or duration in ms (seconds in the output),
% cm(N) a station or length in cm (metres), cms(N) a speed in cm/s (m/s); other
% values (ids, lane numbers, constants) pass as they are.
% ============================================================================

% ---------------------------------------------------------------------------
% The history the causes rest on (fluents carried like any other).

%*! sensed_since(E)
World fluent: the time (ms) since when the sensors have seen E without a break (set when E appears, ended when it leaves).
*%
fluent_unit(sensed_since, ms).
initiates(world, appear(E), sensed_since(E), Ms, T) :- occurs_at(world, appear(E), T), clock(T, Ms).
terminates(world, leave(E), sensed_since(E), T) :- occurs_at(world, leave(E), T).

%*! last_lane_change(E)
World fluent: E's last lane change, lc(From,To,Ms).
*%
initiates(world, change_lane(E,L1,L2,Loc), last_lane_change(E), lc(L1,L2,Ms), T) :-
    occurs_at(world, change_lane(E,L1,L2,Loc), T), clock(T, Ms).
terminates(world, leave(E), last_lane_change(E), T) :- occurs_at(world, leave(E), T).

%*! last_fixation(E)
Driver fluent: when (ms) the driver last perceived E; unlike last_sensed(E) it outlives forgetting (until E is out of scope).
*%
fluent_unit(last_fixation, ms).
initiates(driver, sense(E), last_fixation(E), Ms, T) :- occurs_at(driver, sense(E), T), clock(T, Ms).
terminates(driver, out_of_scope(E), last_fixation(E), T) :- occurs_at(driver, out_of_scope(E), T).

%*! last_look(L)
Driver fluent: when (ms) the driver last perceived a vehicle on lane L.
*%
fluent_unit(last_look, ms).
occurs_at(driver, look_at_lane(L), T) :- sense(E, T), lane_of(world, E, L, T).
initiates(driver, look_at_lane(L), last_look(L), Ms, T) :- occurs_at(driver, look_at_lane(L), T), clock(T, Ms).

%*! last_mirror_check(M)
Driver fluent: when (ms) the driver last looked into mirror M (left, right, interior; a gaze stream's event check_mirror(M)).
*%
fluent_unit(last_mirror_check, ms).
occurs_at(driver, check_mirror(M), T) :- checks_mirror(M, T).
initiates(driver, check_mirror(M), last_mirror_check(M), Ms, T) :- occurs_at(driver, check_mirror(M), T), clock(T, Ms).

% ---------------------------------------------------------------------------
% Vehicles.

%*! because(Kind,Element,Cause,T)
The divergence (Kind,Element) at frame T has the cause Cause (see docs/KB.md for the causes of each kind; details in detail/6).
*%
%*! detail(Kind,Element,Cause,Key,Value,T)
A detail of a cause: Key = Value (with its unit: ms(N), cm(N), cms(N), or a plain value).
*%

% unperceived_vehicle: never fixated since it appeared.
because(unperceived_vehicle, E, never_fixated, T) :- divergence(unperceived_vehicle, E, _, T).
detail(unperceived_vehicle, E, never_fixated, since, ms(S), T) :-
    because(unperceived_vehicle, E, never_fixated, T), holds_at(world, sensed_since(E), S, T).
detail(unperceived_vehicle, E, never_fixated, in_range_for, ms(Ms - S), T) :-
    because(unperceived_vehicle, E, never_fixated, T), holds_at(world, sensed_since(E), S, T), clock(T, Ms).

% With a gaze stream, why it was not seen: it is in the blind spot (only a look
% over the shoulder shows it), or in a mirror's view (the exterior mirror of
% its side, else the interior one) and the driver never looked into that
% mirror, or not since it was last checked (at ms(L): it was not in view then).
because(unperceived_vehicle, E, in_blind_spot, T) :- divergence(unperceived_vehicle, E, _, T), blind_spot(_, E, T).
in_exterior_mirror(E, T) :- divergence(unperceived_vehicle, E, _, T), mirror_shows(M, E, T), M != interior.
mirror_of(E, M, T) :- divergence(unperceived_vehicle, E, _, T), mirror_shows(M, E, T), M != interior.
mirror_of(E, interior, T) :- divergence(unperceived_vehicle, E, _, T), mirror_shows(interior, E, T),
                             not in_exterior_mirror(E, T).
because(unperceived_vehicle, E, mirror_never_checked, T) :- mirror_of(E, M, T), not holds_at(driver, last_mirror_check(M), _, T).
because(unperceived_vehicle, E, mirror_unchecked, T) :- mirror_of(E, M, T), holds_at(driver, last_mirror_check(M), _, T).
detail(unperceived_vehicle, E, mirror_never_checked, mirror, M, T) :- mirror_of(E, M, T),
    not holds_at(driver, last_mirror_check(M), _, T).
detail(unperceived_vehicle, E, mirror_unchecked, mirror, M, T) :- mirror_of(E, M, T), holds_at(driver, last_mirror_check(M), _, T).
detail(unperceived_vehicle, E, mirror_unchecked, last_check, ms(L), T) :- mirror_of(E, M, T),
    holds_at(driver, last_mirror_check(M), L, T).

% forgotten_vehicle: last fixated at t, the retention time passed at t + retention_ms.
because(forgotten_vehicle, E, retention_passed, T) :- divergence(forgotten_vehicle, E, _, T).
detail(forgotten_vehicle, E, retention_passed, last_fixation, ms(L), T) :-
    because(forgotten_vehicle, E, retention_passed, T), holds_at(driver, last_fixation(E), L, T).
detail(forgotten_vehicle, E, retention_passed, forgotten_at, ms(L + retention_ms), T) :-
    because(forgotten_vehicle, E, retention_passed, T), holds_at(driver, last_fixation(E), L, T).

% position_error: believed at XD from the last fixation (speed then V0), actually at
% XW (speed now V1): it braked, accelerated, or (same speed) the belief drifted.
moved_unseen(E, XD, XW, V0, V1, T) :- divergence(position_error, E, _, T),
    at(driver, E, _, XD, _, V0, T), at(world, E, _, XW, _, V1, T).
because(position_error, E, braked_unseen, T)      :- moved_unseen(E, _, _, V0, V1, T), V1 < V0.
because(position_error, E, accelerated_unseen, T) :- moved_unseen(E, _, _, V0, V1, T), V1 > V0.
because(position_error, E, drifted_unseen, T)     :- moved_unseen(E, _, _, V, V, T).
position_detail(E, believed_x, cm(XD), T) :- moved_unseen(E, XD, _, _, _, T).
position_detail(E, actual_x, cm(XW), T)   :- moved_unseen(E, _, XW, _, _, T).
position_detail(E, speed_then, cms(V0), T) :- moved_unseen(E, _, _, V0, _, T).
position_detail(E, speed_now, cms(V1), T)  :- moved_unseen(E, _, _, _, V1, T).
position_detail(E, last_fixation, ms(L), T) :- moved_unseen(E, _, _, _, _, T), holds_at(driver, last_fixation(E), L, T).
detail(position_error, E, C, K, V, T) :- because(position_error, E, C, T), position_detail(E, K, V, T).

% wrong_lane: it changed lanes after the driver's last look at it, or (no such
% change in the record) it is simply believed on another lane.
changed_unseen(E, L1, L2, Ms, L0, T) :- divergence(wrong_lane, E, _, T),
    holds_at(world, last_lane_change(E), lc(L1,L2,Ms), T), holds_at(driver, last_fixation(E), L0, T), Ms > L0.
because(wrong_lane, E, changed_lane_unseen, T) :- changed_unseen(E, _, _, _, _, T).
detail(wrong_lane, E, changed_lane_unseen, from, L1, T) :- changed_unseen(E, L1, _, _, _, T).
detail(wrong_lane, E, changed_lane_unseen, to, L2, T)   :- changed_unseen(E, _, L2, _, _, T).
detail(wrong_lane, E, changed_lane_unseen, t, ms(Ms), T) :- changed_unseen(E, _, _, Ms, _, T).
detail(wrong_lane, E, changed_lane_unseen, last_fixation, ms(L0), T) :- changed_unseen(E, _, _, _, L0, T).
because(wrong_lane, E, believed_on_other_lane, T) :- divergence(wrong_lane, E, _, T), not because(wrong_lane, E, changed_lane_unseen, T).
detail(wrong_lane, E, believed_on_other_lane, believed_lane, LD, T) :-
    because(wrong_lane, E, believed_on_other_lane, T), lane_of(driver, E, LD, T).
detail(wrong_lane, E, believed_on_other_lane, actual_lane, LW, T) :-
    because(wrong_lane, E, believed_on_other_lane, T), lane_of(world, E, LW, T).

% ---------------------------------------------------------------------------
% Gaps.

% phantom_gap gap(A,B): in the world a vehicle X is between A and B: never seen,
% or it moved in after the driver last looked at it, or seen but believed
% elsewhere; or A and B are no longer next to each other on one lane at all.
% in_gap(A,B,X,T): X is the vehicle in it an HMI points at (space_vehicle/4, below).
in_space(world, d(phantom_gap,gap(A,B)), X, T) :- divergence(phantom_gap, gap(A,B), _, T), gap_lane(driver, gap(A,B), L, T),
                      lane_of(world, A, L, T), lane_of(world, B, L, T), next(world, A, X, T), X != B.
in_space(world, d(phantom_gap,gap(A,B)), Y, T) :- in_space(world, d(phantom_gap,gap(A,B)), X, T),
                      next(world, X, Y, T), Y != B.
in_gap(A, B, X, T) :- space_vehicle(world, d(phantom_gap,gap(A,B)), X, T).
moved_in(X, Ms, T) :- in_gap(_, _, X, T), holds_at(world, last_lane_change(X), lc(_,_,Ms), T),
                      holds_at(driver, last_fixation(X), L0, T), Ms > L0.
seen_before(X, T) :- in_gap(_, _, X, T), holds_at(driver, perceived(X), true, T).
because(phantom_gap, gap(A,B), unseen_vehicle_in_gap, T) :- in_gap(A, B, X, T), not seen_before(X, T).
because(phantom_gap, gap(A,B), moved_in_unseen, T)       :- in_gap(A, B, X, T), moved_in(X, _, T).
because(phantom_gap, gap(A,B), vehicle_in_gap, T)        :- in_gap(A, B, X, T), seen_before(X, T), not moved_in(X, _, T).
detail(phantom_gap, gap(A,B), C, vehicle, X, T) :- because(phantom_gap, gap(A,B), C, T), in_gap(A, B, X, T).
detail(phantom_gap, gap(A,B), moved_in_unseen, t, ms(Ms), T) :- in_gap(A, B, X, T), moved_in(X, Ms, T).
% A or B has left the gap's lane (unseen by the driver): to which lane, and when.
left_gap(A, B, X, L2, T) :- divergence(phantom_gap, gap(A,B), _, T), gap_lane(driver, gap(A,B), L, T),
                            gap_member(A, B, X), lane_of(world, X, L2, T), L2 != L.
gap_member(A, B, A) :- divergence(phantom_gap, gap(A,B), _, _).
gap_member(A, B, B) :- divergence(phantom_gap, gap(A,B), _, _).
because(phantom_gap, gap(A,B), vehicle_left, T) :- left_gap(A, B, _, _, T).
detail(phantom_gap, gap(A,B), vehicle_left, vehicle, X, T) :- left_gap(A, B, X, _, T).
detail(phantom_gap, gap(A,B), vehicle_left, to, L2, T) :- left_gap(A, B, _, L2, T).
detail(phantom_gap, gap(A,B), vehicle_left, t, ms(Ms), T) :-
    left_gap(A, B, X, _, T), holds_at(world, last_lane_change(X), lc(_,_,Ms), T).
because(phantom_gap, gap(A,B), not_adjacent, T) :- divergence(phantom_gap, gap(A,B), _, T), not in_gap(A, B, _, T),
                                                   not left_gap(A, B, _, _, T).

% ---------------------------------------------------------------------------
% Lane changes: why a lane change of one view is not possible in the other.
% For the view W that lacks it (the world for an impossible lane change, the
% driver for a missed one): no lane-change task; the location is not free (a
% vehicle that bounds it is elsewhere, or another vehicle is in it); it is out
% of reach; or the
% bounds of its difference constraints leave no room (the tightest lower and
% upper bound and what sets them).

lacks(world, impossible_lane_change, L1, L2, Loc, T) :- divergence(impossible_lane_change, change_lane(L1,L2,Loc), _, T).
lacks(driver, missed_lane_change, L1, L2, Loc, T)    :- divergence(missed_lane_change, change_lane(L1,L2,Loc), _, T).

because(K, change_lane(L1,L2,Loc), no_task, T) :- lacks(W, K, L1, L2, Loc, T), not lane_change_task(W, T).

% The location is not free in W. Either a vehicle that bounds it (the one behind
% or ahead of it) is not on that lane in W (in the driver's view: believed
% elsewhere; in the world: it has moved away), or another vehicle is in it.
taken(W, K, L1, L2, Loc, T) :- lacks(W, K, L1, L2, Loc, T), lane_change_task(W, T), not free(W, L2, Loc, T).
bounded_by(W, K, L1, L2, gap(A,B), A, T) :- taken(W, K, L1, L2, gap(A,B), T).
bounded_by(W, K, L1, L2, gap(A,B), B, T) :- taken(W, K, L1, L2, gap(A,B), T).
bounded_by(W, K, L1, L2, behind(B), B, T) :- taken(W, K, L1, L2, behind(B), T).
bounded_by(W, K, L1, L2, ahead(A), A, T)  :- taken(W, K, L1, L2, ahead(A), T).
elsewhere(W, K, L1, L2, Loc, X, LX, T) :- bounded_by(W, K, L1, L2, Loc, X, T), lane_of(W, X, LX, T), LX != L2.
absent(W, K, L1, L2, Loc, X, T) :- bounded_by(W, K, L1, L2, Loc, X, T), not vehicle(W, X, T).
moved_off(W, K, L1, L2, Loc, T) :- elsewhere(W, K, L1, L2, Loc, _, _, T).
moved_off(W, K, L1, L2, Loc, T) :- absent(W, K, L1, L2, Loc, _, T).
because(K, change_lane(L1,L2,Loc), vehicle_elsewhere, T) :- elsewhere(_, K, L1, L2, Loc, _, _, T).
detail(K, change_lane(L1,L2,Loc), vehicle_elsewhere, vehicle, X, T) :- elsewhere(_, K, L1, L2, Loc, X, _, T).
% Where it really is (the world's lane, also when the driver believes it elsewhere).
detail(K, change_lane(L1,L2,Loc), vehicle_elsewhere, lane, LX, T) :-
    elsewhere(_, K, L1, L2, Loc, X, _, T), lane_of(world, X, LX, T).
% Not in the view at all: in the driver's view never seen or forgotten, in the world gone.
because(K, change_lane(L1,L2,Loc), vehicle_absent, T) :- absent(_, K, L1, L2, Loc, _, T).
detail(K, change_lane(L1,L2,Loc), vehicle_absent, vehicle, X, T) :- absent(_, K, L1, L2, Loc, X, T).
% The vehicles in the location in W: between the two of a gap, behind B (walking back from
% it), ahead of A (walking on from it), or anywhere on a lane believed empty.
in_space(W, d(K,change_lane(L1,L2,gap(A,B))), X, T) :- taken(W, K, L1, L2, gap(A,B), T),
    not moved_off(W, K, L1, L2, gap(A,B), T), next(W, A, X, T), X != B.
in_space(W, d(K,change_lane(L1,L2,gap(A,B))), Y, T) :- in_space(W, d(K,change_lane(L1,L2,gap(A,B))), X, T),
    next(W, X, Y, T), Y != B.
in_space(W, d(K,change_lane(L1,L2,behind(B))), X, T) :- taken(W, K, L1, L2, behind(B), T),
    not moved_off(W, K, L1, L2, behind(B), T), next(W, X, B, T).
in_space(W, d(K,change_lane(L1,L2,behind(B))), Y, T) :- in_space(W, d(K,change_lane(L1,L2,behind(B))), X, T),
    next(W, Y, X, T).
in_space(W, d(K,change_lane(L1,L2,ahead(A))), X, T) :- taken(W, K, L1, L2, ahead(A), T),
    not moved_off(W, K, L1, L2, ahead(A), T), next(W, A, X, T).
in_space(W, d(K,change_lane(L1,L2,ahead(A))), Y, T) :- in_space(W, d(K,change_lane(L1,L2,ahead(A))), X, T),
    next(W, X, Y, T).
in_space(W, d(K,change_lane(L1,L2,empty(L2))), X, T) :- taken(W, K, L1, L2, empty(L2), T), at(W, X, L2, _, _, _, T).
taken_by(W, K, L1, L2, Loc, X, T) :- space_vehicle(W, d(K,change_lane(L1,L2,Loc)), X, T).

%*! space_vehicle(W,D,X,T)
Of the vehicles in view W in the space of divergence D = d(Kind,Element) (a phantom gap, the location of a lane change), X is the one an HMI points at: the one nearest to where the ego car will be at the lane-change horizon (its constant-speed position, the target the projection prefers), ties: the smaller id.
*%
space_distance(W, D, X, |(XX + V * lc_horizon_ms / 1000) - (XE + VE * lc_horizon_ms / 1000)|, T) :-
    in_space(W, D, X, T), at(W, X, _, XX, _, V, T), ego(E), at(W, E, _, XE, _, VE, T).
nearer_in_space(W, D, X, T) :- space_distance(W, D, X, DX, T), space_distance(W, D, Y, DY, T), (DY, Y) < (DX, X).
space_vehicle(W, D, X, T) :- space_distance(W, D, X, _, T), not nearer_in_space(W, D, X, T).
because(K, change_lane(L1,L2,Loc), location_taken, T) :- taken_by(_, K, L1, L2, Loc, _, T).
% Neither: the vehicles that bound it are in place but leave no free space there
% (they touch, or the space lies past the end of the lane) in that view.
because(K, change_lane(L1,L2,Loc), no_space, T) :- taken(W, K, L1, L2, Loc, T), not moved_off(W, K, L1, L2, Loc, T),
                                                  not taken_by(W, K, L1, L2, Loc, _, T).
detail(K, change_lane(L1,L2,Loc), location_taken, vehicle, X, T) :- taken_by(_, K, L1, L2, Loc, X, T).
% In the driver's view: is that vehicle still there (sensed now, at a remembered
% place) or not there at all (a phantom of the driver's memory)?
detail(K, change_lane(L1,L2,Loc), location_taken, believed, stale, T) :-
    taken_by(driver, K, L1, L2, Loc, X, T), vehicle(world, X, T).
detail(K, change_lane(L1,L2,Loc), location_taken, believed, phantom, T) :-
    taken_by(driver, K, L1, L2, Loc, X, T), not vehicle(world, X, T).

% Believed empty only because not looked at: when the driver last saw a vehicle there.
because(impossible_lane_change, change_lane(L1,L2,empty(L2)), lane_unchecked, T) :-
    unchecked(change_lane(_,L1,L2,empty(L2)), T), holds_at(driver, last_look(L2), _, T).
detail(impossible_lane_change, change_lane(L1,L2,empty(L2)), lane_unchecked, last_look, ms(Ms), T) :-
    because(impossible_lane_change, change_lane(L1,L2,empty(L2)), lane_unchecked, T),
    holds_at(driver, last_look(L2), Ms, T).
detail(impossible_lane_change, change_lane(L1,L2,empty(L2)), lane_unchecked, unchecked_for, ms(Now - Ms), T) :-
    because(impossible_lane_change, change_lane(L1,L2,empty(L2)), lane_unchecked, T),
    holds_at(driver, last_look(L2), Ms, T), clock(T, Now).
% Never looked at that lane at all.
because(impossible_lane_change, change_lane(L1,L2,empty(L2)), lane_never_checked, T) :-
    unchecked(change_lane(_,L1,L2,empty(L2)), T), not holds_at(driver, last_look(L2), _, T).

% Out of reach: the vehicle behind the location will be ahead of the ego's reach,
% or the one ahead of it behind the reach.
because(K, change_lane(L1,L2,Loc), out_of_reach, T) :-
    lacks(W, K, L1, L2, Loc, T), lane_change_task(W, T), free(W, L2, Loc, T), out_of_reach(W, Loc, T).

% No room: a candidate in W whose difference constraints cannot be met. The
% tightest lower bound (the vehicle behind and its headway, or braking) exceeds
% the tightest upper bound (the vehicle ahead, accelerating, or the lane end).
unmet(W, K, C, T) :- lacks(W, K, L1, L2, Loc, T), candidate(W, C, T), C = change_lane(_,L1,L2,Loc),
                     not possible(W, C, T).
tightest_lower(W, C, Lo, T) :- unmet(W, _, C, T), Lo = #max{ B : lower_bound(W, C, _, B, T) }, lower_bound(W, C, _, Lo, T).
tightest_upper(W, C, Hi, T) :- unmet(W, _, C, T), Hi = #min{ B : upper_bound(W, C, _, B, T) }, upper_bound(W, C, _, Hi, T).
because(K, change_lane(L1,L2,Loc), too_short, T) :- unmet(_, K, change_lane(_,L1,L2,Loc), T).
detail(K, change_lane(L1,L2,Loc), too_short, short_by, cm(Lo - Hi), T) :-
    unmet(W, K, C, T), C = change_lane(_,L1,L2,Loc), tightest_lower(W, C, Lo, T), tightest_upper(W, C, Hi, T).
detail(K, change_lane(L1,L2,Loc), too_short, lower_bound_by, By, T) :-
    unmet(W, K, C, T), C = change_lane(_,L1,L2,Loc), tightest_lower(W, C, Lo, T), lower_bound(W, C, By, Lo, T).
detail(K, change_lane(L1,L2,Loc), too_short, upper_bound_by, By, T) :-
    unmet(W, K, C, T), C = change_lane(_,L1,L2,Loc), tightest_upper(W, C, Hi, T), upper_bound(W, C, By, Hi, T).
% The vehicle behind the location closing in: its speed over the ego's.
detail(K, change_lane(L1,L2,Loc), too_short, closing_speed, cms(VA - VE), T) :-
    unmet(W, K, C, T), C = change_lane(Ego,L1,L2,Loc), tightest_lower(W, C, Lo, T), lower_bound(W, C, lag(A), Lo, T),
    at(W, A, _, _, _, VA, T), at(W, Ego, _, _, _, VE, T), VA > VE.

% ---------------------------------------------------------------------------
% What a message needs: the lanes of a lane change and its direction, and for a
% vehicle its type and where it is from the driver's seat (the world's rel_lane
% and rel_long; on a lane beyond the next one, for which rel_lane has no side:
% side far_left or far_right, and lanes_over, how many lanes from the ego's).
detail(K, change_lane(L1,L2,Loc), C, from_lane, L1, T) :- because(K, change_lane(L1,L2,Loc), C, T).
detail(K, change_lane(L1,L2,Loc), C, to_lane, L2, T)   :- because(K, change_lane(L1,L2,Loc), C, T).
detail(K, change_lane(L1,L2,Loc), C, direction, left, T)  :- because(K, change_lane(L1,L2,Loc), C, T), left_of(L2, L1).
detail(K, change_lane(L1,L2,Loc), C, direction, right, T) :- because(K, change_lane(L1,L2,Loc), C, T), left_of(L1, L2).
detail(K, E, C, type, Type, T)   :- because(K, E, C, T), vehicle(world, E, T), entity(E, Type).
detail(K, E, C, side, Side, T)   :- because(K, E, C, T), rel_lane(world, E, Side, T).
% lanes_over(E,N,T): E is N lanes left of the ego's lane (negative: right), counted as the driver sees them.
lanes_over(E, I - IE, T) :- because(_, E, _, T), lane_of(world, E, L, T), lateral(L, I),
                            ego(Ego), lane_of(world, Ego, LE, T), lateral(LE, IE).
detail(K, E, C, side, far_left, T)  :- because(K, E, C, T), lanes_over(E, N, T), N > 1.
detail(K, E, C, side, far_right, T) :- because(K, E, C, T), lanes_over(E, N, T), N < -1.
detail(K, E, C, lanes_over, |N|, T) :- because(K, E, C, T), lanes_over(E, N, T), |N| > 1.
detail(K, E, C, position, D, T)  :- because(K, E, C, T), rel_long(world, E, D, T).
