% Two frames in one program: "a" is fixated at both, so last_sensed("a") is the
% clock of each frame, never both values at once (effects carry their frame).
now(1). step(0,1). clock(1,2000).
now(2). step(1,2). clock(2,2050).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("a",450,180).
sensed("ego",-2,10000,-480,3000,1). sensed("ego",-2,10150,-480,3000,2).
sensed("a",-1,12000,-160,3000,1).   sensed("a",-1,12150,-160,3000,2).
fixation("a",900000,1). fixation_time("a",150,1). fixation("a",900000,2). fixation_time("a",200,2).
was(driver,known("a"),true,2). was(driver,perceived("a"),true,2).
was(driver,last_sensed("a"),2000,2). was(driver,on_lane("a",-1),true,2).
predicted("a",-1,12150,-160,3000,2).
row_first(-2,r("ego",sensed),1). row_first(-1,r("a",sensed),1).
row_first(-2,r("ego",sensed),2). row_first(-1,r("a",predicted),2). row_next(-1,r("a",predicted),r("a",sensed),2).
% must: holds_at(driver,last_sensed("a"),2000,1)
% must: holds_at(driver,last_sensed("a"),2050,2)
% must_not: holds_at(driver,last_sensed("a"),2050,1)
% must_not: holds_at(driver,last_sensed("a"),2000,2)
