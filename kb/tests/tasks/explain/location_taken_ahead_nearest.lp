% location_taken names the vehicle in the location, not the frontmost of the lane: as
% location_taken_ahead.lp, with one more never-fixated car "beyond" on -3 at 36000, 60 m
% ahead of z, the frontmost on -3. The driver believes ahead(a) possible (a the frontmost
% they know); in the world z is directly ahead of a, so z is in that place, not beyond.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("z","car"). dimension("z",450,180).
entity("beyond","car"). dimension("beyond",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-3),true,60) :- view(W).
was(world,on_lane("z",-3),true,60). was(world,sensed_since("z"),3000,60).
was(world,on_lane("beyond",-3),true,60). was(world,sensed_since("beyond"),3000,60).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),5900,60). was(driver,last_fixation("a"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-3,4000,-800,2500,60). fixation("a",0,60).
sensed("z",-3,30000,-800,2500,60). fixation("z",0,60).
sensed("beyond",-3,36000,-800,2500,60). fixation("beyond",0,60).
predicted("a",-3,4000,-800,2500,60).
row_first(-2,r("ego",sensed),60).
row_first(-3,r("a",predicted),60). row_next(-3,r("a",predicted),r("a",sensed),60).
row_next(-3,r("a",sensed),r("z",sensed),60). row_next(-3,r("z",sensed),r("beyond",sensed),60).
% must: because(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,60)
% must: detail(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,vehicle,"z",60)
% must_not: detail(impossible_lane_change,change_lane(-2,-3,ahead("a")),location_taken,vehicle,"beyond",60)
