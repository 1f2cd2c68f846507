% Only sensed vehicles are task relevant. The driver looked at "g" 0.5 s ago and still
% believes it 3000 ahead on the ego lane (in memory, within retention), but the sensors no
% longer see it (occluded, or it has left the road). In the driver's view it is in a relevant
% place, yet it is not relevant: no divergence, and no status (statuses are for the sensed
% vehicles). Nothing sensed to know: l1 = l2 = 1000; no task: l3 none.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("g",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,30000,-480,2500,1).
was(driver,known("g"),true,1). was(driver,perceived("g"),true,1). was(driver,last_sensed("g"),500,1).
was(driver,on_lane("g",-2),true,1).
predicted("g",-2,33000,-480,2500,1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("g",predicted),1).
% must: vehicle(driver,"g",1)
% must: relevant_in(driver,"g",1)
% must_not: relevant("g",1)
% must_not: divergence(_,"g",_,1)
% exact: vehicle_status/3
% must: score(l1,1000,1)
% must: score(l2,1000,1)
% must: score(l3,none,1)
% exact: score/3
