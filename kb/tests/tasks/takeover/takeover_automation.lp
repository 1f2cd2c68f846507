% The automation takes control back: the take-over tasks end.
now(9). step(8,9). clock(9,9000).
automation_state(true,9). takeover_request(false,9). audio(false,9).
was(world,automation,false,9). was(world,curr_task(change_lane),true,9). was(world,takeover_request,true,9).
% must: occurs_at(world,takeover_automation,9)
% must: occurs_at(world,takeover_request_end,9)
% must: holds_at(world,automation,true,9)
% must: holds_at(world,takeover_request,false,9)
% must_not: holds_at(world,curr_task(change_lane),true,9)
