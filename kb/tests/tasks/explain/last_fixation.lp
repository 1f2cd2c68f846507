% The driver fluent last_fixation(E): set to the clock when the driver perceives E,
% carried (was/4), kept when E is forgotten (unlike last_sensed), ended when E is out
% of scope (neither sensed nor remembered). Three frames of one drive; the automation
% drives; the ego car is on -2, "v" ahead on the left lane -1.
% - Frame 20 (t = 2000 ms): the driver fixates v (900000 ppm > 50 %, 300 ms >=
%   fixation_min_ms = 0): sense(v), last_fixation(v) = 2000 (and last_sensed(v) = 2000).
% - Frame 101 (10100 ms): not looked at since: 10100 - 2000 = 8100 > retention_ms =
%   8000, v is forgotten (known and last_sensed end) but last_fixation(v) stays 2000.
% - Frame 102 (10200 ms): v has left the sensors' range; the driver had forgotten it:
%   out_of_scope(v) ends last_fixation(v) (and perceived(v)).
now(20). step(19,20). clock(20,2000). clock(19,1900).
now(101). step(100,101). clock(101,10100). clock(100,10000).
now(102). step(101,102). clock(102,10200).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("v","car"). dimension("v",450,180).
automation_state(true,T) :- now(T). takeover_request(false,T) :- now(T). audio(false,T) :- now(T).
was(W,automation,true,T) :- view(W), now(T).
was(W,takeover_request,false,T) :- view(W), now(T).
was(W,on_lane("ego",-2),true,T) :- view(W), now(T).
% frame 20
was(world,on_lane("v",-1),true,20).
sensed("ego",-2,10000,-480,2500,20). sensed("v",-1,14000,-160,2500,20).
fixation("v",900000,20). fixation_time("v",300,20).
row_first(-2,r("ego",sensed),20). row_first(-1,r("v",sensed),20).
% frame 101
was(W,on_lane("v",-1),true,101) :- view(W).
was(driver,known("v"),true,101). was(driver,perceived("v"),true,101).
was(driver,last_sensed("v"),2000,101). was(driver,last_fixation("v"),2000,101).
sensed("ego",-2,30000,-480,2500,101). sensed("v",-1,34000,-160,2500,101). fixation("v",0,101).
predicted("v",-1,34000,-160,2500,101).
row_first(-2,r("ego",sensed),101). row_first(-1,r("v",sensed),101). row_next(-1,r("v",sensed),r("v",predicted),101).
% frame 102
was(world,on_lane("v",-1),true,102).
was(driver,perceived("v"),true,102). was(driver,last_fixation("v"),2000,102).
sensed("ego",-2,30250,-480,2500,102).
row_first(-2,r("ego",sensed),102).
% must: occurs_at(driver,sense("v"),20)
% must: holds_at(driver,last_fixation("v"),2000,20)
% must: value_unit(last_fixation,ms,20)
% must: occurs_at(driver,forget("v"),101)
% must: holds_at(driver,last_fixation("v"),2000,101)
% must_not: holds_at(driver,last_sensed("v"),_,101)
% must: occurs_at(driver,out_of_scope("v"),102)
% must_not: holds_at(driver,last_fixation("v"),_,102)
% must_not: holds_at(world,last_fixation(_),_,_)
