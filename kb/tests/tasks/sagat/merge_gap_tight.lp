% L2 merge_gap(left) is no in dense traffic: on the left lane -2 "b" is 5 m
% behind the ego's rear bumper and "a" 5 m ahead of its front bumper, so no
% free location there leaves 10 m on both sides of the ego car: the gap b-a
% starts 5 m behind (9260 > 9760 - 1000), the space behind b ends behind the
% ego car (8810 < 10240 + 1000), the space ahead of a starts ahead of it
% (11190 > 8760). The driver never looked at -2 and believes it empty: they
% would say yes (the misjudgement a SAGAT probe is for). The far-left lane -1
% is empty, but it is not next to the ego car.
% Ego 9760..10240; b 8810..9260; a 10740..11190.
now(1). step(0,1). clock(1,2000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("b",-2,9035,-480,2500,1).
sensed("a",-2,10965,-480,2500,1).
row_first(-3,r("ego",sensed),1).
row_first(-2,r("b",sensed),1). row_next(-2,r("b",sensed),r("a",sensed),1).
% must: sagat(merge_gap(left),2,world,no,1)
% must: sagat(merge_gap(left),2,driver,yes,1)
% must_not: sagat(merge_gap(left),2,world,yes,1)
% must_not: sagat_query(merge_gap(right),_,1)
