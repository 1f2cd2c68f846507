"""A live SUMO simulation of the take-over case study as a source of records (docs/FORMATS.md).

`SumoSimulation(SimulationConfig(...)).records()` runs SUMO headless through libsumo (in this
process, with variable subscriptions) and yields first the road record, then one frame record per
recorded step. Each frame is a dict exactly like one JSON line of docs/FORMATS.md:

- coordinates are road-aligned: ``x`` the station along the highway from its start, ``y`` the
  lateral offset of the vehicle centre from the median (lanes are 3.2 m wide, lane -1 is the
  leftmost). SUMO reports the front bumper and a compass angle (0 = north, clockwise), so the
  centre is the front bumper minus half the length along the heading;
- SUMO lane index i of n maps to the OpenDRIVE id -(n - i); a vehicle on a junction-internal lane
  gets the lane it is entering (`situ.sim.scenario.RoadLayout`). During a lane change SUMO moves a
  vehicle to the new lane when its front crosses the border; the record lists the lane that holds
  the vehicle centre, so ``lane`` and ``y`` agree (at most a few tenths of a second apart);
- vehicles farther than ``sensor_range`` from the ego centre are not listed.

The ego car drives in automation (SUMO drives it and lane changes are switched off) until its time
to the ODD boundary falls under ``tor_budget``: then the take-over request starts (reason
``construction_site``, criticality 1 above 8 s, 2 above 4 s, else 3; 0 without a request), with the
chime (``audio_signal``) for ``audio_duration`` seconds. ``time_until_odd_boundary`` is the
distance from the ego's front bumper to the end of its lane (the closure, where the construction
site begins) over its speed, on every lane, since the automation cannot drive through the site;
0 once past it. The request ends when the driver takes over.
The driver model (`situ.sim.gaze_model.DriverModel`) decides when the driver takes over
(``ego_automation_state`` false) and when the lane change to the left starts; the lane change is
then a TraCI ``changeLane`` request with a lane-change mode that respects the gaps of the other
vehicles, so SUMO's own safety checks choose the moment a gap is free. The driver model also
gives each listed vehicle its ``fixation_probability`` and ``fixation_time`` and the frame its
``gaze`` ray. Everything is deterministic: the traffic seed fixes SUMO, the driver seed the model.

libsumo holds one simulation per process: only one `SumoSimulation` can run at a time.
"""

from __future__ import annotations

import contextlib
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

from ..sim.gaze_model import DriverModel, EgoPose, SceneObject
from ..sim.scenario import ROUTE_FILE, SCENARIO_DIR, RoadLayout, build_network, sumo_home

TAKEOVER_REASON = "construction_site"
# Lane-change modes (SUMO bit field): 512 = no lane changes of its own; a TraCI request is carried
# out only when it respects the speed and brake gaps of the others (speed adapted to find a gap).
LC_MODE_AUTOMATION = 512
LC_MODE_MANUAL = 512
# Slow at the lane end, the driver squeezes in (zipper merge): the ego then accepts gaps of a third
# of the safe gap (lcAssertive), since the followers slow down to let it in.
SQUEEZE_SPEED = 8.0  # m/s
SQUEEZE_ASSERTIVE = "3"
# Standing at the lane end, the request is carried out whenever it causes no immediate collision.
LC_MODE_STANDING = 256
STANDING_SPEED = 0.5  # m/s
# A vType <param key="situ.laneChangeMode" value="N"/> in the route file sets the lane-change mode
# of its vehicles (e.g. 513: strategic changes only, no cooperative or speed-gain changes).
LC_MODE_PARAM = "situ.laneChangeMode"
_VCLASS_TYPE = {"passenger": "car", "delivery": "van", "truck": "truck", "trailer": "truck",
                "bus": "bus", "coach": "bus", "motorcycle": "motorcycle"}

_running = False


