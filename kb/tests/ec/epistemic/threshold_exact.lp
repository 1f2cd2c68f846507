% The fixation threshold (50 %) is compared on the probability in ppm, exactly: 500001
% ppm (0.500001) is above it, 500000 (0.5) is not. The host rounds probabilities up,
% so 0.503 arrives as 503000.
now(1). step(0,1). clock(1,1000).
ego("ego").
sensed("ego",-2,10000,-480,2500,1).
sensed("a",-1,12000,-160,2500,1). sensed("b",-1,14000,-160,2500,1). sensed("c",-1,16000,-160,2500,1).
fixation("a",500001,1). fixation_time("a",100,1).
fixation("b",500000,1). fixation_time("b",100,1).
fixation("c",503000,1). fixation_time("c",100,1).
% must: looks_at("a",1)
% must: sense("a",1)
% must: sense("c",1)
% must_not: looks_at("b",1)
% must_not: sense("b",1)
% exact: sense/2
% must_not: sense("ego",1)
