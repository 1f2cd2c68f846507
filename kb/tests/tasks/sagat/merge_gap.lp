% L2 merge_gap(left): could the ego car merge into the left lane now, where it
% is? Automated on -3; the left lane -2 holds a gap from "b" (its front 20 m
% behind the ego's rear bumper) to "a" (its rear 30 m ahead of the ego's front
% bumper): more than sagat_gap_margin_cm (10 m) free behind and ahead: yes.
% The driver has seen "a" but not "b": in their picture the free space behind
% "a" (open to the rear, up to a's rear at 13240 >= 10240 + 1000) has room too: yes.
% Ego 9760..10240; b front 7760 (<= 9760 - 1000); a rear 13240.
now(1). step(0,1). clock(1,2000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("b",-2,7535,-480,2500,1).
sensed("a",-2,13465,-480,2500,1).
was(driver,known("a"),true,1). was(driver,last_sensed("a"),1500,1). predicted("a",-2,13465,-480,2500,1).
row_first(-3,r("ego",sensed),1).
row_first(-2,r("b",sensed),1). row_next(-2,r("b",sensed),r("a",predicted),1). row_next(-2,r("a",predicted),r("a",sensed),1).
% must: sagat(merge_gap(left),2,world,yes,1)
% must: sagat(merge_gap(left),2,driver,yes,1)
% must_not: sagat(merge_gap(left),2,_,no,1)
