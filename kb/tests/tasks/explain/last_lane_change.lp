% The world fluent last_lane_change(E) = lc(From,To,Ms): set by E's change_lane event
% (the clock of its frame), carried (was/4), replaced by the next lane change, ended
% when E leaves. Four consecutive frames of one drive (100 ms apart); the automation
% drives throughout; the ego car is on -2.
% - Frame 50 (t = 5000 ms): "v", carried on -1, is sensed on -2 ahead of the ego car:
%   change_lane(v,-1,-2,ahead("ego")), last_lane_change(v) = lc(-1,-2,5000). The
%   driver looks at v and sees the change too, but last_lane_change is a world fluent.
% - Frame 51 (5100 ms): carried, no event: still lc(-1,-2,5000).
% - Frame 52 (5200 ms): v moves back to -1: lc(-2,-1,5200) replaces the old value.
% - Frame 53 (5300 ms): v is no longer sensed: leave(v) ends last_lane_change(v).
now(50). step(49,50). clock(50,5000). clock(49,4900).
now(51). step(50,51). clock(51,5100).
now(52). step(51,52). clock(52,5200).
now(53). step(52,53). clock(53,5300).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("v","car"). dimension("v",450,180).
automation_state(true,T) :- now(T). takeover_request(false,T) :- now(T). audio(false,T) :- now(T).
was(W,automation,true,T) :- view(W), now(T).
was(W,takeover_request,false,T) :- view(W), now(T).
was(W,on_lane("ego",-2),true,T) :- view(W), now(T).
% frame 50: the driver fixates v as it changes lanes
was(W,on_lane("v",-1),true,50) :- view(W).
was(driver,known("v"),true,50). was(driver,perceived("v"),true,50). was(driver,last_sensed("v"),4900,50).
sensed("ego",-2,10000,-480,2500,50). sensed("v",-2,14000,-480,2500,50).
fixation("v",900000,50). fixation_time("v",300,50). predicted("v",-1,14000,-160,2500,50).
row_first(-2,r("ego",sensed),50). row_next(-2,r("ego",sensed),r("v",sensed),50).
row_first(-1,r("v",predicted),50).
% frame 51
was(world,on_lane("v",-2),true,51). was(world,last_lane_change("v"),lc(-1,-2,5000),51).
sensed("ego",-2,10250,-480,2500,51). sensed("v",-2,14250,-480,2500,51). fixation("v",0,51).
row_first(-2,r("ego",sensed),51). row_next(-2,r("ego",sensed),r("v",sensed),51).
% frame 52
was(world,on_lane("v",-2),true,52). was(world,last_lane_change("v"),lc(-1,-2,5000),52).
sensed("ego",-2,10500,-480,2500,52). sensed("v",-1,14500,-160,2500,52). fixation("v",0,52).
row_first(-2,r("ego",sensed),52). row_first(-1,r("v",sensed),52).
% frame 53
was(world,on_lane("v",-1),true,53). was(world,last_lane_change("v"),lc(-2,-1,5200),53).
sensed("ego",-2,10750,-480,2500,53).
row_first(-2,r("ego",sensed),53).
% must: occurs_at(world,change_lane("v",-1,-2,ahead("ego")),50)
% must: holds_at(world,last_lane_change("v"),lc(-1,-2,5000),50)
% must: occurs_at(driver,change_lane("v",-1,-2,ahead("ego")),50)
% must_not: holds_at(driver,last_lane_change(_),_,_)
% must: holds_at(world,last_lane_change("v"),lc(-1,-2,5000),51)
% must: occurs_at(world,change_lane("v",-2,-1,empty(-1)),52)
% must: holds_at(world,last_lane_change("v"),lc(-2,-1,5200),52)
% must_not: holds_at(world,last_lane_change("v"),lc(-1,-2,5000),52)
% must: occurs_at(world,leave("v"),53)
% must_not: holds_at(world,last_lane_change("v"),_,53)
% must_not: holds_at(world,last_lane_change("ego"),_,_)
