% phantom_gap -> vehicle_left, the vehicle behind the gap being the one that left.
% Frame 70 at t = 7000 ms; the automation drives, no take-over request; the ego car is
% on -2 at station 10000, 25 m/s.
% The driver believes the gap between "p" (13000) and "q" (22000, fixated in the last
% frame) on the right lane -3. p was last fixated at 3500 ms and moved left onto the ego
% lane at 5000 ms (carried last_lane_change(p) = lc(-3,-2,5000)); it is now the
% frontmost vehicle there, ahead of the ego car. The gap's vehicle p is on lane -2, not
% on the gap's lane -3: vehicle_left, vehicle = "p", to = -2, t = ms(5000); q is still
% on -3 and is no such vehicle. p: changed_lane_unseen from -3 to -2 at ms(5000),
% last_fixation = ms(3500); rear bumper 13000 - 225 = 12775 >= the ego's front 10240:
% ahead, side same.
now(70). step(69,70). clock(70,7000). clock(69,6900).
lane(-1). lane(-2). lane(-3).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("p","car"). dimension("p",450,180).
entity("q","car"). dimension("q",450,180).
automation_state(true,70). takeover_request(false,70). audio(false,70).
was(W,automation,true,70) :- view(W).
was(W,takeover_request,false,70) :- view(W).
was(W,on_lane("ego",-2),true,70) :- view(W).
was(W,on_lane("q",-3),true,70) :- view(W).
was(driver,known("q"),true,70). was(driver,perceived("q"),true,70).
was(driver,last_sensed("q"),6900,70). was(driver,last_fixation("q"),6900,70).
was(world,on_lane("p",-2),true,70). was(world,last_lane_change("p"),lc(-3,-2,5000),70).
was(driver,on_lane("p",-3),true,70).
was(driver,known("p"),true,70). was(driver,perceived("p"),true,70).
was(driver,last_sensed("p"),3500,70). was(driver,last_fixation("p"),3500,70).
sensed("ego",-2,10000,-480,2500,70).
sensed("p",-2,13000,-480,2500,70). fixation("p",0,70).
sensed("q",-3,22000,-800,2500,70). fixation("q",0,70).
predicted("p",-3,8000,-800,2500,70). predicted("q",-3,22000,-800,2500,70).
row_first(-2,r("p",sensed),70). row_next(-2,r("p",sensed),r("ego",sensed),70).
row_first(-3,r("p",predicted),70). row_next(-3,r("p",predicted),r("q",predicted),70).
row_next(-3,r("q",predicted),r("q",sensed),70).
% must: divergence(phantom_gap,gap("p","q"),_,70)
% must: because(phantom_gap,gap("p","q"),vehicle_left,70)
% must: because(wrong_lane,"p",changed_lane_unseen,70)
% exact: because/4
% must: detail(phantom_gap,gap("p","q"),vehicle_left,vehicle,"p",70)
% must: detail(phantom_gap,gap("p","q"),vehicle_left,to,-2,70)
% must: detail(phantom_gap,gap("p","q"),vehicle_left,t,ms(5000),70)
% must: detail(wrong_lane,"p",changed_lane_unseen,from,-3,70)
% must: detail(wrong_lane,"p",changed_lane_unseen,to,-2,70)
% must: detail(wrong_lane,"p",changed_lane_unseen,t,ms(5000),70)
% must: detail(wrong_lane,"p",changed_lane_unseen,last_fixation,ms(3500),70)
% must: detail(wrong_lane,"p",changed_lane_unseen,type,"car",70)
% must: detail(wrong_lane,"p",changed_lane_unseen,side,same,70)
% must: detail(wrong_lane,"p",changed_lane_unseen,position,ahead,70)
% exact: detail/6
