% A lane end exactly 20 km ahead still counts for the time left (the doc: "more than 20 km
% ahead does not count"; 2000000 x 1000 fits in 32 bits): front bumper at 10240, lane end at
% 2010240, 25 m/s: 2000000 x 1000 / 2500 = 800000 ms left, far outside the 10 s horizon.
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2). lane_end(-2,2010240).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(false,1). audio(false,1).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: time_budget(800000,1)
% must: time_left(800000,1)
% must: urgency(0,1)
% must_not: urgent(1)
