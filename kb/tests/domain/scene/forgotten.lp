% A vehicle in memory that is forgotten at this frame leaves the driver view.
now(1). step(0,1). clock(1,9000).
lane(-1).
ego("ego"). dimension("ego",480,190). dimension("b",450,180).
sensed("ego",-1,10000,-160,3000,1).
sensed("b",-1,20000,-160,3000,1).
was(driver,known("b"),true,1). was(driver,last_sensed("b"),500,1).
predicted("b",-1,19500,-160,3000,1).
row_first(-1,r("ego",sensed),1). row_next(-1,r("ego",sensed),r("b",predicted),1). row_next(-1,r("b",predicted),r("b",sensed),1).
% must: forgets("b",1)
% must: in_view(world,r("b",sensed),1)
% must_not: in_view(driver,r("b",predicted),1)
% must_not: vehicle(driver,"b",1)
