"""The one place where SI floats become the KB's integers (docs/KB.md: integers only inside the KB) and back."""

from __future__ import annotations

import math
from decimal import Decimal

CM_PER_M = 100
MS_PER_S = 1000
PPM = 1_000_000


def cm(metres: float) -> int:
    """Metres (lengths, stations, offsets) or m/s (speeds) to cm or cm/s."""
    return int(round(metres * CM_PER_M))


def ms(seconds: float) -> int:
    """Seconds to milliseconds."""
    return int(round(seconds * MS_PER_S))


def ppm(probability: float) -> int:
    """A probability in [0, 1] to parts per million, rounded up.

    The KB compares probabilities with a strict `>` against thresholds in whole ppm
    (kb/ec/epistemic.lp: P > fixation_threshold * 10000): for an integer K,
    p > K <=> ceil(p) > K, so rounding up never moves a probability across such a
    threshold. The float's shortest decimal form is what is rounded (0.07 is 70000
    ppm, not the 70001 its binary value would give)."""
    return math.ceil(Decimal(repr(float(probability))) * PPM)


def ms_down(milliseconds: float) -> int:
    """A duration in ms to whole ms, rounded down: for an integer K, d >= K <=> floor(d) >= K,
    so the KB's `D >= fixation_min_ms` decides as on the float."""
    return math.floor(Decimal(repr(float(milliseconds))))


def metres(centimetres: int) -> float:
    """cm back to metres, for output."""
    return centimetres / CM_PER_M


def score(permille: int | None) -> float | None:
    """A KB score in permille to 0..1 (None: the level does not apply in this frame)."""
    return None if permille is None else permille / 1000
