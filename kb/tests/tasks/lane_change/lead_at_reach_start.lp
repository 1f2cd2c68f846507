% The boundary of "plainly out of reach" on the near side: the car b behind on the
% target lane will be exactly at the rear end of the ego car's reach. Only a lead
% strictly behind the reach rules a location out, so the space behind b stays a
% candidate (to be found impossible by the difference constraints), and so does the
% space ahead of b.
% Ego: station 10000, 2500 cm/s: 17500 at the horizon at constant speed, reach
% 16150..18400 (braking 2500 x 3 - 300 x 9 / 2 = 6150, accelerating + 200 x 9 / 2 = 900).
% b (-2, 8650, 2500 cm/s) is projected to 8650 + 2500 x 3 = 16150 = the rear of the reach.
% behind(b): the ego car would have to be 225 + 240 + 200 + 2500 x 1 s = 3165 cm behind
% 16150: short of its reach. ahead(b): at least 16150 + 3165 = 19315, past 18400.
% Neither is possible; the only difference constraints are the anchors of the bounding
% cars ego (17500) and b (16150).
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("b",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
was(world,on_lane("ego",-3),true,1).
sensed("ego",-3,10000,-800,2500,1).
row_first(-3,r("ego",sensed),1).
sensed("b",-2,8650,-480,2500,1).
row_first(-2,r("b",sensed),1).
% must: reach(world,16150,18400,1)
% must: projected(world,"b",16150,1)
% must: candidate(world,change_lane("ego",-3,-2,ahead("b")),1)
% must: candidate(world,change_lane("ego",-3,-2,behind("b")),1)
% exact: candidate/3
% exact: possible/3
% must: dl_bound(world,pos(world,"ego",1),0,17500,1)
% must: dl_bound(world,0,pos(world,"ego",1),-17500,1)
% must: dl_bound(world,pos(world,"b",1),0,16150,1)
% must: dl_bound(world,0,pos(world,"b",1),-16150,1)
% exact: dl_bound/5
% lower_bound/5 / upper_bound/5: ahead(b) needs at least 19315 (lag b) and 16150
% (braking), at most 18400 (accelerating); behind(b) at least 16150 (braking), at most
% 12985 (lead b) and 18400 (accelerating).
% must: lower_bound(world,change_lane("ego",-3,-2,ahead("b")),lag("b"),19315,1)
% must: lower_bound(world,change_lane("ego",-3,-2,ahead("b")),braking,16150,1)
% must: lower_bound(world,change_lane("ego",-3,-2,behind("b")),braking,16150,1)
% exact: lower_bound/5
% must: upper_bound(world,change_lane("ego",-3,-2,ahead("b")),accelerating,18400,1)
% must: upper_bound(world,change_lane("ego",-3,-2,behind("b")),lead("b"),12985,1)
% must: upper_bound(world,change_lane("ego",-3,-2,behind("b")),accelerating,18400,1)
% exact: upper_bound/5
