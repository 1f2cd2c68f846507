# The spatial relation of one vehicle to the ego car (docs/FORMATS.md "relations").
# The contract keys `long` and `lane` are spelled `longitudinal` and `lane`
# (`long` is a C++ keyword); JSON null is the empty string / 0.
string id
string longitudinal   # ahead, behind, overlapping
string lane           # same, left, right, or "" (null: a farther lane)
int32 order           # 1 + vehicles in between; 0 = null (overlapping)
