% (the no_space cause: found as a missed lane change without any cause)
% missed ahead(q): the driver's memory extrapolates q past the end of its lane.
% t=10000, lane -1 ends at 22000. q last seen at 6000 ms at 14000 @2500 -> predicted 24000 (front 24225 >= 22000: past the end)
% world: q braked and stands at 18000. Ego -2 at 12000 @2500: reach 18150..20400.
now(100). step(99,100). clock(100,10000). clock(99,9900).
lane(-1). lane(-2). lane_end(-1,22000).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("q","car"). dimension("q",450,180).
automation_state(false,100). takeover_request(true,100). audio(false,100).
was(W,automation,false,100) :- view(W).
was(W,takeover_request,true,100) :- view(W).
was(W,curr_task(change_lane),true,100) :- view(W).
was(W,on_lane("ego",-2),true,100) :- view(W).
was(W,on_lane("q",-1),true,100) :- view(W).
was(driver,known("q"),true,100). was(driver,perceived("q"),true,100).
was(driver,last_sensed("q"),6000,100). was(driver,last_fixation("q"),6000,100).
sensed("ego",-2,12000,-480,2500,100).
sensed("q",-1,18000,-160,0,100).
predicted("q",-1,24000,-160,2500,100).
row_first(-1,r("q",sensed),100). row_next(-1,r("q",sensed),r("q",predicted),100).
row_first(-2,r("ego",sensed),100).
% must: because(missed_lane_change,change_lane(-2,-1,ahead("q")),no_space,100)
% must_not: because(missed_lane_change,change_lane(-2,-1,ahead("q")),location_taken,100)
