% A gaze stream's frame: segment 1 lands on a (30 ms), 2 on the left mirror
% (40 ms), 3 over the left shoulder (50 ms), 4 on nothing (60 ms), 5 on nothing
% (10 ms). The targets: a, mirror(left), shoulder(left), road (70 ms). b, seen in
% the mirror, is looked at but no target of the gaze.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1). sensed("a",-2,14000,-480,2500,1). sensed("b",-1,9000,-130,2600,1).
gaze_stream(1).
gaze_segment(1,fixation,30,1). gaze_segment(2,fixation,40,1). gaze_segment(3,fixation,50,1).
gaze_segment(4,pursuit,60,1). gaze_segment(5,fixation,10,1).
gaze_angle(1,"a",100,1). gaze_angle(2,"a",20000,1). gaze_angle(4,"a",20000,1).
gaze_mirror_angle(2,left,500,1). gaze_yaw(3,120000,1). gaze_yaw(4,0,1).
% must: gaze_target("a",1)
% must: gaze_target(mirror(left),1)
% must: gaze_target(shoulder(left),1)
% must: gaze_target(road,1)
% exact: gaze_target/2
% must: road_time(70,1)
% must: looks_at("b",1)
