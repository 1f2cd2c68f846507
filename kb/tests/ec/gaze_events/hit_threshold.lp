% A pursuit exactly gaze_hit_mdeg (1000 mdeg) from v1 lands on it; one 1 mdeg
% farther from v2 (its only vehicle) does not.
now(1). step(0,1). clock(0,900). clock(1,1000).
sensed("v1",-2,13000,0,2500,1). sensed("v2",-1,13000,350,2500,1).
gaze_segment(1,pursuit,50,1). gaze_segment(2,fixation,40,1).
gaze_angle(1,"v1",1000,1).
gaze_angle(2,"v2",1001,1).
% must: lands_on(1,"v1",1)
% must: looks_at("v1",1)
% must_not: lands_on(2,"v2",1)
% must_not: looks_at("v2",1)
% must_not: on_target("v2",_,1)
