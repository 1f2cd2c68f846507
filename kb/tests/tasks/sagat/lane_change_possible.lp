% L3 lane_change_possible(left), from the projection (possible/3). The driver
% has taken over (the lane-change task in both views) on -3, whose lane ends
% ahead. On the left lane -2 "b" is 50 m behind and "a" 58 m ahead, both at the
% ego's speed: in 3 s the ego car can be in the gap between them at constant
% speed (clear of b by 17500 - 12035 = 5465 >= 3165, of a by 23725 - 17500 =
% 6225 >= 3165): yes. The driver saw b alongside 3 s ago and believes it still
% there (at 10000): in their picture neither the gap b-a (the ego would have to
% be 31.65 m ahead of b, beyond its reach of 18400) nor the space behind b
% (beyond what braking allows, 16150) is reachable, and the space ahead of a is
% out of reach: no.
now(1). step(0,1). clock(1,10000).
lane(-1). lane(-2). lane(-3). lane_end(-3,40000).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(driver,automation,false,1).
was(world,takeover_request,true,1). was(driver,takeover_request,true,1).
was(world,curr_task(change_lane),true,1). was(driver,curr_task(change_lane),true,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("b",-2,4535,-480,2500,1).
sensed("a",-2,16225,-480,2500,1).
was(driver,known("a"),true,1). was(driver,last_sensed("a"),9000,1). predicted("a",-2,16225,-480,2500,1).
was(driver,known("b"),true,1). was(driver,last_sensed("b"),7000,1). predicted("b",-2,10000,-480,2500,1).
row_first(-3,r("ego",sensed),1).
row_first(-2,r("b",sensed),1). row_next(-2,r("b",sensed),r("b",predicted),1).
row_next(-2,r("b",predicted),r("a",predicted),1). row_next(-2,r("a",predicted),r("a",sensed),1).
% must: possible(world,change_lane("ego",-3,-2,gap("b","a")),1)
% must: sagat(lane_change_possible(left),3,world,yes,1)
% must: sagat(lane_change_possible(left),3,driver,no,1)
% must_not: possible(driver,_,1)
% must_not: sagat(lane_change_possible(left),3,world,no,1)
