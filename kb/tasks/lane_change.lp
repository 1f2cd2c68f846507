% ============================================================================
% tasks/lane_change.lp -- projection (L3): the lane changes the ego vehicle
% could perform (paper §3.2, Event Anticipation), with clingo-dl.
%
% Input : holds_at/4 (the current task), lane_of/4, at/7, adjacent/2,
%         free/4, free_from/4, free_to/4 (domain/free_space.lp), dimension/3, ego/1.
% Output: target_lane/3, braking_travel/3, reach/4, candidate/3, lower_bound/5, upper_bound/5, possible/3, keep_speed/3, dl_bound/5, and the
%         difference-logic variables target(W,C,T) (the ego's centre station at
%         the horizon, cm) for every possible lane change C at frame T.
%
% change_lane(ego,L1,L2,Loc) is a candidate when the current task of the view
% calls for a lane change (building situation awareness after a take-over
% request, or changing lanes after taking over), L2 is adjacent to the ego's
% lane L1 and Loc is a free location on L2 not plainly out of reach. It is
% possible when the ego can be in that location at the horizon: the system of
% difference constraints
%    target - pos(lag) >= half lengths + standstill + lag speed x headway
%    pos(lead) - target >= half lengths + standstill + ego speed x headway
%    -brake reach <= target - pos(ego) <= accel reach
%    target <= end of L2 - half ego length - standstill
% over the projected (constant-velocity) positions is satisfiable (each
% constraint is a dl_bound/5 atom, e.g. for `#show dl_bound/5.`). The
% clingo-dl assignment of target(W,C,T) is where the ego car would go: its
% constant-speed position when that is safe (keep_speed/3), else a safe
% position within its reach (clingo-dl assigns the rearmost one).
%
% Each candidate has its own variable, so the candidates are independent: the
% host solves once with the domain heuristic (every possible/3 preferred true),
% the #maximize makes the command line print the same maximal set.
% ============================================================================

%*! lc_horizon_ms
The projection horizon (ms): where the vehicles will be when the lane change is done.
*%
#const lc_horizon_ms = 3000.

%*! lc_headway_ms
Time headway (ms) the follower on the target lane keeps to the ego car, and the ego car to its new leader.
*%
#const lc_headway_ms = 1000.

%*! lc_standstill_cm
Standstill safety distance (cm) to the vehicles around the target location.
*%
#const lc_standstill_cm = 200.

%*! lc_max_accel
Comfortable acceleration of the ego car (cm/s^2) over the horizon.
*%
#const lc_max_accel = 200.

%*! lc_max_decel
Comfortable deceleration of the ego car (cm/s^2) over the horizon.
*%
#const lc_max_decel = 300.

%*! lane_change_task(W,T)
In view W the current task calls for a lane change.
*%
lane_change_task(W, T) :- holds_at(W, curr_task(change_lane), true, T).
lane_change_task(W, T) :- holds_at(W, curr_task(build_sit_aware), true, T).

%*! target_lane(W,L,T)
Lane L is next to the ego's lane while the task of view W calls for a lane change: the lanes whose free locations are candidates.
*%
target_lane(W, L2, T) :- lane_change_task(W, T), ego(Ego), lane_of(W, Ego, L1, T), adjacent(L1, L2).

% Projected centre stations at the horizon (constant velocity): the ego car and
% the vehicles on the target lanes (the only ones that bound a candidate).
projected(W, E, X + V * lc_horizon_ms / 1000, T) :- at(W, E, _, X, _, V, T), lane_change_task(W, T), ego(E).
projected(W, E, X + V * lc_horizon_ms / 1000, T) :- at(W, E, L, X, _, V, T), target_lane(W, L, T).

%*! reach(W,Lo,Hi,T)
The ego car's centre can be between Lo and Hi (cm) at the horizon, from braking to accelerating comfortably. Braking never takes it backwards: a car that would stop within the horizon (V <= lc_max_decel x horizon) travels V^2 / (2 lc_max_decel) and stands; otherwise it travels V x horizon - lc_max_decel x horizon^2 / 2.
*%
reach(W, X + B, P + lc_max_accel * (lc_horizon_ms * lc_horizon_ms / 1000) / 2000, T) :-   % cm; kept inside 32 bits
    ego(Ego), projected(W, Ego, P, T), at(W, Ego, _, X, _, _, T), braking_travel(W, B, T).

