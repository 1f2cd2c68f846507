"""An MCAP sink for Foxglove: the scene in 3D and the assessments, one message per frame each.

    from situ.sinks.foxglove_mcap import FoxgloveMcapSink
    with FoxgloveMcapSink("drive.mcap") as sink:
        for record in records:
            assessment = assessor.feed(record)
            sink.write(record, assessment)      # the road record (assessment None) sets the road
    # or sink.close()

The channels (``/scene``, ``/assessment``, ``/tf``) and the scene are situ.sinks.foxglove_scene's,
the same as the live view's (situ.sinks.foxglove_live).
"""

from __future__ import annotations

import os
from typing import Any

from .foxglove_scene import (  # noqa: F401  (re-exported: the channels' contract)
    ASSESSMENT_SCHEMA,
    EGO_FRAME,
    ROAD_FRAME,
    VIEW_AHEAD,
    VIEW_BEHIND,
    FoxgloveScene,
)


class FoxgloveMcapSink:
    """Write frames to an MCAP file for Foxglove: ``write(record, assessment)`` per record, ``close()``."""

    def __init__(self, path: str | os.PathLike, *, allow_overwrite: bool = True):
        import foxglove

        self.path = os.fspath(path)
        self._context = foxglove.Context()  # own context: several sinks may be open in one process
        self._writer = foxglove.open_mcap(self.path, allow_overwrite=allow_overwrite, context=self._context)
        self._view = FoxgloveScene(self._context)
        self._closed = False
        self.frames = 0

    def write(self, record: dict, assessment: Any = None) -> None:
        """Log one input record with its assessment (an Assessment or its dict). A road record
        (``{"road": ...}``, assessment None) sets the lanes and lane ends; a frame record without an
        assessment is skipped."""
        if self._closed:
            raise ValueError("write() after close()")
        if "road" in record:
            self._view.set_road(record)
            return
        if self._view.log(record, assessment):
            self.frames += 1

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            self._writer.close()

    def __enter__(self) -> "FoxgloveMcapSink":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
