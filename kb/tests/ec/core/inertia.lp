% Textbook cases of the step-form event calculus (no sensing involved):
% f persists by inertia; g is terminated; h is initiated; k is initiated and
% terminated at the same step (initiation wins); two events at once; a
% functional fluent takes a new value and loses the old one; r is released.
now(1). step(0,1). clock(1,1000).
was(world,f,true,1).
was(world,g,true,1).
was(world,speed_class,slow,1).
was(world,r,true,1).
occurs_at(world,e1,1). occurs_at(world,e2,1). occurs_at(world,e3,1).
terminates(world,e1,g,1).
initiates(world,e2,h,true,1).
initiates(world,e2,k,true,1). terminates(world,e3,k,1).
initiates(world,e3,speed_class,fast,1).
% an effect declared for another frame does not apply at 1
initiates(world,e1,f,false,2).
releases(world,r,1).
% must: holds_at(world,f,true,1)
% must: holds_at(world,h,true,1)
% must: holds_at(world,k,true,1)
% must: holds_at(world,speed_class,fast,1)
% must: was(world,g,true,1)
% must_not: holds_at(world,g,true,1)
% must_not: holds_at(world,speed_class,slow,1)
% must_not: holds_at(world,r,true,1)
% must_not: holds_at(world,f,false,1)
% must_not: first_frame(1)
% The KB's fluents with a unit (fluent_unit/2), at every frame: their times are on the clock in ms.
% must: value_unit(last_sensed,ms,1)
% must: value_unit(last_fixation,ms,1)
% must: value_unit(last_look,ms,1)
% must: value_unit(sensed_since,ms,1)
% must: value_unit(last_mirror_check,ms,1)
% exact: value_unit/3
