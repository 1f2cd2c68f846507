% Forgetting needs a gap LONGER than retention_ms (8000 ms), measured from last_sensed to the
% current clock (9000). "a" was last sensed at 1000: exactly 8000 ms, not longer, so it is still
% in memory (known, last_sensed 1000, believed on -1). "b" was last sensed at 999: 8001 ms, so it
% is forgotten now; with it its believed lane goes (it leaves the driver view, leave("b")).
% Both were still known at the previous frame (8900 - 999 = 7901 ms), neither is fixated now.
now(1). step(0,1). clock(0,8900). clock(1,9000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("a",-1,20000,-160,3000,1). sensed("b",-1,30000,-160,3000,1).
predicted("a",-1,20010,-160,3000,1). predicted("b",-1,30010,-160,3000,1).
fixation("a",0,1). fixation_time("a",0,1). fixation("b",0,1). fixation_time("b",0,1).
row_first(-2,r("ego",sensed),1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("a",predicted),1).
row_next(-1,r("a",predicted),r("b",sensed),1). row_next(-1,r("b",sensed),r("b",predicted),1).
was(world,on_lane("ego",-2),true,1). was(world,on_lane("a",-1),true,1). was(world,on_lane("b",-1),true,1).
was(driver,on_lane("ego",-2),true,1). was(driver,on_lane("a",-1),true,1). was(driver,on_lane("b",-1),true,1).
was(driver,known("a"),true,1). was(driver,perceived("a"),true,1). was(driver,last_sensed("a"),1000,1).
was(driver,known("b"),true,1). was(driver,perceived("b"),true,1). was(driver,last_sensed("b"),999,1).
% exact: occurs_at/3
% must: occurs_at(driver,forget("b"),1)
% must: occurs_at(driver,leave("b"),1)
% must: holds_at(driver,known("a"),true,1)
% must: holds_at(driver,last_sensed("a"),1000,1)
% exact: memory/3
% must: memory("a",-1,1)
