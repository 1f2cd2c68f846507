# One SAGAT query of the KB (sagat/5): the sensed scene's answer (truth) and the driver's (predicted).
string query      # e.g. where(c8), lane_change_possible(left) (the KB's vocabulary, open)
int32 level       # the situation-awareness level it probes (1, 2, 3)
string truth      # the world view's answer (several joined by "|"); "" = null (no answer)
string predicted  # the driver view's answer; "" = null
