% The rearmost rows of a lane are not in the driver view: first/4 skips them.
now(1). step(0,1). clock(1,1000).
lane(-1).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("a",-1,5000,-160,3000,1).
sensed("b",-1,15000,-160,3000,1).
fixation("b",800000,1). fixation_time("b",100,1).
row_first(-2,r("ego",sensed),1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("b",sensed),1).
% must: first(world,-1,"a",1)
% must: first(driver,-1,"b",1)
% must: last(driver,-1,"b",1)
% must_not: first(driver,-1,"a",1)
