% impossible_lane_change -> no_task: the driver believes a lane change is due that the
% world's task no longer calls for. The take-over request was raised at 1000 ms without
% a chime; the driver took over anyway at 1500 ms (the world's takeover_manual started
% curr_task(change_lane)) and changed from -2 to -1 at 3000 ms, which completed the
% world's task. Now, frame 40 at t = 4000 ms, the chime sounds: the driver hears the
% request for the first time and, already driving, takes it as a call to change lanes
% (takeover_request_start with the automation off -> curr_task(change_lane) in the
% driver's view only).
% fixated now (the same in both views).
% The driver's projection: reach 16150..18400 (17500 at constant speed, - 1350 braking
% at 300 cm/s^2, + 900 accelerating at 200 cm/s^2); a is projected to 2000 + 7500 =
% 9500, so ahead(a) needs at least max(9500 + 225 + 240 + 200 + 2500, 16150) = 16150
% and allows up to 18400: possible; behind(a) is out of reach (a's 9500 is behind
% 16150). The world has no lane-change task: impossible_lane_change, cause no_task (not
% a location or a bound: nothing else is wrong); from_lane -1, to_lane -2, direction
% right.
now(40). step(39,40). clock(40,4000). clock(39,3900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
automation_state(false,40). takeover_request(true,40). audio(true,40).
was(W,automation,false,40) :- view(W).
was(world,takeover_request,true,40). was(driver,takeover_request,false,40).
was(W,audio_signal,false,40) :- view(W).
was(W,on_lane("ego",-1),true,40) :- view(W).
was(world,last_lane_change("ego"),lc(-2,-1,3000),40).
sensed("ego",-1,10000,-160,2500,40).
row_first(-1,r("ego",sensed),40).
% must: occurs_at(driver,takeover_request_start,40)
% must: lane_change_task(driver,40)
% must_not: lane_change_task(world,40)
% must: because(impossible_lane_change,change_lane(-1,-2,empty(-2)),no_task,40)
% must: divergence(impossible_lane_change,change_lane(-1,-2,empty(-2)),_,40)
% must_not: unchecked(change_lane("ego",-1,-2,empty(-2)),40)
% exact: because/4