%*! braking_travel(W,B,T)
How far (cm) the ego car gets over the horizon when braking at lc_max_decel from its speed, stopping (and staying) if it comes to a standstill.
*%
braking_travel(W, V * lc_horizon_ms / 1000 - lc_max_decel * (lc_horizon_ms * lc_horizon_ms / 1000) / 2000, T) :-
    ego(Ego), at(W, Ego, _, _, _, V, T), lane_change_task(W, T), V * 1000 > lc_max_decel * lc_horizon_ms.
braking_travel(W, V * V / (2 * lc_max_decel), T) :-
    ego(Ego), at(W, Ego, _, _, _, V, T), lane_change_task(W, T), V * 1000 <= lc_max_decel * lc_horizon_ms.

% A free location on a target lane plainly out of reach is no candidate: the
% vehicle behind it will be ahead of the reach, or the vehicle ahead of it
% behind the reach.
lag_of(W, gap(A,B), A, T)   :- free(W, L, gap(A,B), T), target_lane(W, L, T).
lag_of(W, ahead(A), A, T)   :- free(W, L, ahead(A), T), target_lane(W, L, T).
lead_of(W, gap(A,B), B, T)  :- free(W, L, gap(A,B), T), target_lane(W, L, T).
lead_of(W, behind(B), B, T) :- free(W, L, behind(B), T), target_lane(W, L, T).
out_of_reach(W, Loc, T) :- reach(W, _, Hi, T), lag_of(W, Loc, A, T), projected(W, A, P, T), P > Hi.
out_of_reach(W, Loc, T) :- reach(W, Lo, _, T), lead_of(W, Loc, B, T), projected(W, B, P, T), P < Lo.

%*! candidate(W,C,T)
C = change_lane(Ego,L1,L2,Loc) is a lane change to anticipate in view W: the task calls for it, L2 is next to the ego lane and Loc a free location on it not plainly out of reach.
*%
candidate(W, change_lane(Ego,L1,L2,Loc), T) :- target_lane(W, L2, T), ego(Ego),
    lane_of(W, Ego, L1, T), free(W, L2, Loc, T), not out_of_reach(W, Loc, T).

% The vehicles that bound a candidate: lag (behind the location) and lead (ahead of it).
lag(W, change_lane(E,L1,L2,gap(A,B)), A, T)  :- candidate(W, change_lane(E,L1,L2,gap(A,B)), T).
lag(W, change_lane(E,L1,L2,ahead(A)), A, T)   :- candidate(W, change_lane(E,L1,L2,ahead(A)), T).
lead(W, change_lane(E,L1,L2,gap(A,B)), B, T) :- candidate(W, change_lane(E,L1,L2,gap(A,B)), T).
lead(W, change_lane(E,L1,L2,behind(B)), B, T) :- candidate(W, change_lane(E,L1,L2,behind(B)), T).
bounding(W, E, T) :- lag(W, _, E, T).
bounding(W, E, T) :- lead(W, _, E, T).
bounding(W, E, T) :- candidate(W, _, T), ego(E).

