% phantom_gap -> unseen_vehicle_in_gap: the driver believes a gap that a vehicle never
% seen drives in. Frame 50 at t = 5000 ms; the automation drives, no take-over request;
% the ego car is on -2 at station 10000, 25 m/s.
% On the left lane -1 the driver knows "a" (4000) and "b" (18000), both fixated in the
% last frame, and believes the gap between them (front of a 4225 < rear of b 17775).
% "c" drives in it at 10000, alongside the ego car, and has never been fixated (no
% perceived fluent): in the world a's next is c, not b. The phantom gap(a,b) is next to
% a relevant vehicle: cause unseen_vehicle_in_gap, vehicle = "c". c itself is an
% unperceived vehicle, sensed since it appeared at 1000 ms: since = ms(1000),
% in_range_for = 5000 - 1000 = ms(4000); rear bumper 9775 < the ego's front 10240 and
% front bumper 10225 > its rear 9760: overlapping (beside), side left.
now(50). step(49,50). clock(50,5000). clock(49,4900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("b","car"). dimension("b",450,180).
entity("c","car"). dimension("c",450,180).
automation_state(true,50). takeover_request(false,50). audio(false,50).
was(W,automation,true,50) :- view(W).
was(W,takeover_request,false,50) :- view(W).
was(W,on_lane("ego",-2),true,50) :- view(W).
was(W,on_lane("a",-1),true,50) :- view(W).
was(W,on_lane("b",-1),true,50) :- view(W).
was(world,on_lane("c",-1),true,50). was(world,sensed_since("c"),1000,50).
was(driver,known("a"),true,50). was(driver,perceived("a"),true,50).
was(driver,last_sensed("a"),4900,50). was(driver,last_fixation("a"),4900,50).
was(driver,known("b"),true,50). was(driver,perceived("b"),true,50).
was(driver,last_sensed("b"),4900,50). was(driver,last_fixation("b"),4900,50).
sensed("ego",-2,10000,-480,2500,50).
sensed("a",-1,4000,-160,2500,50). fixation("a",0,50).
sensed("c",-1,10000,-160,2500,50). fixation("c",0,50).
sensed("b",-1,18000,-160,2500,50). fixation("b",0,50).
predicted("a",-1,4000,-160,2500,50). predicted("b",-1,18000,-160,2500,50).
row_first(-1,r("a",predicted),50). row_next(-1,r("a",predicted),r("a",sensed),50).
row_next(-1,r("a",sensed),r("c",sensed),50). row_next(-1,r("c",sensed),r("b",predicted),50).
row_next(-1,r("b",predicted),r("b",sensed),50).
row_first(-2,r("ego",sensed),50).
% must: divergence(phantom_gap,gap("a","b"),_,50)
% must: because(phantom_gap,gap("a","b"),unseen_vehicle_in_gap,50)
% must: because(unperceived_vehicle,"c",never_fixated,50)
% exact: because/4
% must: detail(phantom_gap,gap("a","b"),unseen_vehicle_in_gap,vehicle,"c",50)
% must: detail(unperceived_vehicle,"c",never_fixated,since,ms(1000),50)
% must: detail(unperceived_vehicle,"c",never_fixated,in_range_for,ms(4000),50)
% must: detail(unperceived_vehicle,"c",never_fixated,type,"car",50)
% must: detail(unperceived_vehicle,"c",never_fixated,side,left,50)
% must: detail(unperceived_vehicle,"c",never_fixated,position,overlapping,50)
% exact: detail/6
