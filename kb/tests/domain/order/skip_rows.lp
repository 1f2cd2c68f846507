% Each view walks the host's station order of the lane's candidate rows and
% skips the rows it does not hold: the world skips predicted rows, the driver
% skips unfixated sensed rows.
now(1). step(0,1). clock(1,1000).
lane(-1).
ego("ego"). dimension("ego",480,190).
dimension("a",450,180). dimension("b",450,180). dimension("c",450,180).
sensed("ego",-1,10000,-160,3000,1).
sensed("a",-1,20000,-160,3000,1).
sensed("b",-1,30000,-160,3000,1).
sensed("c",-1,40000,-160,3000,1).
was(driver,known("b"),true,1). was(driver,last_sensed("b"),500,1).
predicted("b",-1,29000,-160,3000,1).
fixation("c",900000,1). fixation_time("c",100,1).
row_first(-1,r("ego",sensed),1).
row_next(-1,r("ego",sensed),r("a",sensed),1).
row_next(-1,r("a",sensed),r("b",predicted),1).
row_next(-1,r("b",predicted),r("b",sensed),1).
row_next(-1,r("b",sensed),r("c",sensed),1).
% must: next(world,"ego","a",1)
% must: next(world,"a","b",1)
% must: next(world,"b","c",1)
% must: next(driver,"ego","b",1)
% must: next(driver,"b","c",1)
% must: first(world,-1,"ego",1)
% must: last(world,-1,"c",1)
% must: last(driver,-1,"c",1)
% must_not: next(world,"a","c",1)
% must_not: next(driver,"ego","a",1)
% must_not: next(driver,"ego","c",1)
