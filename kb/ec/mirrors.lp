% ============================================================================
% ec/mirrors.lp -- the ego car's mirrors and the blind spot, as gaze targets.
%
% Input : gaze_stream/1, gaze_segment/4, gaze_mirror_angle/4, gaze_yaw/3 (the
%         host: per eye-movement segment of a gaze stream the angular distance
%         to each mirror of the ego car and the gaze direction's yaw in the ego
%         car's frame), sensed/6, ego/1, lateral/2 (domain/lanes.lp),
%         gaze_on_target_min_ms (ec/gaze_events.lp).
% Output: on_mirror/3, checks_mirror/2, shoulder_check/2, placed/4,
%         mirror_shows/3, blind_spot/3, and looks_at/2 for the vehicles seen in
%         a mirror or over the shoulder (ec/epistemic.lp turns looks_at into
%         dwell and sense).
%
% A driver sees the traffic behind through the mirrors: a fixation on a mirror
% perceives the vehicles in that mirror's view. Which lanes and how far behind
% each mirror shows are the knobs below (a passenger car's mirrors, adjusted as
% driving schools teach): the interior mirror shows the own lane behind and,
% far back, a little of the neighbour lanes; the left (right) exterior mirror
% the lanes to the left (right), from a few metres behind the driver's eyes
% back (UN ECE R46, class III: the strip next to the car from 4 m behind the
% driver's eyes, the lane beyond from farther back). Between the exterior
% mirror's view and what a driver sees looking ahead lies the blind spot: a
% vehicle alongside or just behind on a neighbour lane is perceived only by a
% look over the shoulder, a gaze whose yaw is beyond shoulder_check_mdeg to
% that side. Positions are the vehicles' centres, from the sensed (world)
% state: the mirrors show what is there. Every rule needs gaze facts, so a
% recording without a gaze stream grounds none of them.
% ============================================================================

%*! mirror_hit_mdeg
Angular distance (millidegrees) from a mirror's centre within which a fixation or pursuit lands on that mirror: 4000, about half the angle an exterior mirror's glass (some 18 cm wide) subtends at the driver's eyes a metre away.
*%
#const mirror_hit_mdeg = 4000.

%*! driver_eye_x_cm
The driver's eyes along the road relative to the ego car's centre (cm, forward positive): -30, as the example gaze origin of docs/FORMATS.md. Distances behind (placed/4) are counted from here.
*%
#const driver_eye_x_cm = -30.

%*! mirror_range_cm
How far behind the driver's eyes (cm, to a vehicle's centre) a mirror shows a vehicle: 10000 (100 m; a car farther back is a speck of less than a degree).
*%
#const mirror_range_cm = 10000.

%*! mirror_exterior_near_cm
An exterior mirror shows a vehicle on a lane to its side when the vehicle's centre is at least this far (cm) behind the driver's eyes: 600 (R46's 4 m to the near edge of the neighbour lane; the centre of a car there is some 6 m back, 1.5 m behind a 4.8 m ego car's rear). Nearer on the neighbour lane is the blind spot.
*%
#const mirror_exterior_near_cm = 600.

%*! mirror_exterior_lanes
How many lanes to its side an exterior mirror shows: 2 (the neighbour lane and the one beyond).
*%
#const mirror_exterior_lanes = 2.

%*! mirror_interior_neighbour_cm
The interior mirror shows a vehicle on a neighbour lane when its centre is at least this far (cm) behind the driver's eyes: 2000 (through the rear window the neighbour lanes appear only far back).
*%
#const mirror_interior_neighbour_cm = 2000.

%*! shoulder_check_mdeg
A gaze whose yaw in the ego car's frame (gaze_yaw/3) is at least this far (millidegrees) to one side is a look over the shoulder to that side: 90000, behind the perpendicular to the heading (a vehicle in the blind spot is there as seen from the driver's seat; the exterior mirrors are at about 37 and 60 degrees).
*%
#const shoulder_check_mdeg = 90000.

