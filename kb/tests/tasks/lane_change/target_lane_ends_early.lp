% The target lane ends 20 m ahead of the ego car (a merge): the empty lane is a candidate
% (no car on it is out of reach) but not possible, and an impossible candidate adds no
% difference constraint, not even its lane-end bound; only the ego car is anchored.
% Ego: station 10000, 2500 cm/s: 17500 at the horizon at constant speed, reach
% 16150..18400 (braking 2500 x 3 - 300 x 9 / 2 = 6150, accelerating + 200 x 9 / 2 = 900).
% Lane -2 ends at 12000: the ego's centre must stay 240 (half its length) + 200
% (standstill) before it, at most 11560, short of the 16150 it reaches at the least.
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3). lane_end(-2,12000).
ego("ego"). dimension("ego",480,190).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
was(world,on_lane("ego",-3),true,1).
sensed("ego",-3,10000,-800,2500,1).
row_first(-3,r("ego",sensed),1).
% must: candidate(world,change_lane("ego",-3,-2,empty(-2)),1)
% exact: candidate/3
% exact: possible/3
% must: lower_bound(world,change_lane("ego",-3,-2,empty(-2)),braking,16150,1)
% exact: lower_bound/5
% must: upper_bound(world,change_lane("ego",-3,-2,empty(-2)),lane_end,11560,1)
% must: upper_bound(world,change_lane("ego",-3,-2,empty(-2)),accelerating,18400,1)
% exact: upper_bound/5
% must: dl_bound(world,pos(world,"ego",1),0,17500,1)
% must: dl_bound(world,0,pos(world,"ego",1),-17500,1)
% exact: dl_bound/5
