% Without a gaze stream (no gaze_stream/1) nothing is placed: no mirror shows
% anything, no vehicle is in a blind spot, even with a segment on a mirror.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1). sensed("b",-1,9000,-130,2600,1). sensed("c",-1,9700,-130,2600,1).
gaze_segment(1,fixation,80,1). gaze_mirror_angle(1,left,100,1).
% must: checks_mirror(left,1)
% must_not: placed(_,_,_,1)
% must_not: mirror_shows(_,_,1)
% must_not: blind_spot(_,_,1)
% must_not: looks_at(_,1)
