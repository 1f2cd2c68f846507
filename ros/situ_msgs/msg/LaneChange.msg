# A lane change of the ego car possible in a view (the projection, L3).
# The contract keys `from` and `to` are spelled `from_lane` and `to_lane` (`from` is a Python keyword).
int32 from_lane
int32 to_lane
Location location
float64 target_position   # the station the ego car would take [m]; NaN = null
