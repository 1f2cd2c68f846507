% Without a lane-change task (automation on, no take-over request) the neighbour lanes weigh
% nothing: a vehicle there counts only by nearness. The ego car is at 30000 on -2; "l" is
% 3000 ahead on the left lane -1, "r" 4000 behind on the right lane -3, each the first in
% line on its side: lane weight 0 + nearness 10. Neither has been looked at: unperceived,
% 60 + 0 + 10 = 70 each (during a lane-change task they would be 90, see weights.lp).
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("l",450,180). dimension("r",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,30000,-480,2500,1).
sensed("l",-1,33000,-160,2500,1). sensed("r",-3,26000,-800,2500,1).
row_first(-1,r("l",sensed),1). row_first(-2,r("ego",sensed),1). row_first(-3,r("r",sensed),1).
% must_not: lane_change_task(_,1)
% must: lane_weight(world,"l",0,1)
% must: lane_weight(world,"r",0,1)
% exact: lane_weight/4
% must: divergence(unperceived_vehicle,"l",70,1)
% must: divergence(unperceived_vehicle,"r",70,1)
% exact: divergence/4
