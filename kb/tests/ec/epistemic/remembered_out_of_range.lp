% A vehicle out of sensor range but still in memory is not out of scope: "c" was last sensed
% 2000 ms ago (7000, clock 9000; retention_ms is 8000) and has just left the sensors' range, so
% the world view loses it (leave("c")) while the driver still remembers it on -1 (perceived,
% memory). "gone" was perceived but forgotten long ago and now leaves sensor range too: neither
% sensed nor remembered, it is out of scope and its record (perceived, last_fixation) is dropped.
now(1). step(0,1). clock(0,8900). clock(1,9000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("c",450,180). dimension("gone",450,180).
sensed("ego",-2,10000,-480,3000,1).
predicted("c",-1,30000,-160,3000,1).
row_first(-2,r("ego",sensed),1). row_first(-1,r("c",predicted),1).
was(world,on_lane("ego",-2),true,1). was(world,on_lane("c",-1),true,1). was(world,on_lane("gone",-2),true,1).
was(driver,on_lane("ego",-2),true,1). was(driver,on_lane("c",-1),true,1).
was(driver,known("c"),true,1). was(driver,perceived("c"),true,1). was(driver,last_sensed("c"),7000,1).
was(driver,last_fixation("c"),7000,1).
was(driver,perceived("gone"),true,1). was(driver,last_fixation("gone"),500,1).
% exact: occurs_at/3
% must: occurs_at(world,leave("c"),1)
% must: occurs_at(world,leave("gone"),1)
% must: occurs_at(driver,out_of_scope("gone"),1)
% must: holds_at(driver,perceived("c"),true,1)
% must: memory("c",-1,1)
% must_not: holds_at(driver,perceived("gone"),_,1)
% must_not: holds_at(driver,last_fixation("gone"),_,1)
