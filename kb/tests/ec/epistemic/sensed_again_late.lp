% A vehicle looked at again just after the retention time has passed is not forgotten: "a" was
% last sensed at 1450 and still known at the previous frame (9400 - 1450 = 7950 <= 8000 ms), and
% at 9500 it is 8050 ms since, longer than retention_ms, but the driver fixates it now. Sensing
% renews the memory instead (last_sensed("a") = 9500), so the only driver events are the
% sensing and the look at its lane; there is no forget("a").
now(1). step(0,1). clock(0,9400). clock(1,9500).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("a",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("a",-1,20000,-160,3000,1).
predicted("a",-1,19950,-160,3000,1).
fixation("a",900000,1). fixation_time("a",150,1).
row_first(-2,r("ego",sensed),1).
row_first(-1,r("a",predicted),1). row_next(-1,r("a",predicted),r("a",sensed),1).
was(world,on_lane("ego",-2),true,1). was(world,on_lane("a",-1),true,1).
was(driver,on_lane("ego",-2),true,1). was(driver,on_lane("a",-1),true,1).
was(driver,known("a"),true,1). was(driver,perceived("a"),true,1). was(driver,last_sensed("a"),1450,1).
% exact: occurs_at/3
% must: occurs_at(driver,sense("a"),1)
% must: occurs_at(driver,look_at_lane(-1),1)
% must: holds_at(driver,known("a"),true,1)
% must: holds_at(driver,last_sensed("a"),9500,1)
