% dwell/3 is the duration of the fixation of an object the gaze is on (looks_at): the tracker
% reports a duration for every vehicle, as the recordings do ("b": probability 0, 0 ms), and
% may report one for an object the gaze is only partly on ("c": 40 %, 350 ms). Only "a"
% (90 % > fixation_threshold 50 %) is looked at, so only its 200 ms is a dwell, and only "a" is
% sensed.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190). dimension("a",450,180). dimension("b",450,180). dimension("c",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("a",-1,12000,-160,3000,1). sensed("b",-1,16000,-160,3000,1). sensed("c",-2,20000,-480,3000,1).
fixation("a",900000,1). fixation_time("a",200,1).
fixation("b",0,1). fixation_time("b",0,1).
fixation("c",400000,1). fixation_time("c",350,1).
row_first(-2,r("ego",sensed),1). row_next(-2,r("ego",sensed),r("c",sensed),1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("b",sensed),1).
was(world,on_lane("ego",-2),true,1). was(world,on_lane("a",-1),true,1).
was(world,on_lane("b",-1),true,1). was(world,on_lane("c",-2),true,1).
was(driver,on_lane("ego",-2),true,1).
% exact: dwell/3
% must: dwell("a",200,1)
% exact: sense/2
% must: sense("a",1)
