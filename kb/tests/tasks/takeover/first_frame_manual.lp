% A recording that starts with the driver driving manually and no take-over request: no
% take-over is going on, so there is no lane-change task (nor building situation awareness).
now(0). clock(0,0).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
sensed("ego",-3,10000,-800,2500,0).
row_first(-3,r("ego",sensed),0).
automation_state(false,0). takeover_request(false,0). audio(false,0). time_until_odd_boundary(0,0).
% must: holds_at(world,automation,false,0)
% must: holds_at(driver,automation,false,0)
% must_not: holds_at(_,curr_task(_),_,0)
