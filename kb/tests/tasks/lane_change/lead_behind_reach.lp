% A target lane whose traffic is all behind the ego car's reach, the nearest car b only
% 20 m behind and slower: only the space ahead of b is a candidate, and the ego car
% must speed up a little to be a safe headway ahead of b.
% Ego: station 10000, 2500 cm/s: at 17500 at the horizon at constant speed, reach
% 16150..18400 (braking: 2500 x 3 - 300 x 9 / 2 = 6150; accelerating: + 200 x 9 / 2 = 900).
% a (-2, 4000, 2300) is projected to 4000 + 2300 x 3 = 10900, b (-2, 8000, 2300) to
% 14900, both behind 16150: gap(a,b) is out of reach because its lead b is (its lag a
% alone is not: 10900 is not past 18400), behind(a) because its lead a is.
% ahead(b): the ego car must be 225 + 240 + 200 + 2300 x 1 s = 2965 cm ahead of b's
% 14900, at least 17865: beyond its constant-speed 17500 (no keep_speed) but within its
% reach; the rearmost such position is 17865.
% dl_bound/5: the anchors of ego (17500) and b (14900; a bounds no candidate and is not
% anchored), the lag bound b - target <= -2965 and the reach bounds 900 and 1350.
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
was(world,on_lane("ego",-3),true,1).
sensed("ego",-3,10000,-800,2500,1).
row_first(-3,r("ego",sensed),1).
sensed("a",-2,4000,-480,2300,1). sensed("b",-2,8000,-480,2300,1).
row_first(-2,r("a",sensed),1). row_next(-2,r("a",sensed),r("b",sensed),1).
% must: reach(world,16150,18400,1)
% must: free(world,-2,gap("a","b"),1)
% must: free(world,-2,behind("a"),1)
% must: out_of_reach(world,gap("a","b"),1)
% must: out_of_reach(world,behind("a"),1)
% must: candidate(world,change_lane("ego",-3,-2,ahead("b")),1)
% exact: candidate/3
% must: possible(world,change_lane("ego",-3,-2,ahead("b")),1)
% exact: possible/3
% must_not: keep_speed(world,_,1)
% dl: target(world,change_lane("ego",-3,-2,ahead("b")),1) = 17865
% must: dl_bound(world,pos(world,"ego",1),0,17500,1)
% must: dl_bound(world,0,pos(world,"ego",1),-17500,1)
% must: dl_bound(world,pos(world,"b",1),0,14900,1)
% must: dl_bound(world,0,pos(world,"b",1),-14900,1)
% must: dl_bound(world,pos(world,"b",1),target(world,change_lane("ego",-3,-2,ahead("b")),1),-2965,1)
% must: dl_bound(world,target(world,change_lane("ego",-3,-2,ahead("b")),1),pos(world,"ego",1),900,1)
% must: dl_bound(world,pos(world,"ego",1),target(world,change_lane("ego",-3,-2,ahead("b")),1),1350,1)
% exact: dl_bound/5
% lower_bound/5 / upper_bound/5 of ahead(b): at least 17865 (lag b) and 16150 (braking),
% at most 18400 (accelerating).
% must: lower_bound(world,change_lane("ego",-3,-2,ahead("b")),lag("b"),17865,1)
% must: lower_bound(world,change_lane("ego",-3,-2,ahead("b")),braking,16150,1)
% exact: lower_bound/5
% must: upper_bound(world,change_lane("ego",-3,-2,ahead("b")),accelerating,18400,1)
% exact: upper_bound/5
