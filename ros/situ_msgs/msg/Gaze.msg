# A 3D gaze ray in scene coordinates (docs/FORMATS.md frame key "gaze").
float64[3] origin      # [m]
float64[3] direction   # not necessarily normalised
