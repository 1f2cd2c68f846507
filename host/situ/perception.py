"""Perception (L1): fixation probabilities per scene object.

Inputs usually carry the perception module's result per vehicle
(fixation_probability, fixation_time). Inputs that carry a 3D gaze ray instead
get the probability computed here: the angular distance between the gaze ray
and the vehicle's box, with the eye tracker's accuracy as the spread of a
Gaussian angular error. Nothing is decided here: whether the driver looks at a
vehicle, and for how long (a duration the input does not give is counted from
the frames), is decided by the KB (kb/ec/epistemic.lp: looks_at, dwell, sense).
"""

from __future__ import annotations

import math

from .frame import Frame, Vehicle


def angular_distance(origin, direction, vehicle: Vehicle) -> float:
    """Angle (radians) between the gaze ray and the nearest point of the vehicle's box (0 if the ray hits it)."""
    ox, oy, oz = origin
    norm = math.sqrt(sum(c * c for c in direction))
    dx, dy, dz = (c / norm for c in direction)
    cx, cy, cz = vehicle.position
    hl, hw, hh = (d / 2 for d in vehicle.dimension)
    lo = (cx - hl, cy - hw, cz - hh)
    hi = (cx + hl, cy + hw, cz + hh)
    # Slab test: does the ray pass through the box?
    tmin, tmax = 0.0, math.inf
    for o, d, a, b in zip((ox, oy, oz), (dx, dy, dz), lo, hi):
        if abs(d) < 1e-12:
            if o < a or o > b:
                break
            continue
        t1, t2 = (a - o) / d, (b - o) / d
        tmin, tmax = max(tmin, min(t1, t2)), min(tmax, max(t1, t2))
    else:
        if tmin <= tmax:
            return 0.0
    # Otherwise the box point nearest to the ray point nearest the box centre.
    s = max(0.0, (cx - ox) * dx + (cy - oy) * dy + (cz - oz) * dz)
    px, py, pz = ox + s * dx, oy + s * dy, oz + s * dz
    qx, qy, qz = (min(max(p, a), b) for p, a, b in zip((px, py, pz), lo, hi))
    vx, vy, vz = qx - ox, qy - oy, qz - oz
    length = math.sqrt(vx * vx + vy * vy + vz * vz)
    if length < 1e-9:
        return 0.0
    cosine = (vx * dx + vy * dy + vz * dz) / length
    return math.acos(max(-1.0, min(1.0, cosine)))


class Perception:
    """Per-object fixation probability (and the tracker's fixation time, when given) for each frame."""

    def __init__(self, accuracy_deg: float = 0.6):
        self.sigma = math.radians(accuracy_deg)

    def fixations(self, frame: Frame) -> dict[str, tuple[float, float | None]]:
        """vehicle id -> (probability 0..1, fixation time ms or None); vehicles without data are absent."""
        out: dict[str, tuple[float, float | None]] = {}
        gaze = frame.gaze
        for v in frame.vehicles:
            if v.fixation_probability is not None:
                out[v.id] = (v.fixation_probability, v.fixation_time)
            elif gaze is not None:
                theta = angular_distance(gaze.origin, gaze.direction, v)
                out[v.id] = (math.exp(-0.5 * (theta / self.sigma) ** 2), None)
        return out
