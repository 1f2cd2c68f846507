% phantom_gap -> not_adjacent when the believed gap has closed: its two vehicles are
% still next to each other in the world, with no space between them (a motorcycle that
% slowed down and now rides beside a car in the same lane). Frame 60 at t = 6000 ms;
% the automation drives, no take-over request; the ego car is on -2 at station 10000,
% 25 m/s.
% On the left lane -1 the driver knows the car "a" (14000, fixated in the last frame)
% and the motorcycle "b", last fixated at 3000 ms at 8500 and 2500 cm/s: believed now at
% 8500 + 2500 x 3 = 16000, so the driver believes the gap between them (a's front
% 14225 < b's rear 16000 - 110 = 15890). b braked at 400 cm/s^2 for those 3 s: 2500 -
% 1200 = 1300 cm/s, 2500 x 3 - 400 x 3^2 / 2 = 5700 travelled, at 14200: its rear 14090
% is behind a's front 14225, so in the world b is a's next but there is no gap. The
% phantom gap(a,b) has no vehicle in it (a's next is b itself) and neither vehicle is on
% another lane: not_adjacent ("that gap is not there any more"), not vehicle_in_gap.
% b: braked_unseen with believed_x = cm(16000), actual_x = cm(14200), speed_then =
% cms(2500), speed_now = cms(1300), last_fixation = ms(3000); rear bumper 14090 >= the
% ego's front 10240: ahead, side left.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("b","motorcycle"). dimension("b",220,80).
automation_state(true,60). takeover_request(false,60). audio(false,60).
was(W,automation,true,60) :- view(W).
was(W,takeover_request,false,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-1),true,60) :- view(W).
was(W,on_lane("b",-1),true,60) :- view(W).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),5900,60). was(driver,last_fixation("a"),5900,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),3000,60). was(driver,last_fixation("b"),3000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-1,14000,-200,2500,60). fixation("a",0,60).
sensed("b",-1,14200,-20,1300,60). fixation("b",0,60).
predicted("a",-1,14000,-200,2500,60). predicted("b",-1,16000,-160,2500,60).
row_first(-1,r("a",predicted),60). row_next(-1,r("a",predicted),r("a",sensed),60).
row_next(-1,r("a",sensed),r("b",sensed),60). row_next(-1,r("b",sensed),r("b",predicted),60).
row_first(-2,r("ego",sensed),60).
% must: gap(driver,gap("a","b"),60)
% must: next(world,"a","b",60)
% must_not: gap(world,gap("a","b"),60)
% must: because(phantom_gap,gap("a","b"),not_adjacent,60)
% must: because(position_error,"b",braked_unseen,60)
% exact: because/4
% must: detail(position_error,"b",braked_unseen,believed_x,cm(16000),60)
% must: detail(position_error,"b",braked_unseen,actual_x,cm(14200),60)
% must: detail(position_error,"b",braked_unseen,speed_then,cms(2500),60)
% must: detail(position_error,"b",braked_unseen,speed_now,cms(1300),60)
% must: detail(position_error,"b",braked_unseen,last_fixation,ms(3000),60)
% must: detail(position_error,"b",braked_unseen,type,"motorcycle",60)
% must: detail(position_error,"b",braked_unseen,side,left,60)
% must: detail(position_error,"b",braked_unseen,position,ahead,60)
% exact: detail/6
