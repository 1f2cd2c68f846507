# The ego vehicle (Table 1 "Ego Vehicle" of the paper; docs/FORMATS.md frame key "ego").
# Road-aligned frame: x along the road (station), y to the left, z up; SI units.
# Field names follow the contract; `ID` is spelled `id` (ROS 2 requires lower-case field names).
string id
string type
float64[3] position        # centre of the vehicle [m]
float64[3] orientation     # roll, pitch, yaw [rad]
float64[3] velocities      # [m/s]
bool indicator_left
bool indicator_right
float64 acceleration       # [m/s^2]
float64 current_speed_limit  # as the source gives it (e.g. 120)
int32 current_lane         # OpenDRIVE lane id (never 0)
bool has_dimension         # false: `dimension` is absent (the default 4.8 x 1.9 x 1.5 m applies)
float64[3] dimension       # length, width, height [m]
