% 50 ms on v1 with gaze_on_target_min_ms = 51: not enough to look at it.
now(1). clock(1,1000).
sensed("v1",-2,13000,0,2500,1).
gaze_segment(1,fixation,50,1).
gaze_angle(1,"v1",200,1).
% const: gaze_on_target_min_ms=51
% must: on_target("v1",50,1)
% must_not: looks_at("v1",1)
