% Relevance in both views. "m" was seen beside the ego car (on -3) on the left lane -2
% and moved two lanes over, to -1, unseen: in the world it is on no lane next to the
% ego car (no rel_lane, not relevant there), but the driver still
% believes it beside them on -2, which is what makes them think that lane is blocked.
% It is relevant, and its wrong_lane divergence weighs what it weighs in the driver's
% picture: 50 + 20 (a target lane of the lane-change task) + 10 (alongside) = 80.
% "z" is two lanes over in both views: not relevant, no divergence, status not_relevant; so
% is "q" behind "m". The world's gaps gap(q,m) and gap(m,z) on -1 are next to the relevant
% "m" but on no lane next to the ego car: they do not count for L2 (relevant_gap).
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane(-3). lane(-4).
ego("ego"). dimension("ego",480,190). dimension("m",450,180). dimension("z",450,180).
automation_state(false,1). takeover_request(true,1). audio(false,1).
was(world,automation,false,1). was(world,takeover_request,true,1). was(world,curr_task(change_lane),true,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("m",-1,10100,-160,2500,1).
sensed("z",-1,12000,-160,2500,1).
sensed("q",-1,8000,-160,2500,1). dimension("q",450,180).
was(driver,known("m"),true,1). was(driver,perceived("m"),true,1). was(driver,last_sensed("m"),500,1).
was(driver,on_lane("m",-2),true,1).
predicted("m",-2,10100,-480,2500,1).
row_first(-3,r("ego",sensed),1).
row_first(-1,r("q",sensed),1). row_next(-1,r("q",sensed),r("m",sensed),1). row_next(-1,r("m",sensed),r("z",sensed),1).
row_first(-2,r("m",predicted),1).
% must: relevant_in(driver,"m",1)
% must: relevant("m",1)
% must: divergence(wrong_lane,"m",80,1)
% must: vehicle_status("m",wrong,1)
% must: vehicle_status("z",not_relevant,1)
% must: attention_target("m",1)
% must_not: relevant_in(world,"m",1)
% must_not: relevant("z",1)
% must_not: relevant_gap(gap("q","m"),1)
% must_not: relevant_gap(gap("m","z"),1)
% must: gap(world,gap("q","m"),1)
% must: gap(world,gap("m","z"),1)
% must_not: divergence(unperceived_vehicle,"z",_,1)
% must_not: divergence(wrong_lane,"m",60,1)
