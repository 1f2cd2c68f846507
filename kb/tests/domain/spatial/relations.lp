% Relative direction by the bumpers, relative lane from the driver's seat, and the order.
% ego on -2 at 100 m (bumpers 97.6 .. 102.4 m).
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3). lane(-4).
ego("ego"). dimension("ego",480,190).
dimension("truck",1200,250). dimension("touch",450,180). dimension("far",450,180).
dimension("behind1",450,180). dimension("behind2",450,180). dimension("ahead2",450,180). dimension("right",450,180).
sensed("ego",-2,10000,-480,3000,1).
% a truck alongside on the left lane: overlaps
sensed("truck",-1,10300,-160,3000,1).
% rear bumper exactly at the ego's front bumper: ahead, order 1 on the same lane
sensed("touch",-2,10465,-480,3000,1).
sensed("ahead2",-2,12000,-480,3000,1).
sensed("behind1",-2,9000,-480,3000,1).
sensed("behind2",-2,8000,-480,3000,1).
sensed("right",-3,11000,-800,3000,1).
% two lanes to the right: no rel_lane, but rel_long and order
sensed("far",-4,20000,-1120,3000,1).
row_first(-1,r("truck",sensed),1).
row_first(-2,r("behind2",sensed),1). row_next(-2,r("behind2",sensed),r("behind1",sensed),1).
row_next(-2,r("behind1",sensed),r("ego",sensed),1). row_next(-2,r("ego",sensed),r("touch",sensed),1).
row_next(-2,r("touch",sensed),r("ahead2",sensed),1).
row_first(-3,r("right",sensed),1).
row_first(-4,r("far",sensed),1).
% must: rel_long(world,"truck",overlapping,1)
% must: rel_lane(world,"truck",left,1)
% must: rel_long(world,"touch",ahead,1)
% must: rel_order(world,"touch",1,1)
% must: rel_order(world,"ahead2",2,1)
% must: rel_long(world,"behind1",behind,1)
% must: rel_order(world,"behind1",1,1)
% must: rel_order(world,"behind2",2,1)
% must: rel_lane(world,"behind2",same,1)
% must: rel_lane(world,"right",right,1)
% must: rel_order(world,"right",1,1)
% must: rel_long(world,"far",ahead,1)
% must: rel_order(world,"far",1,1)
% must_not: rel_lane(world,"far",right,1)
% must_not: rel_lane(world,"far",same,1)
% must_not: rel_order(world,"truck",1,1)
% must_not: rel_long(world,"touch",overlapping,1)
% must_not: rel_long(world,"ego",ahead,1)
