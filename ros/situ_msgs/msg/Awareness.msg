# The comparison of the driver's picture with the sensed scene.
float64 l1                 # perception score in [0, 1]; NaN = null
float64 l2                 # interpretation score in [0, 1]; NaN = null
float64 l3                 # projection score in [0, 1]; NaN = null
Divergence[] divergences   # highest priority first
string attention_target    # the element of the first divergence; "" = null
string[] fixated           # ids the driver fixated in this frame
