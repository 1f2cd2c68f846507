# One element on which the driver's picture diverges from the sensed scene.
string kind       # e.g. unperceived_vehicle, forgotten_vehicle, position_error, wrong_lane,
                  # phantom_gap, impossible_lane_change, missed_lane_change (the KB's vocabulary, open)
string element    # a vehicle id, or e.g. "gap(v1,v3)", "change_lane(-2,-1,gap(v1,v3))"
int32 priority    # higher first
Cause[] because   # why (the KB's tasks/explain.lp), sorted by cause kind
string message    # the divergence in words (the message templates); "" = null
