# A vehicle's position in a view (the driver view holds believed positions).
string id
int32 lane
float64 x         # station [m]
float64 y         # lateral offset [m]
float64 speed     # along the road [m/s]
float64 length    # [m]
float64 width     # [m]
