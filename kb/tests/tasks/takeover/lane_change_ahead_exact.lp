% A vehicle that moves ahead of the frontmost vehicle of its new lane: "s" leaves -1 for -2,
% where "r" is behind it and nothing ahead, so its location is ahead("r") only (not empty(-2),
% as "r" is on that lane). The driver has not perceived them, so only the world view has
% the event; everything else is carried unchanged.
now(3). step(2,3). clock(2,2900). clock(3,3000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("r",450,180). dimension("s",450,180).
sensed("ego",-3,1000,-800,2500,3).
sensed("r",-2,5000,-480,2500,3). sensed("s",-2,9000,-480,2500,3).
fixation("r",0,3). fixation_time("r",0,3). fixation("s",0,3). fixation_time("s",0,3).
row_first(-3,r("ego",sensed),3).
row_first(-2,r("r",sensed),3). row_next(-2,r("r",sensed),r("s",sensed),3).
was(world,on_lane("ego",-3),true,3). was(world,on_lane("r",-2),true,3). was(world,on_lane("s",-1),true,3).
was(driver,on_lane("ego",-3),true,3).
% exact: occurs_at/3
% must: occurs_at(world,change_lane("s",-1,-2,ahead("r")),3)
