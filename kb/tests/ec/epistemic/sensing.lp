% Sensing: a fixation over the threshold initiates knowledge of the vehicle and
% of its lane; a weak fixation does not; a vehicle not fixated stays in memory.
now(1). step(0,1). clock(1,2000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180). dimension("c",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("a",-1,12000,-160,3000,1).
sensed("b",-1,20000,-160,3000,1).
sensed("c",-2,30000,-480,3000,1).
fixation("a",900000,1). fixation_time("a",150,1).
fixation("b",400000,1). fixation_time("b",300,1).
was(driver,known("c"),true,1). was(driver,perceived("c"),true,1).
was(driver,last_sensed("c"),1000,1). was(driver,on_lane("c",-2),true,1).
predicted("c",-2,29900,-480,3000,1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("c",predicted),1). row_next(-2,r("c",predicted),r("c",sensed),1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("b",sensed),1).
% must: sense("a",1)
% must: occurs_at(driver,sense("a"),1)
% must: holds_at(driver,known("a"),true,1)
% must: holds_at(driver,perceived("a"),true,1)
% must: holds_at(driver,last_sensed("a"),2000,1)
% must: holds_at(driver,on_lane("a",-1),true,1)
% must: holds_at(driver,known("c"),true,1)
% must: holds_at(driver,last_sensed("c"),1000,1)
% must_not: sense("b",1)
% must_not: holds_at(driver,known("b"),true,1)
% must_not: holds_at(world,known("a"),true,1)
% must: value_unit(last_sensed,ms,1)
