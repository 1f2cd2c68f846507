# A gap between two consecutive vehicles on one lane, `rear` behind `front`.
int32 lane
string rear
string front
float64 size      # bumper to bumper [m]
