# What the driver makes of one vehicle (the KB's vehicle_status/3).
string id
string status     # e.g. known, wrong, missed, not_relevant (the KB's vocabulary, open)
