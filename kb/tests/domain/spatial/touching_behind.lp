% A vehicle whose front bumper is exactly at the ego's rear bumper is behind, not
% overlapping (the doc: behind = E's front bumper at or before the ego's rear bumper).
% ego on -2 at 100 m, 480 cm long: bumpers 97.60 .. 102.40 m. "b" on -2 at 95.35 m,
% 450 cm long: front bumper 95.35 + 2.25 = 97.60 m = the ego's rear bumper. So b is
% behind, directly behind the ego (order 1), on the same lane, and nothing else.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190). entity("b","car"). dimension("b",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("b",-2,9535,-480,3000,1).
row_first(-2,r("b",sensed),1). row_next(-2,r("b",sensed),r("ego",sensed),1).
automation_state(true,1). takeover_request(false,1).
% exact: rel_long/4
% must: rel_long(world,"b",behind,1)
% exact: rel_order/4
% must: rel_order(world,"b",1,1)
% must: rel_lane(world,"b",same,1)
