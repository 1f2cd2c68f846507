% Nearness counts down along the line: 10 for the first vehicle in line (rel_order 1), 11 - N
% for the N-th up to the tenth (1), and 0 from the eleventh on. Slow, dense traffic ahead of
% the ego car (30000, ego lane -2, 10 m/s, no lane-change task): v1..v13 every 1200 cm from
% 31000, so vN is the N-th in line. v12 (44200, 14200 ahead) is still within
% relevance_ahead_cm = 15000, v13 (45400, 15400 ahead) is not: v13 has no weight at all,
% though it is the 13th in line. The driver has looked at none: each relevant vN is an
% unperceived vehicle of 60 + 10 (ego lane) + its nearness, from 80 (v1) down to 71 (v10),
% and 70 for v11 and v12. The highest, v1, is the attention target.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego").
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
dimension("ego",480,190). dimension("v1",450,180). dimension("v2",450,180). dimension("v3",450,180). dimension("v4",450,180). dimension("v5",450,180). dimension("v6",450,180). dimension("v7",450,180).
dimension("v8",450,180). dimension("v9",450,180). dimension("v10",450,180). dimension("v11",450,180). dimension("v12",450,180). dimension("v13",450,180).
sensed("ego",-2,30000,-480,1000,1).
sensed("v1",-2,31000,-480,1000,1). sensed("v2",-2,32200,-480,1000,1). sensed("v3",-2,33400,-480,1000,1). sensed("v4",-2,34600,-480,1000,1). sensed("v5",-2,35800,-480,1000,1).
sensed("v6",-2,37000,-480,1000,1). sensed("v7",-2,38200,-480,1000,1). sensed("v8",-2,39400,-480,1000,1). sensed("v9",-2,40600,-480,1000,1). sensed("v10",-2,41800,-480,1000,1).
sensed("v11",-2,43000,-480,1000,1). sensed("v12",-2,44200,-480,1000,1). sensed("v13",-2,45400,-480,1000,1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("v1",sensed),1). row_next(-2,r("v1",sensed),r("v2",sensed),1). row_next(-2,r("v2",sensed),r("v3",sensed),1).
row_next(-2,r("v3",sensed),r("v4",sensed),1). row_next(-2,r("v4",sensed),r("v5",sensed),1). row_next(-2,r("v5",sensed),r("v6",sensed),1). row_next(-2,r("v6",sensed),r("v7",sensed),1).
row_next(-2,r("v7",sensed),r("v8",sensed),1). row_next(-2,r("v8",sensed),r("v9",sensed),1). row_next(-2,r("v9",sensed),r("v10",sensed),1). row_next(-2,r("v10",sensed),r("v11",sensed),1).
row_next(-2,r("v11",sensed),r("v12",sensed),1). row_next(-2,r("v12",sensed),r("v13",sensed),1).
% must: near_weight(world,"v1",10,1)
% must: near_weight(world,"v2",9,1)
% must: near_weight(world,"v3",8,1)
% must: near_weight(world,"v4",7,1)
% must: near_weight(world,"v5",6,1)
% must: near_weight(world,"v6",5,1)
% must: near_weight(world,"v7",4,1)
% must: near_weight(world,"v8",3,1)
% must: near_weight(world,"v9",2,1)
% must: near_weight(world,"v10",1,1)
% must: near_weight(world,"v11",0,1)
% must: near_weight(world,"v12",0,1)
% exact: near_weight/4
% must: divergence(unperceived_vehicle,"v1",80,1)
% must: divergence(unperceived_vehicle,"v2",79,1)
% must: divergence(unperceived_vehicle,"v3",78,1)
% must: divergence(unperceived_vehicle,"v4",77,1)
% must: divergence(unperceived_vehicle,"v5",76,1)
% must: divergence(unperceived_vehicle,"v6",75,1)
% must: divergence(unperceived_vehicle,"v7",74,1)
% must: divergence(unperceived_vehicle,"v8",73,1)
% must: divergence(unperceived_vehicle,"v9",72,1)
% must: divergence(unperceived_vehicle,"v10",71,1)
% must: divergence(unperceived_vehicle,"v11",70,1)
% must: divergence(unperceived_vehicle,"v12",70,1)
% exact: divergence/4
% must: vehicle_status("v13",not_relevant,1)
% must_not: relevant("v13",1)
% must: attention_target("v1",1)