def _import_libsumo():
    """Import libsumo without letting it print on standard output (which carries the assessments).

    libsumo's import prints a note when the pyarrow in the environment differs from the Arrow
    version it was built with; it uses its own bundled Arrow, so the note is dropped here. Anything
    else it prints goes to standard error.
    """
    import io
    import os

    os.environ.setdefault("SUMO_HOME", sumo_home())
    captured = io.StringIO()
    with contextlib.redirect_stdout(captured):
        import libsumo
    for line in captured.getvalue().splitlines():
        if "pyarrow" not in line:
            print(line, file=sys.stderr)
    return libsumo


def centre_from_front(front_x: float, front_y: float, angle_deg: float, length: float):
    """SUMO's front-bumper position and compass angle (0 = north, clockwise, degrees) to the
    vehicle centre and the yaw (radians, counter-clockwise from +x) in road coordinates."""
    yaw = math.radians(90.0 - angle_deg)
    return front_x - 0.5 * length * math.cos(yaw), front_y - 0.5 * length * math.sin(yaw), yaw


@dataclass
class SimulationConfig:
    profile: str = "attentive"  # driver profile of situ.sim.gaze_model
    seed: int = 1  # driver model seed
    duration: float = 30.0  # simulated seconds
    step_length: float = 0.05  # s, SUMO step
    rate: float | None = None  # recorded frames per second; None: every step
    sensor_range: float = 200.0  # m, centre to centre
    tor_budget: float = 12.0  # s before the ODD boundary when the take-over request starts
    audio_duration: float = 2.0  # s of chime after the request
    traffic_seed: int = 42  # SUMO's random seed (speed factors, driver imperfection)
    lane_change_duration: float = 3.0  # s, SUMO's continuous lane change
    scenario_dir: Path = SCENARIO_DIR
    ego_id: str = "ego"
    decimals: int = 3  # floats in the records are rounded to this many decimals
    map: Path | None = None  # an OpenDRIVE map or SUMO network: the take-over on it (sim/map_scenario.py)
    # A tracker's gaze samples at this rate (Hz) instead of the frames' fixation_probability and gaze
    # (situ.sim.gaze_model.ego_frame_sample; the frames then carry no eye data); None: none
    gaze_rate: float | None = None
    mirror_check: bool = True   # False: the driver never looks in a mirror or over the shoulder


@dataclass
class SimulationLog:
    """What happened, for summaries and tests (times in simulated seconds)."""

    tor: float | None = None
    takeover: float | None = None
    lane_change_request: float | None = None
    lane_change: float | None = None  # the ego's lane id changed
    lane_change_from: int | None = None
    lane_change_to: int | None = None
    collisions: int = 0  # vehicles SUMO reported colliding (summed over steps)
    fixations: list = field(default_factory=list)
    stopped: float | None = None   # the simulated time the run ended before its duration, and why
    stop_reason: str | None = None


