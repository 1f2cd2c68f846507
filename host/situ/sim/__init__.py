"""Simulation support: the SUMO construction-site scenario and a driver gaze model.

- `situ.sim.scenario`: the committed scenario files (fixtures/sumo/) and building the SUMO
  network from them with netconvert into a cache directory.
- `situ.sim.gaze_model`: a seeded, parameterised model of where the driver looks (road ahead,
  mirrors, left lane, HMI, secondary task) that turns a simulated scene into per-vehicle
  fixation probabilities, fixation times and a gaze ray, and decides when the driver takes over
  and starts the lane change.

The SUMO adapter that ties both together is `situ.sources.sumo`.
"""
