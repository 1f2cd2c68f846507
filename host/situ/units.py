"""The one place where SI floats become the KB's integers (DESIGN.md §3.7) and back."""

from __future__ import annotations

CM_PER_M = 100
MS_PER_S = 1000


def cm(metres: float) -> int:
    """Metres (lengths, stations, offsets) or m/s (speeds) to cm or cm/s."""
    return int(round(metres * CM_PER_M))


def ms(seconds: float) -> int:
    """Seconds to milliseconds."""
    return int(round(seconds * MS_PER_S))


def percent(probability: float) -> int:
    """A probability in [0, 1] to percent."""
    return int(round(probability * 100))


def metres(centimetres: int) -> float:
    """cm back to metres, for output."""
    return centimetres / CM_PER_M


def score(permille: int) -> float:
    """A KB score in permille to 0..1."""
    return permille / 1000
