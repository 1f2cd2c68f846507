% position_error -> accelerated_unseen. Frame 60 at t = 6000 ms; the automation drives,
% no take-over request; the ego car is on -2 at station 10000, 25 m/s.
% "a" (a van on the ego lane, behind) was last fixated at 4000 ms at station 3000 and
% 2500 cm/s: the driver's memory puts it at 3000 + 2500 x 2 s = 8000, still at 2500.
% It really accelerated at 300 cm/s^2 for those 2 s: 2500 + 300 x 2 = 3100 cm/s, and
% travelled 2500 x 2 + 300 x 2^2 / 2 = 5600 cm, to 8600: 600 cm off (> 500), faster
% now than then: accelerated_unseen, with believed_x = cm(8000), actual_x = cm(8600),
% speed_then = cms(2500), speed_now = cms(3100), last_fixation = ms(4000); front bumper
% 8600 + 250 = 8850 <= the ego's rear 10000 - 240 = 9760: behind, side same.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","van"). dimension("a",500,200).
automation_state(true,60). takeover_request(false,60). audio(false,60).
was(W,automation,true,60) :- view(W).
was(W,takeover_request,false,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-2),true,60) :- view(W).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),4000,60). was(driver,last_fixation("a"),4000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-2,8600,-480,3100,60). fixation("a",0,60).
predicted("a",-2,8000,-480,2500,60).
row_first(-2,r("a",predicted),60). row_next(-2,r("a",predicted),r("a",sensed),60).
row_next(-2,r("a",sensed),r("ego",sensed),60).
% must: divergence(position_error,"a",_,60)
% must: because(position_error,"a",accelerated_unseen,60)
% exact: because/4
% must: detail(position_error,"a",accelerated_unseen,believed_x,cm(8000),60)
% must: detail(position_error,"a",accelerated_unseen,actual_x,cm(8600),60)
% must: detail(position_error,"a",accelerated_unseen,speed_then,cms(2500),60)
% must: detail(position_error,"a",accelerated_unseen,speed_now,cms(3100),60)
% must: detail(position_error,"a",accelerated_unseen,last_fixation,ms(4000),60)
% must: detail(position_error,"a",accelerated_unseen,type,"van",60)
% must: detail(position_error,"a",accelerated_unseen,side,same,60)
% must: detail(position_error,"a",accelerated_unseen,position,behind,60)
% exact: detail/6
