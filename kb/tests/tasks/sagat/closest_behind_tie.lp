% L3 closest_behind(left) at its bounds (a boundary fixture): "behind" is
% inclusive, as in rel_long (front bumper at or behind the ego's rear bumper),
% and of two vehicles equally close in 3 s the one with the least id is named.
% Automated on -3 at 25 m/s: the ego's rear bumper in 3 s is at 17260. On -2
% "m" runs right behind the ego's rear bumper at its speed (front 9760, in 3 s
% 17260) and "n" closes in at 30 m/s (front 8260, in 3 s 8260 + 9000 = 17260):
% both exactly at the ego's projected rear bumper; the answer is "m". The
% driver has both in memory where they are: "m" too.
now(1). step(0,1). clock(1,2000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("m",450,180). dimension("n",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("m",-2,9535,-480,2500,1).
sensed("n",-2,8035,-480,3000,1).
was(driver,known("m"),true,1). was(driver,last_sensed("m"),1500,1). predicted("m",-2,9535,-480,2500,1).
was(driver,known("n"),true,1). was(driver,last_sensed("n"),1500,1). predicted("n",-2,8035,-480,3000,1).
row_first(-3,r("ego",sensed),1).
row_first(-2,r("n",predicted),1). row_next(-2,r("n",predicted),r("n",sensed),1).
row_next(-2,r("n",sensed),r("m",predicted),1). row_next(-2,r("m",predicted),r("m",sensed),1).
% must: sagat(closest_behind(left),3,world,"m",1)
% must: sagat(closest_behind(left),3,driver,"m",1)
% must_not: sagat(closest_behind(left),3,_,"n",1)
% must_not: sagat(closest_behind(left),3,_,none,1)
