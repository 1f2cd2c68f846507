% L3 closest_behind(left): which vehicle will be closest behind the ego car on
% the left lane in lc_horizon_ms (3 s), at constant speeds. Automated on -3 at
% 25 m/s (rear bumper 9760, in 3 s 17260). On the left lane -2:
%   "b1" is 20 m behind but slower (20 m/s): its front in 3 s 7760 + 6000 = 13760;
%   "b2" is 45 m behind but faster (33 m/s): 5260 + 9900 = 15160, so it will be the
%        nearer one: the truth is b2;
%   "c" is 20 m ahead at the ego's speed: 12690 + 7500 = 20190, still ahead.
% A truck "d" drives 100 m ahead on the ego lane. The driver glanced at b1 and c
% but never saw b2: they would name b1.
now(1). step(0,1). clock(1,4000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("b1",450,180). dimension("b2",450,180).
dimension("c",450,180). dimension("d",1200,250).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("d",-3,20000,-800,2200,1).
sensed("b1",-2,7535,-480,2000,1).
sensed("b2",-2,5035,-480,3300,1).
sensed("c",-2,12465,-480,2500,1).
was(driver,known("b1"),true,1). was(driver,last_sensed("b1"),3000,1). predicted("b1",-2,7535,-480,2000,1).
was(driver,known("c"),true,1). was(driver,last_sensed("c"),3500,1). predicted("c",-2,12465,-480,2500,1).
row_first(-3,r("ego",sensed),1). row_next(-3,r("ego",sensed),r("d",sensed),1).
row_first(-2,r("b2",sensed),1). row_next(-2,r("b2",sensed),r("b1",predicted),1).
row_next(-2,r("b1",predicted),r("b1",sensed),1). row_next(-2,r("b1",sensed),r("c",predicted),1).
row_next(-2,r("c",predicted),r("c",sensed),1).
% must: sagat(closest_behind(left),3,world,"b2",1)
% must: sagat(closest_behind(left),3,driver,"b1",1)
% must_not: sagat(closest_behind(left),3,world,"b1",1)
% must_not: sagat(closest_behind(left),3,world,"c",1)
% must_not: sagat(closest_behind(left),3,driver,"c",1)
% must_not: sagat(closest_behind(left),3,_,none,1)
