% A gaze without a tracker duration (probability only, e.g. from a gaze ray) that was not on
% "a" at the previous frame (no gaze_on("a") carried) moved there after the previous frame:
% gaze_on("a") = the previous frame's clock, 900, and the dwell is 1000 - 900 = 100 ms.
% Neither the current frame's clock (which would give 0 ms) nor any other frame's clock is the
% start: only the frame linked by step(1,2).
now(2). step(1,2). clock(1,900). clock(2,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("a",450,180).
sensed("ego",-2,10000,-480,3000,2).
sensed("a",-1,12000,-160,3000,2).
fixation("a",900000,2).
row_first(-2,r("ego",sensed),2). row_first(-1,r("a",sensed),2).
was(world,on_lane("ego",-2),true,2). was(world,on_lane("a",-1),true,2).
was(driver,on_lane("ego",-2),true,2).
% exact: dwell/3
% must: dwell("a",100,2)
% must: holds_at(driver,gaze_on("a"),900,2)
% must_not: holds_at(driver,gaze_on("a"),1000,2)
