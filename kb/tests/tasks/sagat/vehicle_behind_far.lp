% L1 vehicle_behind_within(left) is no when the nearest vehicle behind on the
% left lane is 60 m back. Automated on -3; on the left lane -2 "c" has its front
% bumper 60 m behind the ego's rear bumper and "d" is 10 m ahead (a vehicle
% ahead does not count); "e" is 20 m behind on the ego's own lane (not a lane
% beside it). The driver keeps all three in memory where they are.
% Ego rear 9760; c front 3760 (9760 - 3760 = 6000 > 5000); d rear 11240; e front 7760.
now(1). step(0,1). clock(1,2000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("c",450,180). dimension("d",450,180). dimension("e",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("c",-2,3535,-480,2500,1).
sensed("d",-2,11465,-480,2500,1).
sensed("e",-3,7535,-800,2500,1).
was(driver,known("c"),true,1). was(driver,last_sensed("c"),1000,1). predicted("c",-2,3535,-480,2500,1).
was(driver,known("d"),true,1). was(driver,last_sensed("d"),1000,1). predicted("d",-2,11465,-480,2500,1).
was(driver,known("e"),true,1). was(driver,last_sensed("e"),1000,1). predicted("e",-3,7535,-800,2500,1).
row_first(-3,r("e",predicted),1). row_next(-3,r("e",predicted),r("e",sensed),1). row_next(-3,r("e",sensed),r("ego",sensed),1).
row_first(-2,r("c",predicted),1). row_next(-2,r("c",predicted),r("c",sensed),1).
row_next(-2,r("c",sensed),r("d",predicted),1). row_next(-2,r("d",predicted),r("d",sensed),1).
% must: sagat(vehicle_behind_within(left),1,world,no,1)
% must: sagat(vehicle_behind_within(left),1,driver,no,1)
% must_not: sagat(vehicle_behind_within(left),1,_,yes,1)
% must_not: sagat(vehicle_behind_within(same),_,_,_,1)
