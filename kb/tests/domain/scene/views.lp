% The world view holds every sensed vehicle; the driver view the ego car, the
% vehicles fixated now (sensed rows) and those in memory (predicted rows).
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190).
dimension("a",450,180). dimension("b",450,180). dimension("c",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("a",-1,12000,-160,3000,1).
sensed("b",-1,20000,-160,3000,1).
sensed("c",-2,30000,-480,3000,1).
% b is in memory (known at frame 0), predicted at 19500 on lane -1; a is fixated now; c is not known.
was(driver,known("b"),true,1). was(driver,last_sensed("b"),500,1).
predicted("b",-1,19500,-160,3000,1).
fixation("a",900000,1). fixation_time("a",120,1). fixation("c",300000,1). fixation_time("c",100,1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("c",sensed),1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("b",predicted),1). row_next(-1,r("b",predicted),r("b",sensed),1).
% must: in_view(world,r("a",sensed),1)
% must: in_view(world,r("b",sensed),1)
% must: in_view(world,r("c",sensed),1)
% must: in_view(driver,r("ego",sensed),1)
% must: in_view(driver,r("a",sensed),1)
% must: in_view(driver,r("b",predicted),1)
% must: at(driver,"b",-1,19500,-160,3000,1)
% must: at(world,"b",-1,20000,-160,3000,1)
% must: front(world,"a",12225,1)
% must: rear(world,"a",11775,1)
% must: vehicle(world,"c",1)
% must_not: vehicle(world,"ego",1)
% must_not: in_view(driver,r("b",sensed),1)
% must_not: in_view(driver,r("c",sensed),1)
% must_not: in_view(world,r("b",predicted),1)
