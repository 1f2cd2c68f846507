% After the take-over the ego car moves from the closing lane -3 into the gap between "a"
% (behind it on -2) and "b" (ahead of it): its location is gap("a","b") and nothing else --
% not behind("b") nor ahead("a") (it has neighbours on both sides) nor empty(-2). The driver
% remembers "a" and "b" on -2 (predicted rows), so the driver view sees the same lane change.
% It is the ego's lane change (ego_lane_change/5, in both views) and it completes the
% lane-change task. "a" and "b" were already on their lanes, so nothing appears: the lane
% changes are the only events.
now(3). step(2,3). clock(2,2900). clock(3,3000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180).
sensed("ego",-2,10000,-480,2500,3).
sensed("a",-2,5000,-480,2500,3). sensed("b",-2,15000,-480,2500,3).
predicted("a",-2,5010,-480,2500,3). predicted("b",-2,14990,-480,2500,3).
fixation("a",0,3). fixation_time("a",0,3). fixation("b",0,3). fixation_time("b",0,3).
row_first(-2,r("a",sensed),3). row_next(-2,r("a",sensed),r("a",predicted),3).
row_next(-2,r("a",predicted),r("ego",sensed),3). row_next(-2,r("ego",sensed),r("b",predicted),3).
row_next(-2,r("b",predicted),r("b",sensed),3).
automation_state(false,3). takeover_request(false,3). audio(false,3). time_until_odd_boundary(0,3).
was(world,automation,false,3). was(world,takeover_request,false,3). was(world,audio_signal,false,3).
was(driver,automation,false,3). was(driver,takeover_request,false,3). was(driver,audio_signal,false,3).
was(world,curr_task(change_lane),true,3). was(driver,curr_task(change_lane),true,3).
was(world,on_lane("ego",-3),true,3). was(world,on_lane("a",-2),true,3). was(world,on_lane("b",-2),true,3).
was(driver,on_lane("ego",-3),true,3). was(driver,on_lane("a",-2),true,3). was(driver,on_lane("b",-2),true,3).
was(driver,known("a"),true,3). was(driver,perceived("a"),true,3). was(driver,last_sensed("a"),1000,3).
was(driver,known("b"),true,3). was(driver,perceived("b"),true,3). was(driver,last_sensed("b"),1000,3).
% exact: occurs_at/3
% must: occurs_at(world,change_lane("ego",-3,-2,gap("a","b")),3)
% must: occurs_at(driver,change_lane("ego",-3,-2,gap("a","b")),3)
% exact: ego_lane_change/5
% must: ego_lane_change(world,-3,-2,gap("a","b"),3)
% must: ego_lane_change(driver,-3,-2,gap("a","b"),3)
% must: holds_at(world,on_lane("ego",-2),true,3)
% must_not: holds_at(_,curr_task(change_lane),_,3)
