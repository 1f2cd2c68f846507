"""A gaze stream generator for tests: a tracker's samples (docs/FORMATS.md gaze sample records, in
the ego car's frame) for a planned sequence of eye movements, with the events planted.

The plan is a list of Fixate / Pursue / Blink items (mirror_glance and shoulder_check make the
Fixate of a look into a mirror and over the shoulder). Between two items the eye makes a saccade
whose duration follows the main sequence (21 ms + 2.2 ms per degree: Carpenter 1988), with a
smooth (minimum-jerk) position profile; its peak velocity (1.875 x mean) is far above any fixation
threshold. A fixation holds a direction (or a vehicle: the gaze follows its centre, as the eye does
with a car ahead); a pursuit follows a direction moving at a set angular velocity (or a vehicle
passing by). A blink drops the confidence to 0 for its duration (the eye keeps its direction).

The tracker's error: each event gets a constant offset whose mean size is the tracker's
documented accuracy (`accuracy_deg`; Pupil Labs Core's spec sheet: 0.60 deg), and each sample
white noise of `precision_deg` RMS sample to sample (0.1 deg by default, above the spec sheets'
figures for a head-mounted tracker in a lab, as a car's vibration gives).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

EYE = (-0.3, 0.4, 1.2)   # the driver's eyes in the ego frame (m), as CONTRACT's example


@dataclass(frozen=True)
class Fixate:
    duration: float                 # s
    azimuth: float = 0.0            # deg, to the left (ego frame); ignored with a target
    elevation: float = 0.0          # deg, up
    target: str | None = None       # a vehicle id: the gaze is on its centre


@dataclass(frozen=True)
class Pursue:
    duration: float
    azimuth: float = 0.0
    elevation: float = 0.0
    azimuth_velocity: float = 30.0  # deg/s
    elevation_velocity: float = 0.0
    target: str | None = None       # a vehicle id: the gaze follows it


@dataclass(frozen=True)
class Blink:
    duration: float = 0.15


@dataclass(frozen=True)
class Planted:
    kind: str                       # fixation, pursuit, saccade, blink
    onset: float                    # s
    offset: float
    target: str | None = None


class Scene:
    """Vehicles' centres relative to the ego car's eyes, interpolated between frame records."""

    def __init__(self, frames: list[dict], eye=EYE):
        from ..gaze import rotation
        self.times = np.array([f["t"] for f in frames])
        self.eye = np.array(eye)
        self.relative: dict[str, np.ndarray] = {}
        for k, f in enumerate(frames):
            ego = f["ego"]
            r = rotation(*ego["orientation"])
            for v in f["vehicles"]:
                rel = r.T @ (np.array(v["position"]) - np.array(ego["position"])) - self.eye
                self.relative.setdefault(v["ID"], np.full((len(frames), 3), np.nan))[k] = rel

    def angles(self, target: str, t: float) -> tuple[float, float]:
        rel = np.array([np.interp(t, self.times, self.relative[target][:, i]) for i in range(3)])
        return (math.degrees(math.atan2(rel[1], rel[0])), math.degrees(math.atan2(rel[2], math.hypot(rel[0], rel[1]))))


def mirror_direction(mirror: str, eye=EYE, mirrors=None) -> tuple[float, float]:
    """(azimuth, elevation) in degrees from the eyes to a mirror's centre (situ.frame.DEFAULT_MIRRORS
    unless `mirrors`, a {name: (x, y, z)} in the ego frame, says otherwise)."""
    from ..frame import DEFAULT_MIRRORS
    at = np.array((mirrors or dict(DEFAULT_MIRRORS))[mirror]) - np.array(eye)
    return (math.degrees(math.atan2(at[1], at[0])), math.degrees(math.atan2(at[2], math.hypot(at[0], at[1]))))


def mirror_glance(mirror: str, duration: float = 0.5, eye=EYE, mirrors=None) -> Fixate:
    """A fixation on a mirror (interior, left, right): drivers' mirror glances last 0.5-1 s."""
    azimuth, elevation = mirror_direction(mirror, eye, mirrors)
    return Fixate(duration, azimuth, elevation)


def shoulder_check(side: str, duration: float = 0.4, azimuth: float = 120.0) -> Fixate:
    """A look over the shoulder to `side` (left, right): the gaze turned `azimuth` degrees from ahead
    (head and eyes together; the blind spot is 90-150 degrees to the side from the driver's seat)."""
    return Fixate(duration, azimuth if side == "left" else -azimuth, -5.0)


def saccade_duration(amplitude_deg: float) -> float:
    """The main sequence: 21 ms + 2.2 ms per degree (Carpenter 1988)."""
    return 0.021 + 0.0022 * amplitude_deg


