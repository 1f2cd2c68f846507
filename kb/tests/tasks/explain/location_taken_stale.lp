% missed_lane_change -> location_taken, believed stale: the driver believes a vehicle on
% the empty target lane that has moved on to another lane. Frame 60 at t = 6000 ms,
% after the take-over (curr_task(change_lane) in both views); the ego car is on -3 at
% station 10000, 25 m/s; the lanes are -1, -2, -3 (-2 left of the ego lane).
% "s" was last fixated at 3000 ms beside the ego car on -2; it moved on to -1 at
% 4500 ms (carried last_lane_change(s) = lc(-2,-1,4500)), where it drives at 10000. The
% driver still believes it beside them on -2.
% Projection: reach 16150..18400 (17500 at constant speed); clearance to a car at
% 2500 cm/s 3165; s (believed) is projected to 17500.
% - The world has empty(-2): 16150..18400, possible. In the driver's view s is on -2,
%   whose behind(s) (at most 17500 - 3165 = 14335) and ahead(s) (at least 17500 + 3165
%   = 20665) are too short, and there is no empty(-2): missed_lane_change, cause
%   location_taken with vehicle = "s" (the first on -2 in the driver's view) and
%   believed = stale (s is still sensed, two lanes over); from_lane -3, to_lane -2,
%   direction left.
% - s is relevant where the driver believes it (beside, on a lane the ego may change
%   to): changed_lane_unseen from -2 to -1 at ms(4500), last_fixation = ms(3000);
%   overlapping (rear 9775 < 10240, front 10225 > 9760); -1 is two lanes left of the
%   ego lane (no rel_lane in the world): side far_left, lanes_over 2.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("s","car"). dimension("s",450,180).
automation_state(false,60). takeover_request(true,60). audio(false,60).
was(W,automation,false,60) :- view(W).
was(W,takeover_request,true,60) :- view(W).
was(W,curr_task(change_lane),true,60) :- view(W).
was(W,on_lane("ego",-3),true,60) :- view(W).
was(world,on_lane("s",-1),true,60). was(world,last_lane_change("s"),lc(-2,-1,4500),60).
was(driver,on_lane("s",-2),true,60).
was(driver,known("s"),true,60). was(driver,perceived("s"),true,60).
was(driver,last_sensed("s"),3000,60). was(driver,last_fixation("s"),3000,60).
sensed("ego",-3,10000,-800,2500,60).
sensed("s",-1,10000,-160,2500,60). fixation("s",0,60).
predicted("s",-2,10000,-480,2500,60).
row_first(-1,r("s",sensed),60). row_first(-2,r("s",predicted),60). row_first(-3,r("ego",sensed),60).
% must: possible(world,change_lane("ego",-3,-2,empty(-2)),60)
% must: because(missed_lane_change,change_lane(-3,-2,empty(-2)),location_taken,60)
% must: because(wrong_lane,"s",changed_lane_unseen,60)
% exact: because/4
% must: detail(missed_lane_change,change_lane(-3,-2,empty(-2)),location_taken,vehicle,"s",60)
% must: detail(missed_lane_change,change_lane(-3,-2,empty(-2)),location_taken,believed,stale,60)
% must: detail(missed_lane_change,change_lane(-3,-2,empty(-2)),location_taken,from_lane,-3,60)
% must: detail(missed_lane_change,change_lane(-3,-2,empty(-2)),location_taken,to_lane,-2,60)
% must: detail(missed_lane_change,change_lane(-3,-2,empty(-2)),location_taken,direction,left,60)
% must: detail(wrong_lane,"s",changed_lane_unseen,from,-2,60)
% must: detail(wrong_lane,"s",changed_lane_unseen,to,-1,60)
% must: detail(wrong_lane,"s",changed_lane_unseen,t,ms(4500),60)
% must: detail(wrong_lane,"s",changed_lane_unseen,last_fixation,ms(3000),60)
% must: detail(wrong_lane,"s",changed_lane_unseen,type,"car",60)
% must: detail(wrong_lane,"s",changed_lane_unseen,position,overlapping,60)
% must: detail(wrong_lane,"s",changed_lane_unseen,side,far_left,60)
% must: detail(wrong_lane,"s",changed_lane_unseen,lanes_over,2,60)
% exact: detail/6
