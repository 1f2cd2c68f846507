% Looks over the right shoulder: segments of -95000 and -90000 mdeg (70 + 30 ms)
% cover 100 ms; with gaze_on_target_min_ms = 100 that is a shoulder check to the
% right, perceiving x in the right blind spot. A look 95000 to the left for
% 99 ms is none (too short).
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1).
sensed("c",-1,9700,-130,2600,1). sensed("x",-3,9700,-830,2600,1).
gaze_stream(1). gaze_segment(1,fixation,70,1). gaze_segment(2,pursuit,30,1). gaze_segment(3,fixation,99,1).
gaze_yaw(1,-95000,1). gaze_yaw(2,-90000,1). gaze_yaw(3,95000,1).
% const: gaze_on_target_min_ms=100
% must: shoulder_time(right,100,1)
% must: shoulder_time(left,99,1)
% must: shoulder_check(right,1)
% exact: shoulder_check/2
% must: looks_at("x",1)
% exact: looks_at/2
