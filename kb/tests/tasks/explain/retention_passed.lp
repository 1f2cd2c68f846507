% forgotten_vehicle -> retention_passed: when the driver last fixated the vehicle and when
% the retention time (retention_ms = 8000) ran out. Frame 120 at t = 12000 ms; the
% automation drives, no take-over request; the ego car is on -2 at station 10000.
% - "f" (ego lane, 40 m ahead) was last fixated at 3900 ms: 12000 - 3900 = 8100 > 8000,
%   so the driver forgets it in this frame (forget(f) ends known(f); its predicted row
%   is no longer in the driver's view) while last_fixation(f) stays: last_fixation =
%   ms(3900), forgotten_at = 3900 + 8000 = ms(11900); rear bumper 14000 - 225 = 13775 >=
%   the ego's front 10240: ahead, side same.
% - "g" (left lane, 30 m back) was last fixated at 1000 ms and forgotten long ago (only
%   perceived and last_fixation are carried): last_fixation = ms(1000), forgotten_at =
%   ms(9000); front bumper 7000 + 225 = 7225 <= the ego's rear 9760: behind, side left.
%   It moved from the ego lane to -1 at 5000 ms, after the driver's last look at it
%   (carried last_lane_change(g) = lc(-2,-1,5000)), but the driver has it on no lane
%   at all: it is forgotten, not on the wrong lane (no changed_lane_unseen).
% - "r" (left lane, ahead) was last fixated at 4000 ms: 12000 - 4000 = 8000 is not more
%   than 8000, it is still remembered where it is: no divergence, no cause.
now(120). step(119,120). clock(120,12000). clock(119,11900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("f","car"). dimension("f",450,180).
entity("g","car"). dimension("g",450,180).
entity("r","car"). dimension("r",450,180).
automation_state(true,120). takeover_request(false,120). audio(false,120).
was(W,automation,true,120) :- view(W).
was(W,takeover_request,false,120) :- view(W).
was(W,on_lane("ego",-2),true,120) :- view(W).
was(world,on_lane("f",-2),true,120). was(world,on_lane("g",-1),true,120). was(world,on_lane("r",-1),true,120).
was(driver,known("f"),true,120). was(driver,perceived("f"),true,120). was(driver,on_lane("f",-2),true,120).
was(driver,last_sensed("f"),3900,120). was(driver,last_fixation("f"),3900,120).
was(driver,perceived("g"),true,120). was(driver,last_fixation("g"),1000,120).
was(world,last_lane_change("g"),lc(-2,-1,5000),120).
was(driver,known("r"),true,120). was(driver,perceived("r"),true,120). was(driver,on_lane("r",-1),true,120).
was(driver,last_sensed("r"),4000,120). was(driver,last_fixation("r"),4000,120).
sensed("ego",-2,10000,-480,2500,120).
sensed("f",-2,14000,-480,2500,120). fixation("f",0,120).
sensed("g",-1,7000,-160,2500,120). fixation("g",0,120).
sensed("r",-1,18000,-160,2500,120). fixation("r",0,120).
predicted("f",-2,14000,-480,2500,120). predicted("r",-1,18000,-160,2500,120).
row_first(-1,r("g",sensed),120). row_next(-1,r("g",sensed),r("r",predicted),120).
row_next(-1,r("r",predicted),r("r",sensed),120).
row_first(-2,r("ego",sensed),120). row_next(-2,r("ego",sensed),r("f",predicted),120).
row_next(-2,r("f",predicted),r("f",sensed),120).
% must: occurs_at(driver,forget("f"),120)
% must: holds_at(driver,last_fixation("f"),3900,120)
% must: because(forgotten_vehicle,"f",retention_passed,120)
% must: because(forgotten_vehicle,"g",retention_passed,120)
% exact: because/4
% must: detail(forgotten_vehicle,"f",retention_passed,last_fixation,ms(3900),120)
% must: detail(forgotten_vehicle,"f",retention_passed,forgotten_at,ms(11900),120)
% must: detail(forgotten_vehicle,"f",retention_passed,type,"car",120)
% must: detail(forgotten_vehicle,"f",retention_passed,side,same,120)
% must: detail(forgotten_vehicle,"f",retention_passed,position,ahead,120)
% must: detail(forgotten_vehicle,"g",retention_passed,last_fixation,ms(1000),120)
% must: detail(forgotten_vehicle,"g",retention_passed,forgotten_at,ms(9000),120)
% must: detail(forgotten_vehicle,"g",retention_passed,type,"car",120)
% must: detail(forgotten_vehicle,"g",retention_passed,side,left,120)
% must: detail(forgotten_vehicle,"g",retention_passed,position,behind,120)
% exact: detail/6