%*! dl_bound(W,U,V,K,T)
The difference constraint U - V <= K (cm) holds in view W at frame T; U and V are difference-logic variables (pos(W,E,T), target(W,C,T)) or 0. Every constraint of the projection is a dl_bound: one &diff rule grounds them all (gringo's cost per theory rule is some ten times that of a plain rule).
*%
&diff{ U - V } <= K :- dl_bound(W, U, V, K, T).

% Anchor each bounding vehicle's projected position.
dl_bound(W, pos(W,E,T), 0, P, T)  :- bounding(W, E, T), projected(W, E, P, T).
dl_bound(W, 0, pos(W,E,T), -P, T) :- bounding(W, E, T), projected(W, E, P, T).

%*! possible(W,C,T)
The lane change C is possible in view W: its difference constraints are satisfiable.
*%
{ possible(W, C, T) } :- candidate(W, C, T).
#heuristic possible(W, C, T) : candidate(W, C, T). [1@2, true]
#maximize{ 1@2, W, C, T : possible(W, C, T) }.

%*! keep_speed(W,C,T)
The possible lane change C can be done at constant speed: the ego car's target is its constant-speed position (preferred; otherwise the target is some safe position within reach).
*%
{ keep_speed(W, C, T) } :- possible(W, C, T).
#heuristic keep_speed(W, C, T) : possible(W, C, T). [1@1, true]
#maximize{ 1@1, W, C, T : keep_speed(W, C, T) }.
dl_bound(W, target(W,C,T), pos(W,Ego,T), 0, T) :- keep_speed(W, C, T), ego(Ego).
dl_bound(W, pos(W,Ego,T), target(W,C,T), 0, T) :- keep_speed(W, C, T), ego(Ego).

% The bounds of a candidate's target station, as plain atoms: the difference
% constraints below are made of them, and tasks/explain.lp reads them to say
% why a lane change cannot be done (the tightest bounds and what sets them).
% The clearance to the vehicle ahead of the location: half lengths, standstill
% distance and the ego's headway; to the vehicle behind it: the same with that
% vehicle's speed (it must be able to keep its headway).
lead_clearance(W, C, B, D, T) :- candidate(W, C, T), lead(W, C, B, T), ego(Ego),
    dimension(B, LB, _), dimension(Ego, LE, _), at(W, Ego, _, _, _, VE, T),
    D = LB/2 + LE/2 + lc_standstill_cm + VE * lc_headway_ms / 1000.
lag_clearance(W, C, A, D, T) :- candidate(W, C, T), lag(W, C, A, T), ego(Ego),
    dimension(A, LA, _), dimension(Ego, LE, _), at(W, A, _, _, _, VA, T),
    D = LA/2 + LE/2 + lc_standstill_cm + VA * lc_headway_ms / 1000.

%*! lower_bound(W,C,By,S,T)
The ego car's centre must be at or ahead of station S (cm) at the horizon for the lane change C: By = lag(A) (clear of the vehicle A behind the location, projected) or braking (the most the ego can brake).
*%
lower_bound(W, C, lag(A), P + D, T) :- lag_clearance(W, C, A, D, T), projected(W, A, P, T).
lower_bound(W, C, braking, Lo, T)   :- candidate(W, C, T), reach(W, Lo, _, T).

%*! upper_bound(W,C,By,S,T)
The ego car's centre must be at or behind station S (cm) at the horizon: By = lead(B) (clear of the vehicle B ahead of the location), accelerating (the most the ego can gain) or lane_end (before the end of the target lane).
*%
upper_bound(W, C, lead(B), P - D, T)  :- lead_clearance(W, C, B, D, T), projected(W, B, P, T).
upper_bound(W, C, accelerating, Hi, T) :- candidate(W, C, T), reach(W, _, Hi, T).
upper_bound(W, change_lane(Ego,L1,L2,Loc), lane_end, S, T) :- candidate(W, change_lane(Ego,L1,L2,Loc), T),
    usable_to(L2, End), dimension(Ego, LE, _), S = End - LE/2 - lc_standstill_cm.

% Behind the lead, ahead of the lag, with headway and standstill distance.
dl_bound(W, target(W,C,T), pos(W,B,T), -D, T) :- possible(W, C, T), lead_clearance(W, C, B, D, T).
dl_bound(W, pos(W,A,T), target(W,C,T), -D, T) :- possible(W, C, T), lag_clearance(W, C, A, D, T).
% Within the ego's reach over the horizon.
dl_bound(W, target(W,C,T), pos(W,Ego,T), Hi - P, T) :- possible(W, C, T), ego(Ego), reach(W, _, Hi, T), projected(W, Ego, P, T).
dl_bound(W, pos(W,Ego,T), target(W,C,T), P - Lo, T) :- possible(W, C, T), ego(Ego), reach(W, Lo, _, T), projected(W, Ego, P, T).
% Before the end of the target lane.
dl_bound(W, target(W,C,T), 0, S, T) :- possible(W, C, T), upper_bound(W, C, lane_end, S, T).
