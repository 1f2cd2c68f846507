% A segment within the hit radius of two mirrors lands on the nearer one; at
% exactly mirror_hit_mdeg it lands; one beyond it lands on none (and may land on
% a vehicle). Segment 3 is 20 ms: with gaze_on_target_min_ms = 30 the interior
% mirror is not checked (20 ms), the right one is (2: 40 ms).
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1). sensed("a",-2,14000,-480,2500,1).
gaze_stream(1).
gaze_segment(1,fixation,50,1). gaze_segment(2,fixation,40,1). gaze_segment(3,fixation,20,1). gaze_segment(4,fixation,60,1).
gaze_mirror_angle(1,left,3000,1). gaze_mirror_angle(1,interior,2000,1).
gaze_mirror_angle(2,right,4000,1). gaze_mirror_angle(3,interior,4000,1).
gaze_mirror_angle(4,left,4001,1). gaze_angle(4,"a",300,1).
gaze_mirror_angle(2,interior,4000,1).
% const: gaze_on_target_min_ms=30
% must: on_mirror(1,interior,1)
% must: on_mirror(2,right,1)
% must: on_mirror(2,interior,1)
% must: on_mirror(3,interior,1)
% exact: on_mirror/3
% must: mirror_time(interior,110,1)
% must: mirror_time(right,40,1)
% must: checks_mirror(interior,1)
% must: checks_mirror(right,1)
% exact: checks_mirror/2
% must: lands_on(4,"a",1)
