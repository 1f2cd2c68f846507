% missed_lane_change -> too_short: the gap has opened up since the driver looked. Frame
% 100 at t = 10000 ms, after the take-over (curr_task(change_lane) in both views); the
% ego car is on -2 at station 10000, 25 m/s; the left lane is -1.
% The driver last fixated "a" and "b" on -1 at 8000 ms, both at 2500 cm/s, a at 1000
% and b at 6000: believed now at 6000 and 11000, at 2500. Since then a braked at
% 250 cm/s^2 (2000 cm/s, 2500 x 2 - 250 x 2^2 / 2 = 4500 travelled: at 5500) and b
% accelerated at 250 cm/s^2 (3000 cm/s, 5500 travelled: at 11500), each 500 cm from
% where the driver believes it (not more than position_tolerance_cm = 500: no position
% error).
% Projection: reach 16150..18400 (17500 at constant speed, - 1350 braking, + 900
% accelerating); clearance to b: 225 + 240 + 200 + 2500 (the ego's headway) = 3165; to
% a: 665 + a's speed.
% - World: a projected to 5500 + 2000 x 3 = 11500 (lag bound 11500 + 665 + 2000 =
%   14165), b to 11500 + 3000 x 3 = 20500 (lead bound 20500 - 3165 = 17335): at least
%   max(14165, 16150) = 16150, at most min(17335, 18400) = 17335: possible.
% - Driver: a projected to 13500 (lag bound 13500 + 665 + 2500 = 16665), b to 18500
%   (lead bound 15335); neither out of reach: a candidate. The tightest lower bound
%   16665 (lag(a); braking 16150) exceeds the tightest upper 15335 (lead(b);
%   accelerating 18400): missed_lane_change, cause too_short with short_by = 16665 -
%   15335 = cm(1330), lower_bound_by = lag("a"), upper_bound_by = lead("b"); a (in the
%   driver's view) is as fast as the ego car, no closing_speed; from_lane -2, to_lane
%   -1, direction left.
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
was(driver,last_sensed("b"),8000,100). was(driver,last_fixation("b"),8000,100).
sensed("ego",-2,10000,-480,2500,100).
sensed("a",-1,5500,-160,2000,100). fixation("a",0,100).
sensed("b",-1,11500,-160,3000,100). fixation("b",0,100).
predicted("a",-1,6000,-160,2500,100). predicted("b",-1,11000,-160,2500,100).
row_first(-1,r("a",sensed),100). row_next(-1,r("a",sensed),r("a",predicted),100).
row_next(-1,r("a",predicted),r("b",predicted),100). row_next(-1,r("b",predicted),r("b",sensed),100).
row_first(-2,r("ego",sensed),100).
% must: possible(world,change_lane("ego",-2,-1,gap("a","b")),100)
% must: candidate(driver,change_lane("ego",-2,-1,gap("a","b")),100)
% must: because(missed_lane_change,change_lane(-2,-1,gap("a","b")),too_short,100)
% exact: because/4
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),too_short,short_by,cm(1330),100)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),too_short,lower_bound_by,lag("a"),100)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),too_short,upper_bound_by,lead("b"),100)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),too_short,from_lane,-2,100)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),too_short,to_lane,-1,100)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),too_short,direction,left,100)
% exact: detail/6
