% A recording that starts with the automation driving and no take-over request: there is no
% task for the driver yet (curr_task needs a request), in either view.
now(0). clock(0,0).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
sensed("ego",-3,10000,-800,2500,0).
row_first(-3,r("ego",sensed),0).
automation_state(true,0). takeover_request(false,0). audio(false,0). time_until_odd_boundary(60000,0).
% must: holds_at(world,automation,true,0)
% must: holds_at(world,takeover_request,false,0)
% must_not: holds_at(_,curr_task(_),_,0)
