# The interpretation (L2) and projection (L3) of one view: `world` (sensed) or `driver` (believed).
string[] entities         # ids of the other vehicles in this view
Gap[] gaps
Relation[] relations
Fluent[] fluents
string[] events
LaneChange[] lane_changes
Position[] positions
LaneChange[] ego_lane_change   # the lane change the ego car makes in this frame: 0 or 1 element
                               # (JSON null when empty); its target_position is NaN
