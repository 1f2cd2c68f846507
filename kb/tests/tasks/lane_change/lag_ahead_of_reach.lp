% A target lane whose traffic is all ahead of the ego car's reach: only the space
% behind the rearmost car is a candidate, and the ego car gets there by braking.
% Ego: station 10000, 2500 cm/s; at constant speed it is at 10000 + 2500 x 3 = 17500 at
% the horizon; braking at 300 it gets 2500 x 3 - 300 x 9 / 2 = 6150 cm (16150),
% accelerating at 200 it gets 900 cm more (18400): reach 16150..18400.
% a (-2, 12000, 2500) is projected to 19500 and b (-2, 16000, 2500) to 23500, both past
% 18400: gap(a,b) is out of reach because its lag a is (its lead b alone is not: 23500
% is not behind 16150), ahead(b) because its lag b is. behind(a) is a candidate: the
% ego car must stay 225 + 240 + 200 + 2500 x 1 s = 3165 cm behind a's 19500, at most
% 16335, which is not its constant-speed 17500 (no keep_speed) but within its reach;
% clingo-dl assigns the rearmost position in reach, 16150.
% dl_bound/5: the anchors of the bounding cars ego (17500) and a (19500; b bounds no
% candidate and is not anchored), the lead bound -3165 and the reach bounds
% target - ego <= 18400 - 17500 = 900 and ego - target <= 17500 - 16150 = 1350.
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
was(world,on_lane("ego",-3),true,1).
sensed("ego",-3,10000,-800,2500,1).
row_first(-3,r("ego",sensed),1).
sensed("a",-2,12000,-480,2500,1). sensed("b",-2,16000,-480,2500,1).
row_first(-2,r("a",sensed),1). row_next(-2,r("a",sensed),r("b",sensed),1).
% must: reach(world,16150,18400,1)
% must: free(world,-2,gap("a","b"),1)
% must: free(world,-2,ahead("b"),1)
% must: out_of_reach(world,gap("a","b"),1)
% must: out_of_reach(world,ahead("b"),1)
% must: candidate(world,change_lane("ego",-3,-2,behind("a")),1)
% exact: candidate/3
% must: possible(world,change_lane("ego",-3,-2,behind("a")),1)
% exact: possible/3
% must_not: keep_speed(world,_,1)
% dl: target(world,change_lane("ego",-3,-2,behind("a")),1) = 16150
% must: dl_bound(world,pos(world,"ego",1),0,17500,1)
% must: dl_bound(world,0,pos(world,"ego",1),-17500,1)
% must: dl_bound(world,pos(world,"a",1),0,19500,1)
% must: dl_bound(world,0,pos(world,"a",1),-19500,1)
% must: dl_bound(world,target(world,change_lane("ego",-3,-2,behind("a")),1),pos(world,"a",1),-3165,1)
% must: dl_bound(world,target(world,change_lane("ego",-3,-2,behind("a")),1),pos(world,"ego",1),900,1)
% must: dl_bound(world,pos(world,"ego",1),target(world,change_lane("ego",-3,-2,behind("a")),1),1350,1)
% exact: dl_bound/5
% lower_bound/5 / upper_bound/5 of behind(a): at least 16150 (braking), at most 16335
% (lead a) and 18400 (accelerating).
% must: lower_bound(world,change_lane("ego",-3,-2,behind("a")),braking,16150,1)
% exact: lower_bound/5
% must: upper_bound(world,change_lane("ego",-3,-2,behind("a")),lead("a"),16335,1)
% must: upper_bound(world,change_lane("ego",-3,-2,behind("a")),accelerating,18400,1)
% exact: upper_bound/5
