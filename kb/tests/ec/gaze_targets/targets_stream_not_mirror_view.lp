% In a gaze-stream frame, a vehicle looked at only in a mirror is no gaze target
% (the mirror is), even with a fixation probability given for it.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1). sensed("b",-1,9000,-130,2600,1).
gaze_stream(1). gaze_segment(1,fixation,80,1). gaze_mirror_angle(1,left,500,1).
% must: looks_at("b",1)
% must: gaze_target(mirror(left),1)
% exact: gaze_target/2
