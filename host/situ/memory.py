"""The driver's mental belief state (MBS, Algorithm 1 step S1): positions of
the vehicles in memory, extrapolated by a constant-velocity Kalman filter.

Which vehicles are in memory, and on which lane the driver believes them, is
decided by the KB's epistemic layer (kb/ec/epistemic.lp): after each frame the
host reads the fluents known(E) and on_lane(E,L) of the driver view and the
sense(E) events. This module only does the numbers: per vehicle a filter with
state (station, speed) along the road and (offset, speed) across it, predicted
every frame, and set to the sensed state whenever the driver fixates the
vehicle (Algorithm 1: the estimate is updated "with the sensed one"), so a
watched car's new speed is believed at once and only unobserved time adds
uncertainty. All filters are stepped together with numpy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .facts import MemoryRow
from .frame import LIMITS


@dataclass
class _Meta:
    type: str
    length: float
    width: float
    lane: int


class Memory:
    def __init__(self, process_noise: float = 0.5, measurement_noise: float = 0.3):
        self.q = process_noise ** 2
        self.r = measurement_noise ** 2
        self.ids: list[str] = []
        self.index: dict[str, int] = {}
        self.meta: list[_Meta] = []
        # state[i] = [x, vx, y, vy]; cov[i, axis] = 2x2 covariance of (pos, vel) of that axis
        self.state = np.zeros((0, 4))
        self.cov = np.zeros((0, 2, 2, 2))
        self.time: float | None = None

    def __len__(self) -> int:
        return len(self.ids)

    def __contains__(self, entity: str) -> bool:
        return entity in self.index

    def predict(self, t: float) -> None:
        """Extrapolate every filter to time t (Kalman predict, constant velocity)."""
        if self.time is not None and len(self.ids):
            dt = t - self.time
            if dt > 0:
                s = self.state
                s[:, 0] += s[:, 1] * dt
                s[:, 2] += s[:, 3] * dt
                f = np.array([[1.0, dt], [0.0, 1.0]])
                q = self.q * np.array([[dt ** 4 / 4, dt ** 3 / 2], [dt ** 3 / 2, dt ** 2]])
                self.cov = f @ self.cov @ f.T + q
        self.time = t

    def rows(self) -> list[MemoryRow]:
        """The believed positions now: the `driver` view fed to the KB, kept inside the supported
        range of stations (frame.LIMITS): a car remembered at 150 m/s for days would leave it."""
        s = self.state
        lo, hi = LIMITS["position"].low, LIMITS["position"].high
        return [MemoryRow(id=e, type=m.type, lane=m.lane, x=min(max(float(s[i, 0]), lo), hi),
                          y=min(max(float(s[i, 2]), lo), hi), vx=float(s[i, 1]), length=m.length, width=m.width)
                for i, (e, m) in enumerate(zip(self.ids, self.meta))]

    def update(self, entity: str, position: tuple[float, float], velocity: tuple[float, float],
               vtype: str, length: float, width: float, lane: int) -> None:
        """The driver fixated `entity`: the belief becomes the sensed state (or a new filter starts),
        with the measurement's uncertainty."""
        z = np.array([position[0], velocity[0], position[1], velocity[1]], dtype=float)
        init = np.diag([self.r, self.r])
        i = self.index.get(entity)
        if i is None:
            self.index[entity] = len(self.ids)
            self.ids.append(entity)
            self.meta.append(_Meta(vtype, length, width, lane))
            self.state = np.vstack([self.state, z.reshape(1, 4)])
            self.cov = np.concatenate([self.cov, np.stack([init, init])[None]], axis=0)
            return
        self.meta[i].lane = lane
        self.state[i] = z
        self.cov[i] = init

    def believe_lane(self, entity: str, lane: int) -> None:
        i = self.index.get(entity)
        if i is not None:
            self.meta[i].lane = lane

    def retain(self, keep: set[str]) -> None:
        """Drop every vehicle the driver no longer has in memory."""
        if all(e in keep for e in self.ids):
            return
        kept = [i for i, e in enumerate(self.ids) if e in keep]
        self.ids = [self.ids[i] for i in kept]
        self.meta = [self.meta[i] for i in kept]
        self.state = self.state[kept]
        self.cov = self.cov[kept]
        self.index = {e: i for i, e in enumerate(self.ids)}
