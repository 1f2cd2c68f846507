% A lane that ends (construction site): usable up to its nearest end; other lanes do not end.
lane(-1). lane(-2). lane(-3).
lane_end(-3, 120000). lane_end(-3, 90000).
% must: usable_to(-3,90000)
% must_not: usable_to(-3,120000)
% must_not: usable_to(-2,90000)
