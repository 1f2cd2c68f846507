% What L1 and L2 count: only relevant vehicles; l1 those in the driver's mind, l2 those in
% mind AND believed right. The ego car is at 30000 on -2 (lanes -1..-4), no lane-change task.
%   "k"  ego lane, 34000, in memory where it is:        relevant, known.
%   "w1" left lane -1 at 33000, in memory at 32000:     relevant, 1000 off: wrong.
%   "w2" right lane -3 at 27000, in memory at 28000:    relevant, 1000 off: wrong.
%   "u1" ego lane, 26000, never looked at:              relevant, missed.
%   "u2" right lane -3, 36000, never looked at:         relevant, missed.
%   "f1", "f2" on -4 (two lanes over) at 31000, 36000, in memory where they are: not
%     relevant, so they count nowhere, though the driver knows them.
% l1 = 1000 * 3 in mind / 5 relevant = 600. l2 = (1 correct + 0 gaps seen) / (5 relevant
% + 1 world gap on a relevant lane, gap(w2,u2) on -3, the driver not knowing u2 + 0 phantom)
% = 1000 / 6 = 166 (gap(f1,f2) on -4 is not on a relevant lane).
% Divergences: "u1" unperceived 60 + 10 (ego lane) + 10 (first behind) = 80; "u2"
% unperceived 60 + 0 + 10 (first ahead on -3) = 70; "w1" and "w2" position errors of
% 40 + 0 + 10 (first in line, in both views) = 50.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3). lane(-4).
ego("ego"). dimension("ego",480,190).
dimension("k",450,180). dimension("w1",450,180). dimension("w2",450,180). dimension("u1",450,180).
dimension("u2",450,180). dimension("f1",450,180). dimension("f2",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,30000,-480,2500,1).
sensed("u1",-2,26000,-480,2500,1). sensed("k",-2,34000,-480,2500,1).
sensed("w1",-1,33000,-160,2500,1).
sensed("w2",-3,27000,-800,2500,1). sensed("u2",-3,36000,-800,2500,1).
sensed("f1",-4,31000,-1120,2500,1). sensed("f2",-4,36000,-1120,2500,1).
was(driver,known("k"),true,1). was(driver,perceived("k"),true,1). was(driver,last_sensed("k"),500,1).
was(driver,known("w1"),true,1). was(driver,perceived("w1"),true,1). was(driver,last_sensed("w1"),500,1).
was(driver,known("w2"),true,1). was(driver,perceived("w2"),true,1). was(driver,last_sensed("w2"),500,1).
was(driver,known("f1"),true,1). was(driver,perceived("f1"),true,1). was(driver,last_sensed("f1"),500,1).
was(driver,known("f2"),true,1). was(driver,perceived("f2"),true,1). was(driver,last_sensed("f2"),500,1).
was(driver,on_lane("k",-2),true,1). was(driver,on_lane("w1",-1),true,1). was(driver,on_lane("w2",-3),true,1).
was(driver,on_lane("f1",-4),true,1). was(driver,on_lane("f2",-4),true,1).
predicted("k",-2,34000,-480,2500,1). predicted("w1",-1,32000,-160,2500,1). predicted("w2",-3,28000,-800,2500,1).
predicted("f1",-4,31000,-1120,2500,1). predicted("f2",-4,36000,-1120,2500,1).
row_first(-1,r("w1",predicted),1). row_next(-1,r("w1",predicted),r("w1",sensed),1).
row_first(-2,r("u1",sensed),1). row_next(-2,r("u1",sensed),r("ego",sensed),1).
row_next(-2,r("ego",sensed),r("k",predicted),1). row_next(-2,r("k",predicted),r("k",sensed),1).
row_first(-3,r("w2",sensed),1). row_next(-3,r("w2",sensed),r("w2",predicted),1).
row_next(-3,r("w2",predicted),r("u2",sensed),1).
row_first(-4,r("f1",predicted),1). row_next(-4,r("f1",predicted),r("f1",sensed),1).
row_next(-4,r("f1",sensed),r("f2",predicted),1). row_next(-4,r("f2",predicted),r("f2",sensed),1).
% must: score(l1,600,1)
% must: score(l2,166,1)
% must: score(l3,none,1)
% exact: score/3
% must: vehicle_status("k",known,1)
% must: vehicle_status("w1",wrong,1)
% must: vehicle_status("w2",wrong,1)
% must: vehicle_status("u1",missed,1)
% must: vehicle_status("u2",missed,1)
% must: vehicle_status("f1",not_relevant,1)
% must: vehicle_status("f2",not_relevant,1)
% exact: vehicle_status/3
% must: divergence(unperceived_vehicle,"u1",80,1)
% must: divergence(unperceived_vehicle,"u2",70,1)
% must: divergence(position_error,"w1",50,1)
% must: divergence(position_error,"w2",50,1)
% exact: divergence/4
