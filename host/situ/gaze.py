"""Gaze streams: eye-tracker samples interleaved with the frames of a recording, or merged from a
file of their own by time (docs/FORMATS.md, "Gaze samples").

`with_gaze(records, gaze=...)` passes a recording's records on and takes the gaze sample lines out:

- each sample is validated (a bad one is named by its line, its time and its field, and stands in
  the stream as a SkippedRecord: `--skip-bad` skips it, nothing else is lost);
- the stream's fixations and smooth pursuits are found (situ.eye_movements, pymovements);
- each frame after the first sample becomes a GazeFrame that carries a GazeWindow: the fixation and
  pursuit segments of the samples since the previous frame and, per vehicle, the smallest angular
  distance (numpy) between each segment's gaze rays and the vehicle's box, the ego pose (for
  samples in the ego car's frame) and the vehicles interpolated between the two frames.

What a segment landed on is decided by the KB (kb/ec/gaze_events.lp), not here. A recording uses
one kind of eye data: gaze samples, or the frames' own `fixation_probability` / `gaze`.
"""

from __future__ import annotations

import math
import sys
from collections import deque
from dataclasses import dataclass
from typing import Iterable, Iterator

import numpy as np

from .eye_movements import KINDS, NONE, GazeSettings, classify
from .frame import (FrameError, SkippedRecord, UnreadableRecord, _Checker, is_frame_record, is_road_record,
                    parse_frame)

GAZE_FIELDS = {"t", "frame", "origin", "direction", "confidence"}
GAZE_FRAMES = ("ego", "scene")


def is_gaze_record(record) -> bool:
    return isinstance(record, dict) and "gaze_sample" in record


class GazeSampleError(FrameError):
    """A gaze sample that does not follow the format: named by its line (the source) and time."""

    def __init__(self, source: str, t: float | None, field: str, problem: str):
        self.source, self.frame, self.field, self.problem, self.t = source, None, field, problem, t
        where = "gaze sample" if t is None else f"gaze sample at t={t}"
        what = f"field '{field}': " if field else ""
        ValueError.__init__(self, f"{source}: {where}: {what}{problem}")

    def __reduce__(self):
        return (GazeSampleError, (self.source, self.t, self.field, self.problem))


def is_gaze_error(err: FrameError) -> bool:
    """A bad gaze sample or a gaze stream that stopped (not a bad frame)."""
    return isinstance(err, GazeSampleError) or err.field == "gaze_sample"


class _SampleChecker(_Checker):
    def __init__(self, source: str, on_unknown=None):
        super().__init__(source, None, on_unknown)
        self.t = None

    def fail(self, field: str, problem: str):
        raise GazeSampleError(self.source, self.t, field, problem)


@dataclass(frozen=True, slots=True)
class GazeSample:
    t: float
    frame: str                       # "ego" or "scene"
    origin: tuple[float, float, float]
    direction: tuple[float, float, float]
    confidence: float


def parse_gaze_sample(record: dict, *, source: str = "<input>", previous_t: float | None = None,
                      on_unknown=None) -> GazeSample:
    """Validate a gaze sample line ({"gaze_sample": {...}}). Raises GazeSampleError; a key the format
    does not name goes to on_unknown (a situ.frame.UnknownField; None: ignored)."""
    check = _SampleChecker(source, on_unknown)
    g = check.obj(record.get("gaze_sample"), "gaze_sample", GAZE_FIELDS)
    if isinstance(g.get("t"), (int, float)) and not isinstance(g.get("t"), bool) and math.isfinite(g["t"]):
        check.t = g["t"]
    t = check.number(g["t"], "gaze_sample.t", limit="t")
    if previous_t is not None and t <= previous_t:
        check.fail("gaze_sample.t", f"times must increase: {t} after {previous_t}")
    frame = g["frame"]
    if frame not in GAZE_FRAMES:
        check.fail("gaze_sample.frame", f"expected \"ego\" or \"scene\", got {frame!r}")
    confidence = check.number(g["confidence"], "gaze_sample.confidence")
    if not 0 <= confidence <= 1:
        check.fail("gaze_sample.confidence", f"{confidence} is outside [0, 1]")
    origin = check.vector(g["origin"], "gaze_sample.origin", limit="position")
    direction = check.vector(g["direction"], "gaze_sample.direction", limit="gaze_direction")
    if not any(direction) and confidence > 0:
        check.fail("gaze_sample.direction", "must not be the zero vector (unless confidence is 0: no gaze)")
    return GazeSample(t, frame, origin, direction, confidence)


