# One cause of a divergence (the KB's because/4), with its details (detail/6) in SI units.
string kind       # e.g. never_fixated, forgotten (the KB's vocabulary, open)
Detail[] details  # in the order of the assessment (sorted by key)
