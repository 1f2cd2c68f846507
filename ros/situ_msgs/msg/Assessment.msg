# The situation-awareness assessment of one frame (docs/FORMATS.md output object), on /situ/assessment.
# header.stamp is copied from the Scene message it assesses.
std_msgs/Header header
uint32 frame
float64 t                  # [s]
View world
View driver
Awareness awareness
bool stale                 # the previous assessment, carried because this frame was late
bool late                  # the solve missed its per-frame time budget
SagatQuery[] sagat         # the KB's SAGAT queries, sorted by query
