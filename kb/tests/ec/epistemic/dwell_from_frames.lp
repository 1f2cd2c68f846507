% Without a duration from the eye tracker the KB counts the fixation from the frames:
% the gaze went to "a" after the previous frame (clock 900), so at frame 2 (clock 1000)
% it has lasted 100 ms, short of fixation_min_ms = 150: not sensed yet. "b" has been
% looked at since 700 (carried gaze_on): 300 ms, sensed. "c" is looked at with the
% tracker's own duration 160 ms, which counts instead. "d" is no longer looked at:
% its gaze_on ends.
% const: fixation_min_ms=150
now(2). step(1,2). clock(2,1000). clock(1,900).
ego("ego").
sensed("ego",-2,10000,-480,2500,2).
sensed("a",-1,12000,-160,2500,2). sensed("b",-1,14000,-160,2500,2). sensed("c",-1,16000,-160,2500,2).
sensed("d",-1,18000,-160,2500,2).
fixation("a",900000,2). fixation("b",900000,2). fixation("c",900000,2). fixation_time("c",160,2).
fixation("d",100000,2).
was(driver,gaze_on("b"),700,2). was(driver,gaze_on("d"),500,2).
% must: dwell("a",100,2)
% must: holds_at(driver,gaze_on("a"),900,2)
% must: dwell("b",300,2)
% must: holds_at(driver,gaze_on("b"),700,2)
% must: dwell("c",160,2)
% must: sense("b",2)
% must: sense("c",2)
% must_not: sense("a",2)
% must_not: holds_at(driver,gaze_on("c"),_,2)
% must_not: holds_at(driver,gaze_on("d"),_,2)
% must_not: dwell("d",_,2)
