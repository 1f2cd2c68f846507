% A gaze counted from the frames that stays on "b": gaze_on("b") = 700 was carried (the gaze
% went to "b" after the frame at 700), so at frame 3 (clock 1100) it still started at 700 and
% the dwell is 1100 - 700 = 400 ms. It did not restart after the previous frame (1000, which
% would give 100 ms) or now (0 ms). The driver already perceived "b" at frame 2 (dwell 300).
now(3). step(2,3). clock(2,1000). clock(3,1100).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("b",450,180).
sensed("ego",-2,10000,-480,3000,3).
sensed("b",-1,14000,-160,3000,3).
predicted("b",-1,14000,-160,3000,3).
fixation("b",900000,3).
row_first(-2,r("ego",sensed),3).
row_first(-1,r("b",sensed),3). row_next(-1,r("b",sensed),r("b",predicted),3).
was(world,on_lane("ego",-2),true,3). was(world,on_lane("b",-1),true,3).
was(driver,on_lane("ego",-2),true,3). was(driver,on_lane("b",-1),true,3).
was(driver,gaze_on("b"),700,3).
was(driver,known("b"),true,3). was(driver,perceived("b"),true,3). was(driver,last_sensed("b"),1000,3).
% exact: dwell/3
% must: dwell("b",400,3)
% must: holds_at(driver,gaze_on("b"),700,3)
% must_not: holds_at(driver,gaze_on("b"),1000,3)
% must_not: holds_at(driver,gaze_on("b"),1100,3)
