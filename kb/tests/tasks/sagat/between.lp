% L2 between(X): how many vehicles are between the ego car and X on X's lane,
% on X's side (rel_order - 1). Automated on -3; on the left lane -2 "p1", "p2"
% and "p3" are 20, 50 and 80 m ahead and "q" is 20 m behind; "s" is alongside.
% The driver saw p1 and p3 but not p2: for p3 they would count one car in
% between (truth: two) and know nothing of p2. "q" was alongside when the driver
% last saw it, 4 s ago, and has dropped back since: the driver believes it still
% alongside (alongside, truth 0). "s" is alongside now: no count is asked for it
% (neither ahead nor behind). "f" is 200 m ahead on -2: not relevant, not asked.
% World order on -2: q (behind, 1st), s (alongside), p1, p2, p3, f (ahead: 1st .. 4th).
% Driver order on -2: q believed alongside, p1 1st and p3 2nd ahead.
now(1). step(0,1). clock(1,5000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
dimension("p1",450,180). dimension("p2",450,180). dimension("p3",450,180).
dimension("q",450,180). dimension("s",450,180). dimension("f",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("q",-2,8000,-480,2300,1).
sensed("s",-2,10000,-480,2500,1).
sensed("p1",-2,12000,-480,2500,1).
sensed("p2",-2,15000,-480,2500,1).
sensed("p3",-2,18000,-480,2500,1).
sensed("f",-2,30000,-480,2500,1).
was(driver,known("p1"),true,1). was(driver,last_sensed("p1"),3000,1). predicted("p1",-2,12000,-480,2500,1).
was(driver,known("p3"),true,1). was(driver,last_sensed("p3"),3500,1). predicted("p3",-2,18000,-480,2500,1).
was(driver,known("q"),true,1). was(driver,last_sensed("q"),1000,1). predicted("q",-2,10000,-480,2500,1).
row_first(-3,r("ego",sensed),1).
row_first(-2,r("q",sensed),1). row_next(-2,r("q",sensed),r("s",sensed),1).
row_next(-2,r("s",sensed),r("q",predicted),1). row_next(-2,r("q",predicted),r("p1",predicted),1).
row_next(-2,r("p1",predicted),r("p1",sensed),1). row_next(-2,r("p1",sensed),r("p2",sensed),1).
row_next(-2,r("p2",sensed),r("p3",predicted),1). row_next(-2,r("p3",predicted),r("p3",sensed),1).
row_next(-2,r("p3",sensed),r("f",sensed),1).
% must: sagat(between("p1"),2,world,0,1)
% must: sagat(between("p1"),2,driver,0,1)
% must: sagat(between("p2"),2,world,1,1)
% must: sagat(between("p2"),2,driver,unknown,1)
% must: sagat(between("p3"),2,world,2,1)
% must: sagat(between("p3"),2,driver,1,1)
% must: sagat(between("q"),2,world,0,1)
% must: sagat(between("q"),2,driver,alongside,1)
% must: sagat(where("q"),1,driver,at(-2,overlapping),1)
% must_not: sagat(between("s"),_,_,_,1)
% must_not: sagat(between("f"),_,_,_,1)
% must_not: sagat(between("q"),2,driver,unknown,1)
% must_not: sagat(between("p3"),2,_,unknown,1)
