"""Settings of a run: KB constant overrides and the host's own knobs."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

_NAME = re.compile(r"^[a-z][a-z0-9_]*$")

#: The most vehicles a frame may list (``Config.max_vehicles``; ``situ run --max-vehicles``). A car's
#: sensors see about 250 m ahead and behind (long-range radar); a standstill jam packs a vehicle
#: into every 7 m of a lane (4.5 m of car, 2.5 m of gap), so 1000 vehicles fill 14 lanes over those
#: 500 m: more than any road has. A larger frame is no scene a car senses but a fault (or an
#: attack): it would hold gigabytes and minutes of grounding before anything is said about it.
MAX_VEHICLES = 1000


@dataclass(frozen=True)
class Config:
    # Overrides of the KB's #const values (e.g. {"fixation_threshold": 70}),
    # passed to clingo as -c options; names are checked, values are integers.
    consts: dict[str, int] = field(default_factory=dict)
    # Memory (S1): constant-velocity Kalman filter noise.
    process_noise: float = 0.5        # m/s^2, white-noise acceleration
    measurement_noise: float = 0.3    # m, sensed position when fixated
    # Perception from a gaze ray: the eye tracker's accuracy (spread of the angular error).
    gaze_accuracy_deg: float = 0.6
    # Per-frame time budget for grounding and solving (None: no deadline).
    budget_ms: float | None = None
    # The language of the divergences' messages (kb/messages/<language>.ini); None: no messages.
    language: str | None = "en"
    # The most vehicles a frame may list; a frame with more is a bad frame (see MAX_VEHICLES).
    max_vehicles: int = MAX_VEHICLES
    # SAGAT answers (kb/tasks/sagat.lp, the assessment's `sagat`): ground and output only when asked
    # (--sagat, the frames `situ sagat plan/score/fit` freeze).
    sagat: bool = False
    # Offline runs (no budget; Assessor.stream): the output stages of frames ahead are assessed in
    # this many worker processes while the carry stage runs in order (None: one per core; 0 or 1:
    # everything in this process, the default: on 2 cores the split costs more CPU than the second
    # core gives back, benchmarks/RESULTS.md, issue 24). Live runs (a budget, --live) assess each
    # frame in this process. `situ run --ahead-workers N`.
    workers: int | None = 1

    def __post_init__(self):
        mv = self.max_vehicles
        if isinstance(mv, bool) or not isinstance(mv, (int, float)) or mv != int(mv) or mv < 0:
            raise ValueError(f"max_vehicles must be a whole number >= 0, got {mv!r}")
        object.__setattr__(self, "max_vehicles", int(mv))   # a ROS parameter comes as a float
        for name, value in self.consts.items():
            if not _NAME.match(name):
                raise ValueError(f"not a KB constant name: {name!r}")
            if isinstance(value, bool) or not isinstance(value, int):
                raise ValueError(f"KB constant {name} must be an integer, got {value!r}")
        from .kb import check_consts   # a name the KB does not know is an error, with the close names
        check_consts(self.consts)

    def clingo_args(self) -> list[str]:
        args = []
        for name in sorted(self.consts):
            args += ["-c", f"{name}={self.consts[name]}"]
        return args
