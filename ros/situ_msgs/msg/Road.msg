# The road (docs/FORMATS.md optional first line {"road": {...}}). Publish it latched on /situ/road.
std_msgs/Header header
int32[] lanes          # OpenDRIVE lane ids; empty = not given (the lanes the vehicles use)
LaneEnd[] lane_ends
