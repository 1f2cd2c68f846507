# One frame of scene data (docs/FORMATS.md frame line; Table 1 of the paper), on /situ/scene.
# header.stamp is the ROS time the frame was taken; `t` is the scenario time in seconds
# (strictly increasing) that the assessment uses.
std_msgs/Header header
float64 t                 # [s]
Ego ego
Automation automation
Vehicle[] vehicles
bool has_audio_signal     # false: "audio_signal" is absent from the frame
bool audio_signal         # the take-over chime is sounding
bool has_gaze             # false: "gaze" is absent from the frame
Gaze gaze
