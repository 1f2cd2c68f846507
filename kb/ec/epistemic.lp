% ============================================================================
% ec/epistemic.lp -- the driver's knowledge (the Memory model of SituMODEL),
% in the spirit of the Epistemic Event Calculus (Miller, Morgenstern & Patkos
% 2013; Ma et al. 2014): the driver's beliefs are the fluents of the driver view
% and change only through the driver's own sensing.
%
% Input : fixation/4, sensed/6, clock/2, audio/2, automation_state/2,
%         takeover_request/2, was/4 (carried), step/2, now/1.
% Output: sense/2, forgets/2, retained/2, obs/4 for the driver view, the
%         events sense(E), forget(E), out_of_scope(E) and the fluents known(E),
%         perceived(E), last_sensed(E) of the driver view. (A forgotten entity
%         leaves the driver view, so tasks/takeover.lp's leave(E) ends its
%         believed on_lane.)
%
% Sensing: a fixation above the fixation threshold that lasts at least the
% minimal fixation time. It initiates knowledge of the entity and of its state
% (its lane and position). Knowledge persists while the entity is not looked
% at: it stays in memory, its position extrapolated by the host's Kalman
% filter, and its believed lane stays the lane it was last seen on, right or
% wrong. Without a fixation for longer than the retention time it is
% forgotten. Hearing the take-over chime is sensing too.
% ============================================================================

%*! fixation_threshold
A fixation probability above this (percent) counts as having looked at the object.
*%
#const fixation_threshold = 50.

%*! fixation_min_ms
The shortest fixation (ms) that counts as perceiving an object (0: the probability alone decides, as in the paper).
*%
#const fixation_min_ms = 0.

%*! retention_ms
An object not fixated for longer than this (ms) is forgotten.
*%
#const retention_ms = 8000.

%*! sense(E,T)
The driver perceives entity E at frame T (a fixation over the threshold on a vehicle the sensors see).
*%
sense(E, T) :- fixation(E, P, D, T), P > fixation_threshold, D >= fixation_min_ms,
               sensed(E, _, _, _, _, T), not ego(E).

occurs_at(driver, sense(E), T) :- sense(E, T).
initiates(driver, sense(E), known(E), true, T)     :- occurs_at(driver, sense(E), T).
initiates(driver, sense(E), perceived(E), true, T) :- occurs_at(driver, sense(E), T).
initiates(driver, sense(E), last_sensed(E), Ms, T) :- occurs_at(driver, sense(E), T), clock(T, Ms).

%*! forget(E)
Event: the driver forgets E, not having fixated it for longer than retention_ms.
*%
forgets(E, T) :- was(driver, known(E), true, T), not sense(E, T),
                 was(driver, last_sensed(E), Ms0, T), clock(T, Ms), Ms - Ms0 > retention_ms.
occurs_at(driver, forget(E), T) :- forgets(E, T).
terminates(driver, forget(E), known(E), T)       :- occurs_at(driver, forget(E), T).
terminates(driver, forget(E), last_sensed(E), T) :- occurs_at(driver, forget(E), T).

%*! out_of_scope(E)
Event: E has been perceived once but is neither sensed nor remembered any more, so the driver's record of it is dropped (keeps the carried state bounded on long drives).
*%
%*! retained(E,T)
E was in the driver's memory at the previous frame and is not forgotten at T.
*%
retained(E, T) :- was(driver, known(E), true, T), not forgets(E, T).
occurs_at(driver, out_of_scope(E), T) :- was(driver, perceived(E), true, T), not sensed(E, _, _, _, _, T),
                                         not sense(E, T), not retained(E, T).
terminates(driver, out_of_scope(E), perceived(E), T) :- occurs_at(driver, out_of_scope(E), T).

% What the driver observes of the ego vehicle and the HMI (obs/4 in the driver view).
% The driver knows whether they or the automation drive (they switch it).
obs(driver, automation, B, T) :- automation_state(B, T).
% Hearing is sensing: the chime is heard while it sounds.
obs(driver, audio_signal, B, T) :- audio(B, T).
% The driver learns of the take-over request from the chime, and that it is
% over when the vehicle withdraws it.
obs(driver, takeover_request, true, T)  :- takeover_request(true, T), audio(true, T).
obs(driver, takeover_request, false, T) :- takeover_request(false, T).
