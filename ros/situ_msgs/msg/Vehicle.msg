# Another vehicle of the scene (Table 1 "Other Vehicles"; docs/FORMATS.md frame key "vehicles").
# `ID` is spelled `id` (ROS 2 requires lower-case field names).
string id
string type
float64[3] position        # centre of the vehicle [m]
float64[3] orientation     # roll, pitch, yaw [rad]
float64[3] velocities      # [m/s]
float64[3] acceleration    # [m/s^2]
float64[3] dimension       # length, width, height [m]
int32 lane                 # OpenDRIVE lane id (never 0)
float64 fixation_probability   # in [0, 1]; NaN = absent (no eye-tracking data for it)
float64 fixation_time          # duration of the current fixation [ms]; NaN = absent
