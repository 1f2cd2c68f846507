% impossible_lane_change to a lane the driver last checked long ago: lane_unchecked,
% with when. Frame 120 at t = 12000 ms, after the take-over (curr_task(change_lane) in
% both views); the ego car is on -2 at station 10000, 25 m/s; the left lane is -1.
% The driver last perceived a vehicle on -1 at 3000 ms (carried last_look(-1) = 3000):
% "y", 40 m behind on -1 (6000, 25 m/s). Not fixated since, y was forgotten (12000 -
% 3000 > retention_ms = 8000), so the driver now believes -1 empty.
% Projection: reach 16150..18400; clearance to a car at 2500 cm/s 3165; y is projected
% to 13500.
% - The driver believes empty(-1) possible (16150..18400); in the world y is on -1:
%   impossible_lane_change, causes lane_unchecked with last_look = ms(3000) and
%   unchecked_for = 12000 - 3000 = ms(9000), and location_taken with vehicle = "y".
% - The world has ahead(y): at least max(13500 + 3165, 16150) = 16665, at most 18400,
%   possible (behind(y) is out of reach). The driver no longer has y in mind:
%   missed_lane_change, cause vehicle_absent, vehicle = "y".
% - y: retention_passed, last_fixation = ms(3000), forgotten_at = ms(11000); front
%   bumper 6225 <= the ego's rear 9760: behind, side left.
% The lane changes are from -2 to -1: direction left.
now(120). step(119,120). clock(120,12000). clock(119,11900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("y","car"). dimension("y",450,180).
automation_state(false,120). takeover_request(true,120). audio(false,120).
was(W,automation,false,120) :- view(W).
was(W,takeover_request,true,120) :- view(W).
was(W,curr_task(change_lane),true,120) :- view(W).
was(W,on_lane("ego",-2),true,120) :- view(W).
was(world,on_lane("y",-1),true,120).
was(driver,perceived("y"),true,120). was(driver,last_fixation("y"),3000,120).
was(driver,last_look(-1),3000,120).
sensed("ego",-2,10000,-480,2500,120).
sensed("y",-1,6000,-160,2500,120). fixation("y",0,120).
row_first(-2,r("ego",sensed),120). row_first(-1,r("y",sensed),120).
% must: possible(driver,change_lane("ego",-2,-1,empty(-1)),120)
% must: possible(world,change_lane("ego",-2,-1,ahead("y")),120)
% must: because(impossible_lane_change,change_lane(-2,-1,empty(-1)),lane_unchecked,120)
% must: because(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,120)
% must: because(missed_lane_change,change_lane(-2,-1,ahead("y")),vehicle_absent,120)
% must: because(forgotten_vehicle,"y",retention_passed,120)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),lane_unchecked,last_look,ms(3000),120)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),lane_unchecked,unchecked_for,ms(9000),120)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),lane_unchecked,from_lane,-2,120)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),lane_unchecked,to_lane,-1,120)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),lane_unchecked,direction,left,120)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,vehicle,"y",120)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,from_lane,-2,120)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,to_lane,-1,120)
% must: detail(impossible_lane_change,change_lane(-2,-1,empty(-1)),location_taken,direction,left,120)
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("y")),vehicle_absent,vehicle,"y",120)
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("y")),vehicle_absent,from_lane,-2,120)
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("y")),vehicle_absent,to_lane,-1,120)
% must: detail(missed_lane_change,change_lane(-2,-1,ahead("y")),vehicle_absent,direction,left,120)
% must: detail(forgotten_vehicle,"y",retention_passed,last_fixation,ms(3000),120)
% must: detail(forgotten_vehicle,"y",retention_passed,forgotten_at,ms(11000),120)
% must: detail(forgotten_vehicle,"y",retention_passed,type,"car",120)
% must: detail(forgotten_vehicle,"y",retention_passed,side,left,120)
% must: detail(forgotten_vehicle,"y",retention_passed,position,behind,120)
% exact: detail/6
