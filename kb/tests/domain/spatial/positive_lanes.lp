% Across the reference line: the ego on -1, a vehicle on 1 is on its left; on -2 on its right.
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-1). lane(1).
ego("ego"). dimension("ego",480,190). dimension("l",450,180). dimension("r",450,180).
sensed("ego",-1,10000,-160,3000,1).
sensed("l",1,9000,160,3000,1).
sensed("r",-2,5000,-480,3000,1).
row_first(-1,r("ego",sensed),1). row_first(1,r("l",sensed),1). row_first(-2,r("r",sensed),1).
% must: rel_lane(world,"l",left,1)
% must: rel_lane(world,"r",right,1)
% must: rel_long(world,"l",behind,1)
% must: rel_order(world,"r",1,1)
