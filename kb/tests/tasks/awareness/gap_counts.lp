% Which gaps l2 counts: the world's gaps on the relevant lanes (the ego lane and the lanes
% next to it), and of those the ones the driver sees too. The ego car is at 30000 on -2
% (lanes -1..-4), no lane-change task; every vehicle the driver knows is in memory where it is.
%   ego lane -2:  "a" 33000, "b" 37000, both known:     gap(a,b), seen.
%   left lane -1: "c" 31000 known, "d" 35000 unseen:    gap(c,d), not seen.
%   right lane -3: "e" 32000 known, "j" 36000 unseen:   gap(e,j), not seen.
%   lane -4 (two over): "g" 32000, "h" 36000, "i" 40000, all known: gap(g,h) and gap(h,i) are
%     seen, but not on a relevant lane: not counted (nor are g, h, i relevant).
% l1 = 1000 * 4 in mind (a, b, c, e) / 6 relevant = 666. l2 = (4 correct + 1 gap seen) /
% (6 relevant + 3 gaps + 0 phantom) = 5000 / 9 = 555.
% Divergences: "d" and "j" unperceived, 60 + 0 (no task) + 9 (second in line ahead) = 69.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3). lane(-4).
ego("ego"). dimension("ego",480,190).
dimension("a",450,180). dimension("b",450,180). dimension("c",450,180). dimension("d",450,180).
dimension("e",450,180). dimension("j",450,180).
dimension("g",450,180). dimension("h",450,180). dimension("i",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,30000,-480,2500,1).
sensed("a",-2,33000,-480,2500,1). sensed("b",-2,37000,-480,2500,1).
sensed("c",-1,31000,-160,2500,1). sensed("d",-1,35000,-160,2500,1).
sensed("e",-3,32000,-800,2500,1). sensed("j",-3,36000,-800,2500,1).
sensed("g",-4,32000,-1120,2500,1). sensed("h",-4,36000,-1120,2500,1). sensed("i",-4,40000,-1120,2500,1).
was(driver,known("a"),true,1). was(driver,perceived("a"),true,1). was(driver,last_sensed("a"),500,1).
was(driver,known("b"),true,1). was(driver,perceived("b"),true,1). was(driver,last_sensed("b"),500,1).
was(driver,known("c"),true,1). was(driver,perceived("c"),true,1). was(driver,last_sensed("c"),500,1).
was(driver,known("e"),true,1). was(driver,perceived("e"),true,1). was(driver,last_sensed("e"),500,1).
was(driver,known("g"),true,1). was(driver,perceived("g"),true,1). was(driver,last_sensed("g"),500,1).
was(driver,known("h"),true,1). was(driver,perceived("h"),true,1). was(driver,last_sensed("h"),500,1).
was(driver,known("i"),true,1). was(driver,perceived("i"),true,1). was(driver,last_sensed("i"),500,1).
was(driver,on_lane("a",-2),true,1). was(driver,on_lane("b",-2),true,1). was(driver,on_lane("c",-1),true,1).
was(driver,on_lane("e",-3),true,1). was(driver,on_lane("g",-4),true,1). was(driver,on_lane("h",-4),true,1).
was(driver,on_lane("i",-4),true,1).
predicted("a",-2,33000,-480,2500,1). predicted("b",-2,37000,-480,2500,1).
predicted("c",-1,31000,-160,2500,1). predicted("e",-3,32000,-800,2500,1).
predicted("g",-4,32000,-1120,2500,1). predicted("h",-4,36000,-1120,2500,1). predicted("i",-4,40000,-1120,2500,1).
row_first(-1,r("c",predicted),1). row_next(-1,r("c",predicted),r("c",sensed),1).
row_next(-1,r("c",sensed),r("d",sensed),1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("a",predicted),1).
row_next(-2,r("a",predicted),r("a",sensed),1). row_next(-2,r("a",sensed),r("b",predicted),1).
row_next(-2,r("b",predicted),r("b",sensed),1).
row_first(-3,r("e",predicted),1). row_next(-3,r("e",predicted),r("e",sensed),1).
row_next(-3,r("e",sensed),r("j",sensed),1).
row_first(-4,r("g",predicted),1). row_next(-4,r("g",predicted),r("g",sensed),1).
row_next(-4,r("g",sensed),r("h",predicted),1). row_next(-4,r("h",predicted),r("h",sensed),1).
row_next(-4,r("h",sensed),r("i",predicted),1). row_next(-4,r("i",predicted),r("i",sensed),1).
% must: gap(world,gap("a","b"),1)
% must: gap(world,gap("c","d"),1)
% must: gap(world,gap("e","j"),1)
% must: gap(world,gap("g","h"),1)
% must: gap(world,gap("h","i"),1)
% exact: gap/3
% must: gap(driver,gap("a","b"),1)
% must: gap(driver,gap("g","h"),1)
% must: gap(driver,gap("h","i"),1)
% must: relevant_lane(-1,1)
% must: relevant_lane(-2,1)
% must: relevant_lane(-3,1)
% exact: relevant_lane/2
% must: score(l1,666,1)
% must: score(l2,555,1)
% must: score(l3,none,1)
% exact: score/3
% must: divergence(unperceived_vehicle,"d",69,1)
% must: divergence(unperceived_vehicle,"j",69,1)
% exact: divergence/4
