% L1 where(X): for every task-relevant vehicle, its lane and whether it is
% ahead, behind or alongside (overlapping) the ego car. Automated on -3.
% "v" is 40 m ahead on -2; it changed there from -1 while the driver looked
%   away, so the driver still believes it on -1: truth at(-2,ahead), predicted
%   at(-1,ahead).
% "w" is alongside on -2 (its rear 9875 < the ego's front 10240, its front
%   10325 > the ego's rear 9760) and fixated now: at(-2,overlapping) in both views.
% "u" is 25 m behind on the ego lane and was never seen: truth at(-3,behind),
%   predicted unknown.
% "x" is alongside two lanes over (-1: not next to -3) and "f" 200 m ahead on
%   the ego lane (beyond relevance_ahead_cm): not relevant, not asked.
now(1). step(0,1). clock(1,3000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
dimension("v",450,180). dimension("w",450,180). dimension("u",450,180). dimension("x",450,180). dimension("f",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("v",-2,14000,-480,2500,1).
sensed("w",-2,10100,-480,2500,1). fixation("w",950000,1). fixation_time("w",250,1).
sensed("u",-3,7500,-800,2500,1).
sensed("x",-1,10000,-160,2500,1).
sensed("f",-3,30000,-800,2500,1).
was(driver,known("v"),true,1). was(driver,last_sensed("v"),1000,1). predicted("v",-1,14000,-160,2500,1).
row_first(-3,r("u",sensed),1). row_next(-3,r("u",sensed),r("ego",sensed),1). row_next(-3,r("ego",sensed),r("f",sensed),1).
row_first(-2,r("w",sensed),1). row_next(-2,r("w",sensed),r("v",sensed),1).
row_first(-1,r("x",sensed),1). row_next(-1,r("x",sensed),r("v",predicted),1).
% must: sagat(where("v"),1,world,at(-2,ahead),1)
% must: sagat(where("v"),1,driver,at(-1,ahead),1)
% must: sagat(where("w"),1,world,at(-2,overlapping),1)
% must: sagat(where("w"),1,driver,at(-2,overlapping),1)
% must: sagat(where("u"),1,world,at(-3,behind),1)
% must: sagat(where("u"),1,driver,unknown,1)
% must_not: sagat(where("u"),1,world,unknown,1)
% must_not: sagat(where("x"),_,_,_,1)
% must_not: sagat(where("f"),_,_,_,1)
% must_not: sagat(where("v"),_,_,unknown,1)
