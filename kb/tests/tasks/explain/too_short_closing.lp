% impossible_lane_change -> too_short: the vehicle behind the gap closes in faster than
% the driver thinks. Frame 100 at t = 10000 ms, after the take-over
% (curr_task(change_lane) in both views); the ego car is on -2 at station 10000,
% 25 m/s; the left lane is -1.
% "b" on -1 at 30000 (25 m/s) is fixated in the last frame. "a" on -1 was last fixated
% at 8000 ms at 1600 and 2500 cm/s: believed at 1600 + 2500 x 2 s = 6600, at 2500. It
% accelerated at 200 cm/s^2: 2500 + 200 x 2 = 2900 cm/s, 2500 x 2 + 200 x 2^2 / 2 =
% 5400 travelled, to 7000 (400 cm off: within position_tolerance_cm = 500).
% Projection: reach 16150..18400 (17500 at constant speed, - 1350 braking at
% 300 cm/s^2, + 900 accelerating at 200 cm/s^2); b is projected to 37500, so the lead
% bound is 37500 - (225 + 240 + 200 + 2500 x 1) = 34335.
% - Driver: a projected to 6600 + 7500 = 14100, lag bound 14100 + 225 + 240 + 200 +
%   2500 = 17265; at least max(17265, 16150) = 17265, at most min(34335, 18400) = 18400:
%   possible.
% - World: a projected to 7000 + 2900 x 3 = 15700 (not ahead of the reach: a
%   candidate), lag bound 15700 + 665 + 2900 = 19265. The tightest lower bound is
%   19265 (lag(a); braking 16150), the tightest upper 18400 (accelerating; lead(b)
%   34335): impossible_lane_change, cause too_short with short_by = 19265 - 18400 =
%   cm(865), lower_bound_by = lag("a"), upper_bound_by = accelerating, and a closing in
%   at closing_speed = 2900 - 2500 = cms(400); from_lane -2, to_lane -1, direction left.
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
was(driver,last_sensed("a"),8000,100). was(driver,last_fixation("a"),8000,100).
was(driver,known("b"),true,100). was(driver,perceived("b"),true,100).
was(driver,last_sensed("b"),9900,100). was(driver,last_fixation("b"),9900,100).
sensed("ego",-2,10000,-480,2500,100).
sensed("a",-1,7000,-160,2900,100). fixation("a",0,100).
sensed("b",-1,30000,-160,2500,100). fixation("b",0,100).
predicted("a",-1,6600,-160,2500,100). predicted("b",-1,30000,-160,2500,100).
row_first(-1,r("a",predicted),100). row_next(-1,r("a",predicted),r("a",sensed),100).
row_next(-1,r("a",sensed),r("b",predicted),100). row_next(-1,r("b",predicted),r("b",sensed),100).
row_first(-2,r("ego",sensed),100).
% must: possible(driver,change_lane("ego",-2,-1,gap("a","b")),100)
% must: lower_bound(world,change_lane("ego",-2,-1,gap("a","b")),lag("a"),19265,100)
% must: because(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,100)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,short_by,cm(865),100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,lower_bound_by,lag("a"),100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,upper_bound_by,accelerating,100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,closing_speed,cms(400),100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,from_lane,-2,100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,to_lane,-1,100)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),too_short,direction,left,100)
% exact: detail/6
