% At the first frame nothing is carried; initially/3 gives the starting values.
now(0). clock(0,0).
initially(world,f,true).
% must: first_frame(0)
% must: holds_at(world,f,true,0)
% must_not: holds_at(world,g,true,0)
