% A phantom gap whose front vehicle left, with another car behind where it was: as
% vehicle_elsewhere.lp (the driver believes gap(a,b) on -1; b cut in on the ego lane,
% unseen), with "c", never fixated, on -1 at 9000, directly ahead of a in the world. The
% gap is phantom because b left (vehicle_left); c is no vehicle "in" gap(a,b), whose
% vehicles are no longer both on its lane.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("b","car"). dimension("b",450,180).
entity("c","car"). dimension("c",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-1),true,60) :- view(W).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),5900,60). was(driver,last_fixation("a"),5900,60).
was(world,on_lane("c",-1),true,60). was(world,sensed_since("c"),5000,60).
was(world,on_lane("b",-2),true,60). was(world,last_lane_change("b"),lc(-1,-2,4000),60).
was(driver,on_lane("b",-1),true,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),3000,60). was(driver,last_fixation("b"),3000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-1,4000,-160,2500,60). fixation("a",0,60).
sensed("b",-2,14000,-480,2500,60). fixation("b",0,60).
sensed("c",-1,9000,-160,2500,60). fixation("c",0,60).
predicted("a",-1,4000,-160,2500,60). predicted("b",-1,14000,-160,2500,60).
row_first(-1,r("a",predicted),60). row_next(-1,r("a",predicted),r("a",sensed),60).
row_next(-1,r("a",sensed),r("c",sensed),60). row_next(-1,r("c",sensed),r("b",predicted),60).
row_first(-2,r("ego",sensed),60). row_next(-2,r("ego",sensed),r("b",sensed),60).
% must: gap(driver,gap("a","b"),60)
% must: because(phantom_gap,gap("a","b"),vehicle_left,60)
% must: detail(phantom_gap,gap("a","b"),vehicle_left,vehicle,"b",60)
% must_not: because(phantom_gap,gap("a","b"),unseen_vehicle_in_gap,60)
% must_not: detail(phantom_gap,gap("a","b"),_,vehicle,"c",60)
