% The driver looks into the right mirror at 1000 ms: the event check_mirror(right),
% and the driver fluent last_mirror_check(right) = 1000 (ms).
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1).
gaze_stream(1). gaze_segment(1,fixation,80,1). gaze_mirror_angle(1,right,500,1).
% must: occurs_at(driver,check_mirror(right),1)
% must: holds_at(driver,last_mirror_check(right),1000,1)
% must_not: holds_at(driver,last_mirror_check(left),_,1)
