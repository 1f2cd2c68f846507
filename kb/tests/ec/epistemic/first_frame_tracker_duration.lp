% At the first frame the eye tracker already reports a fixation of "a" lasting 120 ms: that is
% the dwell. Only a fixation without a duration starts counting at the first frame (0 ms, with
% gaze_on = the first frame's clock), so here there is no dwell of 0 and no gaze_on("a").
now(0). clock(0,0).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("a",450,180).
sensed("ego",-2,10000,-480,3000,0).
sensed("a",-1,12000,-160,3000,0).
fixation("a",900000,0). fixation_time("a",120,0).
row_first(-2,r("ego",sensed),0). row_first(-1,r("a",sensed),0).
% exact: dwell/3
% must: dwell("a",120,0)
% must: sense("a",0)
% must_not: holds_at(driver,gaze_on("a"),_,0)
