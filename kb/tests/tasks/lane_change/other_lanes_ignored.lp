% Only the ego car and the cars on the lanes next to it take part in the projection.
% The ego car (-3, 10000, 2500 cm/s) has its leader c 40 m ahead on its own lane and the
% cars d and e two lanes over (-1); the target lane -2 is empty. c, d and e cannot bound a
% lane change to -2, so none of them is projected to the horizon, and the free locations
% of lane -1 (behind d, between d and e, ahead of e) are not assessed for reach (no
% lag_of/lead_of) and are no candidates: the only candidate is the empty lane -2, taken
% at constant speed (10000 + 2500 x 3 = 17500).
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("c",450,180). dimension("d",450,180). dimension("e",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
was(world,on_lane("ego",-3),true,1).
sensed("ego",-3,10000,-800,2500,1). sensed("c",-3,14000,-800,2200,1).
row_first(-3,r("ego",sensed),1). row_next(-3,r("ego",sensed),r("c",sensed),1).
sensed("d",-1,9000,-1200,2800,1). sensed("e",-1,15000,-1200,2800,1).
row_first(-1,r("d",sensed),1). row_next(-1,r("d",sensed),r("e",sensed),1).
% must: free(world,-1,behind("d"),1)
% must: free(world,-1,gap("d","e"),1)
% must: free(world,-1,ahead("e"),1)
% must: projected(world,"ego",17500,1)
% must_not: projected(world,"c",_,1)
% must_not: projected(world,"d",_,1)
% must_not: projected(world,"e",_,1)
% must_not: lead_of(world,behind("d"),_,1)
% must_not: lag_of(world,gap("d","e"),_,1)
% must_not: lead_of(world,gap("d","e"),_,1)
% must_not: lag_of(world,ahead("e"),_,1)
% must: candidate(world,change_lane("ego",-3,-2,empty(-2)),1)
% exact: candidate/3
% must: keep_speed(world,change_lane("ego",-3,-2,empty(-2)),1)
% dl: target(world,change_lane("ego",-3,-2,empty(-2)),1) = 17500
