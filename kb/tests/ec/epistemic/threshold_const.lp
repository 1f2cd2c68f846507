% The fixation threshold is a #const: raised to 95, a 90 % fixation is not sensing.
% const: fixation_threshold=95
now(1). step(0,1). clock(1,2000).
lane(-1).
ego("ego"). dimension("ego",480,190). dimension("a",450,180).
sensed("ego",-1,10000,-160,3000,1).
sensed("a",-1,12000,-160,3000,1).
fixation("a",900000,1). fixation_time("a",150,1).
row_first(-1,r("ego",sensed),1). row_next(-1,r("ego",sensed),r("a",sensed),1).
% must: vehicle(world,"a",1)
% must_not: sense("a",1)
% must_not: holds_at(driver,known("a"),true,1)
