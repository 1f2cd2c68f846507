% phantom_gap -> vehicle_in_gap: a vehicle the driver has seen is in the gap, and it did
% not move in behind the driver's back: the driver saw it there, then forgot it. Frame
% 125 at t = 12500 ms; the automation drives, no take-over request; the ego car is on
% -2 at station 10000, 25 m/s. The driver glanced at a, b, p and q in the last 0.4 s
% and believes the gaps gap(a,b) on the left lane -1 and gap(p,q) on the right lane -3.
% - "x" changed from -2 to -1 at 2000 ms (last_lane_change lc(-2,-1,2000)), into the gap
%   between a and b, and the driver looked at it there at 3000 ms: the change (2000) is
%   not after the last fixation (3000), so x did not move in unseen. 12500 - 3000 > 8000:
%   forgotten. Cause vehicle_in_gap, vehicle = "x"; x is a forgotten vehicle with
%   last_fixation = ms(3000), forgotten_at = ms(11000); rear bumper 10500 - 225 = 10275
%   >= the ego's front 10240: ahead, side left.
% - "y" changed from -2 to -3 at 4000 ms, into the gap between p and q, while the
%   driver was looking at it (last fixation 4000 ms, the same frame): the driver saw it
%   move in, so vehicle_in_gap, vehicle = "y", not moved_in_unseen. 12500 - 4000 > 8000:
%   forgotten, last_fixation = ms(4000), forgotten_at = ms(12000); front bumper 9500 +
%   225 = 9725 <= the ego's rear 9760: behind, side right.
now(125). step(124,125). clock(125,12500). clock(124,12400).
lane(-1). lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180). entity("b","car"). dimension("b",450,180).
entity("p","car"). dimension("p",450,180). entity("q","car"). dimension("q",450,180).
entity("x","car"). dimension("x",450,180). entity("y","car"). dimension("y",450,180).
automation_state(true,125). takeover_request(false,125). audio(false,125).
was(W,automation,true,125) :- view(W).
was(W,takeover_request,false,125) :- view(W).
was(W,on_lane("ego",-2),true,125) :- view(W).
was(W,on_lane("a",-1),true,125) :- view(W).
was(W,on_lane("b",-1),true,125) :- view(W).
was(W,on_lane("p",-3),true,125) :- view(W).
was(W,on_lane("q",-3),true,125) :- view(W).
was(driver,known("a"),true,125). was(driver,perceived("a"),true,125).
was(driver,last_sensed("a"),12400,125). was(driver,last_fixation("a"),12400,125).
was(driver,known("b"),true,125). was(driver,perceived("b"),true,125).
was(driver,last_sensed("b"),12300,125). was(driver,last_fixation("b"),12300,125).
was(driver,known("p"),true,125). was(driver,perceived("p"),true,125).
was(driver,last_sensed("p"),12200,125). was(driver,last_fixation("p"),12200,125).
was(driver,known("q"),true,125). was(driver,perceived("q"),true,125).
was(driver,last_sensed("q"),12100,125). was(driver,last_fixation("q"),12100,125).
was(world,on_lane("x",-1),true,125). was(world,last_lane_change("x"),lc(-2,-1,2000),125).
was(driver,perceived("x"),true,125). was(driver,last_fixation("x"),3000,125).
was(world,on_lane("y",-3),true,125). was(world,last_lane_change("y"),lc(-2,-3,4000),125).
was(driver,perceived("y"),true,125). was(driver,last_fixation("y"),4000,125).
sensed("ego",-2,10000,-480,2500,125).
sensed("a",-1,4000,-160,2500,125). sensed("x",-1,10500,-160,2500,125). sensed("b",-1,18000,-160,2500,125).
sensed("p",-3,5000,-800,2500,125). sensed("y",-3,9500,-800,2500,125). sensed("q",-3,17000,-800,2500,125).
fixation("a",0,125). fixation("x",0,125). fixation("b",0,125).
fixation("p",0,125). fixation("y",0,125). fixation("q",0,125).
predicted("a",-1,4000,-160,2500,125). predicted("b",-1,18000,-160,2500,125).
predicted("p",-3,5000,-800,2500,125). predicted("q",-3,17000,-800,2500,125).
row_first(-1,r("a",predicted),125). row_next(-1,r("a",predicted),r("a",sensed),125).
row_next(-1,r("a",sensed),r("x",sensed),125). row_next(-1,r("x",sensed),r("b",predicted),125).
row_next(-1,r("b",predicted),r("b",sensed),125).
row_first(-2,r("ego",sensed),125).
row_first(-3,r("p",predicted),125). row_next(-3,r("p",predicted),r("p",sensed),125).
row_next(-3,r("p",sensed),r("y",sensed),125). row_next(-3,r("y",sensed),r("q",predicted),125).
row_next(-3,r("q",predicted),r("q",sensed),125).
% must: divergence(phantom_gap,gap("a","b"),_,125)
% must: divergence(phantom_gap,gap("p","q"),_,125)
% must: because(phantom_gap,gap("a","b"),vehicle_in_gap,125)
% must: because(phantom_gap,gap("p","q"),vehicle_in_gap,125)
% must: because(forgotten_vehicle,"x",retention_passed,125)
% must: because(forgotten_vehicle,"y",retention_passed,125)
% exact: because/4
% must: detail(phantom_gap,gap("a","b"),vehicle_in_gap,vehicle,"x",125)
% must: detail(phantom_gap,gap("p","q"),vehicle_in_gap,vehicle,"y",125)
% must: detail(forgotten_vehicle,"x",retention_passed,last_fixation,ms(3000),125)
% must: detail(forgotten_vehicle,"x",retention_passed,forgotten_at,ms(11000),125)
% must: detail(forgotten_vehicle,"x",retention_passed,type,"car",125)
% must: detail(forgotten_vehicle,"x",retention_passed,side,left,125)
% must: detail(forgotten_vehicle,"x",retention_passed,position,ahead,125)
% must: detail(forgotten_vehicle,"y",retention_passed,last_fixation,ms(4000),125)
% must: detail(forgotten_vehicle,"y",retention_passed,forgotten_at,ms(12000),125)
% must: detail(forgotten_vehicle,"y",retention_passed,type,"car",125)
% must: detail(forgotten_vehicle,"y",retention_passed,side,right,125)
% must: detail(forgotten_vehicle,"y",retention_passed,position,behind,125)
% exact: detail/6
