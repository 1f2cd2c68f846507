% Lane and nearness weights during the lane-change task (the driver took over after a
% take-over request): a relevant vehicle weighs 20 on the lanes the ego car may change to
% (left -1 and right -3 of the ego lane -2), 10 on the ego lane, plus 10 for the first in
% line. Each vehicle has one lane weight per view holding it. The ego car is at 30000.
%   "l" left lane, 3000 ahead, first in line:   20 + 10; unperceived: 60 + 30 = 90.
%   "r" right lane, 4000 behind, first behind:  20 + 10; unperceived: 90.
%   "s" ego lane, 4000 ahead, first in line:    10 + 10; unperceived: 60 + 20 = 80.
% Weights are only for task-relevant vehicles: "fl", "fs", "fr" are 20000 ahead (beyond
% relevance_ahead_cm = 15000) on -1, -2, -3, "o" is alongside two lanes over (-4, no
% rel_lane): none of them has a lane or nearness weight, a divergence or relevance.
% (The lane-change divergences of this scene are not the subject here.)
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3). lane(-4).
ego("ego"). dimension("ego",480,190).
dimension("l",450,180). dimension("r",450,180). dimension("s",450,180). dimension("o",450,180).
dimension("fl",450,180). dimension("fs",450,180). dimension("fr",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(driver,automation,false,1).
was(world,takeover_request,true,1). was(driver,takeover_request,true,1).
was(world,curr_task(change_lane),true,1). was(driver,curr_task(change_lane),true,1).
sensed("ego",-2,30000,-480,2500,1).
sensed("l",-1,33000,-160,2500,1). sensed("fl",-1,50000,-160,2500,1).
sensed("s",-2,34000,-480,2500,1). sensed("fs",-2,50000,-480,2500,1).
sensed("r",-3,26000,-800,2500,1). sensed("fr",-3,50000,-800,2500,1).
sensed("o",-4,30000,-1120,2500,1).
row_first(-1,r("l",sensed),1). row_next(-1,r("l",sensed),r("fl",sensed),1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("s",sensed),1). row_next(-2,r("s",sensed),r("fs",sensed),1).
row_first(-3,r("r",sensed),1). row_next(-3,r("r",sensed),r("fr",sensed),1).
row_first(-4,r("o",sensed),1).
% must: lane_change_task(world,1)
% must: lane_weight(world,"l",20,1)
% must: lane_weight(world,"r",20,1)
% must: lane_weight(world,"s",10,1)
% exact: lane_weight/4
% must: near_weight(world,"l",10,1)
% must: near_weight(world,"r",10,1)
% must: near_weight(world,"s",10,1)
% exact: near_weight/4
% must: relevant("l",1)
% must: relevant("r",1)
% must: relevant("s",1)
% exact: relevant/2
% must: divergence(unperceived_vehicle,"l",90,1)
% must: divergence(unperceived_vehicle,"r",90,1)
% must: divergence(unperceived_vehicle,"s",80,1)
% must_not: divergence(unperceived_vehicle,"r",70,1)
% must_not: divergence(_,"fl",_,1)
% must_not: divergence(_,"fs",_,1)
% must_not: divergence(_,"fr",_,1)
% must_not: divergence(_,"o",_,1)
% must: vehicle_status("o",not_relevant,1)
