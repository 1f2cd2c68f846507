% A vehicle the driver remembers has left the road: three causes at once.
% Frame 60 at t = 6000 ms, after the take-over: the driver drives and is to change
% lanes (curr_task(change_lane) in both views). The ego car is on -2 at station 10000,
% 25 m/s; the road has the lanes -2 and -3 (-3 on its right).
% On -3 the driver knows "p" (last fixated at 3000 ms, believed at 7000) and "q"
% (24000, fixated in the last frame). p has taken an exit: the sensors no longer see it
% (its leave ended world's on_lane); the driver still remembers it (6000 - 3000 =
% 3000 <= retention_ms = 8000).
% The projection (lc_horizon_ms = 3000, lc_headway_ms = 1000, lc_standstill_cm = 200,
% lc_max_accel = 200, lc_max_decel = 300): the ego car is at 10000 + 2500 x 3 = 17500
% at constant speed; braking it travels 2500 x 3 - 300 x 3^2 / 2 = 6150 (16150),
% accelerating 900 more (18400): reach 16150..18400. Clearance to a lead: 225 + 240 +
% 200 + 2500 x 1 = 3165; to a lag at 2500 cm/s: 3165 too. q is projected to 31500, p
% (believed) to 14500.
% - The driver believes gap(p,q) possible: the lag p needs the ego at >= 14500 + 3165 =
%   17665, within reach, q allows up to 31500 - 3165 = 28335. In the world p is gone,
%   so the location is not there: impossible_lane_change, cause vehicle_absent with
%   vehicle = "p".
% - The world has behind(q) (q is the rearmost on -3): at most 28335, at least 16150,
%   possible. In the driver's view p is behind q, so there is no free space behind q:
%   missed_lane_change, cause location_taken with vehicle = "p", believed = phantom (p
%   is not in the world at all).
% - The phantom gap(p,q) (q is relevant): no vehicle is between them in the world and
%   none of them is on another lane (p is on none): not_adjacent.
% Every lane change here is from -2 to -3: from_lane -2, to_lane -3, direction right.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("p","car"). dimension("p",450,180).
entity("q","car"). dimension("q",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("q",-3),true,60) :- view(W).
was(driver,known("q"),true,60). was(driver,perceived("q"),true,60).
was(driver,last_sensed("q"),5900,60). was(driver,last_fixation("q"),5900,60).
was(driver,on_lane("p",-3),true,60).
was(driver,known("p"),true,60). was(driver,perceived("p"),true,60).
was(driver,last_sensed("p"),3000,60). was(driver,last_fixation("p"),3000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("q",-3,24000,-800,2500,60). fixation("q",0,60).
predicted("p",-3,7000,-800,2500,60). predicted("q",-3,24000,-800,2500,60).
row_first(-2,r("ego",sensed),60).
row_first(-3,r("p",predicted),60). row_next(-3,r("p",predicted),r("q",predicted),60).
row_next(-3,r("q",predicted),r("q",sensed),60).
% must: possible(driver,change_lane("ego",-2,-3,gap("p","q")),60)
% must: possible(world,change_lane("ego",-2,-3,behind("q")),60)
% must: because(impossible_lane_change,change_lane(-2,-3,gap("p","q")),vehicle_absent,60)
% must: because(missed_lane_change,change_lane(-2,-3,behind("q")),location_taken,60)
% must: because(phantom_gap,gap("p","q"),not_adjacent,60)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-3,gap("p","q")),vehicle_absent,vehicle,"p",60)
% must: detail(impossible_lane_change,change_lane(-2,-3,gap("p","q")),vehicle_absent,from_lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-3,gap("p","q")),vehicle_absent,to_lane,-3,60)
% must: detail(impossible_lane_change,change_lane(-2,-3,gap("p","q")),vehicle_absent,direction,right,60)
% must: detail(missed_lane_change,change_lane(-2,-3,behind("q")),location_taken,vehicle,"p",60)
% must: detail(missed_lane_change,change_lane(-2,-3,behind("q")),location_taken,believed,phantom,60)
% must: detail(missed_lane_change,change_lane(-2,-3,behind("q")),location_taken,from_lane,-2,60)
% must: detail(missed_lane_change,change_lane(-2,-3,behind("q")),location_taken,to_lane,-3,60)
% must: detail(missed_lane_change,change_lane(-2,-3,behind("q")),location_taken,direction,right,60)
% exact: detail/6
