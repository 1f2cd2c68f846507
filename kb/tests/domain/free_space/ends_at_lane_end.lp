% The ego lane ends at a construction site at 120 m: free space there stops at the end,
% and space wholly past the end is no free location.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane_end(-2,12000).
ego("ego"). dimension("ego",480,190). dimension("past",450,180). dimension("before",450,180).
sensed("ego",-1,10000,-160,3000,1).
sensed("before",-2,8000,-480,3000,1).
sensed("past",-2,13000,-480,3000,1).
row_first(-1,r("ego",sensed),1).
row_first(-2,r("before",sensed),1). row_next(-2,r("before",sensed),r("past",sensed),1).
% must: free(world,-2,gap("before","past"),1)
% must: free_to(world,gap("before","past"),12000,1)
% must: free(world,-2,behind("before"),1)
% must_not: free(world,-2,ahead("past"),1)
