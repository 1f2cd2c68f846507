"""Readers of eye trackers' own export formats: each yields situ's gaze sample records
({"gaze_sample": {...}}, docs/FORMATS.md) in the ego car's frame, for `situ run REC --gaze FILE`.

- **Pupil Labs Core** (head-mounted): the `gaze_positions.csv` that Pupil Player exports, read
  with the csv module by its documented layout (columns gaze_timestamp, world_index, confidence,
  norm_pos_x/y, base_data, gaze_point_3d_x/y/z, eye_center0_3d_x/y/z, gaze_normal0_x/y/z,
  eye_center1_3d_x/y/z, gaze_normal1_x/y/z; millimetres in the world camera's frame: x right,
  y down, z forward). Pupil Labs' package `pupil-labs-neon-recording` reads only Neon's native
  recordings, not Core's exports, so it is not used. The head pose (the world camera in the ego
  frame) is `tracker_pose`; default: at the driver's eyes, looking ahead.
- **Tobii Pro SDK** (remote, in the car): the SDK's gaze data (`tobii_research` gives one dict per
  sample to a subscriber's callback; recorded as one JSON object per line): system_time_stamp
  (µs), left_/right_gaze_origin_in_user_coordinate_system and left_/right_gaze_point_in_user_
  coordinate_system (mm; the user coordinate system: origin at the tracker's front panel, x to the
  user's right, y up, z towards the user), left_/right_gaze_origin_validity and _gaze_point_validity
  (1 valid, 0 not). The SDK (`tobii-research`) only talks to a connected tracker and reads no
  file, so it is not used. `tracker_pose` places the tracker in the ego frame; default: on the
  dashboard in front of the driver, facing them.

A tracker's clock is not the recording's: its first sample is put at `offset` seconds of the
recording (default 0), the others after it by their own clock.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Iterator

import numpy as np

from .frame import FrameError

#: The documented columns of Pupil Player's gaze_positions.csv.
PUPIL_COLUMNS = ("gaze_timestamp", "world_index", "confidence", "norm_pos_x", "norm_pos_y", "base_data",
                 "gaze_point_3d_x", "gaze_point_3d_y", "gaze_point_3d_z",
                 "eye_center0_3d_x", "eye_center0_3d_y", "eye_center0_3d_z",
                 "gaze_normal0_x", "gaze_normal0_y", "gaze_normal0_z",
                 "eye_center1_3d_x", "eye_center1_3d_y", "eye_center1_3d_z",
                 "gaze_normal1_x", "gaze_normal1_y", "gaze_normal1_z")
TOBII_KEYS = ("system_time_stamp", "left_gaze_origin_in_user_coordinate_system",
              "left_gaze_point_in_user_coordinate_system", "left_gaze_origin_validity",
              "left_gaze_point_validity", "right_gaze_origin_in_user_coordinate_system",
              "right_gaze_point_in_user_coordinate_system", "right_gaze_origin_validity",
              "right_gaze_point_validity")

#: Where each tracker's frame sits in the ego frame (x, y, z in m; roll, pitch, yaw in rad).
DEFAULT_POSES = {"pupil": (-0.3, 0.4, 1.2, 0.0, 0.0, 0.0),   # the world camera at the driver's eyes
                 "tobii": (0.4, 0.4, 1.0, 0.0, 0.0, 0.0)}    # on the dashboard, facing the driver
FORMATS = ("auto", "situ", "pupil", "tobii")


def _transform(pose):
    from .gaze import rotation
    x, y, z, roll, pitch, yaw = pose
    return np.array([x, y, z]), rotation(roll, pitch, yaw)


class _Reader:
    """An iterator of sample records; a bad row raises FrameError (naming file:line and the column)
    and the iteration goes on after it."""

    def __init__(self, path, offset: float, pose):
        self.path = Path(path)
        self.source = str(path)
        self.offset = offset
        self.position, self.rotation = _transform(pose)
        self.line = 0
        self.first: float | None = None
        self._rows = None

    def __iter__(self):
        return self

    def fail(self, field: str, problem: str):
        raise FrameError(f"{self.source}:{self.line}", None, field, problem)

    def sample(self, t: float, origin_flu, direction_flu, confidence: float) -> dict:
        if self.first is None:
            self.first = t
        origin = self.position + self.rotation @ np.asarray(origin_flu, dtype=float)
        direction = self.rotation @ np.asarray(direction_flu, dtype=float)
        return {"gaze_sample": {"t": round(t - self.first + self.offset, 6), "frame": "ego",
                                "origin": [float(v) for v in origin], "direction": [float(v) for v in direction],
                                "confidence": confidence}}


class PupilCoreGaze(_Reader):
    """Pupil Labs Core's gaze_positions.csv (see the module doc)."""

    def __next__(self) -> dict:
        if self._rows is None:
            self._file = open(self.path, newline="", encoding="utf-8")
            self._rows = csv.reader(self._file)
            self.line = 1
            header = next(self._rows, None)
            missing = [c for c in ("gaze_timestamp", "confidence", "gaze_point_3d_x") if header is None or c not in header]
            if missing:
                self.fail(missing[0], "missing: not a Pupil Core gaze_positions.csv (columns "
                                      f"{', '.join(PUPIL_COLUMNS[:3])}, ...)")
            self.columns = {name: i for i, name in enumerate(header)}
        row = next(self._rows, None)
        if row is None:
            self._file.close()
            raise StopIteration
        self.line += 1

        def number(name, required=True):
            i = self.columns.get(name)
            text = row[i].strip() if i is not None and i < len(row) else ""
            if text == "":
                if required:
                    self.fail(name, "missing")
                return None
            try:
                value = float(text)
            except ValueError:
                self.fail(name, f"expected a number, got {text!r}")
            if not math.isfinite(value):
                return None
            return value

        def vector(prefix, suffix=""):
            values = [number(f"{prefix}_{axis}{suffix}", required=False) for axis in "xyz"]
            return None if any(v is None for v in values) else np.array(values)

        t = number("gaze_timestamp")
        confidence = number("confidence")
        if confidence is None or not 0 <= confidence <= 1:
            self.fail("confidence", f"{row[self.columns['confidence']]!r} is outside [0, 1]")
        point = vector("gaze_point_3d")
        centres = [c for c in (vector("eye_center0_3d"), vector("eye_center1_3d")) if c is not None]
        normals = [n for n in (vector("gaze_normal0"), vector("gaze_normal1")) if n is not None]
        origin = np.mean(centres, axis=0) if centres else np.zeros(3)
        if point is not None:
            direction = point - origin
        elif normals:
            direction = np.mean(normals, axis=0)
        else:
            direction = np.zeros(3)
        if not np.any(direction):
            confidence = 0.0
        # camera (x right, y down, z forward; mm) -> forward, left, up (m)
        flu = lambda v: np.array([v[2], -v[0], -v[1]]) / 1000.0   # noqa: E731
        return self.sample(t, flu(origin), flu(direction), confidence)


