# One detail of a cause, e.g. since = 0.1 (s), position = "behind", vehicles = ["v1", "v3"].
string key
string value      # its value as JSON text: a number, a quoted string, true/false or a list of these
