% A vehicle stands with its front bumper exactly at the end of its lane (a
% construction site): the space ahead of it has no length (it starts at its front
% bumper and ends at the lane's end, the same station), so ahead("c") is no free
% location; behind it is still free.
% Lane -3 ends at 120 m; "c" (450 cm) at 117.75 m: front bumper 117.75 + 2.25 = 120 m.
% behind("c") ends at min(c's rear 115.50 m, 120 m) = 11550 cm. The ego is alone on
% -2. In the driver view (only the ego) lane -3 is empty, up to its end at 12000.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-2). lane(-3). lane_end(-3,12000).
ego("ego"). entity("ego","car"). dimension("ego",480,190). entity("c","car"). dimension("c",450,180).
sensed("ego",-2,10000,-480,3000,1). sensed("c",-3,11775,-800,0,1).
row_first(-2,r("ego",sensed),1). row_first(-3,r("c",sensed),1).
automation_state(true,1). takeover_request(false,1).
% must: free_from(world,ahead("c"),12000,1)
% must: free_to(world,ahead("c"),12000,1)
% must: free_to(world,behind("c"),11550,1)
% exact: free/4
% must: free(world,-3,behind("c"),1)
% must: free(driver,-3,empty(-3),1)
