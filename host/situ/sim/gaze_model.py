"""A seeded, parameterised model of a driver's gaze and take-over behaviour.

The model stands in for the eye tracker and the human in a simulated take-over. It is a sequence
of fixations separated by saccades. Each fixation is on an *area of interest* (AOI):

``ahead``         the road ahead through the windscreen (any lane),
``mirror_left``   the left exterior mirror (vehicles behind on the lanes to the left),
``mirror_rear``   the interior mirror (vehicles behind),
``mirror_right``  the right exterior mirror,
``left_lane``     a direct look to the left lane beside the car (the shoulder check),
``hmi``           the instrument cluster showing the take-over request,
``secondary``     a secondary task (phone, tablet) in the centre console.

The AOI of the next fixation is drawn from weights that depend on the *phase* of the take-over:
``automation`` (driving automated, before the request), ``build_sa`` (after the request and the
first glance at the HMI, until the driver takes over), ``manual`` (driving, before the lane
change is started), ``lane_change`` (changing lanes) and ``after`` (on the new lane). When the
take-over chime starts, the current fixation is interrupted after the profile's orienting latency
and the next fixation goes to the HMI. Dwell times are log-normal per AOI; saccade durations
follow the main sequence (about 21 ms + 2.2 ms per degree of amplitude). Inside an AOI the
fixation goes to a vehicle (chosen with a salience weight: near and large vehicles attract the
gaze) or to a point of the road, and follows a vehicle as it moves (smooth pursuit).

From the gaze ray the model derives, per vehicle, a fixation probability: a Gaussian of the angle
between the ray and the vehicle's outline (``fovea_sigma_deg``), scaled by the AOI's peak
probability (smaller through mirrors). ``fixation_time`` is the duration of the current fixation
so far (ms) for every vehicle it may be on (probability above 0), else 0: whether the driver
looks at a vehicle is the KB's decision (its fixation threshold), not the eye tracker's. Each fixation has its own
angular error (the tracker's accuracy, about 0.6 degrees), drawn once. Occlusion is not modelled.

The same model decides when the driver takes over (the reaction time after the request) and
when the lane change starts: at the end of the first look to the left (left mirror or shoulder
check) once the driver drives, at once if they had looked left just before taking over, and at
the latest ``lane_change_max_delay`` seconds after taking over.

Profiles: ``attentive``, ``distracted`` (a secondary task during the automated drive, slow to
react to the chime, takes over late, rarely checks mirrors), ``late_left`` (reacts like the
attentive driver but looks to the left lane only late). All randomness comes from one
``numpy.random.Generator`` seeded with the seed, and the order of the draws depends only on the
simulated scene, so the same profile, seed and scene give identical output.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

AOIS = ("ahead", "mirror_left", "mirror_rear", "mirror_right", "left_lane", "hmi", "secondary")
PHASES = ("automation", "build_sa", "manual", "lane_change", "after")
LEFT_CHECKS = ("mirror_left", "left_lane")
CABIN_AOIS = ("hmi", "secondary")


@dataclass(frozen=True)
class Profile:
    """The parameters of one kind of driver. Times in seconds unless named ``_ms``."""

    name: str
    # AOI weights per phase (normalised when drawn; missing AOIs have weight 0).
    weights: dict[str, dict[str, float]]
    # Median dwell time (ms) per AOI; log-normal spread `dwell_sigma` (of the log).
    dwell_ms: dict[str, float]
    dwell_sigma: float = 0.45
    # The take-over: orienting latency to the chime, then the reaction time (log-normal).
    orienting_latency: float = 0.4
    reaction_median: float = 2.5
    reaction_sigma: float = 0.2
    # Left checks (mirror_left, left_lane) are suppressed until this long after the request.
    left_check_delay: float = 0.0
    # A look to the left up to this long before taking over lets the lane change start at once.
    left_check_valid: float = 1.5
    lane_change_max_delay: float = 3.0
    # Probability of fixating into free road instead of a vehicle, per AOI.
    free_gaze: dict[str, float] = field(default_factory=lambda: {"ahead": 0.3, "mirror_left": 0.2,
                                                                  "mirror_rear": 0.3, "mirror_right": 0.4,
                                                                  "left_lane": 0.15})


_DWELL_ATTENTIVE = {"ahead": 900.0, "mirror_left": 650.0, "mirror_rear": 550.0, "mirror_right": 500.0,
                    "left_lane": 500.0, "hmi": 700.0, "secondary": 1500.0}

PROFILES: dict[str, Profile] = {
    "attentive": Profile(
        name="attentive",
        weights={
            "automation": {"ahead": 0.55, "mirror_left": 0.08, "mirror_rear": 0.10, "mirror_right": 0.04,
                           "left_lane": 0.03, "hmi": 0.05, "secondary": 0.15},
            "build_sa": {"ahead": 0.30, "mirror_left": 0.25, "mirror_rear": 0.15, "mirror_right": 0.02,
                         "left_lane": 0.20, "hmi": 0.08},
            "manual": {"ahead": 0.30, "mirror_left": 0.30, "mirror_rear": 0.10, "left_lane": 0.30},
            "lane_change": {"ahead": 0.35, "mirror_left": 0.25, "mirror_rear": 0.05, "left_lane": 0.35},
            "after": {"ahead": 0.65, "mirror_left": 0.10, "mirror_rear": 0.15, "mirror_right": 0.05, "hmi": 0.05},
        },
        dwell_ms=_DWELL_ATTENTIVE,
        orienting_latency=0.4,
        reaction_median=2.5,
        lane_change_max_delay=3.0,
    ),
    "distracted": Profile(
        name="distracted",
        weights={
            "automation": {"ahead": 0.12, "hmi": 0.03, "secondary": 0.85},
            "build_sa": {"ahead": 0.45, "mirror_left": 0.05, "mirror_rear": 0.07, "left_lane": 0.03,
                         "hmi": 0.15, "secondary": 0.25},
            "manual": {"ahead": 0.60, "mirror_left": 0.12, "mirror_rear": 0.10, "left_lane": 0.08, "hmi": 0.10},
            "lane_change": {"ahead": 0.60, "mirror_left": 0.15, "mirror_rear": 0.05, "left_lane": 0.20},
            "after": {"ahead": 0.70, "mirror_rear": 0.10, "hmi": 0.05, "secondary": 0.15},
        },
        dwell_ms={**_DWELL_ATTENTIVE, "ahead": 700.0, "secondary": 3000.0, "hmi": 900.0},
        orienting_latency=1.5,
        reaction_median=6.0,
        lane_change_max_delay=2.0,
    ),
    "late_left": Profile(
        name="late_left",
        weights={
            "automation": {"ahead": 0.55, "mirror_left": 0.08, "mirror_rear": 0.10, "mirror_right": 0.04,
                           "left_lane": 0.03, "hmi": 0.05, "secondary": 0.15},
            "build_sa": {"ahead": 0.40, "mirror_left": 0.25, "mirror_rear": 0.20, "mirror_right": 0.08,
                         "left_lane": 0.15, "hmi": 0.12},
            "manual": {"ahead": 0.35, "mirror_left": 0.30, "mirror_rear": 0.15, "left_lane": 0.30},
            "lane_change": {"ahead": 0.35, "mirror_left": 0.25, "mirror_rear": 0.05, "left_lane": 0.35},
            "after": {"ahead": 0.65, "mirror_left": 0.10, "mirror_rear": 0.15, "mirror_right": 0.05, "hmi": 0.05},
        },
        dwell_ms=_DWELL_ATTENTIVE,
        orienting_latency=0.5,
        reaction_median=3.0,
        left_check_delay=4.0,
        lane_change_max_delay=5.0,
    ),
}

# Peak fixation probability of a vehicle straight on the gaze ray, per AOI (smaller images in mirrors).
PEAK_PROBABILITY = {"ahead": 0.97, "left_lane": 0.95, "mirror_left": 0.88, "mirror_rear": 0.85,
                    "mirror_right": 0.85, "hmi": 0.0, "secondary": 0.0}
# Where a gaze into free space goes, relative to the ego centre: (dx range, lateral lanes).
_FREE_POINTS = {"ahead": ((25.0, 120.0), 0.0), "mirror_left": ((-70.0, -15.0), 1.0),
                "mirror_rear": ((-80.0, -20.0), 0.0), "mirror_right": ((-70.0, -15.0), -1.0),
                "left_lane": ((-5.0, 15.0), 1.0)}
# Directions into the cabin (road frame, before rotating by the ego yaw).
_CABIN_DIRECTIONS = {"hmi": (0.83, -0.05, -0.55), "secondary": (0.45, -0.45, -0.77)}


@dataclass(frozen=True)
class SceneObject:
    """A vehicle as the gaze model sees it (road-aligned metres, centre of the vehicle)."""

    id: str
    x: float
    y: float
    lane: int
    length: float
    width: float
    height: float
    type: str = "car"


@dataclass(frozen=True)
class EgoPose:
    x: float
    y: float
    yaw: float
    lane: int
    length: float = 4.8
    width: float = 1.9
    left_lane_exists: bool = True


@dataclass
class Fixation:
    aoi: str
    start: float  # s
    end: float  # s
    target: str | None  # vehicle id, or None for free road / cabin
    point: tuple[float, float, float]  # free-road point relative to the ego centre (dx, dy, z)
    error: tuple[float, float]  # angular error (yaw, pitch) in radians, drawn once


@dataclass(frozen=True)
class GazeSample:
    """What the model reports for one frame."""

    origin: tuple[float, float, float]
    direction: tuple[float, float, float]
    aoi: str | None  # None during a saccade
    target: str | None
    fixations: dict[str, tuple[float, int]]  # vehicle id -> (probability, fixation time in ms)


def _unit(v) -> tuple[float, float, float]:
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return (v[0] / n, v[1] / n, v[2] / n) if n > 0 else (1.0, 0.0, 0.0)


def _angle(a, b) -> float:
    dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    return math.acos(max(-1.0, min(1.0, dot)))


def _rotate(v, yaw: float, pitch: float = 0.0):
    """Rotate direction v by yaw (about z) and then tilt it by pitch."""
    c, s = math.cos(yaw), math.sin(yaw)
    x, y, z = v[0] * c - v[1] * s, v[0] * s + v[1] * c, v[2]
    if pitch:
        h = math.hypot(x, y)
        elev = math.atan2(z, h) + pitch
        n = math.sqrt(x * x + y * y + z * z)
        k = (n * math.cos(elev)) / h if h > 0 else 0.0
        x, y, z = x * k, y * k, n * math.sin(elev)
    return _unit((x, y, z))


class DriverModel:
    """Gaze and take-over behaviour of one simulated driver.

    Call `notify_tor` when the take-over request (and its chime) starts, `step` once per simulation
    step (it advances the fixation sequence), and `sample` for the frames that are recorded.
    `takeover_due` and `lane_change_due` tell the simulation what the driver does.
    """

    EYE_HEIGHT = 1.2  # m above the road
    FOVEA_SIGMA_DEG = 2.0

    def __init__(self, profile: str | Profile = "attentive", seed: int = 0):
        if isinstance(profile, str):
            if profile not in PROFILES:
                raise ValueError(f"unknown driver profile {profile!r} (known: {', '.join(sorted(PROFILES))})")
            profile = PROFILES[profile]
        self.profile = profile
        self.rng = np.random.Generator(np.random.PCG64(seed))
        self.tor_time: float | None = None
        self.interrupt_time: float | None = None
        self.interrupted = False
        self.orient_pending = False
        self.takeover_time: float | None = None
        self.lane_change_time: float | None = None
        self.lane_change_done = False
        self.start_lane: int | None = None
        self.last_left_check_end: float | None = None
        self.current: Fixation | None = None
        self.previous_direction = (1.0, 0.0, 0.0)
        self.log: list[tuple[float, float, str, str | None]] = []  # (start, end, aoi, target)

    # -- take-over behaviour ---------------------------------------------------------------

    def notify_tor(self, t: float) -> None:
        """The take-over request and its chime start at time t."""
        if self.tor_time is not None:
            return
        p = self.profile
        self.tor_time = t
        self.interrupt_time = t + p.orienting_latency
        reaction = p.reaction_median * math.exp(p.reaction_sigma * float(self.rng.standard_normal()))
        self.takeover_time = t + max(reaction, p.orienting_latency + 0.8)

    def takeover_due(self, t: float) -> bool:
        return self.takeover_time is not None and t >= self.takeover_time

    def lane_change_due(self, t: float) -> bool:
        return self.lane_change_time is not None and t >= self.lane_change_time

    def phase(self, t: float) -> str:
        if self.tor_time is None:
            return "automation"
        if self.lane_change_done:
            return "after"
        if self.lane_change_due(t):
            return "lane_change"
        if self.takeover_due(t):
            return "manual"
        return "build_sa"

    # -- the fixation sequence -------------------------------------------------------------

    def step(self, t: float, ego: EgoPose, objects: list[SceneObject]) -> None:
        """Advance the model to time t (seconds) with the scene at t."""
        if self.start_lane is None:
            self.start_lane = ego.lane
        if self.lane_change_time is not None and ego.lane != self.start_lane:
            self.lane_change_done = True
        if (self.interrupt_time is not None and not self.interrupted and t >= self.interrupt_time
                and self.current is not None):
            self.interrupted = True
            self.orient_pending = True
            if self.current.end > self.interrupt_time:
                self.current.end = max(self.current.start, self.interrupt_time)
        if self.current is None:
            self.current = self._new_fixation(t, t, ego, objects)
        while t >= self.current.end:
            self._finish(self.current)
            start = self.current.end
            nxt = self._new_fixation(start, t, ego, objects)
            self.current = nxt
        self._plan_lane_change(t)

    def _finish(self, fix: Fixation) -> None:
        self.log.append((fix.start, fix.end, fix.aoi, fix.target))
        if fix.aoi in LEFT_CHECKS:
            self.last_left_check_end = fix.end
            if (self.lane_change_time is None and self.takeover_time is not None
                    and fix.end >= self.takeover_time):
                self.lane_change_time = fix.end

    def _plan_lane_change(self, t: float) -> None:
        if self.lane_change_time is not None or self.takeover_time is None or t < self.takeover_time:
            return
        p = self.profile
        if (self.last_left_check_end is not None
                and self.takeover_time - self.last_left_check_end <= p.left_check_valid):
            self.lane_change_time = self.takeover_time
        elif t >= self.takeover_time + p.lane_change_max_delay:
            self.lane_change_time = t

    def _choose_aoi(self, t: float, ego: EgoPose) -> str:
        p = self.profile
        if self.orient_pending:  # the orienting response to the chime: look at the HMI
            self.orient_pending = False
            return "hmi"
        weights = dict(p.weights[self.phase(t)])
        if self.tor_time is not None and t < self.tor_time + p.left_check_delay:
            for aoi in LEFT_CHECKS:
                weights[aoi] = 0.0
        if not ego.left_lane_exists:
            weights["left_lane"] = 0.0
        names = [a for a in AOIS if weights.get(a, 0.0) > 0.0]
        w = np.array([weights[a] for a in names], dtype=float)
        return names[int(self.rng.choice(len(names), p=w / w.sum()))]

    def _new_fixation(self, after: float, t: float, ego: EgoPose, objects: list[SceneObject]) -> Fixation:
        p = self.profile
        aoi = self._choose_aoi(t, ego)
        target, point = self._choose_target(aoi, ego, objects)
        dwell = p.dwell_ms[aoi] * math.exp(p.dwell_sigma * float(self.rng.standard_normal())) / 1000.0
        dwell = min(max(dwell, 0.1), 8.0)
        error = tuple(float(e) for e in self.rng.normal(0.0, math.radians(0.6), size=2))
        fix = Fixation(aoi=aoi, start=after, end=after, target=target, point=point, error=error)
        direction = self._direction(fix, ego, {o.id: o for o in objects})[1]
        amplitude = math.degrees(_angle(self.previous_direction, direction))
        saccade = min(0.2, (21.0 + 2.2 * amplitude) / 1000.0)
        self.previous_direction = direction
        fix.start = after + saccade
        fix.end = fix.start + dwell
        return fix

    def _region(self, aoi: str, ego: EgoPose, o: SceneObject) -> bool:
        dx = o.x - ego.x
        if aoi == "ahead":
            return dx > 0.5 * (ego.length + o.length) and dx < 200.0
        if aoi == "mirror_left":
            return o.lane > ego.lane and -120.0 < dx < -2.0
        if aoi == "mirror_right":
            return o.lane < ego.lane and -100.0 < dx < -2.0
        if aoi == "mirror_rear":
            return abs(o.lane - ego.lane) <= 1 and -150.0 < dx < -3.0
        if aoi == "left_lane":
            return o.lane == ego.lane + 1 and -15.0 < dx < 40.0
        return False

    def _choose_target(self, aoi: str, ego: EgoPose, objects: list[SceneObject]):
        if aoi in CABIN_AOIS:
            return None, (0.0, 0.0, 0.0)
        candidates = [o for o in sorted(objects, key=lambda o: o.id) if self._region(aoi, ego, o)]
        free = self.profile.free_gaze.get(aoi, 0.3)
        u = float(self.rng.random())
        if candidates and u >= free:
            sal = np.array([(1.5 if o.type == "truck" else 1.0) / (1.0 + abs(o.x - ego.x) / 40.0)
                            for o in candidates])
            pick = candidates[int(self.rng.choice(len(candidates), p=sal / sal.sum()))]
            return pick.id, (0.0, 0.0, 0.0)
        (lo, hi), lanes = _FREE_POINTS[aoi]
        dx = float(self.rng.uniform(lo, hi))
        dy = lanes * 3.2 + float(self.rng.uniform(-1.0, 1.0))
        return None, (dx, dy, 0.8)

    # -- geometry --------------------------------------------------------------------------

    def _origin(self, aoi: str, ego: EgoPose) -> tuple[float, float, float]:
        """Eye point, or for mirror glances the mirror (the reported ray is the reflected one)."""
        offsets = {"mirror_left": (0.9, 1.05, 1.05), "mirror_right": (0.9, -1.05, 1.05),
                   "mirror_rear": (0.6, 0.0, 1.3)}
        dx, dy, z = offsets.get(aoi, (-0.2, 0.35, self.EYE_HEIGHT))
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        return (ego.x + dx * c - dy * s, ego.y + dx * s + dy * c, z)

    def _direction(self, fix: Fixation, ego: EgoPose, by_id: dict[str, SceneObject]):
        origin = self._origin(fix.aoi, ego)
        if fix.aoi in CABIN_AOIS:
            base = _rotate(_CABIN_DIRECTIONS[fix.aoi], ego.yaw)
        else:
            obj = by_id.get(fix.target) if fix.target else None
            if obj is not None:
                aim = (obj.x, obj.y, min(obj.height * 0.5, 1.2))
            else:
                aim = (ego.x + fix.point[0], ego.y + fix.point[1], fix.point[2])
            base = _unit((aim[0] - origin[0], aim[1] - origin[1], aim[2] - origin[2]))
        return origin, _rotate(base, fix.error[0], fix.error[1])

    def sample(self, t: float, ego: EgoPose, objects: list[SceneObject]) -> GazeSample:
        """Gaze ray and per-vehicle fixation probability and time at t (after `step(t, ...)`)."""
        fix = self.current
        by_id = {o.id: o for o in objects}
        if fix is None:
            return GazeSample(self._origin("ahead", ego), (1.0, 0.0, 0.0), None, None,
                              {o.id: (0.0, 0) for o in objects})
        origin, direction = self._direction(fix, ego, by_id)
        if t < fix.start:  # in the saccade towards this fixation: no fixation on anything
            return GazeSample(origin, direction, None, None, {o.id: (0.0, 0) for o in objects})
        elapsed = int(round((t - fix.start) * 1000.0))
        peak = PEAK_PROBABILITY[fix.aoi]
        sigma = math.radians(self.FOVEA_SIGMA_DEG)
        out: dict[str, tuple[float, int]] = {}
        for o in objects:
            if peak == 0.0:
                out[o.id] = (0.0, 0)
                continue
            to = (o.x - origin[0], o.y - origin[1], min(o.height * 0.5, 1.2) - origin[2])
            dist = math.sqrt(to[0] ** 2 + to[1] ** 2 + to[2] ** 2)
            u = _unit(to)
            phi = math.atan2(u[1], u[0]) - ego.yaw
            half = max(0.5 * o.length * abs(math.sin(phi)) + 0.5 * o.width * abs(math.cos(phi)), 0.5 * o.height)
            radius = math.atan2(half, max(dist, 0.1))
            off = max(0.0, _angle(u, direction) - radius)
            prob = peak * math.exp(-0.5 * (off / sigma) ** 2)
            if prob < 0.01:
                prob = 0.0
            out[o.id] = (prob, elapsed if prob > 0.0 else 0)
        return GazeSample(origin, direction, fix.aoi, fix.target, out)


#: The looks that see what is behind and beside the car: the mirrors and the shoulder check.
MIRROR_CHECKS = ("mirror_left", "mirror_rear", "mirror_right", "left_lane")

# A tracker's view of the model (situ simulate --gaze-rate): the eyes and the mirrors in the ego
# car's frame (x forward from its centre, y left, z up; metres): the eyes where the KB puts them
# (kb/ec/mirrors.lp driver_eye_x_cm = -30), the mirrors at their defaults (situ.frame.DEFAULT_MIRRORS,
# a passenger car's: docs/FORMATS.md).
EYE_EGO = (-0.3, 0.35, 1.2)
_AOI_OF_MIRROR = {"left": "mirror_left", "right": "mirror_right", "interior": "mirror_rear"}


def _mirrors_ego() -> dict[str, tuple[float, float, float]]:
    from ..frame import DEFAULT_MIRRORS

    return {_AOI_OF_MIRROR[name]: tuple(place) for name, place in DEFAULT_MIRRORS}


MIRRORS_EGO = _mirrors_ego()


def without_mirror_checks(profile: Profile) -> Profile:
    """The profile of a driver who never looks in a mirror or over the shoulder (`situ simulate
    --no-mirror-check`): the weights of MIRROR_CHECKS are 0 in every phase, so the lane change
    starts unchecked, ``lane_change_max_delay`` after taking over."""
    weights = {phase: {aoi: w for aoi, w in ws.items() if aoi not in MIRROR_CHECKS}
               for phase, ws in profile.weights.items()}
    return replace(profile, name=f"{profile.name}_no_mirror_check", weights=weights)


def ego_frame_sample(model: DriverModel, t: float, ego: EgoPose, objects: list[SceneObject]) -> dict:
    """A tracker's gaze sample line (docs/FORMATS.md) of the model at t, in the ego car's frame: from
    the eyes (EYE_EGO) to the mirror for a mirror glance (MIRRORS_EGO: what the mirror shows is the
    KB's decision), else along the model's ray; each fixation keeps its angular error. During a
    saccade the eye is already on its way to the next fixation's target."""
    fix = model.current
    if fix is not None and fix.aoi in MIRRORS_EGO:
        m = MIRRORS_EGO[fix.aoi]
        direction = _rotate(_unit((m[0] - EYE_EGO[0], m[1] - EYE_EGO[1], m[2] - EYE_EGO[2])), fix.error[0],
                            fix.error[1])
    else:
        world = model.sample(t, ego, objects).direction
        c, s = math.cos(-ego.yaw), math.sin(-ego.yaw)
        direction = (world[0] * c - world[1] * s, world[0] * s + world[1] * c, world[2])
    return {"gaze_sample": {"t": t, "frame": "ego", "origin": list(EYE_EGO),
                            "direction": [round(v, 5) for v in direction], "confidence": 1.0}}


def profile_names() -> list[str]:
    return sorted(PROFILES)


def with_overrides(profile: Profile, **changes) -> Profile:
    """A copy of a profile with some parameters changed (for studies)."""
    return replace(profile, **changes)
