% A highway carriageway of lanes -1 (fast, next to the median) .. -3 (slow).
lane(-1). lane(-2). lane(-3).
% must: adjacent(-1,-2)
% must: adjacent(-2,-1)
% must: adjacent(-2,-3)
% must: left_of(-1,-2)
% must: left_of(-2,-3)
% must_not: adjacent(-1,-3)
% must_not: left_of(-3,-2)
% must_not: adjacent(-1,-1)
