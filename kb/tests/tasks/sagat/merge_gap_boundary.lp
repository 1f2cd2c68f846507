% L2 merge_gap(left) at its bounds: exactly sagat_gap_margin_cm (10 m) free
% behind and ahead is room enough. On the left lane -2, "b"'s front bumper is
% exactly 10 m behind the ego's rear bumper (8760 = 9760 - 1000) and "a"'s rear
% bumper exactly 10 m ahead of its front bumper (11240 = 10240 + 1000). The
% driver has both in memory where they are: yes in both views.
now(1). step(0,1). clock(1,2000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("b",-2,8535,-480,2500,1).
sensed("a",-2,11465,-480,2500,1).
was(driver,known("a"),true,1). was(driver,last_sensed("a"),1500,1). predicted("a",-2,11465,-480,2500,1).
was(driver,known("b"),true,1). was(driver,last_sensed("b"),1500,1). predicted("b",-2,8535,-480,2500,1).
row_first(-3,r("ego",sensed),1).
row_first(-2,r("b",predicted),1). row_next(-2,r("b",predicted),r("b",sensed),1).
row_next(-2,r("b",sensed),r("a",predicted),1). row_next(-2,r("a",predicted),r("a",sensed),1).
% must: sagat(merge_gap(left),2,world,yes,1)
% must: sagat(merge_gap(left),2,driver,yes,1)
% must_not: sagat(merge_gap(left),2,_,no,1)
