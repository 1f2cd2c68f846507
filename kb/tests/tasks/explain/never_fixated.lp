% unperceived_vehicle -> never_fixated, with when the sensors first saw the vehicle.
% Frame 20 at t = 2000 ms (clock/2), the drive started at 0 ms; the automation drives,
% no take-over request. The ego car (-2, station 10000, 25 m/s) has two vehicles around
% it the driver has never fixated (no perceived fluent):
% - "u", a car on the left lane -1 at 13000, sensed without a break since it appeared
%   at 1200 ms (carried sensed_since): since = ms(1200), in_range_for = 2000 - 1200 =
%   ms(800); its rear bumper 13000 - 450/2 = 12775 is beyond the ego's front bumper
%   10000 + 480/2 = 10240: position ahead, side left.
% - "n", a van on the ego lane 40 m back, enters the view in this very frame (no carried
%   on_lane): appear(n) starts sensed_since = ms(2000), in_range_for = ms(0); its front
%   bumper 6000 + 500/2 = 6250 is behind the ego's rear bumper 9760: position behind,
%   side same.
% "k" (ahead on -1) is fixated now (930000 ppm > 50 %, 300 ms): known, no divergence, so
% no cause even though it has a sensed_since too (as has the ego car).
now(20). step(19,20). clock(20,2000). clock(19,1900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("u","car"). dimension("u",450,180).
entity("n","van"). dimension("n",500,200).
entity("k","car"). dimension("k",450,180).
automation_state(true,20). takeover_request(false,20). audio(false,20).
was(W,automation,true,20) :- view(W).
was(W,takeover_request,false,20) :- view(W).
was(W,on_lane("ego",-2),true,20) :- view(W).
was(world,sensed_since("ego"),0,20).
was(world,on_lane("u",-1),true,20). was(world,sensed_since("u"),1200,20).
was(W,on_lane("k",-1),true,20) :- view(W).
was(world,sensed_since("k"),500,20).
was(driver,known("k"),true,20). was(driver,perceived("k"),true,20).
was(driver,last_sensed("k"),1900,20). was(driver,last_fixation("k"),1900,20).
was(driver,last_look(-1),1900,20).
sensed("ego",-2,10000,-480,2500,20).
sensed("u",-1,13000,-160,2500,20). fixation("u",0,20).
sensed("n",-2,6000,-480,2600,20). fixation("n",0,20).
sensed("k",-1,20000,-160,2500,20). fixation("k",930000,20). fixation_time("k",300,20).
predicted("k",-1,20000,-160,2500,20).
row_first(-1,r("u",sensed),20). row_next(-1,r("u",sensed),r("k",predicted),20).
row_next(-1,r("k",predicted),r("k",sensed),20).
row_first(-2,r("n",sensed),20). row_next(-2,r("n",sensed),r("ego",sensed),20).
% must: occurs_at(world,appear("n"),20)
% must: holds_at(world,sensed_since("n"),2000,20)
% must: holds_at(world,sensed_since("u"),1200,20)
% must: because(unperceived_vehicle,"u",never_fixated,20)
% must: because(unperceived_vehicle,"n",never_fixated,20)
% exact: because/4
% must: detail(unperceived_vehicle,"u",never_fixated,since,ms(1200),20)
% must: detail(unperceived_vehicle,"u",never_fixated,in_range_for,ms(800),20)
% must: detail(unperceived_vehicle,"u",never_fixated,type,"car",20)
% must: detail(unperceived_vehicle,"u",never_fixated,side,left,20)
% must: detail(unperceived_vehicle,"u",never_fixated,position,ahead,20)
% must: detail(unperceived_vehicle,"n",never_fixated,since,ms(2000),20)
% must: detail(unperceived_vehicle,"n",never_fixated,in_range_for,ms(0),20)
% must: detail(unperceived_vehicle,"n",never_fixated,type,"van",20)
% must: detail(unperceived_vehicle,"n",never_fixated,side,same,20)
% must: detail(unperceived_vehicle,"n",never_fixated,position,behind,20)
% exact: detail/6
