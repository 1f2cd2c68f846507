% L1 vehicle_behind_within on the middle lane -2, on both sides: the range is
% inclusive. "l" on the left lane -1 has its front bumper exactly 50 m
% (sagat_behind_cm = 5000) behind the ego's rear bumper: yes. "r" on the right
% lane -3 is 1 cm farther (5001): no. The driver believes "l" where it is and
% "r" 40 m closer than it is (last seen 3 s ago, slower since): they would say
% yes for both.
% Ego rear 9760; l front 4760; r front 4759, believed 8759 (1001 behind).
now(1). step(0,1). clock(1,5000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("l",450,180). dimension("r",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,10000,-480,2500,1).
sensed("l",-1,4535,-160,2500,1).
sensed("r",-3,4534,-800,2500,1).
was(driver,known("l"),true,1). was(driver,last_sensed("l"),2000,1). predicted("l",-1,4535,-160,2500,1).
was(driver,known("r"),true,1). was(driver,last_sensed("r"),2000,1). predicted("r",-3,8534,-800,2500,1).
row_first(-2,r("ego",sensed),1).
row_first(-1,r("l",predicted),1). row_next(-1,r("l",predicted),r("l",sensed),1).
row_first(-3,r("r",sensed),1). row_next(-3,r("r",sensed),r("r",predicted),1).
% must: sagat(vehicle_behind_within(left),1,world,yes,1)
% must: sagat(vehicle_behind_within(left),1,driver,yes,1)
% must: sagat(vehicle_behind_within(right),1,world,no,1)
% must: sagat(vehicle_behind_within(right),1,driver,yes,1)
% must_not: sagat(vehicle_behind_within(left),1,_,no,1)
% must_not: sagat(vehicle_behind_within(right),1,world,yes,1)
