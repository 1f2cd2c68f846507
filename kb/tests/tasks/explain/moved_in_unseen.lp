% phantom_gap -> moved_in_unseen: a vehicle the driver has seen moved into the gap after
% the driver last looked at it. Frame 60 at t = 6000 ms; the automation drives, no
% take-over request; the ego car is on -2 at station 10000, 25 m/s.
% On the left lane -1 the driver knows "a" (8000) and "b" (20000), fixated in the last
% frame, and believes the gap between them. "m" was last fixated at 3000 ms ahead on
% the ego lane -2 and then changed to -1, into that gap (the world's change_lane at
% 5000 ms, carried as last_lane_change(m) = lc(-2,-1,5000)); the driver still believes
% it on -2 at 14000. So the phantom gap(a,b) has the cause moved_in_unseen, vehicle =
% "m", t = ms(5000) (5000 > the last fixation 3000); m was perceived, and as it moved in
% unseen the gap's cause is not vehicle_in_gap. m itself is on the wrong lane:
% changed_lane_unseen from -2 to -1 at ms(5000), last_fixation = ms(3000); rear bumper
% 14000 - 225 = 13775 >= the ego's front 10240: ahead, side left.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("b","car"). dimension("b",450,180).
entity("m","car"). dimension("m",450,180).
automation_state(true,60). takeover_request(false,60). audio(false,60).
was(W,automation,true,60) :- view(W).
was(W,takeover_request,false,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-1),true,60) :- view(W).
was(W,on_lane("b",-1),true,60) :- view(W).
was(world,on_lane("m",-1),true,60). was(world,last_lane_change("m"),lc(-2,-1,5000),60).
was(driver,on_lane("m",-2),true,60).
was(driver,known("m"),true,60). was(driver,perceived("m"),true,60).
was(driver,last_sensed("m"),3000,60). was(driver,last_fixation("m"),3000,60).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),5900,60). was(driver,last_fixation("a"),5900,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),5900,60). was(driver,last_fixation("b"),5900,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-1,8000,-160,2500,60). fixation("a",0,60).
sensed("m",-1,14000,-160,2500,60). fixation("m",0,60).
sensed("b",-1,20000,-160,2500,60). fixation("b",0,60).
predicted("a",-1,8000,-160,2500,60). predicted("b",-1,20000,-160,2500,60).
predicted("m",-2,14000,-480,2500,60).
row_first(-1,r("a",predicted),60). row_next(-1,r("a",predicted),r("a",sensed),60).
row_next(-1,r("a",sensed),r("m",sensed),60). row_next(-1,r("m",sensed),r("b",predicted),60).
row_next(-1,r("b",predicted),r("b",sensed),60).
row_first(-2,r("ego",sensed),60). row_next(-2,r("ego",sensed),r("m",predicted),60).
% must: divergence(phantom_gap,gap("a","b"),_,60)
% must: because(phantom_gap,gap("a","b"),moved_in_unseen,60)
% must: because(wrong_lane,"m",changed_lane_unseen,60)
% exact: because/4
% must: detail(phantom_gap,gap("a","b"),moved_in_unseen,vehicle,"m",60)
% must: detail(phantom_gap,gap("a","b"),moved_in_unseen,t,ms(5000),60)
% must: detail(wrong_lane,"m",changed_lane_unseen,from,-2,60)
% must: detail(wrong_lane,"m",changed_lane_unseen,to,-1,60)
% must: detail(wrong_lane,"m",changed_lane_unseen,t,ms(5000),60)
% must: detail(wrong_lane,"m",changed_lane_unseen,last_fixation,ms(3000),60)
% must: detail(wrong_lane,"m",changed_lane_unseen,type,"car",60)
% must: detail(wrong_lane,"m",changed_lane_unseen,side,left,60)
% must: detail(wrong_lane,"m",changed_lane_unseen,position,ahead,60)
% exact: detail/6
