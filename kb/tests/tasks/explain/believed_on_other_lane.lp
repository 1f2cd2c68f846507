% wrong_lane -> believed_on_other_lane: believed on another lane, with no lane change in
% the record to explain it. Frame 60 at t = 6000 ms; the automation drives, no take-over
% request; the ego car is on -2 at station 10000, 25 m/s.
% "o" was last fixated at 4000 ms on the left lane -1. The sensors then lost it behind
% other traffic (its leave ended on_lane and any last_lane_change record) and found it
% again at 5500 ms on the ego lane -2 (appear: sensed_since = 5500, no change_lane
% event, as it was on no lane before). The driver still remembers it (6000 - 4000 =
% 2000 <= retention_ms = 8000) on -1: wrong_lane without a last_lane_change:
% believed_on_other_lane, believed_lane = -1, actual_lane = -2; front bumper
% 7000 + 225 = 7225 <= the ego's rear 9760: behind, side same.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("o","car"). dimension("o",450,180).
automation_state(true,60). takeover_request(false,60). audio(false,60).
was(W,automation,true,60) :- view(W).
was(W,takeover_request,false,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(world,on_lane("o",-2),true,60). was(world,sensed_since("o"),5500,60).
was(driver,on_lane("o",-1),true,60).
was(driver,known("o"),true,60). was(driver,perceived("o"),true,60).
was(driver,last_sensed("o"),4000,60). was(driver,last_fixation("o"),4000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("o",-2,7000,-480,2500,60). fixation("o",0,60).
predicted("o",-1,7000,-160,2500,60).
row_first(-1,r("o",predicted),60).
row_first(-2,r("o",sensed),60). row_next(-2,r("o",sensed),r("ego",sensed),60).
% must: divergence(wrong_lane,"o",_,60)
% must: because(wrong_lane,"o",believed_on_other_lane,60)
% exact: because/4
% must: detail(wrong_lane,"o",believed_on_other_lane,believed_lane,-1,60)
% must: detail(wrong_lane,"o",believed_on_other_lane,actual_lane,-2,60)
% must: detail(wrong_lane,"o",believed_on_other_lane,type,"car",60)
% must: detail(wrong_lane,"o",believed_on_other_lane,side,same,60)
% must: detail(wrong_lane,"o",believed_on_other_lane,position,behind,60)
% exact: detail/6
