% location_taken names the vehicle in the location, not the rearmost of the lane: as
% location_taken_behind.lp, with one more never-fixated car "far" on -1 at 1000, 50 m
% behind x (90 m behind the ego car), the rearmost on -1. The driver believes behind(b)
% possible (b the rearmost they know); in the world x is directly behind b, so x is in
% that place, not far (which is behind x).
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("b","car"). dimension("b",450,180).
entity("x","car"). dimension("x",450,180).
entity("far","car"). dimension("far",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("b",-1),true,60) :- view(W).
was(world,on_lane("x",-1),true,60). was(world,sensed_since("x"),1500,60).
was(world,on_lane("far",-1),true,60). was(world,sensed_since("far"),1500,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),5900,60). was(driver,last_fixation("b"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("x",-1,6000,-160,2500,60). fixation("x",0,60).
sensed("far",-1,1000,-160,2500,60). fixation("far",0,60).
sensed("b",-1,16000,-160,2500,60). fixation("b",0,60).
predicted("b",-1,16000,-160,2500,60).
row_first(-1,r("far",sensed),60). row_next(-1,r("far",sensed),r("x",sensed),60). row_next(-1,r("x",sensed),r("b",predicted),60).
row_next(-1,r("b",predicted),r("b",sensed),60).
row_first(-2,r("ego",sensed),60).
% must: because(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,vehicle,"x",60)
% must_not: detail(impossible_lane_change,change_lane(-2,-1,behind("b")),location_taken,vehicle,"far",60)
