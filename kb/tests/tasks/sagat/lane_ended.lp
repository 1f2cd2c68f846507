% No lane beside the ego car, no lane queries. Driving by hand on the middle
% lane -2: the right lane -3 ended at the construction site behind the ego car
% (9000), and the left lane -1 ends exactly at its front bumper (10240, a lane
% drop on the left): a lane that ends at or behind the front bumper does not go
% on beside it. No other vehicle: nothing is asked.
now(1). step(0,1). clock(1,30000).
lane(-1). lane(-2). lane(-3). lane_end(-3,9000). lane_end(-1,10240).
ego("ego"). dimension("ego",480,190).
automation_state(false,1). takeover_request(false,1). audio(false,1).
was(world,automation,false,1). was(driver,automation,false,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: sagat_lane_over(-1,1)
% must: sagat_lane_over(-3,1)
% must_not: sagat_side(_,_,1)
% must_not: sagat_query(_,_,1)
% must_not: sagat(_,_,_,_,1)
