% A fixation 0.4 deg from v1 and 0.9 deg from v2 (both within the 1 deg of
% gaze_hit_mdeg): it lands on the nearer one, v1, and the driver senses it.
now(1). step(0,1). clock(0,900). clock(1,1000).
ego("ego"). sensed("ego",-2,10000,0,2500,1).
sensed("v1",-2,13000,0,2500,1). sensed("v2",-1,13000,350,2500,1).
gaze_segment(1,fixation,80,1).
gaze_angle(1,"v1",400,1). gaze_angle(1,"v2",900,1). gaze_angle(1,"ego",60000,1).
% must: lands_on(1,"v1",1)
% must_not: lands_on(1,"v2",1)
% must: on_target("v1",80,1)
% must: looks_at("v1",1)
% must_not: looks_at("v2",1)
% must: sense("v1",1)
% must: dwell("v1",100,1)
% must_not: sense("v2",1)
