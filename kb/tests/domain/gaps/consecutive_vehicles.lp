% Gaps: consecutive vehicles on one lane with free space between them; none
% across the ego car, none for a vehicle alone on its lane, none between
% overlapping vehicles or vehicles at equal stations.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
dimension("a",450,180). dimension("b",450,180). dimension("c",1200,250). dimension("d",450,180).
dimension("e",450,180). dimension("f",450,180). dimension("alone",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("a",-1,5000,-160,3000,1).
sensed("b",-1,8000,-160,3000,1).
sensed("c",-1,20000,-160,2500,1).
sensed("d",-2,5000,-480,3000,1).
sensed("e",-2,20000,-480,3000,1).
% f at the same station as e
sensed("f",-2,20000,-480,3000,1).
sensed("alone",-3,15000,-800,3000,1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("b",sensed),1). row_next(-1,r("b",sensed),r("c",sensed),1).
row_first(-2,r("d",sensed),1). row_next(-2,r("d",sensed),r("ego",sensed),1). row_next(-2,r("ego",sensed),r("e",sensed),1).
row_next(-2,r("e",sensed),r("f",sensed),1).
row_first(-3,r("alone",sensed),1).
% must: gap(world,gap("a","b"),1)
% must: gap_size(world,gap("a","b"),2550,1)
% must: gap(world,gap("b","c"),1)
% must: gap_size(world,gap("b","c"),11175,1)
% must: gap_lane(world,gap("b","c"),-1,1)
% must_not: gap(world,gap("a","c"),1)
% must_not: gap(world,gap("d","e"),1)
% must_not: gap(world,gap("e","f"),1)
% must_not: gap(world,gap("f","e"),1)
% must_not: gap(world,gap("d","ego"),1)
