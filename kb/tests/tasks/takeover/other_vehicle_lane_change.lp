% Another vehicle's lane change is not the ego's: while the driver (who has taken over) still
% has to leave the closing lane -3, "p" moves from -2 to -1 behind "q", the rearmost vehicle
% there ("p" has nothing behind it on -1, so the location is behind("q") and not empty(-1)).
% That is no ego_lane_change and does not complete the ego's lane-change task, which goes on.
% The driver has not perceived "p" or "q": the driver view sees no lane change.
now(3). step(2,3). clock(2,2900). clock(3,3000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("p",450,180). dimension("q",450,180).
sensed("ego",-3,10000,-800,2500,3).
sensed("p",-1,5000,-160,2500,3). sensed("q",-1,9000,-160,2500,3).
fixation("p",0,3). fixation_time("p",0,3). fixation("q",0,3). fixation_time("q",0,3).
row_first(-3,r("ego",sensed),3).
row_first(-1,r("p",sensed),3). row_next(-1,r("p",sensed),r("q",sensed),3).
automation_state(false,3). takeover_request(false,3). audio(false,3). time_until_odd_boundary(0,3).
was(world,automation,false,3). was(world,takeover_request,false,3). was(world,audio_signal,false,3).
was(driver,automation,false,3). was(driver,takeover_request,false,3). was(driver,audio_signal,false,3).
was(world,curr_task(change_lane),true,3). was(driver,curr_task(change_lane),true,3).
was(world,on_lane("ego",-3),true,3). was(world,on_lane("p",-2),true,3). was(world,on_lane("q",-1),true,3).
was(driver,on_lane("ego",-3),true,3).
% exact: occurs_at/3
% must: occurs_at(world,change_lane("p",-2,-1,behind("q")),3)
% exact: ego_lane_change/5
% must: holds_at(world,curr_task(change_lane),true,3)
% must: holds_at(driver,curr_task(change_lane),true,3)
