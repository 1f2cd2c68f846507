% missed_lane_change -> vehicle_elsewhere: the driver believes a vehicle that bounds the
% world's free location on another lane. Frame 60 at t = 6000 ms, after the take-over
% (curr_task(change_lane) in both views); the ego car is on -2 at station 10000,
% 25 m/s; the left lane is -1.
% "a" on -1 at 4000 is fixated in the last frame. "b" was last fixated at 3000 ms on the
% ego lane and moved left to -1 at 4500 ms (carried last_lane_change(b) =
% lc(-2,-1,4500)); it is at 20000, the driver believes it still on -2 there.
% Projection: reach 16150..18400; clearance to a car at 2500 cm/s 3165 (see
% vehicle_elsewhere.lp); a is projected to 11500, b to 27500.
% - The world has gap(a,b): at least max(11500 + 3165, 16150) = 16150, at most
%   min(27500 - 3165, 18400) = 18400, possible. In the driver's view b, a vehicle that
%   bounds it, is on -2: missed_lane_change, cause vehicle_elsewhere with vehicle = "b"
%   and lane = -1, where b really is (the world's lane: the message tells the driver
%   where it is now, not where they believe it).
% - The driver believes ahead(a) (a the frontmost on -1): 16150..18400, possible. In
%   the world b is ahead of a on -1: impossible_lane_change, cause location_taken with
%   vehicle = "b" (a world cause: no believed detail).
% - b: changed_lane_unseen from -2 to -1 at ms(4500), last_fixation = ms(3000); rear
%   bumper 19775 >= the ego's front 10240: ahead, side left.
% The lane changes are from -2 to -1: direction left.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("b","car"). dimension("b",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-1),true,60) :- view(W).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),5900,60). was(driver,last_fixation("a"),5900,60).
was(world,on_lane("b",-1),true,60). was(world,last_lane_change("b"),lc(-2,-1,4500),60).
was(driver,on_lane("b",-2),true,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),3000,60). was(driver,last_fixation("b"),3000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-1,4000,-160,2500,60). fixation("a",0,60).
sensed("b",-1,20000,-160,2500,60). fixation("b",0,60).
predicted("a",-1,4000,-160,2500,60). predicted("b",-2,20000,-480,2500,60).
row_first(-1,r("a",predicted),60). row_next(-1,r("a",predicted),r("a",sensed),60).
row_next(-1,r("a",sensed),r("b",sensed),60).
row_first(-2,r("ego",sensed),60). row_next(-2,r("ego",sensed),r("b",predicted),60).
% must: possible(world,change_lane("ego",-2,-1,gap("a","b")),60)
% must: possible(driver,change_lane("ego",-2,-1,ahead("a")),60)
% must: because(missed_lane_change,change_lane(-2,-1,gap("a","b")),vehicle_elsewhere,60)
% must: because(impossible_lane_change,change_lane(-2,-1,ahead("a")),location_taken,60)
% must: because(wrong_lane,"b",changed_lane_unseen,60)
% exact: because/4
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),vehicle_elsewhere,vehicle,"b",60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),vehicle_elsewhere,lane,-1,60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),vehicle_elsewhere,from_lane,-2,60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),vehicle_elsewhere,to_lane,-1,60)
% must: detail(missed_lane_change,change_lane(-2,-1,gap("a","b")),vehicle_elsewhere,direction,left,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),location_taken,vehicle,"b",60)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),location_taken,from_lane,-2,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),location_taken,to_lane,-1,60)
% must: detail(impossible_lane_change,change_lane(-2,-1,ahead("a")),location_taken,direction,left,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,from,-2,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,to,-1,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,t,ms(4500),60)
% must: detail(wrong_lane,"b",changed_lane_unseen,last_fixation,ms(3000),60)
% must: detail(wrong_lane,"b",changed_lane_unseen,type,"car",60)
% must: detail(wrong_lane,"b",changed_lane_unseen,side,left,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,position,ahead,60)
% exact: detail/6
