% 4 s before the lane end a missed lane change outranks an unseen car six places ahead
% on the ego lane. The ego (front bumper at 10240, 25 m/s) has 100 m to the end of
% lane -2: time left 4000 ms, urgency 80 x 6000 / 10000 = 48, priority 30 + 48 = 78.
% Six cars ahead on the ego lane, never looked at: unperceived_vehicle 60 + 10 (ego lane)
% + 11 - N for the N-th in line: 80, 79, 78, 77, 76, 75; the sixth (75) ranks below the
% lane change. The target lane -1 is empty: the lane change is possible in the world.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane_end(-2,20240).
ego("ego"). dimension("ego",480,190).
dimension("a1",450,180). dimension("a2",450,180). dimension("a3",450,180).
dimension("a4",450,180). dimension("a5",450,180). dimension("a6",450,180).
automation_state(true,1). takeover_request(true,1). audio(false,1).
was(W,automation,true,1) :- view(W).
was(world,takeover_request,true,1). was(world,curr_task(build_sit_aware),true,1).
was(driver,takeover_request,false,1).
sensed("ego",-2,10000,-480,2500,1).
sensed("a1",-2,11000,-480,2500,1). sensed("a2",-2,12000,-480,2500,1). sensed("a3",-2,13000,-480,2500,1).
sensed("a4",-2,14000,-480,2500,1). sensed("a5",-2,15000,-480,2500,1). sensed("a6",-2,16000,-480,2500,1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("a1",sensed),1).
row_next(-2,r("a1",sensed),r("a2",sensed),1). row_next(-2,r("a2",sensed),r("a3",sensed),1).
row_next(-2,r("a3",sensed),r("a4",sensed),1). row_next(-2,r("a4",sensed),r("a5",sensed),1).
row_next(-2,r("a5",sensed),r("a6",sensed),1).
% must: urgency(48,1)
% must: divergence(missed_lane_change,change_lane(-2,-1,empty(-1)),78,1)
% must: divergence(unperceived_vehicle,"a1",80,1)
% must: divergence(unperceived_vehicle,"a6",75,1)
