% wrong_lane -> changed_lane_unseen: the vehicle changed lanes after the driver's last
% look at it. Frame 60 at t = 6000 ms; the automation drives, no take-over request; the
% ego car is on -2 at station 10000, 25 m/s.
% "w" was last fixated at 3000 ms on the left lane -1, then cut in ahead of the ego car
% (the world's change_lane event at 5000 ms, carried as last_lane_change(w) =
% lc(-1,-2,5000)). The driver still believes it on -1 (its predicted row stays on the
% believed lane), the sensors have it on -2: wrong_lane, and the change (5000) is after
% the last fixation (3000): changed_lane_unseen with from = -1, to = -2, t = ms(5000),
% last_fixation = ms(3000); rear bumper 15000 - 225 = 14775 >= the ego's front 10240:
% ahead, side same. It is not believed_on_other_lane as well: the lane change explains it.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("w","car"). dimension("w",450,180).
automation_state(true,60). takeover_request(false,60). audio(false,60).
was(W,automation,true,60) :- view(W).
was(W,takeover_request,false,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(world,on_lane("w",-2),true,60). was(world,last_lane_change("w"),lc(-1,-2,5000),60).
was(world,sensed_since("w"),0,60).
was(driver,on_lane("w",-1),true,60).
was(driver,known("w"),true,60). was(driver,perceived("w"),true,60).
was(driver,last_sensed("w"),3000,60). was(driver,last_fixation("w"),3000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("w",-2,15000,-480,2500,60). fixation("w",0,60).
predicted("w",-1,15000,-160,2500,60).
row_first(-1,r("w",predicted),60).
row_first(-2,r("ego",sensed),60). row_next(-2,r("ego",sensed),r("w",sensed),60).
% must: divergence(wrong_lane,"w",_,60)
% must: because(wrong_lane,"w",changed_lane_unseen,60)
% exact: because/4
% must: detail(wrong_lane,"w",changed_lane_unseen,from,-1,60)
% must: detail(wrong_lane,"w",changed_lane_unseen,to,-2,60)
% must: detail(wrong_lane,"w",changed_lane_unseen,t,ms(5000),60)
% must: detail(wrong_lane,"w",changed_lane_unseen,last_fixation,ms(3000),60)
% must: detail(wrong_lane,"w",changed_lane_unseen,type,"car",60)
% must: detail(wrong_lane,"w",changed_lane_unseen,side,same,60)
% must: detail(wrong_lane,"w",changed_lane_unseen,position,ahead,60)
% exact: detail/6
