% A gaze stream; the driver has never looked into the left mirror (no
% last_mirror_check(left)): b, 970 cm behind the driver's eyes on the lane to
% the left (in the left mirror's view), unperceived: mirror_never_checked with
% mirror = left. e on the own lane behind (interior mirror only), unperceived,
% the interior mirror checked at 500 ms: mirror_unchecked, last_check 500 ms.
% n on -1 2500 cm behind: left and interior mirror: the exterior mirror is named.
% c in the left blind spot (270 cm behind the eyes): in_blind_spot.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("b","car"). dimension("b",450,180). entity("c","car"). dimension("c",450,180).
entity("e","car"). dimension("e",450,180). entity("n","car"). dimension("n",450,180).
automation_state(true,1). takeover_request(false,1).
sensed("ego",-2,10000,-480,2500,1).
sensed("b",-1,9000,-130,2600,1). sensed("c",-1,9700,-130,2600,1). sensed("e",-2,8000,-480,2500,1).
sensed("n",-1,7470,-130,2600,1).
was(driver,last_mirror_check(interior),500,1).
gaze_stream(1).
% must: because(unperceived_vehicle,"b",mirror_never_checked,1)
% must: detail(unperceived_vehicle,"b",mirror_never_checked,mirror,left,1)
% must: because(unperceived_vehicle,"n",mirror_never_checked,1)
% must: detail(unperceived_vehicle,"n",mirror_never_checked,mirror,left,1)
% must_not: detail(unperceived_vehicle,"n",_,mirror,interior,1)
% must: because(unperceived_vehicle,"e",mirror_unchecked,1)
% must: detail(unperceived_vehicle,"e",mirror_unchecked,mirror,interior,1)
% must: detail(unperceived_vehicle,"e",mirror_unchecked,last_check,ms(500),1)
% must: because(unperceived_vehicle,"c",in_blind_spot,1)
% must_not: because(unperceived_vehicle,"c",mirror_never_checked,1)
% must_not: because(unperceived_vehicle,"b",in_blind_spot,1)
% must_not: because(unperceived_vehicle,"e",mirror_never_checked,1)
% must_not: because(unperceived_vehicle,"b",mirror_unchecked,1)
% must_not: detail(unperceived_vehicle,"e",mirror_never_checked,_,_,1)
% must_not: detail(unperceived_vehicle,"b",mirror_unchecked,_,_,1)
% must: because(unperceived_vehicle,"b",never_fixated,1)
