% The ray passes through two boxes (0 mdeg to both): the segment lands on both.
now(1). clock(1,1000).
sensed("v1",-2,13000,0,2500,1). sensed("v2",-2,16000,0,2500,1).
gaze_segment(1,fixation,30,1).
gaze_angle(1,"v1",0,1). gaze_angle(1,"v2",0,1).
% must: lands_on(1,"v1",1)
% must: lands_on(1,"v2",1)
