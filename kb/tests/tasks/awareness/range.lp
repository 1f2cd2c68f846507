% The relevance range is inclusive at both ends: relevance_ahead_cm = 15000 ahead of the ego
% car, relevance_behind_cm = 10000 behind it (centre stations; on the ego lane or a lane next
% to it). The ego car is at 30000 on -2; no lane-change task (automation on, no request).
% "a" is exactly 15000 ahead (45000) and "c" exactly 10000 behind (20000), both on the ego
% lane: relevant. "b" is 15001 ahead (45001) and "d" 10001 behind (19999) on the left lane
% -1: one cm too far, not relevant. The driver has looked at none of them: "a" and "c" are
% unperceived, each 60 + 10 (ego lane) + 10 (first in line on its side) = 80; the tie at 80
% goes to the lesser element, "a".
% Scores: 2 relevant, none in mind: l1 = 0 / 2 = 0. l2 = (0 correct + 0 gaps seen) /
% (2 relevant + 1 gap on a relevant lane, gap(d,b) on -1 + 0 phantom) = 0. No task: l3 none.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190).
dimension("a",450,180). dimension("b",450,180). dimension("c",450,180). dimension("d",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,30000,-480,2500,1).
sensed("a",-2,45000,-480,2500,1). sensed("c",-2,20000,-480,2500,1).
sensed("b",-1,45001,-160,2500,1). sensed("d",-1,19999,-160,2500,1).
row_first(-2,r("c",sensed),1). row_next(-2,r("c",sensed),r("ego",sensed),1). row_next(-2,r("ego",sensed),r("a",sensed),1).
row_first(-1,r("d",sensed),1). row_next(-1,r("d",sensed),r("b",sensed),1).
% must: relevant("a",1)
% must: relevant("c",1)
% exact: relevant/2
% must: divergence(unperceived_vehicle,"a",80,1)
% must: divergence(unperceived_vehicle,"c",80,1)
% exact: divergence/4
% must: vehicle_status("a",missed,1)
% must: vehicle_status("c",missed,1)
% must: vehicle_status("b",not_relevant,1)
% must: vehicle_status("d",not_relevant,1)
% exact: vehicle_status/3
% must: attention_target("a",1)
% must: score(l1,0,1)
% must: score(l2,0,1)
% must: score(l3,none,1)
% exact: score/3
