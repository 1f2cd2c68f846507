% A road line that gives only the lane ends (docs/FORMATS.md: `lanes` may be left out):
% the host then lists as lanes only those the vehicles use (-2 and -1 here), but still
% passes lane -3's end at 900 m. usable_to is about lanes of the road, so the end of a
% lane that is no lane/1 gives no usable_to; lanes -1 and -2 are still next to each other.
% (Facts in the form `situ facts` writes for such a road line.)
now(1). step(0,1). clock(0,900). clock(1,1000).
entity("ego","car"). dimension("ego",480,190). ego("ego").
sensed("ego",-2,10000,-480,3000,1).
entity("a","car"). dimension("a",450,180).
sensed("a",-1,13000,-160,3000,1).
lane(-2). lane(-1). lane_end(-3,90000).
row_first(-2,r("ego",sensed),1). row_first(-1,r("a",sensed),1).
automation_state(true,1). takeover_request(false,1).
% must: adjacent(-1,-2)
% must_not: usable_to(_,_)