def synthesize(plan, *, rate: float = 120.0, start: float = 0.0, scene: Scene | None = None,
               accuracy_deg: float = 0.6, precision_deg: float = 0.1, seed: int = 0,
               eye=EYE) -> tuple[list[dict], list[Planted]]:
    """The samples of the plan from `start` at `rate` Hz, and the events planted (saccades between
    the items included)."""
    rng = np.random.default_rng(seed)
    period = 1.0 / rate
    sigma_offset = accuracy_deg / math.sqrt(math.pi / 2)   # Rayleigh: mean size = accuracy
    sigma_noise = precision_deg / 2                        # per axis: RMS sample-to-sample = 2 sigma

    def at(item, t0, t):
        if isinstance(item, Fixate):
            return scene.angles(item.target, t) if item.target else (item.azimuth, item.elevation)
        if item.target:
            return scene.angles(item.target, t)
        return (item.azimuth + item.azimuth_velocity * (t - t0), item.elevation + item.elevation_velocity * (t - t0))

    # the timeline: (kind, onset, offset, position function, confidence)
    pieces, planted = [], []
    t = start
    previous = None        # the last eye position function's end
    for item in plan:
        if isinstance(item, Blink):
            pieces.append(("blink", t, t + item.duration, None))
            planted.append(Planted("blink", t, t + item.duration))
            t += item.duration
            continue
        t0 = t
        begin = at(item, t0, t0)
        if previous is not None:
            amplitude = math.hypot(begin[0] - previous[0], begin[1] - previous[1])
            if amplitude > 0.5:
                d = saccade_duration(amplitude)
                a, b = previous, at(item, t0 + d, t0 + d)
                pieces.append(("saccade", t0, t0 + d, (a, b)))
                planted.append(Planted("saccade", t0, t0 + d))
                t0 += d
        kind = "fixation" if isinstance(item, Fixate) else "pursuit"
        offset = rng.normal(0, sigma_offset, 2)
        pieces.append((kind, t0, t0 + item.duration, (item, t0, offset)))
        planted.append(Planted(kind, t0, t0 + item.duration, item.target))
        t = t0 + item.duration
        previous = at(item, t0, t)

    samples = []
    held = (0.0, 0.0)
    times = np.arange(start, t, period)
    for ts in times:
        piece = next((p for p in pieces if p[1] <= ts < p[2]), pieces[-1])
        kind, onset, end, data = piece
        confidence = 1.0
        if kind == "blink":
            az, el = held
            confidence = 0.0
        elif kind == "saccade":
            (a, b) = data
            s = (ts - onset) / (end - onset)
            s = 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5          # minimum jerk
            az, el = a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])
        else:
            item, t0, offset = data
            az, el = at(item, t0, ts)
            az, el = az + offset[0], el + offset[1]
        held = (az, el)
        noise = rng.normal(0, sigma_noise, 2)
        az, el = math.radians(az + noise[0]), math.radians(el + noise[1])
        direction = [math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)]
        samples.append({"gaze_sample": {"t": round(float(ts), 6), "frame": "ego", "origin": list(eye),
                                        "direction": [round(c, 9) for c in direction],
                                        "confidence": confidence}})
    return samples, planted


def interleave(frames: list[dict], samples: list[dict], road: dict | None = None) -> list[dict]:
    """A recording: the road line, then frames and samples in time order (a sample at a frame's
    time comes before the frame)."""
    out = [road] if road is not None else []
    items = [(f["t"], 1, f) for f in frames] + [(s["gaze_sample"]["t"], 0, s) for s in samples]
    items.sort(key=lambda x: (x[0], x[1]))
    return out + [x[2] for x in items]


def match(detected: list[tuple[str, float, float]], planted: list[Planted], kind: str = "fixation",
          share: float = 0.5) -> tuple[float, float]:
    """(precision, recall) of the detected events of `kind` against the planted ones: a detected event
    is right when at least `share` of it lies in planted events of that kind; a planted one is found
    when detected events of that kind cover at least `share` of it."""
    found = [(a, b) for k, a, b in detected if k == kind]
    truth = [(p.onset, p.offset) for p in planted if p.kind == kind]

    def overlap(a, b, spans):
        return sum(max(0.0, min(b, y) - max(a, x)) for x, y in spans)

    right = sum(1 for a, b in found if overlap(a, b, truth) >= share * max(b - a, 1e-9))
    hit = sum(1 for a, b in truth if overlap(a, b, found) >= share * (b - a))
    precision = right / len(found) if found else 0.0
    recall = hit / len(truth) if truth else 0.0
    return precision, recall
