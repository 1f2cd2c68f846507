% phantom_gap -> vehicle_left: the vehicle ahead of the believed gap has left its lane,
% unseen. Frame 60 at t = 6000 ms; the automation drives, no take-over request; the ego
% car is on -2 at station 10000, 25 m/s.
% The driver believes the gap between "a" (6000, fixated in the last frame) and "b"
% (14000) on the left lane -1. b was last fixated at 3000 ms and cut in ahead of the ego
% car at 4000 ms (the world's change_lane, carried as last_lane_change(b) =
% lc(-1,-2,4000)); in the world a is the frontmost car on -1 and has no next: no
% vehicle is in the gap, but b, one of its vehicles, is on lane -2 now, not on the gap's
% lane -1: vehicle_left, vehicle = "b", to = -2, t = ms(4000) (not not_adjacent: that is
% for a gap whose vehicles are on no other lane). b itself is on the wrong lane:
% changed_lane_unseen from -1 to -2 at ms(4000), last_fixation = ms(3000); rear bumper
% 14000 - 225 = 13775 >= the ego's front 10240: ahead, side same.
now(60). step(59,60). clock(60,6000). clock(59,5900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("b","car"). dimension("b",450,180).
automation_state(true,60). takeover_request(false,60). audio(false,60).
was(W,automation,true,60) :- view(W).
was(W,takeover_request,false,60) :- view(W).
was(W,on_lane("ego",-2),true,60) :- view(W).
was(W,on_lane("a",-1),true,60) :- view(W).
was(driver,known("a"),true,60). was(driver,perceived("a"),true,60).
was(driver,last_sensed("a"),5900,60). was(driver,last_fixation("a"),5900,60).
was(world,on_lane("b",-2),true,60). was(world,last_lane_change("b"),lc(-1,-2,4000),60).
was(driver,on_lane("b",-1),true,60).
was(driver,known("b"),true,60). was(driver,perceived("b"),true,60).
was(driver,last_sensed("b"),3000,60). was(driver,last_fixation("b"),3000,60).
sensed("ego",-2,10000,-480,2500,60).
sensed("a",-1,6000,-160,2500,60). fixation("a",0,60).
sensed("b",-2,14000,-480,2500,60). fixation("b",0,60).
predicted("a",-1,6000,-160,2500,60). predicted("b",-1,14000,-160,2500,60).
row_first(-1,r("a",predicted),60). row_next(-1,r("a",predicted),r("a",sensed),60).
row_next(-1,r("a",sensed),r("b",predicted),60).
row_first(-2,r("ego",sensed),60). row_next(-2,r("ego",sensed),r("b",sensed),60).
% must: divergence(phantom_gap,gap("a","b"),_,60)
% must: because(phantom_gap,gap("a","b"),vehicle_left,60)
% must: because(wrong_lane,"b",changed_lane_unseen,60)
% exact: because/4
% must: detail(phantom_gap,gap("a","b"),vehicle_left,vehicle,"b",60)
% must: detail(phantom_gap,gap("a","b"),vehicle_left,to,-2,60)
% must: detail(phantom_gap,gap("a","b"),vehicle_left,t,ms(4000),60)
% must: detail(wrong_lane,"b",changed_lane_unseen,from,-1,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,to,-2,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,t,ms(4000),60)
% must: detail(wrong_lane,"b",changed_lane_unseen,last_fixation,ms(3000),60)
% must: detail(wrong_lane,"b",changed_lane_unseen,type,"car",60)
% must: detail(wrong_lane,"b",changed_lane_unseen,side,same,60)
% must: detail(wrong_lane,"b",changed_lane_unseen,position,ahead,60)
% exact: detail/6
