# The comparison of the driver's picture with the sensed scene.
float64 l1                 # perception score in [0, 1]; NaN = null or absent
float64 l2                 # interpretation score in [0, 1]; NaN = null or absent
float64 l3                 # projection score in [0, 1]; NaN = null or absent
Divergence[] divergences   # highest priority first
string attention_target    # where to direct the driver's attention (the KB's attention_target,
                           # normally the first divergence's element); "" = null
string[] fixated           # ids the driver fixated in this frame
Score[] scores             # every level the KB scores (l1, l2, l3 and any other; JSON awareness.levels),
                           # sorted by level; value NaN = null (the level does not apply in this frame)
string[] relevant          # ids of the vehicles relevant to the ego car
VehicleStatus[] vehicle_status   # per vehicle what the driver makes of it, sorted by id
string[] gaze_targets       # what the driver's gaze landed on in this frame (the KB's gaze_target/2: a vehicle
                           # id, a mirror, shoulder, ...; the report's gaze timeline), sorted
