% A recording that starts after the driver took over during a take-over request (automation
% off, request on, chime on): the status fluents start as observed, and the task the situation
% implies is the lane change, not building situation awareness (the driver already drives).
% The driver hears the chime, so the driver view starts the same way. The first frame has no
% events but the appearance of the ego car in each view.
now(0). clock(0,0).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
sensed("ego",-3,10000,-800,2500,0).
row_first(-3,r("ego",sensed),0).
automation_state(false,0). takeover_request(true,0). audio(true,0). time_until_odd_boundary(4000,0).
% exact: holds_at/4
% must: holds_at(world,automation,false,0)
% must: holds_at(world,takeover_request,true,0)
% must: holds_at(world,audio_signal,true,0)
% must: holds_at(world,curr_task(change_lane),true,0)
% must: holds_at(world,on_lane("ego",-3),true,0)
% must: holds_at(world,sensed_since("ego"),0,0)
% must: holds_at(driver,automation,false,0)
% must: holds_at(driver,takeover_request,true,0)
% must: holds_at(driver,audio_signal,true,0)
% must: holds_at(driver,curr_task(change_lane),true,0)
% must: holds_at(driver,on_lane("ego",-3),true,0)
% exact: occurs_at/3
% must: occurs_at(world,appear("ego"),0)
% must: occurs_at(driver,appear("ego"),0)
