% The world fluent sensed_since(E): set to the clock when E appears, carried from frame
% to frame (was/4), ended when E leaves. Four consecutive frames of one drive (100 ms
% apart), each with the facts the host feeds for it; the automation drives throughout.
% - Frame 10 (t = 1000 ms) is the first: the ego car and "v" (left lane -1) appear:
%   sensed_since = 1000 for both.
% - Frame 11 (1100 ms): both carried (was(world,sensed_since(..),1000,11)), no event:
%   still 1000.
% - Frame 12 (1200 ms): v is no longer sensed: leave(v) ends sensed_since(v) (the ego
%   car's stays 1000).
% - Frame 13 (1300 ms): v is sensed again, on no carried lane: appear(v) sets
%   sensed_since(v) = 1300, the start of the new unbroken run.
now(10). clock(10,1000).
now(11). step(10,11). clock(11,1100).
now(12). step(11,12). clock(12,1200).
now(13). step(12,13). clock(13,1300).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("v","car"). dimension("v",450,180).
automation_state(true,T) :- now(T). takeover_request(false,T) :- now(T). audio(false,T) :- now(T).
was(W,automation,true,T) :- view(W), step(_,T).
was(W,takeover_request,false,T) :- view(W), step(_,T).
was(W,audio_signal,false,T) :- view(W), step(_,T).
was(W,on_lane("ego",-2),true,T) :- view(W), step(_,T).
was(world,sensed_since("ego"),1000,T) :- step(_,T).
% frame 10
sensed("ego",-2,10000,-480,2500,10). sensed("v",-1,14000,-160,2500,10). fixation("v",0,10).
row_first(-2,r("ego",sensed),10). row_first(-1,r("v",sensed),10).
% frame 11
was(world,on_lane("v",-1),true,11). was(world,sensed_since("v"),1000,11).
sensed("ego",-2,10250,-480,2500,11). sensed("v",-1,14250,-160,2500,11). fixation("v",0,11).
row_first(-2,r("ego",sensed),11). row_first(-1,r("v",sensed),11).
% frame 12
was(world,on_lane("v",-1),true,12). was(world,sensed_since("v"),1000,12).
sensed("ego",-2,10500,-480,2500,12).
row_first(-2,r("ego",sensed),12).
% frame 13
sensed("ego",-2,10750,-480,2500,13). sensed("v",-1,14750,-160,2500,13). fixation("v",0,13).
row_first(-2,r("ego",sensed),13). row_first(-1,r("v",sensed),13).
% must: occurs_at(world,appear("v"),10)
% must: value_unit(sensed_since,ms,10)
% must: holds_at(world,sensed_since("ego"),1000,10)
% must: holds_at(world,sensed_since("v"),1000,10)
% must: holds_at(world,sensed_since("v"),1000,11)
% must: holds_at(world,sensed_since("ego"),1000,12)
% must: occurs_at(world,leave("v"),12)
% must_not: holds_at(world,sensed_since("v"),_,12)
% must: occurs_at(world,appear("v"),13)
% must: holds_at(world,sensed_since("v"),1300,13)
% must: holds_at(world,sensed_since("ego"),1000,13)
% must_not: holds_at(world,sensed_since("v"),1300,11)
% must_not: holds_at(world,sensed_since("v"),1000,13)
% must_not: holds_at(driver,sensed_since(_),_,_)
