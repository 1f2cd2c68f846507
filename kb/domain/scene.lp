% ============================================================================
% domain/scene.lp -- the two views of the scene (paper §3.2, S1-S2).
%
% Input : sensed/6, predicted/6, dimension/3, ego/1,
%         sense/2 and retained/2 (ec/epistemic.lp).
% Output: view/1, in_view/3, at/7, front/4, rear/4, vehicle/3, lane_of/4.
%
% Every entity position comes from a candidate row: r(E,sensed) (the sensors'
% ground truth) or r(E,predicted) (the driver's memory, extrapolated by the
% host's Kalman filter). The world view holds every sensed row. The driver view
% holds the ego vehicle, the sensed rows of the vehicles the driver fixates now,
% and the predicted rows of the vehicles still in memory and not fixated now.
% All later rules are written once for a view W in {world, driver}.
% ============================================================================

view(world; driver).

%*! in_view(W,R,T)
Candidate row R is part of view W at frame T.
*%
in_view(world, r(E,sensed), T)     :- sensed(E, _, _, _, _, T).
in_view(driver, r(E,sensed), T)    :- sensed(E, _, _, _, _, T), ego(E).
in_view(driver, r(E,sensed), T)    :- sensed(E, _, _, _, _, T), sense(E, T).
in_view(driver, r(E,predicted), T) :- predicted(E, _, _, _, _, T), retained(E, T), not sense(E, T).

%*! at(W,E,L,X,Y,V,T)
In view W at frame T entity E is on lane L at centre station X, lateral offset Y (cm), with speed V (cm/s): the data of its row in the view.
*%
at(W, E, L, X, Y, V, T) :- in_view(W, r(E,sensed), T), sensed(E, L, X, Y, V, T).
at(W, E, L, X, Y, V, T) :- in_view(W, r(E,predicted), T), predicted(E, L, X, Y, V, T).

%*! front(W,E,S,T)
The front bumper of E is at station S in view W.
*%
front(W, E, X + Len/2, T) :- at(W, E, _, X, _, _, T), dimension(E, Len, _).

%*! rear(W,E,S,T)
The rear bumper of E is at station S in view W.
*%
rear(W, E, X - Len/2, T)  :- at(W, E, _, X, _, _, T), dimension(E, Len, _).

%*! vehicle(W,E,T)
E is a vehicle other than the ego vehicle in view W (the contract's `entities`).
*%
vehicle(W, E, T) :- at(W, E, _, _, _, _, T), not ego(E).

%*! lane_of(W,E,L,T)
E is on lane L in view W at frame T.
*%
lane_of(W, E, L, T) :- at(W, E, L, _, _, _, T).
