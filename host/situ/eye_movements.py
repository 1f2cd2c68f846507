"""Eye-movement events of a gaze stream, found with pymovements (PyPI; the `gaze` extra).

A gaze sample's direction becomes two angles in degrees (azimuth and elevation in the frame the
tracker gives it in), its angular velocity comes from pymovements' Savitzky-Golay differentiation
(`pos2vel`), and the samples are labelled with pymovements' velocity-threshold detector (`ivt`):

- **fixation**: I-VT (Salvucci & Goldberg 2000): velocity below `fixation_velocity` deg/s for at
  least `fixation_min_ms`.
- **pursuit**: pymovements has no smooth-pursuit detector, so pursuit is the second threshold of
  the velocity-velocity scheme I-VVT (Komogortsev & Karpov 2013), made of the same piece: `ivt`
  with `saccade_velocity` gives the intervals between saccades; what in them is no fixation, for
  at least `pursuit_min_ms`, is pursuit.
- everything else (a saccade, a blink: confidence below `min_confidence`, noise between events)
  is no event, and perceives nothing.

The thresholds are the fields of GazeSettings (docs/FORMATS.md, `situ run --gaze-param NAME=VALUE`).
pymovements is imported when the first gaze stream is classified (it takes seconds to import), so a
recording without one never pays for it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np

NONE, FIXATION, PURSUIT = 0, 1, 2
KINDS = {FIXATION: "fixation", PURSUIT: "pursuit"}


@dataclass(frozen=True)
class GazeSettings:
    """The eye-movement detection's thresholds (documented in docs/FORMATS.md)."""
    fixation_velocity: float = 20.0     # deg/s: below it, a fixation (I-VT; pymovements' default)
    saccade_velocity: float = 70.0      # deg/s: above it, a saccade; between the two, pursuit
    fixation_min_ms: int = 100          # the shortest fixation (Salvucci & Goldberg; pymovements' default)
    pursuit_min_ms: int = 100           # the shortest pursuit
    min_confidence: float = 0.6         # a sample below it is no gaze (Pupil Labs' recommended threshold)
    smoothing_ms: float = 40.0          # the Savitzky-Golay window (order 2) of the velocity
    lookback_ms: int = 600              # samples before the previous frame kept for the detector
    max_gap_ms: int = 1000              # no sample for longer than this before a frame: the stream stopped

    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value) or value < 0:
                raise ValueError(f"gaze setting {f.name} must be a non-negative number, got {value!r}")
        if not 0 < self.fixation_velocity < self.saccade_velocity:
            raise ValueError("gaze settings: 0 < fixation_velocity < saccade_velocity must hold, got "
                             f"{self.fixation_velocity} and {self.saccade_velocity}")
        if self.min_confidence > 1:
            raise ValueError(f"gaze setting min_confidence must be in [0, 1], got {self.min_confidence}")

    @classmethod
    def from_items(cls, items: list[str], option: str = "--gaze-param") -> GazeSettings:
        """NAME=VALUE items (the command line's) over the defaults; an unknown name is an error."""
        import difflib
        names = [f.name for f in fields(cls)]
        values = {}
        for item in items:
            name, sep, text = item.partition("=")
            name = name.strip()
            if not sep or name not in names:
                close = difflib.get_close_matches(name, names, n=2)
                hint = f" (did you mean {' or '.join(close)}?)" if close else f" (one of {', '.join(names)})"
                raise ValueError(f"{option} {item}: expected NAME=VALUE with a gaze setting's name{hint}")
            try:
                values[name] = float(text)
            except ValueError:
                raise ValueError(f"{option} {item}: {text!r} is not a number") from None
            if name.endswith("_ms"):
                values[name] = int(values[name]) if values[name].is_integer() else values[name]
        return replace(cls(), **values)


def angles_deg(directions: np.ndarray) -> np.ndarray:
    """(N,3) direction vectors -> (N,2) azimuth (to the left) and elevation (up) in degrees, the
    azimuth unwrapped so that a look over the shoulder does not jump by 360."""
    x, y, z = directions[:, 0], directions[:, 1], directions[:, 2]
    azimuth = np.unwrap(np.arctan2(y, x))
    elevation = np.arctan2(z, np.hypot(x, y))
    return np.degrees(np.stack([azimuth, elevation], axis=1))


def classify(times: np.ndarray, directions: np.ndarray, confidence: np.ndarray,
             settings: GazeSettings) -> np.ndarray:
    """The label of each sample (NONE, FIXATION, PURSUIT): times in s, increasing; directions (N,3)."""
    n = len(times)
    labels = np.zeros(n, dtype=np.int8)
    if n < 3:
        return labels
    from pymovements.events import ivt
    from pymovements.transforms.numpy import pos2vel

    positions = angles_deg(directions)
    positions[confidence < settings.min_confidence] = np.nan
    period = float(np.median(np.diff(times)))
    rate = 1.0 / period
    window = max(3, int(round(settings.smoothing_ms / 1000 * rate)) | 1)   # odd, at least 3 samples
    if n < window:
        return labels
    velocities = pos2vel(positions, sampling_rate=rate, method="savitzky_golay", window_length=window,
                         polyorder=min(2, window - 1), mode="nearest")   # "interp" fails on a blink at an end
    steps = np.round(times * 1000).astype(np.int64)
    index = {int(s): i for i, s in enumerate(steps)}

    def spans(events):
        frame = events.frame
        return [(index[int(a)], index[int(b)]) for a, b in zip(frame["onset"].to_list(), frame["offset"].to_list())]

    for a, b in spans(ivt(velocities, timesteps=steps, minimum_duration=int(settings.fixation_min_ms),
                          velocity_threshold=settings.fixation_velocity)):
        labels[a:b + 1] = FIXATION
    for a, b in spans(ivt(velocities, timesteps=steps, minimum_duration=int(settings.pursuit_min_ms),
                          velocity_threshold=settings.saccade_velocity, name="intersaccadic")):
        # the runs of non-fixation samples between two saccades, long enough: pursuit
        i = a
        while i <= b:
            if labels[i] != NONE:
                i += 1
                continue
            j = i
            while j + 1 <= b and labels[j + 1] == NONE:
                j += 1
            if steps[j] - steps[i] >= settings.pursuit_min_ms:
                labels[i:j + 1] = PURSUIT
            i = j + 1
    return labels


def events_of(times: np.ndarray, labels: np.ndarray) -> list[tuple[str, float, float]]:
    """The events of a labelled stream: (kind, onset s, offset s), runs of one label."""
    out = []
    i, n = 0, len(labels)
    while i < n:
        j = i
        while j + 1 < n and labels[j + 1] == labels[i]:
            j += 1
        if labels[i] != NONE:
            out.append((KINDS[int(labels[i])], float(times[i]), float(times[j])))
        i = j + 1
    return out
