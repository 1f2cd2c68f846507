% A recording with per-vehicle fixation probabilities (no gaze stream): the
% targets are the vehicles looked at (a: 0.9), not b (0.2); no road.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1). sensed("a",-2,14000,-480,2500,1). sensed("b",-2,18000,-480,2500,1).
fixation("a",900000,1). fixation("b",200000,1).
% must: gaze_target("a",1)
% exact: gaze_target/2
