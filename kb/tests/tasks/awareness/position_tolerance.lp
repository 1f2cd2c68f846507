% A position error needs a believed station off by MORE than position_tolerance_cm = 500
% (same lane in both views). No lane-change task; the ego car is at 30000 on -2.
%   "p500" on the ego lane at 34000, in memory at 33500: exactly 500 off, no error: known.
%   "p501" on the left lane -1 at 36000, in memory at 36501: 501 off: a position error of
%     40 + 0 (no task) + 10 (first in line ahead, in both views) = 50: wrong.
% Scores: both relevant and in mind: l1 = 2 / 2 = 1000; one of them correct, no gaps (the
% ego car is the only one behind "p500" on -2, "p501" is alone on -1): l2 = 1000 * 1 / 2 = 500.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("p500",450,180). dimension("p501",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,30000,-480,2500,1).
sensed("p500",-2,34000,-480,2500,1). sensed("p501",-1,36000,-160,2500,1).
was(driver,known("p500"),true,1). was(driver,perceived("p500"),true,1). was(driver,last_sensed("p500"),500,1).
was(driver,on_lane("p500",-2),true,1).
was(driver,known("p501"),true,1). was(driver,perceived("p501"),true,1). was(driver,last_sensed("p501"),500,1).
was(driver,on_lane("p501",-1),true,1).
predicted("p500",-2,33500,-480,2500,1). predicted("p501",-1,36501,-160,2500,1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("p500",predicted),1).
row_next(-2,r("p500",predicted),r("p500",sensed),1).
row_first(-1,r("p501",sensed),1). row_next(-1,r("p501",sensed),r("p501",predicted),1).
% must: divergence(position_error,"p501",50,1)
% exact: divergence/4
% must: vehicle_status("p500",known,1)
% must: vehicle_status("p501",wrong,1)
% exact: vehicle_status/3
% must: attention_target("p501",1)
% must: score(l1,1000,1)
% must: score(l2,500,1)
% must: score(l3,none,1)
% exact: score/3
