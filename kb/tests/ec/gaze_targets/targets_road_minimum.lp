% With gaze_on_target_min_ms = 50: segments on no vehicle, mirror or shoulder cover exactly
% 50 ms (20 + 30): the road is a target (exactly the minimum counts, as for a vehicle).
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1). sensed("a",-2,14000,-480,2500,1).
gaze_stream(1). gaze_segment(1,fixation,20,1). gaze_segment(2,pursuit,30,1).
gaze_angle(1,"a",9000,1). gaze_angle(2,"a",9000,1).
% const: gaze_on_target_min_ms=50
% must: road_time(50,1)
% must: gaze_target(road,1)
% exact: gaze_target/2
