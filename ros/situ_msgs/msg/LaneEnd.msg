# A lane ends at station x (CONTRACT.md road key "lane_ends").
int32 lane     # OpenDRIVE lane id
float64 x      # station [m]
