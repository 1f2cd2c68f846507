% location_taken on a lane believed empty names the vehicle on it nearest to the ego car,
% not the rearmost: as lane_unchecked.lp, with one more never-fixated car "far" on -1 at
% station 0, 60 m behind y (100 m behind the ego car at 10000; y is 40 m behind it).
now(120). step(119,120). clock(120,12000). clock(119,11900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("y","car"). dimension("y",450,180).
entity("far","car"). dimension("far",450,180).
automation_state(false,120). takeover_request(true,120). audio(false,120).
was(W,automation,false,120) :- view(W).
was(W,takeover_request,true,120) :- view(W).
was(W,curr_task(change_lane),true,120) :- view(W).
was(W,on_lane("ego",-2),true,120) :- view(W).
was(world,on_lane("y",-1),true,120). was(world,on_lane("far",-1),true,120).
was(driver,perceived("y"),true,120). was(driver,last_fixation("y"),3000,120).
was(driver,last_look(-1),3000,120).
sensed("ego",-2,10000,-480,2500,120).
sensed("y",-1,6000,-160,2500,120). fixation("y",0,120).
sensed("far",-1,0,-160,2500,120). fixation("far",0,120).
row_first(-2,r("ego",sensed),120). row_first(-1,r("far",sensed),120). row_next(-1,r("far",sensed),r("y",sensed),120).
% must: because(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,120)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,vehicle,"y",120)
% must_not: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,vehicle,"far",120)
