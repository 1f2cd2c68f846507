% Two vehicles on one lane whose bumpers overlap (sensor noise) leave no gap; the next pair does.
now(1). step(0,1). clock(1,1000).
lane(-1).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180). dimension("c",450,180).
sensed("ego",-2,0,-480,3000,1).
sensed("a",-1,10000,-160,3000,1).
sensed("b",-1,10300,-160,3000,1).
sensed("c",-1,13000,-160,3000,1).
row_first(-2,r("ego",sensed),1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("b",sensed),1). row_next(-1,r("b",sensed),r("c",sensed),1).
% must: next(world,"a","b",1)
% must: gap(world,gap("b","c"),1)
% must: gap_size(world,gap("b","c"),2250,1)
% must_not: gap(world,gap("a","b"),1)
