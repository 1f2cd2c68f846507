"""Recordings in map coordinates (docs/FORMATS.md "Input in map coordinates"): a JSON-lines recording
whose road line names a map, read as the road-aligned records the KB understands.

`MapRecords` reads the recording twice: first the ego car's positions, to find its route on the map
(`situ.maps.MapProjection.for_drive`), then every frame, projected onto that route. It yields the
road line the map implies (the route's lanes and lane ends) and then the frames in road coordinates.
Vehicles it leaves out (off the map, on the opposite carriageway, off the route) and given lanes
that disagree with the map are `situ.maps.MapWarning`s: kept in ``warnings`` and written to standard
error (``on_warning``) as they occur, never dropped silently. A frame whose ego car is on no lane of
its route raises FrameError (a bad frame: ``situ run --skip-bad`` skips it); like JsonlRecords the
iteration goes on after any FrameError.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable, Iterator

from ..frame import FrameError
from .jsonl import parse_json_line, read_jsonl_records


def map_of(path: str | Path) -> str | None:
    """The map a JSON-lines recording's road line names (as written), or None. Reads one line."""
    try:
        with open(path, "rb") as stream:
            for raw in stream:
                if raw.strip():
                    record = parse_json_line(raw.decode("utf-8").removeprefix("\ufeff"))
                    road = record.get("road") if isinstance(record, dict) else None
                    if isinstance(road, dict) and isinstance(road.get("map"), str):
                        return road["map"]
                    return None
    except (OSError, ValueError):
        return None
    return None


def _stderr(source: str) -> Callable:
    def write(warning) -> None:
        print(f"situ: {source}: {warning}", file=sys.stderr)
    return write


class MapRecords:
    """The records of a JSON-lines recording in map coordinates, in road coordinates."""

    def __init__(self, path: str | Path, on_warning: Callable | None = None):
        self.path = Path(path)
        self.source = str(path)
        self.warnings: list = []
        self.on_warning = on_warning if on_warning is not None else _stderr(self.source)
        self.projection = None
        self._records = None
        self._frames = 0
        self._road_sent = False

    def _start(self) -> None:
        from ..maps import MapError, MapProjection, _pose, load_network

        first = read_jsonl_records(self.path)
        road = None
        poses = []
        while True:
            try:
                record = next(first)
            except StopIteration:
                break
            except FrameError:
                continue
            if "road" in record:
                road = road if road is not None else record
                continue
            ego = record.get("ego")
            pose = _pose(ego) if isinstance(ego, dict) else None
            if pose is not None:
                poses.append(pose)
        name = road["road"].get("map") if road is not None and isinstance(road.get("road"), dict) else None
        extra = sorted(set(road["road"]) - {"map"}) if road is not None else []
        if not isinstance(name, str) or not name:
            raise FrameError(self.source, None, "road.map", "expected the file name of a map")
        if extra:
            raise FrameError(self.source, None, f"road.{extra[0]}",
                             "a road line naming a map has no other keys (the map gives the lanes)")
        map_path = Path(name) if Path(name).is_absolute() else self.path.parent / name
        try:
            network = load_network(map_path)
            self.projection = MapProjection.for_drive(network, poses)
        except (MapError, OSError) as err:
            raise FrameError(self.source, None, "road.map", str(err)) from None
        self._records = read_jsonl_records(self.path)

    def __iter__(self) -> MapRecords:
        return self

    def __next__(self) -> dict:
        if self._records is None:
            self._start()
        if not self._road_sent:
            self._road_sent = True
            return self.projection.road_record()
        while True:
            try:
                record = next(self._records)    # StopIteration passes through
            except FrameError as err:
                if err.frame is not None:       # an unreadable line stands for a frame
                    self._frames += 1
                raise
            if "road" in record:
                continue                        # the map's road line: replaced by the route's
            index = self._frames
            self._frames += 1
            try:
                out, warnings = self.projection.project(record, index)
            except ValueError as err:
                raise FrameError(self.source, index, "ego.position", str(err)) from None
            for warning in warnings:
                self.warnings.append(warning)
                self.on_warning(warning)
            return out

    def close(self) -> None:
        if self._records is not None:
            self._records.close()


def read_map_records(path: str | Path, on_warning: Callable | None = None) -> Iterator[dict]:
    return MapRecords(path, on_warning)
