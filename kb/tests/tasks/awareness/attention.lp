% The attention target is the element of the divergence with the highest priority, and
% among equal priorities the least (kind, element) in clingo's term order: here three
% divergences tie at 90 (kinds compared by name: forgotten < unperceived; then the element).
now(1).
divergence(unperceived_vehicle,"b",90,1). divergence(unperceived_vehicle,"a",90,1).
divergence(forgotten_vehicle,"c",90,1). divergence(position_error,"d",70,1).
% must: top_priority(90,1)
% must: attention_target("c",1)
% exact: attention_target/2