class SumoSimulation:
    """One run of the scenario: `records()` yields its records; `log` tells what happened."""

    def __init__(self, config: SimulationConfig | None = None, **overrides):
        self.config = config or SimulationConfig()
        for key, value in overrides.items():
            if not hasattr(self.config, key):
                raise TypeError(f"unknown simulation setting {key!r}")
            setattr(self.config, key, value)
        if self.config.step_length <= 0 or self.config.duration <= 0:
            raise ValueError("step length and duration must be positive")
        self.log = SimulationLog()
        self.scenario = None
        if self.config.map is not None:   # a real road: records in map coordinates
            from ..sim.map_scenario import MapScenario

            self.scenario = MapScenario(self.config.map)
            self.net_file = self.scenario.net_file
            self.route_file = self.scenario.route_file
            self.layout = self.scenario.layout
        else:
            self.net_file = build_network(self.config.scenario_dir)
            self.route_file = Path(self.config.scenario_dir) / ROUTE_FILE
            self.layout = RoadLayout.from_net(self.net_file)
        profile = self.config.profile
        if not self.config.mirror_check:
            from ..sim.gaze_model import PROFILES, without_mirror_checks

            profile = without_mirror_checks(PROFILES[profile] if isinstance(profile, str) else profile)
        self.driver = DriverModel(profile, self.config.seed)
        if self.config.gaze_rate is not None and not self.config.gaze_rate > 0:
            raise ValueError(f"the gaze rate must be positive, not {self.config.gaze_rate}")
        ends = [e["x"] for e in self.layout.lane_ends]
        # The ODD boundary: the automation cannot drive through the construction site (on a map:
        # the end of the main route).
        self.boundary_x = min(ends) if ends else math.inf

    # -- running ---------------------------------------------------------------------------

    def _sumo_args(self) -> list[str]:
        c = self.config
        return [
            "sumo",
            "--net-file", str(self.net_file),
            "--route-files", str(self.route_file),
            "--step-length", repr(float(c.step_length)),
            "--lanechange.duration", repr(float(c.lane_change_duration)),
            "--seed", str(int(c.traffic_seed)),
            "--end", repr(float(c.duration) + 1.0),
            "--time-to-teleport", "-1",
            "--collision.action", "warn",
            "--xml-validation", "never",
            "--no-step-log", "true",
            "--duration-log.disable", "true",
            "--threads", "1",
        ]

    def records(self) -> Iterator[dict]:
        """The road record, then one frame record per recorded step."""
        global _running
        if _running:
            raise RuntimeError("a SUMO simulation is already running in this process (libsumo holds one)")
        ls = _import_libsumo()
        c = self.config
        every = 1 if not c.rate else max(1, int(round(1.0 / (c.rate * c.step_length))))
        steps = int(round(c.duration / c.step_length))
        audio_steps = int(round(c.audio_duration / c.step_length))
        _running = True
        ls.start(self._sumo_args())
        try:
            yield self.layout.road_record()
            tc = ls.constants
            variables = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ACCELERATION,
                         tc.VAR_LANE_ID, tc.VAR_SIGNALS]
            if self.scenario is not None:
                variables.append(tc.VAR_LANEPOSITION_LAT)
            static: dict[str, tuple] = {}
            automation = True
            tor_step: int | None = None
            start_lane: int | None = None
            squeezing = standing = False
            for step in range(1, steps + 1):
                ls.simulationStep()
                for vid in ls.simulation.getDepartedIDList():
                    ls.vehicle.subscribe(vid, variables)
                    static[vid] = (ls.vehicle.getVehicleClass(vid), ls.vehicle.getLength(vid),
                                   ls.vehicle.getWidth(vid), ls.vehicle.getHeight(vid))
                    if vid == c.ego_id:
                        ls.vehicle.setLaneChangeMode(vid, LC_MODE_AUTOMATION)
                    else:  # a vehicle type may fix its lane-change mode (scenario data)
                        mode = ls.vehicletype.getParameter(ls.vehicle.getTypeID(vid), LC_MODE_PARAM)
                        if mode:
                            ls.vehicle.setLaneChangeMode(vid, int(mode))
                t = round(step * c.step_length, 6)
                self.log.collisions += ls.simulation.getCollidingVehiclesNumber()
                results = ls.vehicle.getAllSubscriptionResults()
                if c.ego_id not in results:
                    if self.log.tor is None and step * c.step_length < 1.0:
                        continue  # not yet inserted
                    # the ego has left the road: at the end of its route, or removed by SUMO
                    self.log.stopped = round((step - 1) * c.step_length, 6)
                    if c.ego_id in ls.simulation.getArrivedIDList():
                        where = ("the end of the map's main route" if self.scenario is not None
                                 else "the end of the road")
                        self.log.stop_reason = f"the ego car reached {where}"
                    else:
                        self.log.stop_reason = "SUMO removed the ego car (a teleport or a collision)"
                    break
                states = {vid: self._state(vid, res, static[vid], tc) for vid, res in results.items()}
                ego = states.pop(c.ego_id)
                if start_lane is None:
                    start_lane = ego["lane"]

                # the automation and the take-over
                if self.scenario is None:
                    dist = self.boundary_x - ego["front"]
                else:   # along the route to its end
                    last = self.scenario.route_edges[-1]
                    dist = ls.vehicle.getDrivingDistance(c.ego_id, last, self.scenario.network.net.getEdge(last).getLength())
                    dist = dist if dist >= 0 else 0.0
                    ego["lat"] = results[c.ego_id].get(tc.VAR_LANEPOSITION_LAT, 0.0)
                budget = dist / max(ego["speed"], 0.1) if dist > 0 else 0.0
                if automation and tor_step is None and budget <= c.tor_budget:
                    tor_step = step
                    self.log.tor = t
                    self.driver.notify_tor(t)

                visible = sorted((vid for vid, s in states.items()
                                  if math.hypot(s["x"] - ego["x"], s["y"] - ego["y"]) <= c.sensor_range))
                pose = EgoPose(x=ego["x"], y=ego["y"], yaw=ego["yaw"], lane=ego["lane"],
                               length=ego["length"], width=ego["width"],
                               left_lane_exists=((ego["lane"] + 1) in self.layout.lanes if self.scenario is None
                                                 else self.layout.left_lane_exists(ego["sumo_lane"])))
                objects = [SceneObject(id=vid, x=states[vid]["x"], y=states[vid]["y"], lane=states[vid]["lane"],
                                       length=states[vid]["length"], width=states[vid]["width"],
                                       height=states[vid]["height"], type=states[vid]["type"])
                           for vid in visible]
                self.driver.step(t, pose, objects)
                if c.gaze_rate:   # the samples of (t - step, t], at the step's scene
                    from ..sim.gaze_model import ego_frame_sample

                    k0 = math.floor((t - c.step_length) * c.gaze_rate + 1e-9) + 1
                    for k in range(max(k0, 0), math.floor(t * c.gaze_rate + 1e-9) + 1):
                        yield ego_frame_sample(self.driver, round(k / c.gaze_rate, 6), pose, objects)

                # what the driver does: take over, then start the lane change to the left
                if automation and self.driver.takeover_due(t):
                    automation = False
                    self.log.takeover = t
                    ls.vehicle.setLaneChangeMode(c.ego_id, LC_MODE_MANUAL)
                if (not automation and self.log.lane_change_request is None
                        and self.driver.lane_change_due(t)):
                    self.log.lane_change_request = t
                    index = ls.vehicle.getLaneIndex(c.ego_id)
                    ls.vehicle.changeLane(c.ego_id, index + 1, max(c.duration, 1.0))
                if (self.log.lane_change_request is not None and self.log.lane_change is None
                        and not squeezing and ego["speed"] < SQUEEZE_SPEED):
                    squeezing = True
                    ls.vehicle.setParameter(c.ego_id, "laneChangeModel.lcAssertive", SQUEEZE_ASSERTIVE)
                if (squeezing and not standing and self.log.lane_change is None
                        and ego["speed"] < STANDING_SPEED):
                    standing = True
                    ls.vehicle.setLaneChangeMode(c.ego_id, LC_MODE_STANDING)
                if self.log.lane_change is None and ego["lane"] != start_lane:
                    self.log.lane_change = t
                    self.log.lane_change_from, self.log.lane_change_to = start_lane, ego["lane"]
                tor_active = automation and tor_step is not None
                audio = tor_step is not None and step - tor_step < audio_steps
                if step % every:
                    continue
                gaze = self.driver.sample(t, pose, objects)
                indicator_left = ego["left"] or (self.log.lane_change_request is not None
                                                 and not self._lateral_done(ego))
                yield self._frame(t, ego, states, visible, gaze, indicator_left, automation, tor_active,
                                  budget, audio)
            self.log.fixations = list(self.driver.log)
        finally:
            ls.close()
            _running = False

    def _lateral_done(self, ego: dict) -> bool:
        """The ego has reached the centre of its new lane."""
        if self.log.lane_change is None:
            return False
        if self.scenario is not None:
            return abs(ego.get("lat", 0.0)) < 0.2
        centre = -(self.layout.lanes.index(ego["lane"]) + 0.5) * self.layout.lane_width
        return abs(ego["y"] - centre) < 0.2

    def _state(self, vid: str, res: dict, static: tuple, tc) -> dict:
        vclass, length, width, height = static
        fx, fy = res[tc.VAR_POSITION]
        x, y, yaw = centre_from_front(fx, fy, res[tc.VAR_ANGLE], length)
        lane = self.layout.lane_at(res[tc.VAR_LANE_ID], y)
        if lane is None:
            raise RuntimeError(f"vehicle {vid} is on an unknown lane {res[tc.VAR_LANE_ID]!r}")
        signals = res[tc.VAR_SIGNALS]
        return {
            "id": vid, "type": _VCLASS_TYPE.get(vclass, "car"),
            "x": x, "y": y,
            "front": fx, "yaw": yaw, "speed": res[tc.VAR_SPEED], "acc": res[tc.VAR_ACCELERATION],
            "lane": lane, "sumo_lane": res[tc.VAR_LANE_ID],
            "length": length, "width": width, "height": height,
            "right": bool(signals & 1), "left": bool(signals & 2),
        }

    # -- records ---------------------------------------------------------------------------

    def _frame(self, t, ego, states, visible, gaze, indicator_left, automation, tor_active, budget, audio):
        d = self.config.decimals

        def r(v: float) -> float:
            v = round(float(v), d)
            return 0.0 if v == 0 else v  # no "-0.0"

        def vec(*vs) -> list[float]:
            return [r(v) for v in vs]

        if not tor_active:
            criticality = 0
        elif budget > 8.0:
            criticality = 1
        elif budget > 4.0:
            criticality = 2
        else:
            criticality = 3
        speed_limit = self.layout.lane_speed.get(ego["sumo_lane"], 0.0) * 3.6
        cos, sin = math.cos(ego["yaw"]), math.sin(ego["yaw"])
        vehicles = []
        for vid in visible:
            s = states[vid]
            c, sn = math.cos(s["yaw"]), math.sin(s["yaw"])
            p, ms = gaze.fixations.get(vid, (0.0, 0))
            vehicles.append({
                "ID": vid, "type": s["type"],
                "position": vec(s["x"], s["y"], 0.0),
                "orientation": vec(0.0, 0.0, s["yaw"]),
                "velocities": vec(s["speed"] * c, s["speed"] * sn, 0.0),
                "acceleration": vec(s["acc"] * c, s["acc"] * sn, 0.0),
                "dimension": vec(s["length"], s["width"], s["height"]),
                "lane": s["lane"],
                "fixation_probability": r(p),
                "fixation_time": int(ms),
            })
        on_map = self.scenario is not None
        if on_map:
            # SUMO's lane is the lane of a vehicle's front, the record's position its centre: at a
            # merge they differ for half a vehicle length, and the map's projection would find the
            # simulator at odds with itself. On a map the lanes are the map's (docs/FORMATS.md).
            for v in vehicles:
                del v["lane"]
        if self.config.gaze_rate:   # the eye data are the gaze samples
            for v in vehicles:
                del v["fixation_probability"], v["fixation_time"]
        frame = {
            "t": r(t),
            "ego": {
                "ID": self.config.ego_id, "type": ego["type"],
                "position": vec(ego["x"], ego["y"], 0.0),
                "orientation": vec(0.0, 0.0, ego["yaw"]),
                "velocities": vec(ego["speed"] * cos, ego["speed"] * sin, 0.0),
                "indicator_left": bool(indicator_left), "indicator_right": bool(ego["right"]),
                "acceleration": r(ego["acc"]),
                "current_speed_limit": int(round(speed_limit)),
                "current_lane": ego["lane"],
                "dimension": vec(ego["length"], ego["width"], ego["height"]),
            },
            "automation": {
                "takeover_request": bool(tor_active),
                "time_until_odd_boundary": r(budget),
                "criticality_level": criticality,
                "takeover_reason": TAKEOVER_REASON if tor_active else "",
                "ego_automation_state": bool(automation),
            },
            "vehicles": vehicles,
            "audio_signal": bool(audio),
            "gaze": {"origin": vec(*gaze.origin), "direction": vec(*gaze.direction)},
        }
        if on_map:
            del frame["ego"]["current_lane"]
        if self.config.gaze_rate:
            del frame["gaze"]
        return frame


def simulate_records(**kwargs) -> Iterator[dict]:
    """Shorthand: the records of a simulation with the given SimulationConfig fields."""
    return SumoSimulation(SimulationConfig(**kwargs)).records()
