% A recording that starts during a take-over request while the automation still drives: the
% task is building situation awareness, and not yet the lane change (that starts with
% takeover_manual). Same in the driver view, which hears the chime.
now(0). clock(0,0).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190).
sensed("ego",-3,10000,-800,2500,0).
row_first(-3,r("ego",sensed),0).
automation_state(true,0). takeover_request(true,0). audio(true,0). time_until_odd_boundary(8000,0).
% exact: holds_at/4
% must: holds_at(world,automation,true,0)
% must: holds_at(world,takeover_request,true,0)
% must: holds_at(world,audio_signal,true,0)
% must: holds_at(world,curr_task(build_sit_aware),true,0)
% must: holds_at(world,on_lane("ego",-3),true,0)
% must: holds_at(world,sensed_since("ego"),0,0)
% must: holds_at(driver,automation,true,0)
% must: holds_at(driver,takeover_request,true,0)
% must: holds_at(driver,audio_signal,true,0)
% must: holds_at(driver,curr_task(build_sit_aware),true,0)
% must: holds_at(driver,on_lane("ego",-3),true,0)
