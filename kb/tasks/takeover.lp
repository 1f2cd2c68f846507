% ============================================================================
% tasks/takeover.lp -- the take-over task: events and fluents of Table 2.
%
% Input : automation_state/2, takeover_request/2, time_until_odd_boundary/2,
%         audio/2 (sensed), obs/4 of
%         the driver view (ec/epistemic.lp), lane_of/4, next/4, first/4,
%         last/4 (domain), was/4, first_frame/1 (ec/core.lp), ego/1.
% Output: request_over/1, ego_lane_change/5, obs/4 of the world view; the events audio_signal_start,
%         audio_signal_end, takeover_request_start, takeover_request_end,
%         takeover_manual, takeover_automation, change_lane(E,L1,L2,Loc),
%         appear(E), leave(E); the fluents automation, audio_signal,
%         takeover_request (true/false), curr_task(Task) and on_lane(E,L)
%         (true while they hold).
%
% The same rules run for both views: in the world view on the sensed data, in
% the driver view on what the driver observes (ec/epistemic.lp) and on the
% lanes the driver believes the vehicles to be on.
% ============================================================================

%*! request_over(T)
No take-over request is active at frame T: the vehicle withdrew it (takeover_request false), or it expired (the time until the ODD boundary ran out while it was still flagged).
*%
request_over(T) :- takeover_request(false, T).
request_over(T) :- takeover_request(true, T), time_until_odd_boundary(Ms, T), Ms <= 0.

% The sensors observe everything in the world view.
obs(world, automation, B, T)          :- automation_state(B, T).
obs(world, audio_signal, B, T)        :- audio(B, T).
obs(world, takeover_request, true, T) :- takeover_request(true, T), not request_over(T).
obs(world, takeover_request, false, T) :- request_over(T).

%*! status(F)
F is a true/false fluent that follows an observation of the vehicle or the HMI: automation, audio_signal, takeover_request.
*%
status(automation; audio_signal; takeover_request).

% At the first frame the status fluents start as observed, and the task as the
% situation implies.
initially(W, F, B) :- status(F), obs(W, F, B, T), first_frame(T).
initially(W, curr_task(build_sit_aware), true) :- first_frame(T),
    obs(W, takeover_request, true, T), obs(W, automation, true, T).
initially(W, curr_task(change_lane), true) :- first_frame(T),
    obs(W, takeover_request, true, T), obs(W, automation, false, T).

% A status fluent switches with an observation that differs from its value.
switch_on(W, F, T)  :- status(F), obs(W, F, true, T),  not was(W, F, true, T), not first_frame(T).
switch_off(W, F, T) :- status(F), obs(W, F, false, T), was(W, F, true, T).

%*! audio_signal_start
Event: the take-over chime starts (heard, in the driver view).
*%
occurs_at(W, audio_signal_start, T) :- switch_on(W, audio_signal, T).
initiates(W, audio_signal_start, audio_signal, true, T) :- occurs_at(W, audio_signal_start, T).

%*! audio_signal_end
Event: the take-over chime stops.
*%
occurs_at(W, audio_signal_end, T) :- switch_off(W, audio_signal, T).
initiates(W, audio_signal_end, audio_signal, false, T) :- occurs_at(W, audio_signal_end, T).

%*! takeover_request_start
Event: the vehicle requests the driver to take over (in the driver view: the driver learns of it). Starts the task of building situation awareness.
*%
occurs_at(W, takeover_request_start, T) :- switch_on(W, takeover_request, T).
initiates(W, takeover_request_start, takeover_request, true, T) :- occurs_at(W, takeover_request_start, T).
initiates(W, takeover_request_start, curr_task(build_sit_aware), true, T) :-
    occurs_at(W, takeover_request_start, T), not obs(W, automation, false, T).
% A request that reaches a driver who already drives (took over before hearing
% it) calls for the lane change at once, as at a first frame.
initiates(W, takeover_request_start, curr_task(change_lane), true, T) :-
    occurs_at(W, takeover_request_start, T), obs(W, automation, false, T).

%*! takeover_request_end
Event: the take-over request is withdrawn or expired. While the automation still drives, it ends the task of building situation awareness: no take-over is due any more.
*%
occurs_at(W, takeover_request_end, T) :- switch_off(W, takeover_request, T).
initiates(W, takeover_request_end, takeover_request, false, T) :- occurs_at(W, takeover_request_end, T).
terminates(W, takeover_request_end, curr_task(build_sit_aware), T) :-
    occurs_at(W, takeover_request_end, T), not obs(W, automation, false, T).

% A take-over request is active in view W at T (known before; one that starts at
% the take-over gives the lane-change task through takeover_request_start).
tor_active(W, T) :- was(W, takeover_request, true, T).