class TobiiProGaze(_Reader):
    """The Tobii Pro SDK's gaze data dicts, one JSON object per line (see the module doc)."""

    def __next__(self) -> dict:
        if self._rows is None:
            self._rows = open(self.path, encoding="utf-8")
        for text in self._rows:
            self.line += 1
            if text.strip():
                break
        else:
            self._rows.close()
            raise StopIteration
        try:
            data = json.loads(text)
        except json.JSONDecodeError as err:
            self.fail("", f"not valid JSON ({err.msg})")
        if not isinstance(data, dict):
            self.fail("", "a line must hold the SDK's gaze data object")
        for key in TOBII_KEYS:
            if key not in data:
                self.fail(key, "missing")
        stamp = data["system_time_stamp"]
        if isinstance(stamp, bool) or not isinstance(stamp, (int, float)) or not math.isfinite(stamp):
            self.fail("system_time_stamp", f"expected a number of microseconds, got {stamp!r}")
        origins, points = [], []
        for eye in ("left", "right"):
            if data[f"{eye}_gaze_origin_validity"] == 1 and data[f"{eye}_gaze_point_validity"] == 1:
                o = data[f"{eye}_gaze_origin_in_user_coordinate_system"]
                p = data[f"{eye}_gaze_point_in_user_coordinate_system"]
                for key, v in ((f"{eye}_gaze_origin_in_user_coordinate_system", o),
                               (f"{eye}_gaze_point_in_user_coordinate_system", p)):
                    if (not isinstance(v, list) or len(v) != 3
                            or not all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in v)):
                        self.fail(key, f"expected 3 numbers (mm), got {v!r}")
                if all(math.isfinite(c) for c in o + p):
                    origins.append(o)
                    points.append(p)
        if origins:
            origin, point = np.mean(origins, axis=0), np.mean(points, axis=0)
            direction, confidence = point - origin, 1.0
            if not np.any(direction):
                confidence = 0.0
        else:
            origin, direction, confidence = np.zeros(3), np.zeros(3), 0.0
        # user coordinate system (x user's right, y up, z towards the user; mm) -> forward, left, up (m)
        flu = lambda v: np.array([-v[2], -v[0], v[1]]) / 1000.0   # noqa: E731
        return self.sample(stamp / 1e6, flu(origin), flu(direction), confidence)


def gaze_format_of(path) -> str:
    """"pupil", "tobii" or "situ", from the file's name and first line."""
    p = Path(path)
    try:
        with open(p, encoding="utf-8") as f:
            first = f.readline()
    except (OSError, UnicodeDecodeError):
        return "situ"
    if p.suffix.lower() == ".csv" or first.startswith("gaze_timestamp"):
        return "pupil"
    try:
        record = json.loads(first)
    except json.JSONDecodeError:
        return "situ"
    if isinstance(record, dict) and "system_time_stamp" in record:
        return "tobii"
    return "situ"


def read_gaze_file(path, gaze_format: str = "auto", *, tracker_pose=None, offset: float = 0.0) -> Iterator[dict]:
    """The gaze sample records of a gaze file: situ's own lines, or a tracker's export."""
    if gaze_format not in FORMATS:
        raise ValueError(f"gaze format {gaze_format!r}: expected one of {', '.join(FORMATS)}")
    if not Path(path).is_file():
        raise FileNotFoundError(f"{path}: no such file")
    kind = gaze_format_of(path) if gaze_format == "auto" else gaze_format
    if kind == "situ":
        from .sources.jsonl import read_jsonl_records
        return read_jsonl_records(path)
    reader = PupilCoreGaze if kind == "pupil" else TobiiProGaze
    return reader(path, offset, tracker_pose if tracker_pose is not None else DEFAULT_POSES[kind])
