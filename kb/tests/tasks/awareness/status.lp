% Each sensed vehicle's status: "k" relevant and believed right (known), "w" believed
% 10 m off (wrong: a position error), "u" relevant and not believed (missed).
now(1). step(0,1). clock(1,1000).
lane(-2). lane(-3).
ego("ego"). dimension("ego",480,190). dimension("k",450,180). dimension("w",450,180). dimension("u",450,180).
automation_state(true,1). takeover_request(false,1). audio(false,1).
was(world,automation,true,1). was(world,takeover_request,false,1).
sensed("ego",-3,10000,-800,2500,1).
sensed("k",-3,13000,-800,2500,1). sensed("w",-2,16000,-480,2500,1). sensed("u",-2,5000,-480,2500,1).
was(driver,known("k"),true,1). was(driver,perceived("k"),true,1). was(driver,last_sensed("k"),500,1).
was(driver,known("w"),true,1). was(driver,perceived("w"),true,1). was(driver,last_sensed("w"),500,1).
was(driver,on_lane("k",-3),true,1). was(driver,on_lane("w",-2),true,1).
predicted("k",-3,13000,-800,2500,1). predicted("w",-2,15000,-480,2500,1).
row_first(-3,r("ego",sensed),1). row_next(-3,r("ego",sensed),r("k",predicted),1). row_next(-3,r("k",predicted),r("k",sensed),1).
row_first(-2,r("u",sensed),1). row_next(-2,r("u",sensed),r("w",predicted),1). row_next(-2,r("w",predicted),r("w",sensed),1).
% must: vehicle_status("k",known,1)
% must: vehicle_status("w",wrong,1)
% must: vehicle_status("u",missed,1)
% exact: vehicle_status/3
