% (the no_space cause: found as a missed lane change without any cause)
% missed lane change into gap(a,b) whose cars the driver believes bumper to bumper.
% t=10000. Driver last looked at 4000: a at 0 @3500, b at 6000 @2500 (a closing in).
% Predicted now (6 s): a 21000 @3500, b 21000 @2500 -> same station: no driver gap.
% World: a braked to 2500 right after: a at 0+3500*... say a at 15500 @2500, b at 21000 @2500.
now(100). step(99,100). clock(100,10000). clock(99,9900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180). entity("b","car"). dimension("b",450,180).
automation_state(false,100). takeover_request(true,100). audio(false,100).
was(W,automation,false,100) :- view(W).
was(W,takeover_request,true,100) :- view(W).
was(W,curr_task(change_lane),true,100) :- view(W).
was(W,on_lane("ego",-2),true,100) :- view(W).
was(W,on_lane("a",-1),true,100) :- view(W).
was(W,on_lane("b",-1),true,100) :- view(W).
was(driver,known("a"),true,100). was(driver,perceived("a"),true,100).
was(driver,last_sensed("a"),4000,100). was(driver,last_fixation("a"),4000,100).
was(driver,known("b"),true,100). was(driver,perceived("b"),true,100).
was(driver,last_sensed("b"),4000,100). was(driver,last_fixation("b"),4000,100).
sensed("ego",-2,13000,-480,2500,100).
sensed("a",-1,8000,-160,2500,100). sensed("b",-1,21000,-160,2500,100).
predicted("a",-1,20900,-160,3500,100). predicted("b",-1,21000,-160,2500,100).
row_first(-1,r("a",sensed),100). row_next(-1,r("a",sensed),r("a",predicted),100).
row_next(-1,r("a",predicted),r("b",predicted),100). row_next(-1,r("b",predicted),r("b",sensed),100).
row_first(-2,r("ego",sensed),100).
% must: because(missed_lane_change,change_lane(-2,-1,gap("a","b")),no_space,100)
% must_not: because(missed_lane_change,change_lane(-2,-1,gap("a","b")),location_taken,100)
% must_not: because(missed_lane_change,change_lane(-2,-1,gap("a","b")),vehicle_elsewhere,100)
