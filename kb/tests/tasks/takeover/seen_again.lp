% ... and when the driver fixates it again, the driver view sees the lane change.
now(4). step(3,4). clock(4,3100).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("v",450,180).
sensed("ego",-2,10000,-480,3000,4).
sensed("v",-2,20300,-480,3000,4).
predicted("v",-1,20300,-160,3000,4).
fixation("v",950000,4). fixation_time("v",80,4).
was(world,on_lane("v",-2),true,4). was(world,on_lane("ego",-2),true,4).
was(driver,on_lane("v",-1),true,4). was(driver,on_lane("ego",-2),true,4).
was(driver,known("v"),true,4). was(driver,perceived("v"),true,4). was(driver,last_sensed("v"),1000,4).
row_first(-2,r("ego",sensed),4). row_next(-2,r("ego",sensed),r("v",sensed),4).
row_first(-1,r("v",predicted),4).
% must: occurs_at(driver,sense("v"),4)
% must: occurs_at(driver,change_lane("v",-1,-2,ahead("ego")),4)
% must: holds_at(driver,on_lane("v",-2),true,4)
% must_not: holds_at(driver,on_lane("v",-1),true,4)
