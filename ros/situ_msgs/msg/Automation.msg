# The ego automation (Table 1 "Ego Automation"; docs/FORMATS.md frame key "automation").
bool takeover_request
float64 time_until_odd_boundary   # [s]
int32 criticality_level
string takeover_reason   # "" when there is none (JSON null or "")
bool ego_automation_state
