% ============================================================================
% domain/order.lp -- who follows whom on a lane, in each view.
%
% Input : row_next/4, row_first/3 (the host's station order of the candidate
%         rows of each lane), in_view/3 (domain/scene.lp).
% Output: next/4, first/4, last/4.
%
% The host lists the candidate rows of a lane in station order once; here each
% view walks that chain, skipping the rows it does not hold. Every row is
% skipped by at most one walk per view, so grounding is linear in the number of
% rows (a "no vehicle in between" rule over all triples would be cubic, a
% #min over all vehicles of a lane quadratic).
% ============================================================================

% walk(W,A,R,T): walking forward from row A (in view W), R is the next candidate row.
walk(W, A, R, T)  :- in_view(W, A, T), row_next(_, A, R, T).
walk(W, A, R2, T) :- walk(W, A, R, T), not in_view(W, R, T), row_next(_, R, R2, T).

% walk_start(W,L,R,T): walking from the rear end of lane L.
walk_start(W, L, R, T)  :- view(W), row_first(L, R, T).
walk_start(W, L, R2, T) :- walk_start(W, L, R, T), not in_view(W, R, T), row_next(L, R, R2, T).

next_row(W, A, B, T) :- walk(W, A, B, T), in_view(W, B, T).

%*! next(W,A,B,T)
In view W, B is the entity directly ahead of A on their lane (nothing in between in that view).
*%
next(W, A, B, T) :- next_row(W, r(A,_), r(B,_), T).

%*! first(W,L,E,T)
E is the rearmost entity of lane L in view W.
*%
first(W, L, E, T) :- walk_start(W, L, r(E,K), T), in_view(W, r(E,K), T).

%*! last(W,L,E,T)
E is the frontmost entity of lane L in view W.
*%
last(W, L, E, T) :- at(W, E, L, _, _, _, T), not next(W, E, _, T).
