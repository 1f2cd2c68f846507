% impossible_lane_change -> out_of_reach: the vehicle behind the believed gap is faster
% than the driver thinks and will be ahead of the ego car's reach. Frame 80 at t =
% 8000 ms, after the take-over (curr_task(change_lane) in both views); the ego car is
% on -2 at station 30000, 25 m/s; the left lane is -1.
% "b" on -1 at 50000 (25 m/s) is fixated in the last frame. "a" on -1 was last fixated
% at 4000 ms at 16000 and 2500 cm/s: the driver's memory puts it at 16000 + 2500 x 4 s
% = 26000. It accelerated at 250 cm/s^2 for those 4 s: 2500 + 250 x 4 = 3500 cm/s, and
% travelled 2500 x 4 + 250 x 4^2 / 2 = 12000, to 28000.
% Projection (lc_horizon_ms = 3000): the ego car at 30000 + 2500 x 3 = 37500; braking
% at 300 cm/s^2 it travels 2500 x 3 - 300 x 3^2 / 2 = 6150 (36150), accelerating at
% 200 cm/s^2 900 more (38400): reach 36150..38400. b is projected to 57500.
% - In the driver's view a is projected to 26000 + 7500 = 33500: gap(a,b) needs at least
%   max(33500 + 225 + 240 + 200 + 2500, 36150) = 36665 and allows up to min(57500 - 3165,
%   38400) = 38400: possible.
% - In the world a is projected to 28000 + 3500 x 3 = 38500, ahead of the reach's end
%   38400: gap(a,b) is out of reach (no candidate): impossible_lane_change, cause
%   out_of_reach; from_lane -2, to_lane -1, direction left. (The world's behind(a),
%   at most 38500 - 3165 = 35335 < 36150, is not possible either: nothing missed.)
% - a: accelerated_unseen, believed_x = cm(26000), actual_x = cm(28000), speed_then =
%   cms(2500), speed_now = cms(3500), last_fixation = ms(4000); front bumper 28225 <=
%   the ego's rear 29760: behind, side left.
now(80). step(79,80). clock(80,8000). clock(79,7900).
lane(-1). lane(-2).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180).
entity("b","car"). dimension("b",450,180).
automation_state(false,80). takeover_request(true,80). audio(false,80).
was(W,automation,false,80) :- view(W).
was(W,takeover_request,true,80) :- view(W).
was(W,curr_task(change_lane),true,80) :- view(W).
was(W,on_lane("ego",-2),true,80) :- view(W).
was(W,on_lane("a",-1),true,80) :- view(W).
was(W,on_lane("b",-1),true,80) :- view(W).
was(driver,known("a"),true,80). was(driver,perceived("a"),true,80).
was(driver,last_sensed("a"),4000,80). was(driver,last_fixation("a"),4000,80).
was(driver,known("b"),true,80). was(driver,perceived("b"),true,80).
was(driver,last_sensed("b"),7900,80). was(driver,last_fixation("b"),7900,80).
sensed("ego",-2,30000,-480,2500,80).
sensed("a",-1,28000,-160,3500,80). fixation("a",0,80).
sensed("b",-1,50000,-160,2500,80). fixation("b",0,80).
predicted("a",-1,26000,-160,2500,80). predicted("b",-1,50000,-160,2500,80).
row_first(-1,r("a",predicted),80). row_next(-1,r("a",predicted),r("a",sensed),80).
row_next(-1,r("a",sensed),r("b",predicted),80). row_next(-1,r("b",predicted),r("b",sensed),80).
row_first(-2,r("ego",sensed),80).
% must: reach(world,36150,38400,80)
% must: possible(driver,change_lane("ego",-2,-1,gap("a","b")),80)
% must: out_of_reach(world,gap("a","b"),80)
% must: because(impossible_lane_change,change_lane(-2,-1,gap("a","b")),out_of_reach,80)
% must: because(position_error,"a",accelerated_unseen,80)
% exact: because/4
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),out_of_reach,from_lane,-2,80)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),out_of_reach,to_lane,-1,80)
% must: detail(impossible_lane_change,change_lane(-2,-1,gap("a","b")),out_of_reach,direction,left,80)
% must: detail(position_error,"a",accelerated_unseen,believed_x,cm(26000),80)
% must: detail(position_error,"a",accelerated_unseen,actual_x,cm(28000),80)
% must: detail(position_error,"a",accelerated_unseen,speed_then,cms(2500),80)
% must: detail(position_error,"a",accelerated_unseen,speed_now,cms(3500),80)
% must: detail(position_error,"a",accelerated_unseen,last_fixation,ms(4000),80)
% must: detail(position_error,"a",accelerated_unseen,type,"car",80)
% must: detail(position_error,"a",accelerated_unseen,side,left,80)
% must: detail(position_error,"a",accelerated_unseen,position,behind,80)
% exact: detail/6
