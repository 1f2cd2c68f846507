% Two frames in one program (as when a user grounds several frames' facts
% together): frame 1 is just_fits.lp, frame 2 open_gap.lp (the lead b further
% ahead). Each frame has its own difference-logic variables, so the tight gap
% of frame 1 does not constrain frame 2 and the other way round.
now(1). step(0,1). clock(1,1000).
now(2). step(1,2). clock(2,1050).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
automation_state(false,2). takeover_request(true,2). audio(false,2).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
was(world,on_lane("ego",-3),true,1).
was(world,automation,false,2). was(world,takeover_request,true,2). was(world,curr_task(change_lane),true,2).
was(world,on_lane("ego",-3),true,2).
sensed("ego",-3,10000,-800,2500,1). sensed("ego",-3,10000,-800,2500,2).
row_first(-3,r("ego",sensed),1). row_first(-3,r("ego",sensed),2).
sensed("a",-2,6000,-480,2500,1). sensed("b",-2,12330,-480,2500,1).
row_first(-2,r("a",sensed),1). row_next(-2,r("a",sensed),r("b",sensed),1).
sensed("a",-2,6000,-480,2500,2). sensed("b",-2,30000,-480,2500,2).
row_first(-2,r("a",sensed),2). row_next(-2,r("a",sensed),r("b",sensed),2).
% must: possible(world,change_lane("ego",-3,-2,gap("a","b")),1)
% must_not: keep_speed(world,change_lane("ego",-3,-2,gap("a","b")),1)
% must: possible(world,change_lane("ego",-3,-2,gap("a","b")),2)
% must: keep_speed(world,change_lane("ego",-3,-2,gap("a","b")),2)
% dl: target(world,change_lane("ego",-3,-2,gap("a","b")),1) = 16665
% dl: target(world,change_lane("ego",-3,-2,gap("a","b")),2) = 17500
