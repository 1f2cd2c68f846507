% Which vehicle divergence applies follows the driver's history with the vehicle (no
% lane-change task; the ego car at 30000 on -2):
%   "k" (34000) and "k2" (38000) on the ego lane: looked at 0.5 s ago, in memory where they
%     are: no divergence, known. Their real gap, seen by the driver, is no phantom gap.
%   "u" on the left lane -1, 2000 ahead, never looked at: unperceived, 60 + 0 (no task)
%     + 10 (first in line ahead) = 70, the attention target.
%   "f" on -1, 3000 behind: perceived once, since forgotten (perceived, not known): forgotten,
%     55 + 0 + 10 (first in line behind) = 65; not also unperceived.
% Scores: 4 relevant, 2 in mind: l1 = 1000 * 2 / 4 = 500. l2 = (2 correct + 1 gap seen,
% gap(k,k2)) / (4 relevant + 2 world gaps on relevant lanes, gap(k,k2) and gap(f,u) + 0
% phantom) = 3000 / 6 = 500.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190).
dimension("k",450,180). dimension("k2",450,180). dimension("u",450,180). dimension("f",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,30000,-480,2500,1).
sensed("k",-2,34000,-480,2500,1). sensed("k2",-2,38000,-480,2500,1).
sensed("u",-1,32000,-160,2500,1). sensed("f",-1,27000,-160,2500,1).
was(driver,known("k"),true,1). was(driver,perceived("k"),true,1). was(driver,last_sensed("k"),500,1).
was(driver,on_lane("k",-2),true,1).
was(driver,known("k2"),true,1). was(driver,perceived("k2"),true,1). was(driver,last_sensed("k2"),500,1).
was(driver,on_lane("k2",-2),true,1).
was(driver,perceived("f"),true,1).
predicted("k",-2,34000,-480,2500,1). predicted("k2",-2,38000,-480,2500,1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("k",predicted),1).
row_next(-2,r("k",predicted),r("k",sensed),1). row_next(-2,r("k",sensed),r("k2",predicted),1).
row_next(-2,r("k2",predicted),r("k2",sensed),1).
row_first(-1,r("f",sensed),1). row_next(-1,r("f",sensed),r("u",sensed),1).
% must: gap(driver,gap("k","k2"),1)
% must: gap(world,gap("k","k2"),1)
% must: divergence(unperceived_vehicle,"u",70,1)
% must: divergence(forgotten_vehicle,"f",65,1)
% exact: divergence/4
% must: attention_target("u",1)
% must: vehicle_status("k",known,1)
% must: vehicle_status("k2",known,1)
% must: vehicle_status("u",missed,1)
% must: vehicle_status("f",missed,1)
% exact: vehicle_status/3
% must: score(l1,500,1)
% must: score(l2,500,1)
% must: score(l3,none,1)
% exact: score/3
