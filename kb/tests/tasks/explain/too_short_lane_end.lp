% impossible_lane_change -> too_short, bounded above by the end of the target lane.
% Frame 100 at t = 10000 ms, after the take-over (curr_task(change_lane) in both
% views); the ego car is on -2 at station 10000, 25 m/s; the left lane -1 ends at
% 17800 (a construction site).
% "a" is the only car on -1. The driver last fixated it at 8000 ms at 6000 and
% 1500 cm/s: believed at 6000 + 1500 x 2 = 9000, at 1500. It accelerated at
% 250 cm/s^2: 2000 cm/s, 1500 x 2 + 250 x 2^2 / 2 = 3500 travelled, at 9500 (500 cm
% off: not more than the tolerance, no position error).
% Projection: reach 16150..18400; the lane end allows the ego's centre up to 17800 -
% 480/2 - 200 = 17360. The location is ahead(a).
% - Driver: a projected to 9000 + 1500 x 3 = 13500, lag bound 13500 + 225 + 240 + 200
%   + 1500 = 15665: at least max(15665, 16150) = 16150, at most min(17360, 18400) =
%   17360: possible.
% - World: a projected to 9500 + 2000 x 3 = 15500, lag bound 15500 + 665 + 2000 =
%   18165. The tightest lower bound is 18165 (lag(a)), the tightest upper 17360
%   (lane_end): impossible_lane_change, cause too_short with short_by = 18165 - 17360 =
%   cm(805), lower_bound_by = lag("a"), upper_bound_by = lane_end; a is slower than the
%   ego car (2000 < 2500), it does not close in: no closing_speed. from_lane -2,
%   to_lane -1, direction left.
now(100). step(99,100). clock(100,10000). clock(99,9900).
lane(-1). lane(-2). lane_end(-1,17800).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
automation_state(false,100). takeover_request(true,100). audio(false,100).
was(W,automation,false,100) :- view(W).
was(W,takeover_request,true,100) :- view(W).
was(W,curr_task(change_lane),true,100) :- view(W).
was(W,on_lane("ego",-2),true,100) :- view(W).
was(W,on_lane("a",-1),true,100) :- view(W).
was(driver,known("a"),true,100). was(driver,perceived("a"),true,100).
was(driver,last_sensed("a"),8000,100). was(driver,last_fixation("a"),8000,100).
sensed("ego",-2,10000,-480,2500,100).
sensed("a",-1,9500,-160,2000,100). fixation("a",0,100).
predicted("a",-1,9000,-160,1500,100).
row_first(-1,r("a",predicted),100). row_next(-1,r("a",predicted),r("a",sensed),100).
row_first(-2,r("ego",sensed),100).
% must: possible(driver,change_lane("ego",-2,-1,ahead("a")),100)
% must: upper_bound(world,change_lane("ego",-2,-1,ahead("a")),lane_end,17360,100)
% must: because(impossible_lane_change,change_lane(-2,-1,ahead("a")),too_short,100)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),too_short,short_by,cm(805),100)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),too_short,lower_bound_by,lag("a"),100)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),too_short,upper_bound_by,lane_end,100)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),too_short,from_lane,-2,100)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),too_short,to_lane,-1,100)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),too_short,direction,left,100)
% exact: detail/6
