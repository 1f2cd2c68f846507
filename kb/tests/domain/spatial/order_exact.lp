% The whole spatial configuration of a busy scene, exactly: every relation, no more.
% ego on -2 at 100 m, 480 cm long: bumpers 97.60 .. 102.40 m. Every other car is 450 cm
% long (bumpers at its centre -/+ 2.25 m).
%   lane -2 (same):  b2 at 70 m (front 72.25) and b1 at 90 m (front 92.25) are behind
%                    (front <= 97.60); a1 at 120 m (rear 117.75) and a2 at 150 m
%                    (rear 147.75) are ahead (rear >= 102.40).
%   lane -1 (left):  l1 at 60 m behind; lo at 101 m (98.75 .. 103.25) overlaps the ego
%                    (rear < 102.40, front > 97.60); l2 at 140 m ahead.
%   lane -3 (right): r at 50 m behind.
% Order = 1 + the vehicles between E and the ego on E's lane, on E's side: on -2, a1 is
% the first ahead (1) and a2 has a1 between (2); b1 is the first behind (1) and b2 has
% b1 between (2). On -1 the overlapping lo is on neither side: l1 and l2 are both 1, lo
% has no order. r is 1. The ego itself has no relation to itself, and the driver view
% (nothing fixated, nothing in memory) holds only the ego: no relations there.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("b2","car"). dimension("b2",450,180). entity("b1","car"). dimension("b1",450,180).
entity("a1","car"). dimension("a1",450,180). entity("a2","car"). dimension("a2",450,180).
entity("l1","car"). dimension("l1",450,180). entity("lo","car"). dimension("lo",450,180).
entity("l2","car"). dimension("l2",450,180). entity("r","car"). dimension("r",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("b2",-2,7000,-480,3000,1). sensed("b1",-2,9000,-480,3000,1).
sensed("a1",-2,12000,-480,3000,1). sensed("a2",-2,15000,-480,3000,1).
sensed("l1",-1,6000,-160,3000,1). sensed("lo",-1,10100,-160,3000,1). sensed("l2",-1,14000,-160,3000,1).
sensed("r",-3,5000,-800,3000,1).
row_first(-2,r("b2",sensed),1). row_next(-2,r("b2",sensed),r("b1",sensed),1).
row_next(-2,r("b1",sensed),r("ego",sensed),1). row_next(-2,r("ego",sensed),r("a1",sensed),1).
row_next(-2,r("a1",sensed),r("a2",sensed),1).
row_first(-1,r("l1",sensed),1). row_next(-1,r("l1",sensed),r("lo",sensed),1).
row_next(-1,r("lo",sensed),r("l2",sensed),1).
row_first(-3,r("r",sensed),1).
automation_state(true,1). takeover_request(false,1).
% exact: rel_long/4
% must: rel_long(world,"b2",behind,1)
% must: rel_long(world,"b1",behind,1)
% must: rel_long(world,"a1",ahead,1)
% must: rel_long(world,"a2",ahead,1)
% must: rel_long(world,"l1",behind,1)
% must: rel_long(world,"lo",overlapping,1)
% must: rel_long(world,"l2",ahead,1)
% must: rel_long(world,"r",behind,1)
% exact: rel_lane/4
% must: rel_lane(world,"b2",same,1)
% must: rel_lane(world,"b1",same,1)
% must: rel_lane(world,"a1",same,1)
% must: rel_lane(world,"a2",same,1)
% must: rel_lane(world,"l1",left,1)
% must: rel_lane(world,"lo",left,1)
% must: rel_lane(world,"l2",left,1)
% must: rel_lane(world,"r",right,1)
% exact: rel_order/4
% must: rel_order(world,"a1",1,1)
% must: rel_order(world,"a2",2,1)
% must: rel_order(world,"b1",1,1)
% must: rel_order(world,"b2",2,1)
% must: rel_order(world,"l1",1,1)
% must: rel_order(world,"l2",1,1)
% must: rel_order(world,"r",1,1)
