% position_error -> braked_unseen: believed where constant speed from the last look puts
% it, but it braked since. Frame 70 at t = 7000 ms; the automation drives, no take-over
% request; the ego car is on -2 at station 10000, 25 m/s.
% "b" (left lane -1) was last fixated at 5000 ms at station 12000 and 2500 cm/s. The
% driver's memory (constant velocity) puts it at 12000 + 2500 x 2 s = 17000 with
% 2500 cm/s; it really braked at 500 cm/s^2 for those 2 s: 2500 - 500 x 2 = 1500 cm/s,
% and it travelled 2500 x 2 - 500 x 2^2 / 2 = 4000 cm, to 16000. The believed position
% is 1000 cm off (> position_tolerance_cm = 500) on the right lane: a position error,
% and the speed now (1500) is below the speed then (2500): braked_unseen, with
% believed_x = cm(17000), actual_x = cm(16000), speed_then = cms(2500), speed_now =
% cms(1500), last_fixation = ms(5000); rear bumper 16000 - 225 = 15775 >= the ego's
% front 10240: ahead, side left.
% "k" (ego lane, ahead) is fixated now: the driver view holds its sensed row, the same
% as the world's, and there is no cause for it.
now(70). step(69,70). clock(70,7000). clock(69,6900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("b","car"). dimension("b",450,180).
entity("k","car"). dimension("k",450,180).
automation_state(true,70). takeover_request(false,70). audio(false,70).
was(W,automation,true,70) :- view(W).
was(W,takeover_request,false,70) :- view(W).
was(W,on_lane("ego",-2),true,70) :- view(W).
was(W,on_lane("b",-1),true,70) :- view(W).
was(W,on_lane("k",-2),true,70) :- view(W).
was(driver,known("b"),true,70). was(driver,perceived("b"),true,70).
was(driver,last_sensed("b"),5000,70). was(driver,last_fixation("b"),5000,70).
was(driver,known("k"),true,70). was(driver,perceived("k"),true,70).
was(driver,last_sensed("k"),6900,70). was(driver,last_fixation("k"),6900,70).
sensed("ego",-2,10000,-480,2500,70).
sensed("b",-1,16000,-160,1500,70). fixation("b",0,70).
sensed("k",-2,20000,-480,2500,70). fixation("k",900000,70). fixation_time("k",400,70).
predicted("b",-1,17000,-160,2500,70). predicted("k",-2,20000,-480,2500,70).
row_first(-1,r("b",sensed),70). row_next(-1,r("b",sensed),r("b",predicted),70).
row_first(-2,r("ego",sensed),70). row_next(-2,r("ego",sensed),r("k",predicted),70).
row_next(-2,r("k",predicted),r("k",sensed),70).
% must: divergence(position_error,"b",_,70)
% must: because(position_error,"b",braked_unseen,70)
% exact: because/4
% must: detail(position_error,"b",braked_unseen,believed_x,cm(17000),70)
% must: detail(position_error,"b",braked_unseen,actual_x,cm(16000),70)
% must: detail(position_error,"b",braked_unseen,speed_then,cms(2500),70)
% must: detail(position_error,"b",braked_unseen,speed_now,cms(1500),70)
% must: detail(position_error,"b",braked_unseen,last_fixation,ms(5000),70)
% must: detail(position_error,"b",braked_unseen,type,"car",70)
% must: detail(position_error,"b",braked_unseen,side,left,70)
% must: detail(position_error,"b",braked_unseen,position,ahead,70)
% exact: detail/6
