% The queries per lane beside the ego car, on both sides. After the take-over
% and the lane change the driver drives by hand on the middle lane -2; the right
% lane -3 ends at the construction site 100 m ahead (20000; it goes on beside
% the ego car, whose front bumper is at 10240), the left lane -1 is empty.
% A truck "t" is 30 m behind on -3 (its front 6760), unseen by the driver; a car
% "g" is 140 m ahead on -2, past the end of -3.
% Queries: the four lane queries for left and right, where and between for t
% and g (both relevant: t 38.4 m behind on a lane beside, g 140 m ahead on the
% ego lane, within 100 m / 150 m).
% Right: vehicle_behind_within: 9760 - 6760 = 3000 <= 5000, yes (driver: no);
% merge_gap: the space ahead of t from 6760 to the lane end 20000 leaves room
% (6760 <= 8760, 20000 >= 11240): yes, and the driver believes -3 empty up to
% its end: yes; closest_behind: t (6760 + 2200 x 3 = 13360 <= 17260), driver
% none. No task (manual driving, no request): no lane change possible.
% Left: empty in both views: no vehicle behind, room to merge, none behind.
now(1). step(0,1). clock(1,20000).
lane(-1). lane(-2). lane(-3). lane_end(-3,20000).
ego("ego"). dimension("ego",480,190). dimension("t",1200,250). dimension("g",450,180).
automation_state(false,1). takeover_request(false,1). audio(false,1).
was(world,automation,false,1). was(driver,automation,false,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-2,10000,-480,2500,1).
sensed("t",-3,6160,-800,2200,1).
sensed("g",-2,24000,-480,2500,1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("g",sensed),1).
row_first(-3,r("t",sensed),1).
% must: sagat_side(left,-1,1)
% must: sagat_side(right,-3,1)
% exact: sagat_side/3
% must: sagat_query(vehicle_behind_within(left),1,1)
% must: sagat_query(vehicle_behind_within(right),1,1)
% must: sagat_query(merge_gap(left),2,1)
% must: sagat_query(merge_gap(right),2,1)
% must: sagat_query(lane_change_possible(left),3,1)
% must: sagat_query(lane_change_possible(right),3,1)
% must: sagat_query(closest_behind(left),3,1)
% must: sagat_query(closest_behind(right),3,1)
% must: sagat_query(where("t"),1,1)
% must: sagat_query(where("g"),1,1)
% must: sagat_query(between("t"),2,1)
% must: sagat_query(between("g"),2,1)
% exact: sagat_query/3
% must: sagat(vehicle_behind_within(right),1,world,yes,1)
% must: sagat(vehicle_behind_within(right),1,driver,no,1)
% must: sagat(vehicle_behind_within(left),1,world,no,1)
% must: sagat(vehicle_behind_within(left),1,driver,no,1)
% must: sagat(merge_gap(right),2,world,yes,1)
% must: sagat(merge_gap(right),2,driver,yes,1)
% must: sagat(merge_gap(left),2,world,yes,1)
% must: sagat(merge_gap(left),2,driver,yes,1)
% must: sagat(closest_behind(right),3,world,"t",1)
% must: sagat(closest_behind(right),3,driver,none,1)
% must: sagat(closest_behind(left),3,world,none,1)
% must: sagat(closest_behind(left),3,driver,none,1)
% must: sagat(lane_change_possible(right),3,world,no,1)
% must: sagat(lane_change_possible(left),3,driver,no,1)
