% Forgetting: not fixated for longer than retention_ms (8 s), a vehicle leaves memory,
% its believed lane goes with it; it stays perceived while the sensors see it.
% A vehicle out of the scene and out of memory is dropped (out_of_scope).
now(1). step(0,1). clock(1,9000).
lane(-1).
ego("ego"). dimension("ego",480,190). dimension("a",450,180).
sensed("ego",-1,10000,-160,3000,1).
sensed("a",-1,20000,-160,3000,1).
was(driver,known("a"),true,1). was(driver,perceived("a"),true,1).
was(driver,last_sensed("a"),500,1). was(driver,on_lane("a",-1),true,1).
was(driver,perceived("gone"),true,1).
predicted("a",-1,19900,-160,3000,1).
row_first(-1,r("ego",sensed),1). row_next(-1,r("ego",sensed),r("a",predicted),1). row_next(-1,r("a",predicted),r("a",sensed),1).
% must: occurs_at(driver,forget("a"),1)
% must: occurs_at(driver,leave("a"),1)
% must: holds_at(driver,perceived("a"),true,1)
% must: occurs_at(driver,out_of_scope("gone"),1)
% must_not: holds_at(driver,known("a"),true,1)
% must_not: holds_at(driver,last_sensed("a"),500,1)
% must_not: holds_at(driver,on_lane("a",-1),true,1)
% must_not: holds_at(driver,perceived("gone"),true,1)
