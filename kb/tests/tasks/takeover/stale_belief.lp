% A vehicle changed lanes while the driver did not look: the world view has
% the new lane at once; the driver still believes the old one (its predicted
% row stays on the believed lane) and sees no lane change.
now(3). step(2,3). clock(3,3000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("v",450,180).
sensed("ego",-2,10000,-480,3000,3).
sensed("v",-2,20000,-480,3000,3).
predicted("v",-1,20000,-160,3000,3).
was(world,on_lane("v",-1),true,3). was(world,on_lane("ego",-2),true,3).
was(driver,on_lane("v",-1),true,3). was(driver,on_lane("ego",-2),true,3).
was(driver,known("v"),true,3). was(driver,perceived("v"),true,3). was(driver,last_sensed("v"),1000,3).
row_first(-2,r("ego",sensed),3). row_next(-2,r("ego",sensed),r("v",sensed),3).
row_first(-1,r("v",predicted),3).
% must: occurs_at(world,change_lane("v",-1,-2,ahead("ego")),3)
% must: holds_at(world,on_lane("v",-2),true,3)
% must: holds_at(driver,on_lane("v",-1),true,3)
% must: lane_of(driver,"v",-1,3)
% must_not: holds_at(driver,on_lane("v",-2),true,3)
% must_not: occurs_at(driver,change_lane("v",-1,-2,ahead("ego")),3)
