% With no input at all the KB grounds (every input predicate is #defined in
% inputs.lp) and derives nothing about the scene.
% must: view(world)
% must: view(driver)
% must_not: now(0)
% must_not: score(l1,1000,0)
