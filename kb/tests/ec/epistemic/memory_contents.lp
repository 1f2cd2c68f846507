% memory/3 lists the objects the driver keeps in memory with their believed lane: "a", sensed
% now on -1, and "c", remembered on -2 (last sensed 1000 ms ago, retention_ms 8000), not "b",
% which the driver has never perceived, and not the ego vehicle: the driver view has the ego
% car's lane, but the ego is never sensed (sense/2 excludes it), so never known.
now(1). step(0,1). clock(0,1900). clock(1,2000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180). dimension("c",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("a",-1,12000,-160,3000,1). sensed("b",-1,20000,-160,3000,1). sensed("c",-2,30000,-480,3000,1).
predicted("c",-2,29900,-480,3000,1).
fixation("a",900000,1). fixation_time("a",150,1).
fixation("b",100000,1). fixation_time("b",0,1).
fixation("c",0,1). fixation_time("c",0,1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("c",predicted),1). row_next(-2,r("c",predicted),r("c",sensed),1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("b",sensed),1).
was(world,on_lane("ego",-2),true,1). was(world,on_lane("a",-1),true,1).
was(world,on_lane("b",-1),true,1). was(world,on_lane("c",-2),true,1).
was(driver,on_lane("ego",-2),true,1). was(driver,on_lane("c",-2),true,1).
was(driver,known("c"),true,1). was(driver,perceived("c"),true,1). was(driver,last_sensed("c"),1000,1).
% exact: memory/3
% must: memory("a",-1,1)
% must: memory("c",-2,1)
% must: holds_at(driver,on_lane("ego",-2),true,1)
