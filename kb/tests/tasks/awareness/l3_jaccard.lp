% l3 is the Jaccard index of the two views' possible lane changes: those possible in both over
% those possible in either. After taking over (the lane-change task in both views; no lane
% end, no time until an ODD boundary), the ego car is at 30000 on -2 at 25 m/s. The right lane
% -3 is empty: the change to it is possible in both views. On the left lane -1 "a" drives
% alongside at the ego's speed; the driver has never looked there and believes -1 empty,
% a change the world does not allow (getting behind or ahead of "a" needs more than 31 m
% relative to it within the 3 s horizon: braking gains 13.5 m, accelerating 9 m).
% l3 = 1000 * 1 / 2 = 500. "a" and "u" (6000 ahead on the ego lane, never looked at) are
% relevant and not in mind: l1 = 0 / 2 = 0, l2 = (0 + 0) / (2 + 0 gaps + 0 phantom) = 0.
% Divergences: "a" unperceived 60 + 20 (target lane) + 10 (alongside) = 90, "u" unperceived
% 60 + 10 (ego lane) + 10 (first in line) = 80, and the unchecked change to -1.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("u",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(driver,automation,false,1).
was(world,takeover_request,true,1). was(driver,takeover_request,true,1).
was(world,curr_task(change_lane),true,1). was(driver,curr_task(change_lane),true,1).
sensed("ego",-2,30000,-480,2500,1).
sensed("a",-1,30000,-160,2500,1). sensed("u",-2,36000,-480,2500,1).
row_first(-1,r("a",sensed),1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("u",sensed),1).
% must: possible(world,change_lane("ego",-2,-3,empty(-3)),1)
% must: possible(driver,change_lane("ego",-2,-3,empty(-3)),1)
% must: possible(driver,change_lane("ego",-2,-1,empty(-1)),1)
% exact: possible/3
% must: score(l1,0,1)
% must: score(l2,0,1)
% must: score(l3,500,1)
% exact: score/3
% must: divergence(unperceived_vehicle,"a",90,1)
% must: divergence(unperceived_vehicle,"u",80,1)
% must: divergence(impossible_lane_change,change_lane(-2,-1,empty(-1)),_,1)
% must_not: divergence(missed_lane_change,_,_,1)
% must_not: divergence(impossible_lane_change,change_lane(-2,-3,empty(-3)),_,1)
