% ============================================================================
% inputs.lp -- the input vocabulary (host -> KB), declared in one place.
%
% Purpose : declare every predicate the host feeds, so partial fixtures ground
%           without warnings and domain experts see the whole input at a glance.
% Units   : integers only: lengths in cm, speeds in cm/s, times in ms,
%           probabilities in ppm (parts per million; the host converts SI floats
%           at the boundary, rounding probabilities up and durations down, so
%           that no rounding moves a value across a threshold the KB compares).
% Time    : a time point is a frame index T; the previous assessed frame is P,
%           linked by step(P,T). The host carries the fluent values of the
%           previous solve in as was(W,F,V,T) (see ec/core.lp).
% ============================================================================

%*! now(T)
The frame being assessed.
*%
#defined now/1.

%*! step(P,T)
P is the previous assessed frame and T the current one (absent at the first frame).
*%
#defined step/2.

%*! clock(T,Ms)
The timestamp of frame T in milliseconds (given for the current frame and, after the first frame, for the previous one).
*%
#defined clock/2.

%*! lane(L)
L is a lane of the road (OpenDRIVE id: negative right of the reference line, positive left, never 0).
*%
#defined lane/1.

%*! lane_end(L,S)
Lane L ends at station S (cm), e.g. at a construction site.
*%
#defined lane_end/2.

%*! against_reference_line
The ego car drives against the direction of the OpenDRIVE reference line of its road (on lanes with positive ids: in right-hand traffic the carriageway left of the reference line). Left and right across the lanes are then mirrored (domain/lanes.lp lateral/2): lane 1 is next to the reference line on the driver's left, lane 2 right of lane 1, lane -1 left of lane 1. Absent: the ego car drives along the reference line (lane -1 next to it on the driver's left, lane -2 right of -1, lane 1 left of -1). Lane ids stay as on the road either way.
*%
#defined against_reference_line/0.

%*! ego(E)
E is the ego vehicle.
*%
#defined ego/1.

%*! entity(E,Type)
E is a vehicle of the given type in the world or in the driver's memory.
*%
#defined entity/2.

%*! dimension(E,Length,Width)
Size of entity E in cm.
*%
#defined dimension/3.

%*! sensed(E,L,X,Y,V,T)
The sensors (ground truth) see entity E at frame T on lane L, centre station X and lateral offset Y (cm), speed V along the road (cm/s). Includes the ego vehicle.
*%
#defined sensed/6.

%*! predicted(E,L,X,Y,V,T)
The driver's memory (constant-velocity Kalman filter) places entity E at X,Y with speed V at frame T; L is the lane the driver believes E is on (the driver view's on_lane at the previous frame).
*%
#defined predicted/6.

%*! row_next(L,R1,R2,T)
On lane L, candidate row R2 follows R1 in station order. A row is r(E,sensed) or r(E,predicted): one position source of one entity. The host sorts; the KB decides which rows belong to which view (domain/scene.lp).
*%
#defined row_next/4.

%*! row_first(L,R,T)
R is the rearmost candidate row on lane L.
*%
#defined row_first/3.

%*! fixation(E,P,T)
The eye tracker's probability P (ppm, 0..1000000, rounded up) that the driver's gaze is on entity E at frame T. Vehicles without gaze data have no fixation.
*%
#defined fixation/3.

%*! fixation_time(E,D,T)
The eye tracker's duration D (ms, rounded down) of the current fixation on E at frame T, when the input gives one (ec/epistemic.lp counts it from the frames otherwise).
*%
#defined fixation_time/3.

%*! gaze_segment(S,Kind,Ms,T)
A gaze stream's eye-movement segment S (1, 2, ... within frame T) since the previous frame: Kind is fixation or pursuit (the host's detector: I-VT fixations, pursuit between the fixation and the saccade velocity thresholds), lasting Ms ms (rounded down) of that time. Saccades, blinks and noise are no segments.
*%
#defined gaze_segment/4.

%*! gaze_angle(S,E,A,T)
The smallest angular distance A (millidegrees, rounded up) between a gaze ray of segment S and vehicle E's box, E at its positions interpolated between the previous frame and frame T.
*%
#defined gaze_angle/4.

%*! gaze_stream(T)
Frame T has its eye data from a gaze stream (its segments, gaze_segment/4, may be none: a frame of saccades). The mirrors and the blind spot (ec/mirrors.lp) are placed in these frames only.
*%
#defined gaze_stream/1.

%*! gaze_mirror_angle(S,M,A,T)
The smallest angular distance A (millidegrees, rounded up) between a gaze ray of segment S and the centre of the ego car's mirror M (left, right, interior; placed as the ego record says, or at the defaults of docs/FORMATS.md).
*%
#defined gaze_mirror_angle/4.

%*! gaze_yaw(S,Y,T)
The yaw Y (millidegrees, rounded toward 0) of segment S's gaze direction in the ego car's frame, the median of its samples: 0 straight ahead, positive to the left (90000: square to the left), negative to the right, up to 180000 behind.
*%
#defined gaze_yaw/3.

%*! automation_state(B,T)
The ego automation is active (B = true) or not (B = false) at frame T, as sensed.
*%
#defined automation_state/2.

%*! takeover_request(B,T)
A take-over request is active (true) or not (false).
*%
#defined takeover_request/2.

%*! time_until_odd_boundary(Ms,T)
Time until the automation leaves its operational design domain.
*%
#defined time_until_odd_boundary/2.

%*! criticality_level(N,T)
Criticality level of the take-over request.
*%
#defined criticality_level/2.

%*! takeover_reason(S,T)
Reason of the take-over request (a string from the vehicle).
*%
#defined takeover_reason/2.

%*! audio(B,T)
The take-over audio signal (chime) is sounding (true) or not (false). Absent when the input has no audio channel: unknown, not "on" (see chime_when_audio_unknown in ec/epistemic.lp).
*%
#defined audio/2.

%*! indicator(Side,B,T)
The ego's left or right indicator is on (true) or off (false).
*%
#defined indicator/3.

%*! speed_limit(KmH,T)
Current speed limit for the ego vehicle in km/h.
*%
#defined speed_limit/2.

%*! was(W,F,V,T)
Carried state: fluent F had value V in view W at the frame before T. The host turns each holds_at(W,F,V,P) of the previous solve into was(W,F,V,T); keeping the two names apart keeps the program stratified, so the grounder evaluates each frame in one pass.
*%
#defined was/4.
