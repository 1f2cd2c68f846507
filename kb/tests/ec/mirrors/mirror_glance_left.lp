% A fixation (80 ms) 1.2 degrees from the left mirror, farther from the others:
% it lands on the left mirror, not on v_ahead (nearer than the hit radius of a
% vehicle, but behind the mirror). The ego car is on -2 at station 10000, its
% driver's eyes at 10000 - 30 = 9970.
% - b on -1 (one lane left) at 9000: 970 cm behind the eyes >= 600: in the left
%   mirror, perceived. 
% - c on -1 at 9700: 270 cm behind: in the blind spot, not in the mirror.
% - d two lanes left (1) at 5000: 4970 behind: in the left mirror too.
% - e on the own lane at 8000 (1970 behind): in the interior mirror only.
% - f on -1 at 20000 (ahead): in no mirror.
% - g on -1 at -1000: 10970 behind, beyond mirror_range_cm.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(1). lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1).
sensed("b",-1,9000,-130,2600,1). sensed("c",-1,9700,-130,2600,1). sensed("d",1,5000,200,2600,1).
sensed("e",-2,8000,-480,2600,1). sensed("f",-1,20000,-130,2600,1). sensed("g",-1,-1000,-130,2600,1).
sensed("v_ahead",-1,11000,-130,2600,1).
gaze_stream(1). gaze_segment(1,fixation,80,1).
gaze_mirror_angle(1,left,1200,1). gaze_mirror_angle(1,right,60000,1). gaze_mirror_angle(1,interior,58000,1).
gaze_angle(1,"v_ahead",500,1). gaze_yaw(1,37000,1).
% must: on_mirror(1,left,1)
% exact: on_mirror/3
% must: checks_mirror(left,1)
% exact: checks_mirror/2
% must: mirror_time(left,80,1)
% must: placed("b",1,970,1)
% must: placed("d",2,4970,1)
% must: placed("e",0,1970,1)
% must: placed("f",1,-10030,1)
% must: mirror_shows(left,"b",1)
% must: mirror_shows(left,"d",1)
% must: mirror_shows(interior,"e",1)
% exact: mirror_shows/3
% must: blind_spot(left,"c",1)
% exact: blind_spot/3
% must: looks_at("b",1)
% must: looks_at("d",1)
% exact: looks_at/2
% must_not: lands_on(1,"v_ahead",1)
% must_not: shoulder_check(_,1)
