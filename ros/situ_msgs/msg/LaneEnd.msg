# A lane ends at station x (docs/FORMATS.md road key "lane_ends").
int32 lane     # OpenDRIVE lane id
float64 x      # station [m]
