% ============================================================================
% tasks/sagat.lp -- validation queries (SAGAT freeze probes), answered in both
% views.
%
% Input : rel_lane/4, rel_long/4, rel_order/4, relevant/2 (tasks/awareness.lp),
%         at/7, front/4, rear/4, lane_of/4, free/4, free_from/4, free_to/4
%         (domain/free_space.lp), possible/3 (tasks/lane_change.lp),
%         left_of/2, usable_to/2 (domain/lanes.lp), view/1, ego/1.
% Output: sagat/5, sagat_query/3, sagat_answer/4, sagat_default/3,
%         sagat_side/3.
%
% SAGAT (Endsley's Situation Awareness Global Assessment Technique) freezes a
% drive and asks the driver questions about the situation. Each question is a
% query term with its SA level (1 perception, 2 comprehension, 3 projection),
% answered at a frame in both views: the world view's answer is the truth, the
% driver view's is situ's prediction of what the driver will answer. A study
% compares both with what people answer (`situ sagat score`, docs/SAGAT.md).
% Answers are plain terms: yes/no, a lane id, a count, a vehicle id, none,
% unknown (the driver has no such vehicle in mind).
%
% Adding a query (a domain expert's job, no host change; docs/SAGAT.md):
%   1. when it is asked, with its level:  sagat_query(Q, Level, T) :- ...
%   2. the answer in a view W:            sagat_answer(W, Q, Answer, T) :- ...
%      (rules written once for both views, one answer per view;
%      sagat_answer may be derived for more terms than are asked: only the
%      queries of sagat_query/3 are shown)
%   3. optionally the answer of a view that derives none (no, none,
%      unknown):                          sagat_default(Q, Answer, T) :- sagat_query(Q, _, T).
%   4. its question text, by the query's name, in kb/messages/sagat/en.ini;
%      a fixture under kb/tests/tasks/sagat/.
% For example "is the lane to your left empty?":
%   sagat_query(lane_empty(Side), 1, T) :- sagat_side(Side, _, T).
%   sagat_answer(W, lane_empty(Side), no, T) :- rel_lane(W, _, Side, T).
%   sagat_default(lane_empty(Side), yes, T) :- sagat_query(lane_empty(Side), _, T).
% ============================================================================

%*! sagat_behind_cm
How far behind the ego car (cm, its rear bumper to the other's front bumper) a vehicle on a lane next to it counts for the L1 query vehicle_behind_within(Side).
*%
#const sagat_behind_cm = 5000.

%*! sagat_gap_margin_cm
For the L2 query merge_gap(Side): the free room (cm) a free location on the lane beside the ego car must leave behind its rear bumper and ahead of its front bumper for the ego car to merge into it now.
*%
#const sagat_gap_margin_cm = 1000.

%*! sagat(Query,Level,View,Answer,T)
The SAGAT query Query (a term, e.g. where("v3")), of SA level Level (1, 2 or 3), has the answer Answer in view View at frame T: in the world view the truth, in the driver view situ's prediction of the driver's answer. Every query asked has exactly one answer per view (as long as each query's rules give at most one).
*%
sagat(Q, Level, W, A, T) :- sagat_query(Q, Level, T), sagat_answer(W, Q, A, T).
sagat(Q, Level, W, A, T) :- sagat_query(Q, Level, T), view(W), sagat_default(Q, A, T),
                            not sagat_answered(W, Q, T).
sagat_answered(W, Q, T) :- sagat_answer(W, Q, _, T).

%*! sagat_query(Query,Level,T)
The query Query of SA level Level is asked at frame T (the rules of each query say when it makes sense: per lane beside the ego car, per relevant vehicle).
*%
%*! sagat_answer(W,Query,Answer,T)
The answer to Query in view W at frame T, where the view derives one.
*%
%*! sagat_default(Query,Answer,T)
The answer to Query in a view that derives no sagat_answer for it (no, none, unknown).
*%

%*! sagat_side(Side,L,T)
Lane L is next to the ego car on its Side (left or right) at frame T and goes on beside it: a lane whose end lies at or behind the ego's front bumper is gone. The ego car is sensed in both views, so the lane is the same in both.
*%
sagat_side(left, L, T)  :- ego(E), lane_of(world, E, LE, T), left_of(L, LE), not sagat_lane_over(L, T).
sagat_side(right, L, T) :- ego(E), lane_of(world, E, LE, T), left_of(LE, L), not sagat_lane_over(L, T).
sagat_lane_over(L, T) :- usable_to(L, S), ego(E), front(world, E, F, T), S <= F.

% ---------------------------------------------------------------------------
% L1 (perception)

% vehicle_behind_within(Side): "Is there a vehicle less than sagat_behind_cm
% behind you on the lane to your Side?" yes / no.
sagat_query(vehicle_behind_within(Side), 1, T) :- sagat_side(Side, _, T).
sagat_answer(W, vehicle_behind_within(Side), yes, T) :- rel_lane(W, E, Side, T), rel_long(W, E, behind, T),
    front(W, E, S, T), ego(Ego), rear(W, Ego, R, T), R - S <= sagat_behind_cm.
sagat_default(vehicle_behind_within(Side), no, T) :- sagat_query(vehicle_behind_within(Side), _, T).

% where(X): "Where is vehicle X?" at(Lane, ahead|behind|overlapping), for every
% task-relevant vehicle; unknown when the driver has no X in mind.
sagat_query(where(X), 1, T) :- relevant(X, T).
sagat_answer(W, where(X), at(L, D), T) :- lane_of(W, X, L, T), rel_long(W, X, D, T).
sagat_default(where(X), unknown, T) :- sagat_query(where(X), _, T).

% ---------------------------------------------------------------------------
% L2 (comprehension)

% merge_gap(Side): "Is there a gap on the lane to your Side you could merge
% into now?" yes when a free location on that lane leaves sagat_gap_margin_cm
% behind the ego car and ahead of it at its present position; no otherwise.
sagat_query(merge_gap(Side), 2, T) :- sagat_side(Side, _, T).
sagat_answer(W, merge_gap(Side), yes, T) :- sagat_side(Side, L, T), free(W, L, Loc, T),
    not sagat_tight_behind(W, Loc, T), not sagat_tight_ahead(W, Loc, T).
sagat_tight_behind(W, Loc, T) :- free_from(W, Loc, S, T), ego(E), rear(W, E, R, T), S > R - sagat_gap_margin_cm.
sagat_tight_ahead(W, Loc, T)  :- free_to(W, Loc, S, T), ego(E), front(W, E, F, T), S < F + sagat_gap_margin_cm.
sagat_default(merge_gap(Side), no, T) :- sagat_query(merge_gap(Side), _, T).

% between(X): "How many vehicles are between you and X (on X's lane, on its
% side)?" a count (rel_order - 1), for every task-relevant vehicle ahead of or
% behind the ego car; alongside when the driver believes X beside them,
% unknown when X is not in mind.
sagat_query(between(X), 2, T) :- relevant(X, T), rel_order(world, X, _, T).
sagat_answer(W, between(X), N - 1, T) :- rel_order(W, X, N, T).
sagat_answer(W, between(X), alongside, T) :- rel_long(W, X, overlapping, T).
sagat_default(between(X), unknown, T) :- sagat_query(between(X), _, T).

% ---------------------------------------------------------------------------
% L3 (projection), over the lane-change horizon lc_horizon_ms (tasks/lane_change.lp)

% lane_change_possible(Side): "Will a lane change to the Side be possible within
% the next lc_horizon_ms?" yes when the view projects a possible lane change to
% that lane (possible/3; none without a lane-change task), no otherwise.
sagat_query(lane_change_possible(Side), 3, T) :- sagat_side(Side, _, T).
sagat_answer(W, lane_change_possible(Side), yes, T) :- sagat_side(Side, L, T),
    possible(W, change_lane(_, _, L, _), T).
sagat_default(lane_change_possible(Side), no, T) :- sagat_query(lane_change_possible(Side), _, T).

% closest_behind(Side): "Which vehicle will be closest behind you on the lane to
% your Side in lc_horizon_ms?" The vehicle of that lane whose front bumper,
% projected at constant speed, will be nearest behind the ego's projected rear
% bumper (ties: the least id); none when no vehicle will be behind.
sagat_query(closest_behind(Side), 3, T) :- sagat_side(Side, _, T).
sagat_behind_then(W, Side, E, F + V * lc_horizon_ms / 1000, T) :- sagat_side(Side, L, T),
    at(W, E, L, _, _, V, T), front(W, E, F, T), ego(Ego), rear(W, Ego, R, T), at(W, Ego, _, _, _, VE, T),
    F + V * lc_horizon_ms / 1000 <= R + VE * lc_horizon_ms / 1000.
sagat_closer(W, Side, E, T) :- sagat_behind_then(W, Side, E, F, T), sagat_behind_then(W, Side, _, F2, T), F2 > F.
sagat_closer(W, Side, E, T) :- sagat_behind_then(W, Side, E, F, T), sagat_behind_then(W, Side, E2, F, T), E2 < E.
sagat_answer(W, closest_behind(Side), E, T) :- sagat_behind_then(W, Side, E, _, T), not sagat_closer(W, Side, E, T).
sagat_default(closest_behind(Side), none, T) :- sagat_query(closest_behind(Side), _, T).
