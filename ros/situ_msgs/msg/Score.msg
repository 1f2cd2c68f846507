# The score of one awareness level the KB defines (score/3): l1, l2, l3, or a level a rule adds.
string level      # e.g. "l1"
float64 value     # in [0, 1]
