# One eye-tracker gaze sample (docs/FORMATS.md "Gaze samples": the {"gaze_sample": {...}} line), on
# /situ/gaze. A tracker publishes at its own rate (60-250 Hz); `situ ros` merges the samples with
# the scenes by `t`, as `situ run --gaze FILE` merges a gaze file.
# header.stamp is the ROS time the sample was taken; `t` is the scenario time in seconds (the
# scenes' clock), strictly increasing.
std_msgs/Header header
float64 t              # [s]
string frame           # "ego" (the ego car's frame: x forward, y left, z up) or "scene"
float64[3] origin      # the eye [m]
float64[3] direction   # the gaze direction, not necessarily normalised (zero with confidence 0)
float64 confidence     # in [0, 1]; below the detector's min_confidence the sample is no gaze (a blink)
