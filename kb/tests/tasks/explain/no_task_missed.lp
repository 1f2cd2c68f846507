% missed_lane_change -> no_task: the driver has not noticed the take-over request.
% Frame 30 at t = 3000 ms: the automation drives and raises its take-over request in
% this frame, without a chime yet (audio false), so only the world's view starts the
% task (takeover_request_start -> curr_task(build_sit_aware)); the driver's view has no
% lane-change task. The ego car is on -2 at station 10000, 25 m/s.
% "x" drives 40 m behind on the left lane -1 (6000, 25 m/s), sensed since 1000 ms and
% never fixated. Projection (lc_horizon_ms = 3000): the ego car at 10000 + 2500 x 3 =
% 17500 at constant speed, reach 16150..18400 (braking at lc_max_decel = 300 loses
% 300 x 3^2 / 2 = 1350, accelerating at lc_max_accel = 200 gains 200 x 3^2 / 2 = 900); x is
% projected to 13500, so ahead(x) needs at least max(13500 + 225 + 240 + 200 + 2500,
% 16150) = 16665 and allows up to 18400: possible in the world (behind(x) is out of
% reach). missed_lane_change, cause no_task only (the driver's view, which lacks the
% lane change, has no lane-change task; that x is not in the driver's mind is no
% further cause without a task); from_lane -2, to_lane -1, direction left.
% x: never_fixated, since = ms(1000), in_range_for = 3000 - 1000 = ms(2000); front
% bumper 6225 <= the ego's rear 9760: behind, side left.
now(30). step(29,30). clock(30,3000). clock(29,2900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("x","car"). dimension("x",450,180).
automation_state(true,30). takeover_request(true,30). audio(false,30).
was(W,automation,true,30) :- view(W).
was(W,takeover_request,false,30) :- view(W).
was(W,on_lane("ego",-2),true,30) :- view(W).
was(world,on_lane("x",-1),true,30). was(world,sensed_since("x"),1000,30).
sensed("ego",-2,10000,-480,2500,30).
sensed("x",-1,6000,-160,2500,30). fixation("x",0,30).
row_first(-2,r("ego",sensed),30). row_first(-1,r("x",sensed),30).
% must: occurs_at(world,takeover_request_start,30)
% must: lane_change_task(world,30)
% must_not: lane_change_task(driver,30)
% must: possible(world,change_lane("ego",-2,-1,ahead("x")),30)
% must: because(missed_lane_change,change_lane(-2,-1,ahead("x")),no_task,30)
% must: because(unperceived_vehicle,"x",never_fixated,30)
% exact: because/4
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("x")),no_task,from_lane,-2,30)
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("x")),no_task,to_lane,-1,30)
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("x")),no_task,direction,left,30)
% must: detail(unperceived_vehicle,"x",never_fixated,since,ms(1000),30)
% must: detail(unperceived_vehicle,"x",never_fixated,in_range_for,ms(2000),30)
% must: detail(unperceived_vehicle,"x",never_fixated,type,"car",30)
% must: detail(unperceived_vehicle,"x",never_fixated,side,left,30)
% must: detail(unperceived_vehicle,"x",never_fixated,position,behind,30)
% exact: detail/6
