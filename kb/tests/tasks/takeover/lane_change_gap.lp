% The ego car moved from -3 into the gap between a and b on -2; c appears; d left the scene.
now(3). step(2,3). clock(3,3000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180). dimension("c",450,180).
sensed("ego",-2,10000,-480,3000,3).
sensed("a",-2,5000,-480,3000,3).
sensed("b",-2,15000,-480,3000,3).
sensed("c",-3,15000,-800,3000,3).
row_first(-2,r("a",sensed),3). row_next(-2,r("a",sensed),r("ego",sensed),3). row_next(-2,r("ego",sensed),r("b",sensed),3).
row_first(-3,r("c",sensed),3).
was(world,on_lane("ego",-3),true,3). was(world,on_lane("a",-2),true,3). was(world,on_lane("b",-2),true,3).
was(world,on_lane("d",-2),true,3). was(world,curr_task(change_lane),true,3).
% must: occurs_at(world,change_lane("ego",-3,-2,gap("a","b")),3)
% must: holds_at(world,on_lane("ego",-2),true,3)
% must: occurs_at(world,appear("c"),3)
% must: holds_at(world,on_lane("c",-3),true,3)
% must: occurs_at(world,leave("d"),3)
% must_not: holds_at(world,on_lane("ego",-3),true,3)
% must_not: holds_at(world,on_lane("d",-2),true,3)
% must_not: holds_at(world,curr_task(change_lane),true,3)
% must_not: occurs_at(world,change_lane("a",-2,-2,gap("a","b")),3)
