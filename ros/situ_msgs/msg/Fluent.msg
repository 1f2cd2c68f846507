# A fluent that holds at this frame (Table 2 of the paper), e.g. curr_task(change_lane).
string fluent
string value      # its value as JSON text: "true", "false", a number or a quoted string
