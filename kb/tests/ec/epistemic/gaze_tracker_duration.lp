% When the eye tracker gives the fixation's duration (fixation_time/3), that duration is the
% dwell, even if the gaze on "a" was counted from the frames before. At frame 1 the input had
% no duration for "a" (gaze_on("a") = 600 was carried), at frame 2 the tracker reports 250 ms.
% So dwell("a") is 250 and nothing else (not 1000 - 600 = 400 from the carried gaze_on), and
% gaze_on("a") is not held any more: it is kept only while the dwell is counted from the frames
% (it is released each frame and re-derived only for a fixation without a duration).
now(2). step(1,2). clock(1,900). clock(2,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("a",450,180).
sensed("ego",-2,10000,-480,3000,2).
sensed("a",-1,12000,-160,3000,2).
predicted("a",-1,11990,-160,3000,2).
fixation("a",900000,2). fixation_time("a",250,2).
row_first(-2,r("ego",sensed),2).
row_first(-1,r("a",predicted),2). row_next(-1,r("a",predicted),r("a",sensed),2).
was(world,on_lane("ego",-2),true,2). was(world,on_lane("a",-1),true,2).
was(driver,on_lane("ego",-2),true,2). was(driver,on_lane("a",-1),true,2).
was(driver,gaze_on("a"),600,2).
was(driver,known("a"),true,2). was(driver,perceived("a"),true,2). was(driver,last_sensed("a"),900,2).
% exact: dwell/3
% must: dwell("a",250,2)
% must: sense("a",2)
% must_not: holds_at(driver,gaze_on("a"),_,2)
