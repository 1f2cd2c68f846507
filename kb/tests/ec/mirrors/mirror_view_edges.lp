% The edges of the mirrors' views. Ego on -2 at 10000: eyes at 9970.
% Interior: own lane from just behind the eyes (h1: 1 cm behind) to
% mirror_range_cm (h2: exactly 10000 behind; h3: 10001 behind, out); a
% neighbour lane from mirror_interior_neighbour_cm back (n1: 2000 behind on -1,
% in; n2: 1999 behind on -3, out of the interior mirror).
% Left: -1 from mirror_exterior_near_cm back (l1: exactly 600, in; l2: 599,
% it is out: the blind spot), up to mirror_exterior_lanes lanes (1 is two lanes left,
% l3 in; 2 is three lanes left, l4 out), at most mirror_range_cm back (l5:
% 10000 in, l6: 10001 out).
% Right: -3 (one lane right) likewise: r1 600 in, r2 599 out (blind spot right);
% -4 two lanes right: r3 in; -5 three lanes right: r4 out; r5 10000 back in,
% r6 10001 out; r9 1 cm ahead of the eyes is in no blind spot. The own lane at the
% eyes (h0: 0 behind) is in no mirror; b0 on -1 at the eyes (0 behind) and r0 on
% -3 at the eyes are in the blind spot, b9 on -1 1 cm ahead of the eyes is not.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(2). lane(1). lane(-1). lane(-2). lane(-3). lane(-4). lane(-5).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
sensed("ego",-2,10000,-480,2500,1).
sensed("h1",-2,9969,0,0,1). sensed("h2",-2,-30,0,0,1). sensed("h3",-2,-31,0,0,1).
sensed("n1",-1,7970,0,0,1). sensed("n2",-3,7971,0,0,1).
sensed("l1",-1,9370,0,0,1). sensed("l2",-1,9371,0,0,1). sensed("l3",1,5000,0,0,1). sensed("l4",2,5000,0,0,1).
sensed("l5",-1,-30,0,0,1). sensed("l6",-1,-31,0,0,1).
sensed("r1",-3,9370,0,0,1). sensed("r2",-3,9371,0,0,1). sensed("r3",-4,5000,0,0,1). sensed("r4",-5,5000,0,0,1).
sensed("h0",-2,9970,0,0,1). sensed("r5",-3,-30,0,0,1). sensed("r6",-3,-31,0,0,1). sensed("r9",-3,9971,0,0,1).
sensed("b0",-1,9970,0,0,1). sensed("r0",-3,9970,0,0,1). sensed("b9",-1,9971,0,0,1).
gaze_stream(1).
% must: mirror_shows(interior,"h1",1)
% must: mirror_shows(interior,"h2",1)
% must: mirror_shows(interior,"n1",1)
% must: mirror_shows(interior,"l5",1)
% must: mirror_shows(left,"l1",1)
% must: mirror_shows(left,"l3",1)
% must: mirror_shows(left,"l5",1)
% must: mirror_shows(left,"n1",1)
% must: mirror_shows(right,"r1",1)
% must: mirror_shows(right,"r3",1)
% must: mirror_shows(right,"n2",1)
% must: mirror_shows(right,"r5",1)
% must: mirror_shows(interior,"r5",1)
% exact: mirror_shows/3
% must: blind_spot(left,"l2",1)
% must: blind_spot(left,"b0",1)
% must: blind_spot(right,"r2",1)
% must: blind_spot(right,"r0",1)
% exact: blind_spot/3
% must: placed("h3",0,10001,1)
% must: placed("n2",-1,1999,1)
