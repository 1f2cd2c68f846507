% ============================================================================
% ec/epistemic.lp -- the driver's knowledge (the Memory model of SituMODEL),
% in the spirit of the Epistemic Event Calculus (Miller, Morgenstern & Patkos
% 2013; Ma et al. 2014): the driver's beliefs are the fluents of the driver view
% and change only through the driver's own sensing.
%
% Input : fixation/3, fixation_time/3, sensed/6, clock/2, step/2, audio/2,
%         automation_state/2, takeover_request/2, request_over/1
%         (tasks/takeover.lp), was/4 (carried), first_frame/1, now/1.
% Output: looks_at/2, dwell/3, sense/2, forgets/2, retained/2, memory/3, obs/4 for the
%         driver view, the events sense(E), forget(E), out_of_scope(E) and the
%         fluents known(E), perceived(E), last_sensed(E), gaze_on(E) of the
%         driver view. (A forgotten entity leaves the driver view, so
%         tasks/takeover.lp's leave(E) ends its believed on_lane.)
%
% Every perceptual decision is made here, once: the host passes the eye
% tracker's probabilities, durations and the audio channel as given.
% Sensing: a fixation above the fixation threshold that lasts at least the
% minimal fixation time. It initiates knowledge of the entity and of its state
% (its lane and position). Knowledge persists while the entity is not looked
% at: it stays in memory, its position extrapolated by the host's Kalman
% filter, and its believed lane stays the lane it was last seen on, right or
% wrong. Without a fixation for longer than the retention time it is
% forgotten. Hearing the take-over chime is sensing too.
% ============================================================================

%*! fixation_threshold
A fixation probability above this (percent) counts as looking at the object (looks_at/2).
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

%*! looks_at(E,T)
The driver's gaze is on entity E at frame T: its fixation probability (ppm, parts per million) is above fixation_threshold (percent). The host passes the probability rounded up to a whole ppm, which keeps this strict comparison exact.
*%
looks_at(E, T) :- fixation(E, P, T), P > fixation_threshold * 10000.

% A fixation whose duration the eye tracker gives (fixation_time/3) lasts that
% long; without it, the gaze has been on E since the frame before the first
% frame of the current run of frames with looks_at(E) (the gaze moved there in
% between), kept as the driver fluent gaze_on(E) = that time (ms).
timed(E, T) :- fixation_time(E, _, T).
gaze_since(E, On, T) :- looks_at(E, T), not timed(E, T), was(driver, gaze_on(E), On, T).
gaze_since(E, Ms, T) :- looks_at(E, T), not timed(E, T), not was(driver, gaze_on(E), _, T),
                        step(P, T), clock(P, Ms).
gaze_since(E, Ms, T) :- looks_at(E, T), not timed(E, T), first_frame(T), clock(T, Ms).
% gaze_on(E) is a state fluent: it holds exactly while the gaze stays on E.
holds_at(driver, gaze_on(E), On, T) :- gaze_since(E, On, T).
releases(driver, gaze_on(E), T) :- was(driver, gaze_on(E), _, T).

%*! dwell(E,D,T)
The driver's current fixation of E has lasted D ms at frame T (given by the eye tracker, or counted from the frames: see gaze_on(E)).
*%
dwell(E, D, T) :- looks_at(E, T), fixation_time(E, D, T).
dwell(E, Ms - On, T) :- gaze_since(E, On, T), clock(T, Ms).

%*! sense(E,T)
The driver perceives entity E at frame T: the gaze is on it (looks_at) for at least fixation_min_ms, and the sensors see it.
*%
sense(E, T) :- looks_at(E, T), dwell(E, D, T), D >= fixation_min_ms,
               sensed(E, _, _, _, _, T), not ego(E).

occurs_at(driver, sense(E), T) :- sense(E, T).
initiates(driver, sense(E), known(E), true, T)     :- occurs_at(driver, sense(E), T).
initiates(driver, sense(E), perceived(E), true, T) :- occurs_at(driver, sense(E), T).
initiates(driver, sense(E), last_sensed(E), Ms, T) :- occurs_at(driver, sense(E), T), clock(T, Ms).
fluent_unit(last_sensed, ms).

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
% Hearing is sensing: the chime is heard while it sounds. Without an audio
% channel in the input (no audio/2) the chime is unknown, not "on".
obs(driver, audio_signal, B, T) :- audio(B, T).

%*! chime_when_audio_unknown
1: a take-over request in a recording without an audio channel is taken as heard (requests come with a chime); 0: only a recorded chime tells the driver of a request.
*%
#const chime_when_audio_unknown = 1.

audio_known(T) :- audio(_, T).
%*! hears_request(T)
The driver learns of the active take-over request at frame T: the chime sounds, or the audio channel is unknown and chime_when_audio_unknown = 1.
*%
hears_request(T) :- takeover_request(true, T), not request_over(T), audio(true, T).
hears_request(T) :- takeover_request(true, T), not request_over(T), not audio_known(T),
                    chime_when_audio_unknown = 1.
% The driver learns of the take-over request from the chime, and that it is
% over when the vehicle withdraws it or it expires (the HMI shows it).
obs(driver, takeover_request, true, T)  :- hears_request(T).
obs(driver, takeover_request, false, T) :- request_over(T).

%*! memory(E,L,T)
After frame T the driver keeps E in memory, believed on lane L. The host's Kalman filter of E (host/situ/memory.py) lives while memory(E,_,T) holds and is set to the sensed state at each sense(E,T).
*%
memory(E, L, T) :- holds_at(driver, known(E), true, T), holds_at(driver, on_lane(E,L), true, T).
