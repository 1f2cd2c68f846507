"""Sinks beyond standard output: ROS bags and Foxglove MCAP files (optional extras)."""

from __future__ import annotations


def open_sinks(args) -> list:
    """The extra sinks a `situ run` asked for; each has write(assessment) and close()."""
    sinks = []
    if getattr(args, "out_bag", None):
        raise SystemExit("situ: --out-bag is not available in this installation")
    if getattr(args, "mcap", None):
        raise SystemExit("situ: --mcap is not available in this installation")
    return sinks
