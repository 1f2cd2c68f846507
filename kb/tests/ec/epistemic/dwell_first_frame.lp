% At the first frame there is no previous frame: a fixation counted from the frames
% starts now (0 ms). With fixation_min_ms = 0 (the default) it is sensed at once.
now(0). clock(0,0).
ego("ego").
sensed("ego",-2,10000,-480,2500,0). sensed("a",-1,12000,-160,2500,0).
fixation("a",900000,0).
% must: dwell("a",0,0)
% must: holds_at(driver,gaze_on("a"),0,0)
% must: sense("a",0)
