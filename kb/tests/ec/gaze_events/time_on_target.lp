% Two segments land on v1 (30 ms and 20 ms), one on v2 (20 ms): with
% gaze_on_target_min_ms = 50 the driver looks at v1 (50 ms), not at v2.
now(1). step(0,1). clock(0,900). clock(1,1000).
sensed("v1",-2,13000,0,2500,1). sensed("v2",-1,20000,350,2500,1).
gaze_segment(1,fixation,30,1). gaze_segment(2,pursuit,20,1). gaze_segment(3,fixation,20,1).
gaze_angle(1,"v1",200,1). gaze_angle(2,"v1",300,1). gaze_angle(3,"v2",100,1).
gaze_angle(1,"v2",9000,1). gaze_angle(2,"v2",9000,1). gaze_angle(3,"v1",9000,1).
% const: gaze_on_target_min_ms=50
% must: on_target("v1",50,1)
% must: on_target("v2",20,1)
% must: looks_at("v1",1)
% must_not: looks_at("v2",1)