%*! on_mirror(S,M,T)
Eye-movement segment S landed on mirror M (left, right, interior) at frame T: within mirror_hit_mdeg of its centre and no mirror nearer (ties: all of the nearest). A segment on a mirror lands on no vehicle (ec/gaze_events.lp): the mirror covers the view through the window behind it.
*%
mirror_nearer(S, M, T) :- gaze_mirror_angle(S, M, A, T), gaze_mirror_angle(S, M2, A2, T), A2 < A.
on_mirror(S, M, T) :- gaze_mirror_angle(S, M, A, T), A <= mirror_hit_mdeg, not mirror_nearer(S, M, T).
on_a_mirror(S, T) :- on_mirror(S, _, T).

%*! checks_mirror(M,T)
The driver looks into mirror M at frame T: segments on it cover at least gaze_on_target_min_ms of the time since the previous frame.
*%
mirror_time(M, Ms, T) :- on_mirror(_, M, T), Ms = #sum{ D, S : on_mirror(S, M, T), gaze_segment(S, _, D, T) }.
checks_mirror(M, T) :- mirror_time(M, Ms, T), Ms >= gaze_on_target_min_ms.

%*! shoulder_check(Side,T)
The driver looks over the shoulder to Side (left, right) at frame T: segments whose yaw is at least shoulder_check_mdeg to that side cover at least gaze_on_target_min_ms of the time since the previous frame.
*%
over_shoulder(S, left, T)  :- gaze_yaw(S, Y, T), Y >= shoulder_check_mdeg.
over_shoulder(S, right, T) :- gaze_yaw(S, Y, T), -Y >= shoulder_check_mdeg.
shoulder_time(Side, Ms, T) :- over_shoulder(_, Side, T),
                              Ms = #sum{ D, S : over_shoulder(S, Side, T), gaze_segment(S, _, D, T) }.
shoulder_check(Side, T) :- shoulder_time(Side, Ms, T), Ms >= gaze_on_target_min_ms.

%*! placed(E,N,B,T)
In a frame with a gaze stream, vehicle E (sensed) is N lanes left of the ego car's lane (negative: right; as the driver sees them, domain/lanes.lp lateral/2) with its centre B cm behind the driver's eyes (negative: ahead).
*%
placed(E, I - IG, XG + driver_eye_x_cm - X, T) :- gaze_stream(T), ego(G), sensed(G, LG, XG, _, _, T), lateral(LG, IG),
                                                 sensed(E, L, X, _, _, T), E != G, lateral(L, I).

%*! mirror_shows(M,E,T)
Mirror M shows vehicle E at frame T: the interior mirror the own lane behind the driver and the neighbour lanes from mirror_interior_neighbour_cm back; the left (right) mirror the mirror_exterior_lanes lanes to the left (right) from mirror_exterior_near_cm back; none farther back than mirror_range_cm.
*%
mirror_shows(interior, E, T) :- placed(E, 0, B, T), B > 0, B <= mirror_range_cm.
mirror_shows(interior, E, T) :- placed(E, N, B, T), |N| = 1, B >= mirror_interior_neighbour_cm, B <= mirror_range_cm.
mirror_shows(left, E, T)     :- placed(E, N, B, T), N >= 1, N <= mirror_exterior_lanes,
                                B >= mirror_exterior_near_cm, B <= mirror_range_cm.
mirror_shows(right, E, T)    :- placed(E, N, B, T), N <= -1, -N <= mirror_exterior_lanes,
                                B >= mirror_exterior_near_cm, B <= mirror_range_cm.

%*! blind_spot(Side,E,T)
Vehicle E is in the blind spot on Side at frame T: on the neighbour lane to that side, its centre at or behind the driver's eyes and nearer than mirror_exterior_near_cm (alongside or just behind: in no mirror, and out of sight of a driver looking ahead).
*%
blind_spot(left, E, T)  :- placed(E, 1, B, T), B >= 0, B < mirror_exterior_near_cm.
blind_spot(right, E, T) :- placed(E, -1, B, T), B >= 0, B < mirror_exterior_near_cm.

% What the driver sees: the vehicles in a mirror looked into, those in the
% blind spot looked at over the shoulder.
looks_at(E, T) :- checks_mirror(M, T), mirror_shows(M, E, T).
looks_at(E, T) :- shoulder_check(Side, T), blind_spot(Side, E, T).
