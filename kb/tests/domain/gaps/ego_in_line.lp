% The ego vehicle bounds no gap: on its lane the space behind or ahead of the ego is
% no gap, only the space between two other vehicles is.
% Lane -2: "d" at 50 m, the ego at 100 m (front 102.40 m), "e" at 150 m (450 cm: rear
% 147.75, front 152.25), "f" at 200 m (rear 197.75). d..ego and ego..e are no gaps
% (one end is the ego); d..e is none either (the ego is between them, e is not next of
% d). The only gap is e..f: 197.75 - 152.25 = 45.50 m = 4550 cm, on lane -2.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("d","car"). dimension("d",450,180). entity("e","car"). dimension("e",450,180).
entity("f","car"). dimension("f",450,180).
sensed("d",-2,5000,-480,3000,1). sensed("ego",-2,10000,-480,3000,1).
sensed("e",-2,15000,-480,3000,1). sensed("f",-2,20000,-480,3000,1).
row_first(-2,r("d",sensed),1). row_next(-2,r("d",sensed),r("ego",sensed),1).
row_next(-2,r("ego",sensed),r("e",sensed),1). row_next(-2,r("e",sensed),r("f",sensed),1).
automation_state(true,1). takeover_request(false,1).
% exact: gap/3
% must: gap(world,gap("e","f"),1)
% exact: gap_size/4
% must: gap_size(world,gap("e","f"),4550,1)
% exact: gap_lane/4
% must: gap_lane(world,gap("e","f"),-2,1)
