% Driving against the reference line (lanes 1, 2: lane 2 is right of lane 1):
% the ego car on 1, b on 2 is one lane to the right; in the right mirror.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(1). lane(2). against_reference_line.
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",1,10000,0,2500,1). sensed("b",2,9000,0,2600,1).
gaze_stream(1). gaze_segment(1,fixation,80,1). gaze_mirror_angle(1,right,100,1).
% must: placed("b",-1,970,1)
% must: mirror_shows(right,"b",1)
% exact: mirror_shows/3
% must: looks_at("b",1)
