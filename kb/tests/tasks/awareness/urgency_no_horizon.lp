% With urgency_horizon_ms = 0 nothing is urgent before the time is up, and "no time left"
% (exactly 0 ms before the ODD boundary) still gives the full prio_urgency_max = 80.
% const: urgency_horizon_ms=0
now(1). step(0,1). clock(1,1000).
lane(-1). lane(-2).
ego("ego"). dimension("ego",480,190).
automation_state(true,1). takeover_request(false,1). audio(false,1). time_until_odd_boundary(0,1).
sensed("ego",-2,10000,-480,2500,1).
row_first(-2,r("ego",sensed),1).
% must: time_left(0,1)
% must: urgent(1)
% must: urgency(80,1)
% exact: urgency/2
