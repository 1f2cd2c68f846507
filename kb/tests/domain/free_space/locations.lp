% Free locations: a gap, behind the rearmost, ahead of the frontmost vehicle, an empty lane.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180). dimension("solo",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("a",-1,5000,-160,3000,1).
sensed("b",-1,15000,-160,3000,1).
row_first(-2,r("ego",sensed),1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("b",sensed),1).
% must: free(world,-1,gap("a","b"),1)
% must: free_from(world,gap("a","b"),5225,1)
% must: free_to(world,gap("a","b"),14775,1)
% must: free(world,-1,behind("a"),1)
% must: free_to(world,behind("a"),4775,1)
% must: free(world,-1,ahead("b"),1)
% must: free_from(world,ahead("b"),15225,1)
% must: free(world,-3,empty(-3),1)
% must_not: free(world,-1,empty(-1),1)
% must_not: free(world,-2,empty(-2),1)
% must_not: free(world,-2,behind("ego"),1)
