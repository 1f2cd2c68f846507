% position_error -> drifted_unseen: the speed now is the speed at the last look, but the
% vehicle is not where the driver thinks. Frame 70 at t = 7000 ms; the automation
% drives, no take-over request; the ego car is on -2 at station 10000, 25 m/s.
% "d" (a truck on the left lane -1) was last fixated at 3000 ms at station 12000 and
% 2500 cm/s: the driver's memory puts it at 12000 + 2500 x 4 s = 22000, at 2500. Unseen,
% it slowed at 200 cm/s^2 for 2 s (to 2100) and sped up at 200 cm/s^2 for 2 s (back to
% 2500): each phase lost 200 x 2^2 / 2 = 400 cm against constant speed, so it is at
% 22000 - 800 = 21200, 800 cm off (> 500), with the same speed: drifted_unseen, with
% believed_x = cm(22000), actual_x = cm(21200), speed_then = speed_now = cms(2500),
% last_fixation = ms(3000); rear bumper 21200 - 825 = 20375 >= the ego's front 10240:
% ahead, side left.
now(70). step(69,70). clock(70,7000). clock(69,6900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("d","truck"). dimension("d",1650,255).
automation_state(true,70). takeover_request(false,70). audio(false,70).
was(W,automation,true,70) :- view(W).
was(W,takeover_request,false,70) :- view(W).
was(W,on_lane("ego",-2),true,70) :- view(W).
was(W,on_lane("d",-1),true,70) :- view(W).
was(driver,known("d"),true,70). was(driver,perceived("d"),true,70).
was(driver,last_sensed("d"),3000,70). was(driver,last_fixation("d"),3000,70).
sensed("ego",-2,10000,-480,2500,70).
sensed("d",-1,21200,-160,2500,70). fixation("d",0,70).
predicted("d",-1,22000,-160,2500,70).
row_first(-1,r("d",sensed),70). row_next(-1,r("d",sensed),r("d",predicted),70).
row_first(-2,r("ego",sensed),70).
% must: divergence(position_error,"d",_,70)
% must: because(position_error,"d",drifted_unseen,70)
% exact: because/4
% must: detail(position_error,"d",drifted_unseen,believed_x,cm(22000),70)
% must: detail(position_error,"d",drifted_unseen,actual_x,cm(21200),70)
% must: detail(position_error,"d",drifted_unseen,speed_then,cms(2500),70)
% must: detail(position_error,"d",drifted_unseen,speed_now,cms(2500),70)
% must: detail(position_error,"d",drifted_unseen,last_fixation,ms(3000),70)
% must: detail(position_error,"d",drifted_unseen,type,"truck",70)
% must: detail(position_error,"d",drifted_unseen,side,left,70)
% must: detail(position_error,"d",drifted_unseen,position,ahead,70)
% exact: detail/6
