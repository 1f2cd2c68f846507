% ============================================================================
% ec/core.lp -- the discrete event calculus in step form, per view.
%
% Input : was/4 (the values at the previous frame, carried by the host),
%         step/2, now/1, occurs_at/3, initiates/5, terminates/4, releases/3,
%         initially/3 (from the task and epistemic files).
% Output: holds_at/4 at the current frame T, first_frame/1, value_unit/3.
%
% Fluents are functional: holds_at(W,F,V,T) says fluent F has value V in view
% W at frame T. An event at T takes effect at T (it happened between P and T):
%   - initiates(W,E,F,V,T): E occurring at T gives F the value V (and F loses
%                           every other value);
%   - terminates(W,E,F,T):  E occurring at T leaves F without a value;
%   - releases(W,F,T):    F is not carried by inertia at T (its value, if any,
%                         comes from state rules, e.g. the sensors).
% Otherwise F keeps its value from P (inertia). Effects carry the frame, as
% they may depend on it (last_sensed(E) takes the clock of the sensing), so
% several frames can be grounded together (e.g. on the command line). The
% host solves one step at a time, so its cost does not grow with the length of
% the drive.
% ============================================================================

#defined occurs_at/3.
#defined initiates/5.
#defined terminates/4.
#defined releases/3.
#defined initially/3.

%*! fluent_unit(F,U)
The values of the fluents named F are quantities in the KB's integer unit U: ms (a time on the drive's clock), cm or cms (cm/s). Declared beside the fluent; the output gives such values in SI (seconds, metres, m/s).
*%
#defined fluent_unit/2.

%*! value_unit(F,U,T)
At frame T the values of the fluents named F are in unit U (fluent_unit/2): for the host, which reads a frame's atoms.
*%
value_unit(F, U, T) :- fluent_unit(F, U), now(T).

%*! first_frame(T)
T is the first frame of the drive: no state is carried into it.
*%
first_frame(T) :- now(T), not step(_, T).

% An event at T changes F.
changed(W, F, T) :- occurs_at(W, E, T), initiates(W, E, F, _, T).
changed(W, F, T) :- occurs_at(W, E, T), terminates(W, E, F, T).

%*! holds_at(W,F,V,T)
Fluent F has value V in view W at frame T.
*%
holds_at(W, F, V, T) :- occurs_at(W, E, T), initiates(W, E, F, V, T).
holds_at(W, F, V, T) :- was(W, F, V, T), not changed(W, F, T), not releases(W, F, T).
holds_at(W, F, V, T) :- first_frame(T), initially(W, F, V).
