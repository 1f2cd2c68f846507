% Divergences about vehicles, weighted for the lane-change task:
% u never looked at (left lane, next in line): unperceived, 60 + 20 + 10;
% f seen before but forgotten (same lane, next): forgotten, 55 + 10 + 10;
% w believed on -1 but on -3 (a target lane, next behind): wrong_lane, 50 + 20 + 10;
% p believed 60 m behind where it is (left lane: second in line, first in the driver's
%   mind, which weighs most): position_error, 40 + 20 + 10;
% far is 250 m ahead: not task relevant, no divergence.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
dimension("u",450,180). dimension("f",450,180). dimension("w",450,180). dimension("p",450,180). dimension("far",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
sensed("ego",-2,10000,-480,2500,1).
sensed("u",-1,12000,-160,2500,1).
sensed("p",-1,20000,-160,2500,1).
sensed("far",-1,35000,-160,2500,1).
sensed("f",-2,15000,-480,2500,1).
sensed("w",-3,8000,-800,2500,1).
was(driver,perceived("f"),true,1).
was(driver,known("w"),true,1). was(driver,perceived("w"),true,1). was(driver,last_sensed("w"),500,1).
was(driver,known("p"),true,1). was(driver,perceived("p"),true,1). was(driver,last_sensed("p"),500,1).
predicted("w",-1,8000,-160,2500,1).
predicted("p",-1,14000,-160,2500,1).
row_first(-1,r("w",predicted),1). row_next(-1,r("w",predicted),r("u",sensed),1). row_next(-1,r("u",sensed),r("p",predicted),1).
row_next(-1,r("p",predicted),r("p",sensed),1). row_next(-1,r("p",sensed),r("far",sensed),1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("f",sensed),1).
row_first(-3,r("w",sensed),1).
% must: relevant("u",1)
% must: divergence(unperceived_vehicle,"u",90,1)
% must: divergence(forgotten_vehicle,"f",75,1)
% must: divergence(wrong_lane,"w",80,1)
% must: divergence(position_error,"p",70,1)
% must_not: divergence(position_error,"p",69,1)
% must: score(l1,500,1)
% must_not: relevant("far",1)
% must_not: divergence(unperceived_vehicle,"far",60,1)
% must_not: divergence(unperceived_vehicle,"f",70,1)
% must_not: divergence(position_error,"w",80,1)
