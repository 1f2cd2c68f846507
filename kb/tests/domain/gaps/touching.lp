% Vehicles that touch bumper to bumper leave no gap (the header: "Vehicles that touch
% or overlap leave no gap"), so they have no gap_size either (not a gap of 0 cm).
% Lane -1, cars 450 cm long: "a" at 100 m (front 102.25 m), "b" at 104.50 m (rear
% 102.25 m = a's front: touching), "c" at 130 m (rear 127.75 m). So the only gap is
% b..c, 127.75 - 106.75 (b's front) = 21.00 m = 2100 cm, on lane -1. The ego on -2 is
% alone; the driver view (nothing fixated) holds only the ego: no gaps there.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180). entity("b","car"). dimension("b",450,180).
entity("c","car"). dimension("c",450,180).
sensed("ego",-2,8000,-480,3000,1).
sensed("a",-1,10000,-160,3000,1). sensed("b",-1,10450,-160,3000,1). sensed("c",-1,13000,-160,3000,1).
row_first(-2,r("ego",sensed),1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("b",sensed),1). row_next(-1,r("b",sensed),r("c",sensed),1).
automation_state(true,1). takeover_request(false,1).
% must: next(world,"a","b",1)
% exact: gap/3
% must: gap(world,gap("b","c"),1)
% exact: gap_size/4
% must: gap_size(world,gap("b","c"),2100,1)
% exact: gap_lane/4
% must: gap_lane(world,gap("b","c"),-1,1)