@dataclass(frozen=True, slots=True)
class GazeWindow:
    """The eye data of one frame from a gaze stream: segments (kind, ms) numbered 1, 2, ... and
    (segment, vehicle id, smallest angular distance in millidegrees, rounded up); per segment the
    angular distance to each mirror of the ego car and the gaze's yaw in the ego car's frame."""
    segments: tuple[tuple[str, int], ...] = ()
    angles: tuple[tuple[int, str, int], ...] = ()
    samples: int = 0                 # the samples since the previous frame
    # (segment, mirror name, angular distance to its centre in millidegrees, rounded up)
    mirrors: tuple[tuple[int, str, int], ...] = ()
    # (segment, the median yaw of its gaze in the ego frame, millidegrees to the left, toward 0)
    yaws: tuple[tuple[int, int], ...] = ()


class GazeFrame(dict):
    """A frame record with the GazeWindow of the gaze stream since the previous frame."""

    __slots__ = ("window",)

    def __init__(self, record: dict, window: GazeWindow):
        super().__init__(record)
        self.window = window

    def __reduce__(self):   # picklable, for the isolated assessor's child process
        return (GazeFrame, (dict(self), self.window))


# ---------------------------------------------------------------------------
# Geometry (numpy).

def rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """The rotation of a body with these angles (radians): R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return rotations(np.array([[roll, pitch, yaw]], dtype=float))[0]


def angular_distances(origins: np.ndarray, directions: np.ndarray, centres: np.ndarray,
                      halves: np.ndarray) -> np.ndarray:
    """(N,M) angles (radians) between N rays and M axis-aligned boxes at each ray's time
    (centres (N,M,3), half sizes (M,3)): 0 when the ray passes through the box, else the angle to
    the box point nearest the ray point nearest the box centre (as situ.perception.angular_distance)."""
    d = directions / np.linalg.norm(directions, axis=1, keepdims=True)
    o = origins[:, None, :]
    dd = d[:, None, :]
    lo, hi = centres - halves[None], centres + halves[None]
    safe = np.where(np.abs(dd) < 1e-12, 1e-12, dd)
    t1, t2 = (lo - o) / safe, (hi - o) / safe
    tmin = np.maximum(np.minimum(t1, t2).max(axis=2), 0.0)
    tmax = np.maximum(t1, t2).min(axis=2)
    hit = tmin <= tmax
    s = np.maximum(((centres - o) * dd).sum(axis=2), 0.0)
    p = o + s[..., None] * dd
    v = np.clip(p, lo, hi) - o
    length = np.linalg.norm(v, axis=2)
    cosine = np.where(length < 1e-9, 1.0, (v * dd).sum(axis=2) / np.maximum(length, 1e-12))
    angle = np.arccos(np.clip(cosine, -1.0, 1.0))
    return np.where(hit, 0.0, angle)


def rotations(rpy: np.ndarray) -> np.ndarray:
    """(N,3,3): the rotation of each row of roll, pitch, yaw (radians): R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = np.cos(rpy[:, 0]), np.sin(rpy[:, 0])
    cp, sp = np.cos(rpy[:, 1]), np.sin(rpy[:, 1])
    cy, sy = np.cos(rpy[:, 2]), np.sin(rpy[:, 2])
    return np.stack([np.stack([cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr], axis=1),
                     np.stack([sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], axis=1),
                     np.stack([-sp, cp * sr, cp * cr], axis=1)], axis=1)