%*! takeover_manual
Event: the driver takes over control: the fluent automation was true and the sensed automation state is false. Initiates curr_task(change_lane) (when a take-over was requested), terminates automation and curr_task(build_sit_aware).
*%
occurs_at(W, takeover_manual, T) :- was(W, automation, true, T), obs(W, automation, false, T).
initiates(W, takeover_manual, automation, false, T) :- occurs_at(W, takeover_manual, T).
initiates(W, takeover_manual, curr_task(change_lane), true, T) :- occurs_at(W, takeover_manual, T), tor_active(W, T).
terminates(W, takeover_manual, curr_task(build_sit_aware), T) :- occurs_at(W, takeover_manual, T).

%*! takeover_automation
Event: the automation takes over control again. Ends the take-over tasks.
*%
occurs_at(W, takeover_automation, T) :- was(W, automation, false, T), obs(W, automation, true, T).
initiates(W, takeover_automation, automation, true, T) :- occurs_at(W, takeover_automation, T).
terminates(W, takeover_automation, curr_task(change_lane), T)     :- occurs_at(W, takeover_automation, T).
terminates(W, takeover_automation, curr_task(build_sit_aware), T) :- occurs_at(W, takeover_automation, T).

% ---------------------------------------------------------------------------
% on_lane(E,L) and the lane-change event of any entity.

%*! appear(E)
Event: E enters the view (first sensed, or perceived again after being forgotten). Initiates on_lane.
*%
on_some_lane(W, E, T) :- was(W, on_lane(E,_), true, T).
occurs_at(W, appear(E), T) :- lane_of(W, E, _, T), not on_some_lane(W, E, T).
initiates(W, appear(E), on_lane(E,L), true, T) :- occurs_at(W, appear(E), T), lane_of(W, E, L, T).

%*! leave(E)
Event: E leaves the view (out of sensor range, or forgotten by the driver). Ends on_lane.
*%
occurs_at(W, leave(E), T) :- on_some_lane(W, E, T), view(W), not lane_of(W, E, _, T).
terminates(W, leave(E), on_lane(E,L), T) :- occurs_at(W, leave(E), T), was(W, on_lane(E,L), true, T).

%*! change_lane(E,L1,L2,Loc)
Event: entity E changed from lane L1 to lane L2 into the location Loc: gap(A,B) between two vehicles, behind(B) (behind the rearmost vehicle B), ahead(A) (ahead of the frontmost vehicle A) or empty(L2). In the driver view it is seen only when the driver looks at E again.
*%
lane_switch(W, E, L1, L2, T) :- was(W, on_lane(E,L1), true, T), lane_of(W, E, L2, T), L1 != L2.
occurs_at(W, change_lane(E,L1,L2,Loc), T) :- lane_switch(W, E, L1, L2, T), moved_into(W, E, L2, Loc, T).
initiates(W, change_lane(E,L1,L2,Loc), on_lane(E,L2), true, T) :- occurs_at(W, change_lane(E,L1,L2,Loc), T).
terminates(W, change_lane(E,L1,L2,Loc), on_lane(E,L1), T)      :- occurs_at(W, change_lane(E,L1,L2,Loc), T).
%*! ego_lane_change(W,L1,L2,Loc,T)
In view W the ego vehicle changed from lane L1 to lane L2 into location Loc at frame T (its change_lane event, for studies).
*%
ego_lane_change(W, L1, L2, Loc, T) :- occurs_at(W, change_lane(E,L1,L2,Loc), T), ego(E).
% The ego vehicle's own lane change completes the lane-change task.
terminates(W, change_lane(E,L1,L2,Loc), curr_task(change_lane), T) :- occurs_at(W, change_lane(E,L1,L2,Loc), T), ego(E).

% The location a lane-changing entity moved into: its new neighbours on the new lane.
has_behind(W, E, T) :- lane_switch(W, E, _, _, T), next(W, _, E, T).
has_ahead(W, E, T)  :- lane_switch(W, E, _, _, T), next(W, E, _, T).
moved_into(W, E, L, gap(A,B), T)  :- lane_switch(W, E, _, L, T), next(W, A, E, T), next(W, E, B, T).
moved_into(W, E, L, behind(B), T) :- lane_switch(W, E, _, L, T), next(W, E, B, T), not has_behind(W, E, T).
moved_into(W, E, L, ahead(A), T)  :- lane_switch(W, E, _, L, T), next(W, A, E, T), not has_ahead(W, E, T).
moved_into(W, E, L, empty(L), T)  :- lane_switch(W, E, _, L, T), not has_behind(W, E, T), not has_ahead(W, E, T).
