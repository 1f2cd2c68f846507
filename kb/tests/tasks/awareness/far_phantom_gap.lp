% A phantom gap 300 m ahead (z, never looked at, drives between x and y) is
% no divergence: it is not next to a task-relevant vehicle.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("x",450,180). dimension("y",450,180). dimension("z",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(W,automation,true,1) :- view(W).
sensed("ego",-2,10000,-480,2500,1).
sensed("x",-1,40000,-160,2500,1). sensed("z",-1,41000,-160,2500,1). sensed("y",-1,42000,-160,2500,1).
was(driver,known("x"),true,1). was(driver,perceived("x"),true,1). was(driver,last_sensed("x"),500,1).
was(driver,known("y"),true,1). was(driver,perceived("y"),true,1). was(driver,last_sensed("y"),500,1).
predicted("x",-1,40000,-160,2500,1). predicted("y",-1,42000,-160,2500,1).
row_first(-2,r("ego",sensed),1).
row_first(-1,r("x",sensed),1). row_next(-1,r("x",sensed),r("x",predicted),1). row_next(-1,r("x",predicted),r("z",sensed),1).
row_next(-1,r("z",sensed),r("y",sensed),1). row_next(-1,r("y",sensed),r("y",predicted),1).
% must: gap(driver,gap("x","y"),1)
% must: phantom(gap("x","y"),1)
% must_not: relevant("x",1)
% must_not: divergence(phantom_gap,gap("x","y"),80,1)
% must_not: because(phantom_gap,gap("x","y"),_,1)
