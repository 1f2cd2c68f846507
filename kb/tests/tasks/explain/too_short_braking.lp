% impossible_lane_change -> too_short, bounded below by braking: the vehicle ahead of
% the gap is slower than the driver thinks, the faster vehicle behind is far back.
% Frame 100 at t = 10000 ms, after the take-over (curr_task(change_lane) in both
% views); the ego car is on -2 at station 10000, 25 m/s; the left lane is -1.
% "a" on -1 at 2000, 30 m/s, is fixated now (the same in both views). "b" on -1 was
% last fixated at 8000 ms at 7400 and 2500 cm/s: believed at 7400 + 5000 = 12400, at
% 2500. It braked at 200 cm/s^2: 2100 cm/s, 2500 x 2 - 200 x 2^2 / 2 = 4600
% travelled, at 12000 (400 cm off: no position error).
% Projection: reach 16150..18400; a is projected to 2000 + 3000 x 3 = 11000, lag
% bound 11000 + 225 + 240 + 200 + 3000 = 14665 in both views; the lead bound of b is
% its projection - 3165.
% - Driver: b projected to 12400 + 7500 = 19900, lead bound 16735: at least
%   max(14665, 16150) = 16150, at most min(16735, 18400) = 16735: possible.
% - World: b projected to 12000 + 2100 x 3 = 18300 (not behind the reach: a
%   candidate), lead bound 15135. The tightest lower bound is 16150 (braking: the ego
%   cannot fall back further), the tightest upper 15135 (lead(b)):
%   impossible_lane_change, cause too_short with short_by = 16150 - 15135 = cm(1015),
%   lower_bound_by = braking, upper_bound_by = lead("b"); a is faster than the ego car
%   but does not set the bound: no closing_speed. from_lane -2, to_lane -1, direction
%   left.
now(100). step(99,100). clock(100,10000). clock(99,9900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("b","car"). dimension("b",450,180).
automation_state(false,100). takeover_request(true,100). audio(false,100).
was(W,automation,false,100) :- view(W).
was(W,takeover_request,true,100) :- view(W).
was(W,curr_task(change_lane),true,100) :- view(W).
was(W,on_lane("ego",-2),true,100) :- view(W).
was(W,on_lane("a",-1),true,100) :- view(W).
was(W,on_lane("b",-1),true,100) :- view(W).
was(driver,known("a"),true,100). was(driver,perceived("a"),true,100).
was(driver,last_sensed("a"),9900,100). was(driver,last_fixation("a"),9900,100).
was(driver,known("b"),true,100). was(driver,perceived("b"),true,100).
was(driver,last_sensed("b"),8000,100). was(driver,last_fixation("b"),8000,100).
sensed("ego",-2,10000,-480,2500,100).
sensed("a",-1,2000,-160,3000,100). fixation("a",800000,100). fixation_time("a",200,100).
sensed("b",-1,12000,-160,2100,100). fixation("b",0,100).
predicted("a",-1,2000,-160,3000,100). predicted("b",-1,12400,-160,2500,100).
row_first(-1,r("a",predicted),100). row_next(-1,r("a",predicted),r("a",sensed),100).
row_next(-1,r("a",sensed),r("b",sensed),100). row_next(-1,r("b",sensed),r("b",predicted),100).
row_first(-2,r("ego",sensed),100).
% must: possible(driver,change_lane("ego",-2,-1,gap("a","b")),100)
% must: because(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,100)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,short_by,cm(1015),100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,lower_bound_by,braking,100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,upper_bound_by,lead("b"),100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,from_lane,-2,100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,to_lane,-1,100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,direction,left,100)
% exact: detail/6
