% A look over the left shoulder (segment 1: yaw 90000, exactly shoulder_check_mdeg,
% 120 ms) perceives c in the left blind spot; not x in the right blind spot
% (segment 2 looks right only 89999 mdeg: no shoulder check to the right), nor
% b in the left mirror's view. Ego on -2 at 10000 (eyes at 9970); the lanes:
% -1 left, -3 right.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1).
sensed("c",-1,9700,-130,2600,1). sensed("x",-3,9700,-830,2600,1). sensed("b",-1,9000,-130,2600,1).
gaze_stream(1). gaze_segment(1,fixation,120,1). gaze_segment(2,fixation,100,1).
gaze_yaw(1,90000,1). gaze_yaw(2,-89999,1).
% must: over_shoulder(1,left,1)
% exact: over_shoulder/3
% must: shoulder_time(left,120,1)
% must: shoulder_check(left,1)
% exact: shoulder_check/2
% must: looks_at("c",1)
% exact: looks_at/2
% must: sense("c",1)
