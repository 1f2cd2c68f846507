% ============================================================================
% ec/gaze_targets.lp -- where the driver looked, frame by frame (the report's
% gaze timeline).
%
% Input : looks_at/2 (ec/epistemic.lp), on_target/3, lands_on/3
%         (ec/gaze_events.lp), checks_mirror/2, shoulder_check/2, on_a_mirror/2,
%         over_shoulder/3 (ec/mirrors.lp), gaze_segment/4, gaze_stream/1.
% Output: gaze_target/2.
%
% With a gaze stream the targets are what the eye movements landed on: a
% vehicle (directly, not the vehicles seen in a mirror), a mirror, a look over
% the shoulder, or the road (a fixation or pursuit on none of these: the road
% ahead, or elsewhere out of the windows). A recording with per-vehicle fixation
% probabilities has vehicles only: those the driver looks at.
% ============================================================================

%*! gaze_target(X,T)
The driver's gaze was on X since the previous frame: a vehicle id (a gaze stream's segments on it cover gaze_on_target_min_ms; without a gaze stream: looks_at), mirror(M) (checks_mirror), shoulder(Side) (shoulder_check) or road (segments on none of them cover gaze_on_target_min_ms).
*%
gaze_target(E, T) :- looks_at(E, T), not gaze_stream(T).
gaze_target(E, T) :- on_target(E, Ms, T), Ms >= gaze_on_target_min_ms.
gaze_target(mirror(M), T) :- checks_mirror(M, T).
gaze_target(shoulder(Side), T) :- shoulder_check(Side, T).

on_road(S, T) :- gaze_segment(S, _, _, T), not lands_on(S, _, T), not on_a_mirror(S, T), not over_shoulder(S, _, T).
road_time(Ms, T) :- on_road(_, T), Ms = #sum{ D, S : on_road(S, T), gaze_segment(S, _, D, T) }.
gaze_target(road, T) :- road_time(Ms, T), Ms >= gaze_on_target_min_ms.