def point_angles(origins: np.ndarray, directions: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(N,M) angles (radians) between N rays and the directions from their origins to M points."""
    d = directions / np.linalg.norm(directions, axis=1, keepdims=True)
    v = points[None, :, :] - origins[:, None, :]
    length = np.maximum(np.linalg.norm(v, axis=2), 1e-12)
    return np.arccos(np.clip((v * d[:, None, :]).sum(axis=2) / length, -1.0, 1.0))


@dataclass(frozen=True)
class _Pose:
    t: float
    position: np.ndarray            # the ego car's (3,)
    angles: np.ndarray              # roll, pitch, yaw
    vehicles: dict                  # id -> (position (3,), half size (3,))
    mirrors: tuple = ()             # (name, (3,) in the ego frame) of each mirror


def _pose(frame) -> _Pose:
    return _Pose(frame.t, np.array(frame.ego.position), np.array(frame.ego.orientation),
                 {v.id: (np.array(v.position), np.array(v.dimension) / 2) for v in frame.vehicles},
                 tuple((name, np.array(at)) for name, at in frame.ego.mirrors))


def _mdeg_up(radians: float) -> int:
    return int(math.ceil(math.degrees(radians) * 1000 - 1e-9))


def window_of(samples: list[GazeSample], labels: np.ndarray, previous: _Pose | None, current: _Pose) -> GazeWindow:
    """The GazeWindow of the samples (labelled) of the time since the previous frame."""
    if not samples:
        return GazeWindow()
    times = np.array([s.t for s in samples])
    period = float(np.median(np.diff(times))) if len(times) > 1 else 0.0
    if previous is None or current.t <= previous.t:
        fraction = np.ones(len(samples))
    else:
        fraction = np.clip((times - previous.t) / (current.t - previous.t), 0.0, 1.0)
    # segments: runs of one label
    runs = []
    i = 0
    while i < len(samples):
        j = i
        while j + 1 < len(samples) and labels[j + 1] == labels[i]:
            j += 1
        if labels[i] != NONE:
            runs.append((int(labels[i]), i, j))
        i = j + 1
    if not runs:
        return GazeWindow(samples=len(samples))
    ids = sorted(current.vehicles)
    segments, angles, mirror_angles, yaws = [], [], [], []
    origins = np.array([s.origin for s in samples], dtype=float)
    directions = np.array([s.direction for s in samples], dtype=float)
    valid = np.linalg.norm(directions, axis=1) > 0
    directions[~valid] = (1.0, 0.0, 0.0)
    ego = np.array([s.frame == "ego" for s in samples])
    # the ego pose at each sample's time, interpolated between the two frames
    before = previous if previous is not None else current
    f = fraction[:, None]
    position = before.position + f * (current.position - before.position)
    turn = (current.angles - before.angles + math.pi) % (2 * math.pi) - math.pi
    r = rotations(before.angles + f * turn)
    # the rays in the scene's frame (for the vehicles) and in the ego car's (mirrors, yaw)
    scene_o, scene_d = origins.copy(), directions.copy()
    ego_o, ego_d = origins.copy(), directions.copy()
    if ego.any():
        scene_o[ego] = position[ego] + np.einsum("nij,nj->ni", r[ego], origins[ego])
        scene_d[ego] = np.einsum("nij,nj->ni", r[ego], directions[ego])
    if (~ego).any():
        ego_o[~ego] = np.einsum("nji,nj->ni", r[~ego], origins[~ego] - position[~ego])
        ego_d[~ego] = np.einsum("nji,nj->ni", r[~ego], directions[~ego])
    if ids:
        centres = np.empty((len(samples), len(ids), 3))
        halves = np.empty((len(ids), 3))
        for m, vid in enumerate(ids):
            now, half = current.vehicles[vid]
            then = previous.vehicles[vid][0] if previous is not None and vid in previous.vehicles else now
            centres[:, m] = then + fraction[:, None] * (now - then)
            halves[m] = half
        theta = angular_distances(scene_o, scene_d, centres, halves)
    names = [name for name, _ in current.mirrors]
    if names:
        phi = point_angles(ego_o, ego_d, np.array([at for _, at in current.mirrors]))
    yaw = np.degrees(np.arctan2(ego_d[:, 1], ego_d[:, 0]))
    for number, (label, i, j) in enumerate(runs, 1):
        segments.append((KINDS[label], int(math.floor((j - i + 1) * period * 1000 + 1e-9))))
        if ids:
            nearest = theta[i:j + 1].min(axis=0)
            for m, vid in enumerate(ids):
                angles.append((number, vid, _mdeg_up(nearest[m])))
        if names:
            nearest = phi[i:j + 1].min(axis=0)
            for m, name in enumerate(names):
                mirror_angles.append((number, name, _mdeg_up(nearest[m])))
        # the median direction's yaw (of the unwrapped angles: a look behind does not jump by 360)
        median = float(np.median(np.unwrap(np.radians(yaw[i:j + 1]))))
        median = math.degrees(math.atan2(math.sin(median), math.cos(median)))
        yaws.append((number, int(median * 1000)))    # toward 0: |yaw| >= a threshold stays exact
    return GazeWindow(tuple(segments), tuple(angles), len(samples), tuple(mirror_angles), tuple(yaws))


# ---------------------------------------------------------------------------
# The stream of records.

def eye_data_of(record: dict) -> str | None:
    """Which per-frame eye data a frame record carries: "fixation_probability", "gaze" or None."""
    if record.get("gaze") is not None:
        return "gaze"
    vehicles = record.get("vehicles")
    if isinstance(vehicles, list):
        for v in vehicles:
            if isinstance(v, dict) and v.get("fixation_probability") is not None:
                return "fixation_probability"
    return None


class GazeStream:
    """The records of a recording with its gaze samples turned into GazeFrames (see the module doc).

    `records`: the recording's records (a JsonlRecords or any iterable; a FrameError raised by its
    next() for an unreadable line becomes an UnreadableRecord, as situ.sources.unreadable_as_records
    does); `gaze`: the records of a gaze file ({"gaze_sample": ...} dicts, merged by time), or None.
    """

    def __init__(self, records: Iterable[dict], gaze: Iterable[dict] | None = None, *,
                 settings: GazeSettings | None = None, source: str = "<input>", gaze_source: str = "<gaze>",
                 on_unknown=lambda text: print(f"situ: {text}", file=sys.stderr)):
        self.records = iter(records)
        self.gaze = iter(gaze) if gaze is not None else None
        self.settings = settings or GazeSettings()
        self.on_unknown = on_unknown     # a line of text per unknown field of the samples (None: silent)
        self.unknown_fields: set[str] = set()
        self.source = getattr(records, "source", source)
        self.gaze_source = getattr(gaze, "source", gaze_source)
        self._line_of = records
        self._gaze_line_of = gaze
        self.samples: list[GazeSample] = []        # the detector's buffer
        self.first_sample: float | None = None     # time of the first valid sample
        self.last_sample: float | None = None
        self.frame_kind: tuple[int, str] | None = None   # (frame index, kind) of per-frame eye data seen
        self.frames = 0
        self.previous: _Pose | None = None
        self.last_frame_t: float | None = None
        self.stopped = False
        self._peek = None
        self._out: deque = deque()

    def __iter__(self) -> GazeStream:
        return self

    def __next__(self) -> dict:
        """The next record. A FrameError of the recording's source (an unreadable line) is raised
        as it is, and the iteration goes on after it, as the source's does."""
        while not self._out:
            record = next(self.records)
            self._out.extend(self._handle(record))
        return self._out.popleft()

    def push(self, record: dict, index: int | None = None) -> list[dict]:
        """Push-style, for a live source (situ.ros_node): what one record gives, as iterating over
        a recording that holds it next would: nothing for a good sample, a SkippedRecord for a bad
        one; for a frame a SkippedRecord if the stream stopped, then the frame (a GazeFrame once
        samples came). ``index``: the frame's number in its drive (a live source drops frames, so
        the stream's own count would not be it)."""
        if index is not None and not is_gaze_record(record):
            self.frames = index
        return list(self._handle(record))

    def _unknown(self, unknown) -> None:
        """A key of a gaze sample the format does not name: ignored, said once per field."""
        if self.on_unknown is not None and unknown.field not in self.unknown_fields:
            self.unknown_fields.add(unknown.field)
            hint = f" (did you mean '{unknown.close}'?)" if unknown.close else ""
            self.on_unknown(f"{unknown.source}: gaze sample: field '{unknown.field}' is not part of the "
                            f"input format: ignored{hint}")

    def _where(self, of, source) -> str:
        line = getattr(of, "line", None)
        return f"{source}:{line}" if line else source

    def _sample(self, record: dict, source: str) -> SkippedRecord | None:
        """Take one sample record into the buffer; a SkippedRecord (its error) when it is bad."""
        try:
            if self.frame_kind is not None:
                index, kind = self.frame_kind
                raise GazeSampleError(source, None, "gaze_sample",
                                      f"a recording uses one kind of eye data: frame {index} has `{kind}`, "
                                      "this line is a gaze sample")
            sample = parse_gaze_sample(record, source=source, previous_t=self.last_sample,
                                       on_unknown=self._unknown)
            if self.last_frame_t is not None and sample.t < self.last_frame_t:
                raise GazeSampleError(source, sample.t, "gaze_sample.t",
                                      f"times go back: the sample is older than the frame before it "
                                      f"(t={self.last_frame_t}); samples and frames are in time order")
        except GazeSampleError as err:
            return SkippedRecord(err)
        self.samples.append(sample)
        self.last_sample = sample.t
        if self.first_sample is None:
            self.first_sample = sample.t
        self.stopped = False
        return None

    def _next_gaze(self):
        """The next record of the gaze file (None at its end); a bad line becomes a SkippedRecord."""
        try:
            return next(self.gaze)
        except StopIteration:
            self.gaze = None
            return None
        except FrameError as err:
            return SkippedRecord(GazeSampleError(err.source, None, err.field, err.problem))

    def _handle(self, record) -> Iterator[dict]:
        if is_gaze_record(record):
            where = self._where(self._line_of, self.source)
            if self._gaze_line_of is not None:
                yield SkippedRecord(GazeSampleError(where, None, "gaze_sample",
                                                    "the recording has gaze samples and a gaze file "
                                                    "was given too: a recording uses one kind of eye data"))
                return
            bad = self._sample(record, where)
            if bad is not None:
                yield bad
            return
        if is_road_record(record) or not isinstance(record, dict) or isinstance(record, (UnreadableRecord, SkippedRecord)):
            if isinstance(record, UnreadableRecord):
                self.frames += 1
            yield record
            return
        yield from self._frame(record)

    def _frame(self, record: dict) -> Iterator[dict]:
        index = self.frames
        self.frames += 1
        t = record.get("t")
        timed = isinstance(t, (int, float)) and not isinstance(t, bool) and math.isfinite(t)
        while self.gaze is not None and timed:   # the gaze file's samples up to this frame
            if self._peek is None:
                self._peek = self._next_gaze()
                if self._peek is None:
                    break
            if isinstance(self._peek, SkippedRecord):
                yield self._peek
                self._peek = None
                continue
            st = self._peek.get("gaze_sample", {}).get("t") if isinstance(self._peek.get("gaze_sample"), dict) else None
            if isinstance(st, (int, float)) and not isinstance(st, bool) and st > t:
                break
            bad = self._sample(self._peek, self._where(self._gaze_line_of, self.gaze_source))
            self._peek = None
            if bad is not None:
                yield bad
        kind = eye_data_of(record) if is_frame_record(record) else None
        if kind is not None:
            if self.first_sample is not None:
                yield UnreadableRecord(FrameError(self.source, index, kind,
                                                  f"a recording uses one kind of eye data: it has gaze samples "
                                                  f"(the first at t={self.first_sample}), this frame has `{kind}`"))
                return
            if self.frame_kind is None:
                self.frame_kind = (index, kind)
        if self.first_sample is None:
            yield record          # no gaze stream (yet): the frame as it is
            return
        try:
            frame = parse_frame(record, source=self.source, index=index, on_unknown=None)
        except FrameError:
            yield record          # the assessor reports it
            return
        if self.last_frame_t is not None and frame.t <= self.last_frame_t:
            yield record          # the assessor reports it
            return
        s = self.settings
        if not self.stopped and self.last_sample is not None and (frame.t - self.last_sample) * 1000 > s.max_gap_ms:
            self.stopped = True
            yield SkippedRecord(FrameError(self.source, index, "gaze_sample",
                                           f"the gaze stream stopped: no sample since t={self.last_sample} "
                                           f"({frame.t - self.last_sample:.3f} s before this frame, more than "
                                           f"max_gap_ms = {s.max_gap_ms}); the frames go on without eye data"))
        start = self.last_frame_t
        keep_from = (start if start is not None else frame.t) - s.lookback_ms / 1000
        self.samples = [x for x in self.samples if x.t >= keep_from]
        buffered = [x for x in self.samples if x.t <= frame.t]
        mine = [k for k, x in enumerate(buffered) if start is None or x.t > start]
        if buffered and mine:
            labels = classify(np.array([x.t for x in buffered]), np.array([x.direction for x in buffered], dtype=float),
                              np.array([x.confidence for x in buffered]), s)
            window = window_of([buffered[k] for k in mine], labels[mine], self.previous, current := _pose(frame))
        else:
            window, current = GazeWindow(), _pose(frame)
        self.previous = current
        self.last_frame_t = frame.t
        yield GazeFrame(record, window)


def with_gaze(records: Iterable[dict], gaze: Iterable[dict] | None = None, *,
              settings: GazeSettings | None = None) -> GazeStream:
    """The records with their gaze samples (and those of a gaze file) turned into GazeFrames."""
    return GazeStream(records, gaze, settings=settings)
