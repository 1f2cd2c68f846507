# Where a lane change would put the ego car (docs/FORMATS.md lane_changes[].location).
string kind       # gap (rear, front), behind (rear), ahead (front), empty (lane)
string rear       # "" when absent
string front      # "" when absent
int32 lane        # the empty lane; 0 when absent (0 is never a lane)
