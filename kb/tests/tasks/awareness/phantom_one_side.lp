% A phantom gap is a divergence when either vehicle bounding it is task relevant; one is
% enough. The ego car is at 30000 on -2, no lane-change task. The driver has "a", "b", "c",
% "d" in memory where they are, but never looked at "z" and "y", which drive in between:
%   left lane -1: "a" at 44000 (14000 ahead, within relevance_ahead_cm = 15000: relevant),
%     "z" at 45600 and "b" at 47200 (15600 and 17200 ahead: not relevant);
%   right lane -3: "c" at 18500 and "y" at 19300 (11500 and 10700 behind, beyond
%     relevance_behind_cm = 10000: not relevant), "d" at 20500 (9500 behind: relevant).
% The driver's gaps gap(a,b) and gap(c,d) are not in the world: phantom gaps of
% prio_phantom_gap = 80 each, gap(a,b) by its rear vehicle "a", gap(c,d) by its front vehicle
% "d". "a" and "d" are believed right: no vehicle divergence; "z" and "y" are not relevant.
% The tie at 80 goes to the lesser element, gap("a","b"). "b" and "c" are in the driver's mind
% but not relevant: their status is not_relevant, not known.
% Scores: "a" and "d" relevant and in mind: l1 = 1000. l2 = (2 correct + 0 gaps seen) /
% (2 relevant + 2 world gaps next to a relevant vehicle on relevant lanes, gap(a,z) and
% gap(y,d) (gap(z,b) and gap(c,y) lie beyond the relevance range) + 2 phantom) = 2000 / 6
% = 333.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
dimension("a",450,180). dimension("b",450,180). dimension("c",450,180). dimension("d",450,180).
dimension("z",450,180). dimension("y",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,30000,-480,2500,1).
sensed("a",-1,44000,-160,2500,1). sensed("z",-1,45600,-160,2500,1). sensed("b",-1,47200,-160,2500,1).
sensed("c",-3,18500,-800,2500,1). sensed("y",-3,19300,-800,2500,1). sensed("d",-3,20500,-800,2500,1).
was(driver,known("a"),true,1). was(driver,perceived("a"),true,1). was(driver,last_sensed("a"),500,1).
was(driver,known("b"),true,1). was(driver,perceived("b"),true,1). was(driver,last_sensed("b"),500,1).
was(driver,known("c"),true,1). was(driver,perceived("c"),true,1). was(driver,last_sensed("c"),500,1).
was(driver,known("d"),true,1). was(driver,perceived("d"),true,1). was(driver,last_sensed("d"),500,1).
was(driver,on_lane("a",-1),true,1). was(driver,on_lane("b",-1),true,1).
was(driver,on_lane("c",-3),true,1). was(driver,on_lane("d",-3),true,1).
predicted("a",-1,44000,-160,2500,1). predicted("b",-1,47200,-160,2500,1).
predicted("c",-3,18500,-800,2500,1). predicted("d",-3,20500,-800,2500,1).
row_first(-1,r("a",predicted),1). row_next(-1,r("a",predicted),r("a",sensed),1).
row_next(-1,r("a",sensed),r("z",sensed),1). row_next(-1,r("z",sensed),r("b",predicted),1).
row_next(-1,r("b",predicted),r("b",sensed),1).
row_first(-2,r("ego",sensed),1).
row_first(-3,r("c",predicted),1). row_next(-3,r("c",predicted),r("c",sensed),1).
row_next(-3,r("c",sensed),r("y",sensed),1). row_next(-3,r("y",sensed),r("d",predicted),1).
row_next(-3,r("d",predicted),r("d",sensed),1).
% must: relevant("a",1)
% must: relevant("d",1)
% exact: relevant/2
% must: phantom(gap("a","b"),1)
% must: phantom(gap("c","d"),1)
% exact: phantom/2
% must: divergence(phantom_gap,gap("a","b"),80,1)
% must: divergence(phantom_gap,gap("c","d"),80,1)
% exact: divergence/4
% must: attention_target(gap("a","b"),1)
% must: vehicle_status("a",known,1)
% must: vehicle_status("d",known,1)
% must: vehicle_status("b",not_relevant,1)
% must: vehicle_status("c",not_relevant,1)
% must: vehicle_status("z",not_relevant,1)
% must: vehicle_status("y",not_relevant,1)
% exact: vehicle_status/3
% must: score(l1,1000,1)
% must: score(l2,333,1)
% must: relevant_gap(gap("a","z"),1)
% must: relevant_gap(gap("y","d"),1)
% must_not: relevant_gap(gap("z","b"),1)
% must_not: relevant_gap(gap("c","y"),1)
% must: score(l3,none,1)
% exact: score/3
