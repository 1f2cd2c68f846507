% ============================================================================
% ec/gaze_events.lp -- what the eye movements of a gaze stream landed on.
%
% Input : gaze_segment/4, gaze_angle/4 (the host: the fixations and smooth
%         pursuits that an eye-movement detector found in the gaze samples since
%         the previous frame, and the angular distance of each to each vehicle),
%         on_a_mirror/2 (ec/mirrors.lp).
% Output: lands_on/3, on_target/3, and looks_at/2 for recordings with a gaze
%         stream (ec/epistemic.lp turns looks_at into dwell and sense).
%
% Only fixations and pursuits are segments: samples within a saccade, a blink
% or noise perceive nothing, the host passes none of them. A segment lands on
% the vehicle nearest to it if that one is within gaze_hit_mdeg and the segment
% is on no mirror (ec/mirrors.lp: the mirror covers the window behind it); the driver
% looks at a vehicle at frame T when segments that landed on it cover at least
% gaze_on_target_min_ms of the time since the previous frame.
% ============================================================================

%*! gaze_hit_mdeg
Angular distance (millidegrees) within which a fixation or pursuit lands on a vehicle: 1000, the radius of the central 2 degrees of the visual field that the fovea sees sharply.
*%
#const gaze_hit_mdeg = 1000.

%*! gaze_on_target_min_ms
The time (ms) since the previous frame that segments landing on a vehicle must cover for the driver to look at it (looks_at/2) at this frame.
*%
#const gaze_on_target_min_ms = 1.

%*! lands_on(S,E,T)
Eye-movement segment S (a fixation or pursuit since the previous frame) landed on vehicle E at frame T: E is within gaze_hit_mdeg of it, no vehicle is nearer (ties: all of the nearest) and S is on no mirror (ec/mirrors.lp on_mirror/3).
*%
nearer(S, E, T) :- gaze_angle(S, E, A, T), gaze_angle(S, E2, A2, T), A2 < A.
lands_on(S, E, T) :- gaze_angle(S, E, A, T), A <= gaze_hit_mdeg, not nearer(S, E, T), not on_a_mirror(S, T).

%*! on_target(E,Ms,T)
The segments that landed on E cover Ms ms of the time since the previous frame.
*%
on_target(E, Ms, T) :- lands_on(_, E, T), Ms = #sum{ D, S : lands_on(S, E, T), gaze_segment(S, _, D, T) }.

looks_at(E, T) :- on_target(E, Ms, T), Ms >= gaze_on_target_min_ms.
