% The scene of mirror_never_checked.lp (a gaze stream, the left mirror never checked), but the
% driver has seen b (in the left mirror's view), c (in the left blind spot) and e (on the own lane
% behind: the interior mirror's view) and believes each where it is: none of them is an
% unperceived_vehicle, so no mirror or blind-spot cause is worked out for them (the mirror helpers
% and lanes_over are derived only for the elements that have a divergence or a cause).
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("b","car"). dimension("b",450,180). entity("c","car"). dimension("c",450,180).
entity("e","car"). dimension("e",450,180).
automation_state(true,1). takeover_request(false,1).
sensed("ego",-2,10000,-480,2500,1).
sensed("b",-1,9000,-130,2600,1). sensed("c",-1,9700,-130,2600,1). sensed("e",-2,8000,-480,2500,1).
predicted("b",-1,9000,-130,2600,1). predicted("c",-1,9700,-130,2600,1). predicted("e",-2,8000,-480,2500,1).
was(driver,known("b"),true,1). was(driver,perceived("b"),true,1). was(driver,last_sensed("b"),900,1). was(driver,on_lane("b",-1),true,1).
was(driver,known("c"),true,1). was(driver,perceived("c"),true,1). was(driver,last_sensed("c"),900,1). was(driver,on_lane("c",-1),true,1).
was(driver,known("e"),true,1). was(driver,perceived("e"),true,1). was(driver,last_sensed("e"),900,1). was(driver,on_lane("e",-2),true,1).
was(driver,last_mirror_check(interior),500,1).
gaze_stream(1).
% must: blind_spot(left,"c",1)
% must: mirror_shows(left,"b",1)
% must: mirror_shows(interior,"e",1)
% must_not: divergence(unperceived_vehicle,_,_,1)
% must_not: because(unperceived_vehicle,"c",in_blind_spot,1)
% must_not: in_exterior_mirror(_,1)
% must_not: mirror_of(_,_,1)
% must_not: lanes_over(_,_,1)
