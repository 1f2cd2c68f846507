% The bounds of each free location, exactly: where it starts (the front bumper of the
% vehicle behind it) and where it ends (the nearer of the rear bumper of the vehicle
% ahead and the lane's end). Open-ended sides have no bound.
% Lane -1 ends at 300 m. Cars 450 cm long: "a" at 50 m (4775 .. 5225 cm), "b" at
% 150 m (14775 .. 15225 cm). The ego (alone on -2, which does not end) leaves no free
% location on its lane.
%   gap(a,b):  from a's front 5225; to min(b's rear 14775, end 30000) = 14775.
%   behind(a): no start; to min(a's rear 4775, end 30000) = 4775.
%   ahead(b):  from b's front 15225; to the lane's end 30000 (> 15225: free).
% The driver view holds only the ego, so lane -1 is empty there: empty(-1) ends at
% the lane's end 30000 and has no start. No location starts or ends at the ego.
now(1). step(0,1). clock(0,900). clock(1,1000).
lane(-1). lane(-2). lane_end(-1,30000).
ego("ego"). entity("ego","car"). dimension("ego",480,190).
entity("a","car"). dimension("a",450,180). entity("b","car"). dimension("b",450,180).
sensed("ego",-2,10000,-480,3000,1).
sensed("a",-1,5000,-160,3000,1). sensed("b",-1,15000,-160,3000,1).
row_first(-2,r("ego",sensed),1).
row_first(-1,r("a",sensed),1). row_next(-1,r("a",sensed),r("b",sensed),1).
automation_state(true,1). takeover_request(false,1).
% exact: free_from/4
% must: free_from(world,gap("a","b"),5225,1)
% must: free_from(world,ahead("b"),15225,1)
% exact: free_to/4
% must: free_to(world,gap("a","b"),14775,1)
% must: free_to(world,behind("a"),4775,1)
% must: free_to(world,ahead("b"),30000,1)
% must: free_to(driver,empty(-1),30000,1)
% exact: free/4
% must: free(world,-1,gap("a","b"),1)
% must: free(world,-1,behind("a"),1)
% must: free(world,-1,ahead("b"),1)
% must: free(driver,-1,empty(-1),1)
