% Lane-change locations: behind the rearmost vehicle, ahead of the frontmost one, onto an empty lane.
now(3). step(2,3). clock(3,3000).
lane(-1). lane(-2). lane(-3). lane(-4).
ego("ego"). dimension("ego",480,190).
dimension("p",450,180). dimension("q",450,180). dimension("r",450,180). dimension("s",450,180). dimension("u",450,180).
sensed("ego",-4,0,-1120,3000,3).
sensed("p",-1,5000,-160,3000,3). sensed("q",-1,9000,-160,3000,3).
sensed("r",-2,5000,-480,3000,3). sensed("s",-2,9000,-480,3000,3).
sensed("u",-3,5000,-800,3000,3).
row_first(-4,r("ego",sensed),3).
row_first(-1,r("p",sensed),3). row_next(-1,r("p",sensed),r("q",sensed),3).
row_first(-2,r("r",sensed),3). row_next(-2,r("r",sensed),r("s",sensed),3).
row_first(-3,r("u",sensed),3).
was(world,on_lane("p",-2),true,3). was(world,on_lane("q",-1),true,3).
was(world,on_lane("r",-2),true,3). was(world,on_lane("s",-1),true,3).
was(world,on_lane("u",-2),true,3). was(world,on_lane("ego",-4),true,3).
% must: occurs_at(world,change_lane("p",-2,-1,behind("q")),3)
% must: occurs_at(world,change_lane("s",-1,-2,ahead("r")),3)
% must: occurs_at(world,change_lane("u",-2,-3,empty(-3)),3)
% must_not: occurs_at(world,change_lane("q",-1,-1,behind("q")),3)
