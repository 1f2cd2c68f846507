% Segments on the left mirror covering 20 ms, less than gaze_on_target_min_ms = 30:
% the mirror is not checked, the vehicle in its view not looked at. The right
% mirror's 30 ms (exactly the minimum) is a check.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1). sensed("b",-1,9000,-130,2600,1).
gaze_stream(1). gaze_segment(1,fixation,20,1). gaze_mirror_angle(1,left,100,1).
gaze_segment(2,fixation,30,1). gaze_mirror_angle(2,right,100,1).
% const: gaze_on_target_min_ms=30
% must: mirror_time(left,20,1)
% must_not: checks_mirror(left,1)
% must: checks_mirror(right,1)
% must_not: looks_at("b",1)
% must: mirror_shows(left,"b",1)
% must_not: placed("ego",_,_,1)
