% The target lane ends 3 m ahead of where the ego car would be at constant speed: the
% lane change is possible only slower, and the target is the rearmost safe position in
% reach (braking: 175 m - 13.5 m).
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3). lane_end(-2,17800).
ego("ego"). dimension("ego",480,190).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
sensed("ego",-3,10000,-800,2500,1).
row_first(-3,r("ego",sensed),1).
% must: candidate(world,change_lane("ego",-3,-2,empty(-2)),1)
% must: possible(world,change_lane("ego",-3,-2,empty(-2)),1)
% must_not: keep_speed(world,change_lane("ego",-3,-2,empty(-2)),1)
% dl: target(world,change_lane("ego",-3,-2,empty(-2)),1) = 16150
