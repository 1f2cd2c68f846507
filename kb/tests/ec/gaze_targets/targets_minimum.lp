% With gaze_on_target_min_ms = 50: a is on target 40 ms (no target), b 50 ms (a
% target: exactly the minimum), the road 49 ms (no target).
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1). sensed("a",-2,14000,-480,2500,1). sensed("b",-2,18000,-480,2500,1).
gaze_stream(1). gaze_segment(1,fixation,40,1). gaze_segment(2,fixation,49,1). gaze_segment(3,fixation,50,1).
gaze_angle(1,"a",100,1). gaze_angle(2,"a",9000,1). gaze_angle(3,"b",100,1).
% const: gaze_on_target_min_ms=50
% must: gaze_target("b",1)
% exact: gaze_target/2
% must: road_time(49,1)
