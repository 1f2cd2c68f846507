% Effect axioms act only through an occurrence: initiates/terminates declare what an
% event would do at frame 1, but e9 does not occur at 1 (no occurs_at), so nothing
% changes: f and g keep their carried values by inertia (neither is "changed"), and h,
% which only e9 would initiate, gets no value. (A textbook case like inertia.lp: the
% KB's own effect axioms all require their event's occurrence, so a real scene cannot
% show this; it pins the calculus for effect axioms written without that guard.)
now(1). step(0,1). clock(0,900). clock(1,1000).
was(world,f,true,1).
was(world,g,true,1).
initiates(world,e9,f,false,1).
terminates(world,e9,g,1).
initiates(world,e9,h,true,1).
% exact: holds_at/4
% must: holds_at(world,f,true,1)
% must: holds_at(world,g,true,1)
% must_not: changed(world,_,1)
