% ============================================================================
% domain/free_space.lp -- free locations on a lane (paper §3.2, Event Anticipation).
%
% Input : gap/3, gap_lane/4, first/4, last/4, front/4, rear/4, lane/1,
%         usable_to/2 (domain/lanes.lp), at/7, ego/1.
% Output: free/4, free_from/4, free_to/4.
%
% A free location on lane L is a gap, the free space behind the last
% (rearmost) vehicle, ahead of the first (frontmost) vehicle, or the whole lane
% when no vehicle is on it. Its extent is bounded by the neighbouring bumpers
% and by the end of the lane; a location that lies wholly past the end of its
% lane is not free. The ego vehicle's own place is no free location.
% ============================================================================

occupied(W, L, T) :- at(W, _, L, _, _, _, T), view(W).

candidate_free(W, L, gap(A,B), T)  :- gap(W, gap(A,B), T), gap_lane(W, gap(A,B), L, T).
candidate_free(W, L, behind(E), T) :- first(W, L, E, T), not ego(E).
candidate_free(W, L, ahead(E), T)  :- last(W, L, E, T), not ego(E).
candidate_free(W, L, empty(L), T)  :- lane(L), view(W), now(T), not occupied(W, L, T).

%*! free_from(W,Loc,S,T)
The free location Loc starts at station S (the front bumper of the vehicle behind it). Open-ended locations have no free_from.
*%
free_from(W, gap(A,B), S, T) :- candidate_free(W, _, gap(A,B), T), front(W, A, S, T).
free_from(W, ahead(E), S, T) :- candidate_free(W, _, ahead(E), T), front(W, E, S, T).

% The end of the free space before the lane's end.
space_to(W, gap(A,B), S, T)  :- candidate_free(W, _, gap(A,B), T), rear(W, B, S, T).
space_to(W, behind(E), S, T) :- candidate_free(W, _, behind(E), T), rear(W, E, S, T).
space_to(W, Loc, S, T)       :- candidate_free(W, L, Loc, T), usable_to(L, S).

%*! free_to(W,Loc,S,T)
The free location Loc ends at station S (the rear bumper of the vehicle ahead, or the end of the lane). Open-ended locations have no free_to.
*%
free_to(W, Loc, S, T) :- space_to(W, Loc, S, T), not space_shorter(W, Loc, S, T).
space_shorter(W, Loc, S, T) :- space_to(W, Loc, S, T), space_to(W, Loc, S2, T), S2 < S.

%*! free(W,L,Loc,T)
Loc is a free location on lane L in view W: gap(A,B), behind(E) (behind the rearmost vehicle E), ahead(E) (ahead of the frontmost vehicle E) or empty(L).
*%
free(W, L, Loc, T) :- candidate_free(W, L, Loc, T), not past_end(W, Loc, T).
past_end(W, Loc, T) :- free_from(W, Loc, From, T), free_to(W, Loc, To, T), To <= From.
