% A car the driver last saw ahead on the left lane slowed down and crossed over to the
% right lane, behind the ego car (e.g. for an exit): four lane changes diverge, each
% explained by where that car really is. Frame 70 at t = 7000 ms, after the take-over
% (curr_task(change_lane) in both views); the ego car is on -2 at station 20000,
% 25 m/s, between -1 (left) and -3 (right).
% "v" was last fixated at 2000 ms on -1 at 9500, 2500 cm/s: believed now at 9500 +
% 2500 x 5 = 22000 on -1. It braked at 320 cm/s^2 for those 5 s: 2500 - 1600 = 900
% cm/s, 2500 x 5 - 320 x 5^2 / 2 = 8500 travelled, at 18000; it changed to -2 at
% 4000 ms and to -3 at 5500 ms (carried last_lane_change(v) = lc(-2,-3,5500)). The
% driver has never perceived a vehicle on -3 (only last_look(-1) = 2000).
% Projection: the ego car at 20000 + 7500 = 27500 at constant speed, reach
% 26150..28400 (- 1350 braking at 300 cm/s^2, + 900 accelerating at 200 cm/s^2). v is
% projected to 22000 + 7500 = 29500 in the driver's view, 18000 + 900 x 3 = 20700 in
% the world.
% - Driver: behind(v) on -1, at least 26150, at most min(29500 - (225 + 240 + 200 +
%   2500), 28400) = 26335: possible. In the world v, which bounds it, is on -3:
%   impossible_lane_change, cause vehicle_elsewhere, vehicle = "v", lane = -3.
% - World: -1 is empty, 26150..28400: possible. In the driver's view v is on it:
%   missed_lane_change, cause location_taken, vehicle = "v", believed = stale.
% - World: ahead(v) on -3, at least max(20700 + 665 + 900, 26150) = 26150, at most
%   28400: possible (behind(v) is out of reach there: 20700 is behind 26150). In the
%   driver's view v is on -1: missed_lane_change, cause vehicle_elsewhere, vehicle =
%   "v", lane = -3 (where v really is: the world's lane).
% - Driver: -3 believed empty, 26150..28400, possible; v is on it in the world:
%   impossible_lane_change (unchecked), causes lane_never_checked (no last_look(-3))
%   and location_taken, vehicle = "v".
% - v: changed_lane_unseen from -2 to -3 at ms(5500), last_fixation = ms(2000); front
%   bumper 18225 <= the ego's rear 19760: behind, side right.
% The changes to -1 are to the left, those to -3 to the right.
now(70). step(69,70). clock(70,7000). clock(69,6900).
lane(-1). lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("v","car"). dimension("v",450,180).
automation_state(false,70). takeover_request(true,70). audio(false,70).
was(W,automation,false,70) :- view(W).
was(W,takeover_request,true,70) :- view(W).
was(W,curr_task(change_lane),true,70) :- view(W).
was(W,on_lane("ego",-2),true,70) :- view(W).
was(world,on_lane("v",-3),true,70). was(world,last_lane_change("v"),lc(-2,-3,5500),70).
was(driver,on_lane("v",-1),true,70).
was(driver,known("v"),true,70). was(driver,perceived("v"),true,70).
was(driver,last_sensed("v"),2000,70). was(driver,last_fixation("v"),2000,70).
was(driver,last_look(-1),2000,70).
sensed("ego",-2,20000,-480,2500,70).
sensed("v",-3,18000,-800,900,70). fixation("v",0,70).
predicted("v",-1,22000,-160,2500,70).
row_first(-1,r("v",predicted),70). row_first(-2,r("ego",sensed),70). row_first(-3,r("v",sensed),70).
% must: possible(driver,change_lane("ego",-2,-1,behind("v")),70)
% must: possible(world,change_lane("ego",-2,-1,empty(-1)),70)
% must: possible(world,change_lane("ego",-2,-3,ahead("v")),70)
% must: possible(driver,change_lane("ego",-2,-3,empty(-3)),70)
% must: because(impossible_lane_change,change_lane(-2,-1,behind("v")),vehicle_elsewhere,70)
% must: because(missed_lane_change,change_lane(-2,-1,empty(-1)),location_taken,70)
% must: because(missed_lane_change,change_lane(-2,-3,ahead("v")),vehicle_elsewhere,70)
% must: because(impossible_lane_change,change_lane(-2,-3,empty(-3)),lane_never_checked,70)
% must: because(impossible_lane_change,change_lane(-2,-3,empty(-3)),location_taken,70)
% must: because(wrong_lane,"v",changed_lane_unseen,70)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("v")),vehicle_elsewhere,vehicle,"v",70)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("v")),vehicle_elsewhere,lane,-3,70)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("v")),vehicle_elsewhere,from_lane,-2,70)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("v")),vehicle_elsewhere,to_lane,-1,70)
% must: detail(impossible_lane_change,change_lane(-2,-1,behind("v")),vehicle_elsewhere,direction,left,70)
% must: detail(missed_lane_change,change_lane(-2,-1,empty(-1)),location_taken,vehicle,"v",70)
% must: detail(missed_lane_change,change_lane(-2,-1,empty(-1)),location_taken,believed,stale,70)
% must: detail(missed_lane_change,change_lane(-2,-1,empty(-1)),location_taken,from_lane,-2,70)
% must: detail(missed_lane_change,change_lane(-2,-1,empty(-1)),location_taken,to_lane,-1,70)
% must: detail(missed_lane_change,change_lane(-2,-1,empty(-1)),location_taken,direction,left,70)
% must: detail(missed_lane_change,change_lane(-2,-3,ahead("v")),vehicle_elsewhere,vehicle,"v",70)
% must: detail(missed_lane_change,change_lane(-2,-3,ahead("v")),vehicle_elsewhere,lane,-3,70)
% must: detail(missed_lane_change,change_lane(-2,-3,ahead("v")),vehicle_elsewhere,from_lane,-2,70)
% must: detail(missed_lane_change,change_lane(-2,-3,ahead("v")),vehicle_elsewhere,to_lane,-3,70)
% must: detail(missed_lane_change,change_lane(-2,-3,ahead("v")),vehicle_elsewhere,direction,right,70)
% must: detail(impossible_lane_change,change_lane(-2,-3,empty(-3)),lane_never_checked,from_lane,-2,70)
% must: detail(impossible_lane_change,change_lane(-2,-3,empty(-3)),lane_never_checked,to_lane,-3,70)
% must: detail(impossible_lane_change,change_lane(-2,-3,empty(-3)),lane_never_checked,direction,right,70)
% must: detail(impossible_lane_change,change_lane(-2,-3,empty(-3)),location_taken,vehicle,"v",70)
% must: detail(impossible_lane_change,change_lane(-2,-3,empty(-3)),location_taken,from_lane,-2,70)
% must: detail(impossible_lane_change,change_lane(-2,-3,empty(-3)),location_taken,to_lane,-3,70)
% must: detail(impossible_lane_change,change_lane(-2,-3,empty(-3)),location_taken,direction,right,70)
% must: detail(wrong_lane,"v",changed_lane_unseen,from,-2,70)
% must: detail(wrong_lane,"v",changed_lane_unseen,to,-3,70)
% must: detail(wrong_lane,"v",changed_lane_unseen,t,ms(5500),70)
% must: detail(wrong_lane,"v",changed_lane_unseen,last_fixation,ms(2000),70)
% must: detail(wrong_lane,"v",changed_lane_unseen,type,"car",70)
% must: detail(wrong_lane,"v",changed_lane_unseen,side,right,70)
% must: detail(wrong_lane,"v",changed_lane_unseen,position,behind,70)
% exact: detail/6
