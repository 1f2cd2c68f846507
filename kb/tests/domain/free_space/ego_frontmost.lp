% The ego vehicle's own place is no free location: when the ego is the frontmost
% vehicle of its lane there is no ahead("ego"), and a gap needs two other vehicles.
% Lane -2: "d" at 50 m behind the ego at 100 m. So lane -2 has one free location,
% behind("d") (d is the rearmost, not the ego), and no ahead("ego"); lane -1 is empty.
% The driver view (nothing fixated, nothing in memory) holds only the ego: lane -2 has
% no free location there (the ego is first and last), lane -1 is empty.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190). entity("d","car"). dimension("d",450,180).
sensed("d",-2,5000,-480,3000,1). sensed("ego",-2,10000,-480,3000,1).
row_first(-2,r("d",sensed),1). row_next(-2,r("d",sensed),r("ego",sensed),1).
automation_state(true,1). takeover_request(false,1).
% must: last(world,-2,"ego",1)
% exact: free/4
% must: free(world,-2,behind("d"),1)
% must: free(world,-1,empty(-1),1)
% must: free(driver,-1,empty(-1),1)
