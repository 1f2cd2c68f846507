% The driver fluent last_look(L): when the driver last perceived a vehicle on lane L
% (look_at_lane(L) at each sense(E) of a vehicle the sensors have on L), carried
% (was/4). Two frames of one drive; the automation drives; the ego car is on -2 with
% "w" 40 m ahead of it, "v" on the left lane -1.
% - Frame 30 (t = 3000 ms): the driver fixates v: look_at_lane(-1), last_look(-1) =
%   3000. Nobody on -2 is perceived (w is not fixated; the ego car is no vehicle the
%   driver looks at): no last_look(-2).
% - Frame 31 (3100 ms): last_look(-1) carried, still 3000; now the driver fixates w:
%   last_look(-2) = 3100.
now(30). step(29,30). clock(30,3000). clock(29,2900).
now(31). step(30,31). clock(31,3100).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("v","car"). dimension("v",450,180). entity("w","car"). dimension("w",450,180).
automation_state(true,T) :- now(T). takeover_request(false,T) :- now(T). audio(false,T) :- now(T).
was(W,automation,true,T) :- view(W), now(T).
was(W,takeover_request,false,T) :- view(W), now(T).
was(W,on_lane("ego",-2),true,T) :- view(W), now(T).
was(world,on_lane("v",-1),true,T) :- now(T).
was(world,on_lane("w",-2),true,T) :- now(T).
% frame 30
sensed("ego",-2,10000,-480,2500,30). sensed("w",-2,14000,-480,2500,30). sensed("v",-1,12000,-160,2500,30).
fixation("v",900000,30). fixation_time("v",300,30). fixation("w",0,30).
row_first(-2,r("ego",sensed),30). row_next(-2,r("ego",sensed),r("w",sensed),30). row_first(-1,r("v",sensed),30).
% frame 31
was(driver,on_lane("v",-1),true,31).
was(driver,known("v"),true,31). was(driver,perceived("v"),true,31).
was(driver,last_sensed("v"),3000,31). was(driver,last_fixation("v"),3000,31).
was(driver,last_look(-1),3000,31).
sensed("ego",-2,10250,-480,2500,31). sensed("w",-2,14250,-480,2500,31). sensed("v",-1,12250,-160,2500,31).
fixation("v",0,31). fixation("w",900000,31). fixation_time("w",200,31).
predicted("v",-1,12250,-160,2500,31).
row_first(-2,r("ego",sensed),31). row_next(-2,r("ego",sensed),r("w",sensed),31).
row_first(-1,r("v",sensed),31). row_next(-1,r("v",sensed),r("v",predicted),31).
% must: occurs_at(driver,look_at_lane(-1),30)
% must: holds_at(driver,last_look(-1),3000,30)
% must: value_unit(last_look,ms,30)
% must_not: occurs_at(driver,look_at_lane(-2),30)
% must_not: holds_at(driver,last_look(-2),_,30)
% must: holds_at(driver,last_look(-1),3000,31)
% must: occurs_at(driver,look_at_lane(-2),31)
% must: holds_at(driver,last_look(-2),3100,31)
% must_not: occurs_at(driver,look_at_lane(-1),31)
% must_not: holds_at(world,last_look(_),_,_)
