% L1 vehicle_behind_within(left), with every query of the frame pinned (exact).
% Automated driving on the right lane -3 of three (no take-over request, so no
% lane-change task). A car "b" is 30 m behind on the left lane -2 and catching
% up (28 m/s against the ego's 25 m/s); the driver has not looked at it. The
% driver is looking at the truck "a" 60 m ahead on the ego lane.
% Ego: centre 10000, rear bumper 9760, front 10240 (cm).
%   b: centre 6535, front 6760: 9760 - 6760 = 3000 <= sagat_behind_cm (5000): yes in the
%      world; the driver has no b in mind: no (the default).
%   where: a is ahead on -3 (its rear 15400 >= 10240) in both views; b behind on -2,
%      unknown to the driver. between: each is first in line on its side: 0; b unknown.
%   merge_gap(left): in the world the free space ahead of b starts at 6760, more than
%      10 m behind the ego's rear (8760) and is open ahead: yes; the driver believes
%      -2 empty: yes.
%   lane_change_possible(left): no task, no projection: no in both views.
%   closest_behind(left): b's front in 3 s: 6760 + 2800 x 3 = 15160 <= the ego's rear
%      then, 9760 + 2500 x 3 = 17260: b in the world; none for the driver.
%   No lane right of -3: no right-hand queries.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",1200,250). dimension("b",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(driver,automation,true,1).
was(world,takeover_request,false,1). was(driver,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("a",-3,16000,-800,2200,1).
sensed("b",-2,6535,-480,2800,1).
fixation("a",900000,1). fixation_time("a",300,1).
row_first(-3,r("ego",sensed),1). row_next(-3,r("ego",sensed),r("a",sensed),1).
row_first(-2,r("b",sensed),1).
% must: sagat(vehicle_behind_within(left),1,world,yes,1)
% must: sagat(vehicle_behind_within(left),1,driver,no,1)
% must: sagat(where("a"),1,world,at(-3,ahead),1)
% must: sagat(where("a"),1,driver,at(-3,ahead),1)
% must: sagat(where("b"),1,world,at(-2,behind),1)
% must: sagat(where("b"),1,driver,unknown,1)
% must: sagat(between("a"),2,world,0,1)
% must: sagat(between("a"),2,driver,0,1)
% must: sagat(between("b"),2,world,0,1)
% must: sagat(between("b"),2,driver,unknown,1)
% must: sagat(merge_gap(left),2,world,yes,1)
% must: sagat(merge_gap(left),2,driver,yes,1)
% must: sagat(lane_change_possible(left),3,world,no,1)
% must: sagat(lane_change_possible(left),3,driver,no,1)
% must: sagat(closest_behind(left),3,world,"b",1)
% must: sagat(closest_behind(left),3,driver,none,1)
% exact: sagat/5
