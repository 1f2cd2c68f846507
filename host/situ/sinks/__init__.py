"""Sinks beyond standard output: ROS bags, Foxglove MCAP files and the live Foxglove view.

A sink has write(record, assessment) (assessment None for the road record) and close()."""

from __future__ import annotations


class BagSink:
    """`situ run --out-bag FILE`: the assessments on /situ/assessment (ROS 1 .bag, ROS 2 directory or .mcap)."""

    def __init__(self, path: str):
        from ..sources.bags import AssessmentBagWriter
        self.writer = AssessmentBagWriter(path).__enter__()

    def write(self, record: dict, assessment) -> None:
        if assessment is not None:
            self.writer.write(assessment.to_dict())

    def close(self) -> None:
        self.writer.__exit__(None, None, None)


def open_sinks(args) -> list:
    """The extra sinks a `situ run` asked for."""
    sinks = []
    if getattr(args, "out_bag", None):
        sinks.append(BagSink(args.out_bag))
    if getattr(args, "mcap", None):
        from .foxglove_mcap import FoxgloveMcapSink
        sinks.append(FoxgloveMcapSink(args.mcap))
    if getattr(args, "live", False):
        from .foxglove_live import open_live
        try:
            sinks.append(open_live(args))   # LiveViewError when the port is taken
        except Exception:
            for sink in sinks:
                sink.close()
            raise
    return sinks
