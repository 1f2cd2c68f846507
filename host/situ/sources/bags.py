"""ROS bags: read scenario records from them, write assessments into them.

Formats (all through the pure-Python ``rosbags`` library; no ROS installation needed):

=================  ======================================================  ===============
kind               what                                                    ``fmt``
=================  ======================================================  ===============
ROS 1 bag          a file ``NAME.bag`` (rosbag format 2.0)                 ``ros1``
ROS 2 bag          a directory with ``metadata.yaml`` and ``.db3`` files    ``sqlite3``
ROS 2 bag          a directory with ``metadata.yaml`` and ``.mcap`` files   ``mcap``
bare MCAP file     a file ``NAME.mcap`` (ROS 2 CDR messages)               ``mcap``
bare sqlite3 file  a file ``NAME.db3``                                     ``sqlite3``
=================  ======================================================  ===============

The messages are situ's own (``ros/situ_msgs``): ``situ_msgs/Road`` on ``/situ/road`` (optional,
normally once, at the start) and ``situ_msgs/Scene`` on ``/situ/scene``; assessments are
``situ_msgs/Assessment`` on ``/situ/assessment`` with the attention target as ``std_msgs/String``
on ``/situ/attention_target``.

    for record in read_bag_records("drive.bag"): ...            # docs/FORMATS.md records
    convert_records_to_bag("drive.mcap", records)              # format from the path
    write_assessment_bag("out.bag", assessments)               # stamps default to each "t"
    with AssessmentBagWriter("out_dir", fmt="mcap") as w:       # streaming
        w.write(assessment)
"""

from __future__ import annotations

import math

import shutil
import tempfile
from pathlib import Path
from typing import Any, Iterable, Iterator, Mapping

from situ import rosmsg

SCENE_TOPIC = "/situ/scene"
ROAD_TOPIC = "/situ/road"
GAZE_TOPIC = "/situ/gaze"
ASSESSMENT_TOPIC = "/situ/assessment"
ATTENTION_TOPIC = "/situ/attention_target"

#: Output formats: a ROS 1 bag, a ROS 2 bag with sqlite3 storage, a ROS 2 bag with MCAP storage.
FORMATS = ("ros1", "sqlite3", "mcap")

#: Bag time of scenario time t = 0, in seconds: bag time is ``start + t``. Not 0, because ROS 1
#: tools take time 0 for "unset" (``rosbag play`` skips messages stamped 0).
DEFAULT_START = 1.0

# rosbag2 metadata version written: 8 (read by ROS 2 Iron and later and by rosbags; 9 is Jazzy's).
ROS2_BAG_VERSION = 8


class BagError(ValueError):
    """A bag that cannot be read as a situ recording (wrong kind, topic or message type)."""


def record_error(err: rosmsg.MessageError, source: str, frame: int | None):
    """A record that does not fit the messages (rosmsg.MessageError) as the FrameError of the frame
    numbered ``frame`` (as `situ run` numbers them: the road line is no frame; None: the road) of
    ``source``: ``SOURCE: frame 30: field 'vehicles[1].velocities': missing``."""
    from situ.frame import FrameError

    field = err.field or ""
    text = str(err)
    problem = text[len(field) + 2:] if field and text.startswith(field + ": ") else text
    return FrameError(source, frame, field, problem)


# --------------------------------------------------------------------------------------------
# kinds


def bag_kind(path: str | Path) -> str | None:
    """``"ros1"``, ``"ros2"`` (a rosbag2 directory), ``"mcap"`` or ``"db3"`` (bare storage files),
    or None when ``path`` is not a bag. Decided by the name and, for directories, metadata.yaml."""
    path = Path(path)
    if path.is_dir():
        return "ros2" if (path / "metadata.yaml").is_file() else None
    suffix = path.suffix.lower()
    return {".bag": "ros1", ".mcap": "mcap", ".db3": "db3"}.get(suffix)


def is_bag(path: str | Path) -> bool:
    """True when :func:`read_bag_records` can read ``path`` (see :func:`bag_kind`)."""
    return bag_kind(path) is not None


def output_format(path: str | Path, fmt: str | None = None) -> tuple[str, bool]:
    """The format (one of FORMATS) to write ``path`` in, and whether it is a bare storage file.

    ``.bag`` → ros1; ``.mcap`` → a bare MCAP file; ``.db3`` → a bare sqlite3 file; any other name
    → a ROS 2 bag directory, sqlite3 storage unless ``fmt`` says ``mcap``. A ``fmt`` that
    contradicts the suffix is an error.
    """
    suffix = Path(path).suffix.lower()
    by_suffix = {".bag": ("ros1", False), ".mcap": ("mcap", True), ".db3": ("sqlite3", True)}
    if fmt is not None and fmt not in FORMATS:
        raise ValueError(f"unknown bag format {fmt!r}; choose one of {', '.join(FORMATS)}")
    if suffix in by_suffix:
        kind = by_suffix[suffix]
        if fmt is not None and fmt != kind[0]:
            raise ValueError(f"{path}: the suffix {suffix} means {kind[0]}, not {fmt}")
        return kind
    if fmt == "ros1":
        raise ValueError(f"{path}: a ROS 1 bag must be named *.bag")
    return (fmt or "sqlite3"), False


# --------------------------------------------------------------------------------------------
# reading


def _open_reader(path: Path, kind: str):
    if kind == "ros1":
        from rosbags.rosbag1 import Reader

        return Reader(path), 1
    from rosbags.rosbag2 import Reader

    return Reader(path), 2


def _expected_digest(msgtype: str, ros_version: int) -> str:
    store = rosmsg.typestore(ros_version)
    if ros_version == 1:
        return store.generate_msgdef(msgtype)[1]
    return store.hash_rihs01(msgtype)


def _check_connections(path: Path, reader, topic: str, msgtype: str, ros_version: int, required: bool):
    conns = [c for c in reader.connections if c.topic == topic]
    if not conns:
        if required:
            have = ", ".join(sorted({f"{c.topic} ({c.msgtype})" for c in reader.connections})) or "none"
            hint = ""
            if msgtype == rosmsg.SCENE and any(c.msgtype == rosmsg.ASSESSMENT for c in reader.connections):
                hint = ("; it holds assessments (the output of `situ run --out-bag`), not a recording: "
                        "`situ run` reads bags with situ_msgs/Scene messages")
            raise BagError(f"{path}: no topic {topic}; the bag has: {have}{hint}")
        return []
    expected = _expected_digest(msgtype, ros_version)
    for c in conns:
        if c.msgtype != msgtype:
            raise BagError(f"{path}: topic {topic} carries {c.msgtype}, expected {msgtype}")
        if c.digest and c.digest != expected:
            raise BagError(
                f"{path}: topic {topic}: the bag's {msgtype} definition ({c.digest}) differs from "
                f"this situ's ({expected}); it was recorded with another version of situ_msgs"
            )
    return conns


def _messages(path: str | Path, topics: Mapping[str, tuple[str, bool]]) -> Iterator[tuple[str, int, Any]]:
    """(topic, timestamp ns, deserialised message) for the given {topic: (msgtype, required)}."""
    path = Path(path)
    kind = bag_kind(path)
    if kind is None:
        if not path.exists():
            raise FileNotFoundError(f"{path}: no such file or directory")
        raise BagError(f"{path}: not a bag (expected NAME.bag, NAME.mcap, NAME.db3 or a rosbag2 directory)")
    reader, ros_version = _open_reader(path, kind)
    store = rosmsg.typestore(ros_version)
    deserialize = store.deserialize_ros1 if ros_version == 1 else store.deserialize_cdr
    try:
        reader.open()
    except Exception as err:  # rosbags' ReaderError: not a ROS bag inside, truncated, ...
        if isinstance(err, OSError):
            raise
        hint = " (an MCAP file of situ's Foxglove sink is for viewing, not a recording)" if kind == "mcap" else ""
        raise BagError(f"{path}: cannot read it as a ROS {ros_version} bag: {err}{hint}") from err
    try:
        conns = []
        for topic, (msgtype, required) in topics.items():
            conns += _check_connections(path, reader, topic, msgtype, ros_version, required)
        if not conns:
            return
        for conn, timestamp, raw in reader.messages(connections=conns):
            try:
                msg = deserialize(raw, conn.msgtype)
            except Exception as err:  # noqa: BLE001 - a truncated or corrupt message
                raise BagError(f"{path}: {conn.topic} at {timestamp} ns: cannot deserialise: {err}") from err
            yield conn.topic, timestamp, msg
    finally:
        reader.close()


def read_bag_records(
    path: str | Path, *, scene_topic: str = SCENE_TOPIC, road_topic: str = ROAD_TOPIC,
    gaze_topic: str | None = GAZE_TOPIC,
) -> Iterator[dict]:
    """The records (docs/FORMATS.md dicts) of a recording: road records, frame records and the gaze
    sample lines of ``gaze_topic`` (situ_msgs/GazeSample, optional) in bag time order; a road message
    or a gaze sample stamped at the same time as a scene comes first.

    Works for ROS 1 bags, ROS 2 bag directories (sqlite3 or MCAP) and bare ``.mcap``/``.db3``
    files. Raises BagError for a bag without ``scene_topic`` or with other message types there.
    The records are converted, not validated: the pipeline's frame parser does that.
    """
    pending: list[dict] = []  # scene records at pending_ts
    pending_ts = None
    topics = {road_topic: (rosmsg.ROAD, False), scene_topic: (rosmsg.SCENE, True)}
    if gaze_topic:
        topics[gaze_topic] = (rosmsg.GAZE_SAMPLE, False)
    stream = _messages(path, topics)
    for topic, timestamp, msg in stream:
        if pending and timestamp != pending_ts:
            yield from pending
            pending = []
        if topic == gaze_topic:
            yield rosmsg.gaze_sample_to_record(msg)
        elif topic == road_topic:
            yield rosmsg.road_to_record(msg)
        else:
            pending.append(rosmsg.scene_to_record(msg))
            pending_ts = timestamp
    yield from pending


def read_bag_assessments(path: str | Path, *, topic: str = ASSESSMENT_TOPIC) -> Iterator[dict]:
    """The assessments (dicts with the docs/FORMATS.md output keys) recorded on ``topic``."""
    for _, _, msg in _messages(path, {topic: (rosmsg.ASSESSMENT, True)}):
        yield rosmsg.msg_to_assessment(msg)


# --------------------------------------------------------------------------------------------
# writing


class _BagWriter:
    """Writes messages of situ's types into a bag of one of FORMATS (see output_format)."""

    def __init__(self, path: str | Path, fmt: str | None = None):
        self.path = Path(path)
        self.fmt, self.bare = output_format(self.path, fmt)
        if self.path.exists():
            raise FileExistsError(f"{self.path} exists already; not overwriting")
        self.ros_version = 1 if self.fmt == "ros1" else 2
        self.store = rosmsg.typestore(self.ros_version)
        self.flavour = rosmsg.RosbagsFlavour(self.store)
        self.serialize = self.store.serialize_ros1 if self.ros_version == 1 else self.store.serialize_cdr
        self._connections: dict[str, Any] = {}
        self._tmp: Path | None = None
        if self.ros_version == 1:
            from rosbags.rosbag1 import Writer

            self.writer = Writer(self.path)
        else:
            from rosbags.rosbag2 import StoragePlugin, Writer

            target = self.path
            if self.bare:  # write a bag directory beside the target, then keep its one storage file
                self._tmp = Path(tempfile.mkdtemp(prefix=".situ-bag-", dir=self.path.parent or None))
                target = self._tmp / "bag"
            plugin = StoragePlugin.MCAP if self.fmt == "mcap" else StoragePlugin.SQLITE3
            self.writer = Writer(target, version=ROS2_BAG_VERSION, storage_plugin=plugin)
        self.writer.open()
        self._open = True

    def connection(self, topic: str, msgtype: str, latched: bool = False):
        conn = self._connections.get(topic)
        if conn is None:
            extra = {"latching": 1} if latched and self.ros_version == 1 else {}
            conn = self.writer.add_connection(topic, msgtype, typestore=self.store, **extra)
            self._connections[topic] = conn
        return conn

    def write(self, topic: str, msgtype: str, msg, stamp_ns: int, latched: bool = False) -> None:
        """Write one message; ``latched`` marks the topic latched in a ROS 1 bag, so that
        ``rosbag play`` hands it to subscribers that connect later (the road)."""
        if stamp_ns < 0:
            raise ValueError(f"bag time must not be negative ({stamp_ns} ns)")
        conn = self.connection(topic, msgtype, latched)
        self.writer.write(conn, int(stamp_ns), self.serialize(msg, msgtype))

    def close(self) -> None:
        if not self._open:
            return
        self._open = False
        self.writer.close()
        if self._tmp is not None:
            files = [p for p in (self._tmp / "bag").iterdir() if p.suffix in (".mcap", ".db3")]
            if len(files) != 1:  # pragma: no cover - rosbags writes exactly one storage file
                raise BagError(f"expected one storage file in {self._tmp}, found {files}")
            shutil.move(str(files[0]), self.path)
            shutil.rmtree(self._tmp, ignore_errors=True)

    def abort(self) -> None:
        """Close after an error, leaving no half-written output behind."""
        if self._open:
            self._open = False
            try:
                self.writer.close()
            except Exception:  # noqa: BLE001
                pass
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)
        elif self.path.is_dir():
            shutil.rmtree(self.path, ignore_errors=True)
        elif self.path.exists():
            self.path.unlink()

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            self.close()
        else:
            self.abort()


class AssessmentBagWriter(_BagWriter):
    """Streams assessments into a bag: ``situ_msgs/Assessment`` on ``topic`` and the attention
    target (``""`` when there is none) as ``std_msgs/String`` on ``attention_topic`` (None: not
    written). Use as a context manager; on an exception the partial bag is removed."""

    def __init__(
        self,
        path: str | Path,
        fmt: str | None = None,
        *,
        topic: str = ASSESSMENT_TOPIC,
        attention_topic: str | None = ATTENTION_TOPIC,
        start: float = DEFAULT_START,
    ):
        super().__init__(path, fmt)
        self.start = start
        self.topic = topic
        self.attention_topic = attention_topic
        self.count = 0

    def write(self, assessment, stamp: float | None = None) -> None:  # type: ignore[override]
        """Write one assessment (an Assessment or its to_dict()); ``stamp`` is the bag time in
        seconds, by default ``start`` plus the assessment's ``t``."""
        if hasattr(assessment, "to_dict"):
            assessment = assessment.to_dict()
        ns = rosmsg.seconds_to_ns(self.start + assessment["t"] if stamp is None else stamp)
        msg = rosmsg.assessment_to_msg(assessment, self.flavour, stamp_ns=ns)
        super().write(self.topic, rosmsg.ASSESSMENT, msg, ns)
        if self.attention_topic:
            target = (assessment.get("awareness") or {}).get("attention_target") or ""
            super().write(self.attention_topic, rosmsg.STRING, self.flavour.make(rosmsg.STRING, data=target), ns)
        self.count += 1


def write_assessment_bag(
    path: str | Path,
    assessments: Iterable,
    stamps: Iterable[float] | None = None,
    *,
    fmt: str | None = None,
    topic: str = ASSESSMENT_TOPIC,
    attention_topic: str | None = ATTENTION_TOPIC,
    start: float = DEFAULT_START,
) -> int:
    """Write assessments (Assessment objects or dicts) into a new bag; returns how many.

    ``stamps``: the bag time of each in seconds; default ``start + t`` of each assessment, which
    lines up with a bag written by convert_records_to_bag with the same ``start``. The format follows the path (see output_format), ``fmt`` picks the ROS 2
    storage for a directory. Consumes ``assessments`` lazily, so it can follow a running pipeline.
    """
    stamp_iter = iter(stamps) if stamps is not None else None
    with AssessmentBagWriter(path, fmt, topic=topic, attention_topic=attention_topic, start=start) as writer:
        for assessment in assessments:
            stamp = None
            if stamp_iter is not None:
                try:
                    stamp = next(stamp_iter)
                except StopIteration:
                    raise ValueError("fewer stamps than assessments") from None
            writer.write(assessment, stamp)
        return writer.count


def convert_records_to_bag(
    path: str | Path,
    records: Iterable[Mapping],
    fmt: str | None = None,
    *,
    scene_topic: str = SCENE_TOPIC,
    road_topic: str = ROAD_TOPIC,
    gaze_topic: str = GAZE_TOPIC,
    start: float = DEFAULT_START,
    source: str = "<input>",
) -> int:
    """Write records (e.g. a JSON-lines scenario) into a new bag as Road and Scene messages, and its
    gaze sample lines as GazeSample messages on ``gaze_topic`` (stamped ``start + t``, as they are:
    the reader's situ.gaze judges them); returns the number of frames.

    Bag time and header stamps are ``start + t`` seconds; a road record is stamped like the frame
    after it (the reader yields it first) and its topic is latched in a ROS 1 bag. A record that
    does not fit the messages raises situ.frame.FrameError naming ``source``, the frame (numbered
    as `situ run` numbers them) and the field (the partial bag is removed), as does a line
    ``records`` cannot read.
    """
    records = list(records) if not isinstance(records, list) else records
    frames = 0
    with _BagWriter(path, fmt) as writer:
        flavour = writer.flavour
        next_t = [None] * (len(records) + 1)  # the t of the next frame at or after each index
        upcoming = None
        for i in range(len(records) - 1, -1, -1):
            if "road" not in records[i] and "gaze_sample" not in records[i]:
                upcoming = records[i].get("t", upcoming)
            next_t[i] = upcoming
        for i, record in enumerate(records):
            if "road" in record:
                t = next_t[i] if isinstance(next_t[i], (int, float)) else 0.0
                ns = rosmsg.seconds_to_ns(start + t)
                try:
                    msg = rosmsg.record_to_road(record, flavour, ns)
                except rosmsg.MessageError as err:
                    raise record_error(err, source, None) from None
                writer.write(road_topic, rosmsg.ROAD, msg, ns, latched=True)
            elif isinstance(record, Mapping) and "gaze_sample" in record:
                try:
                    msg = rosmsg.record_to_gaze_sample(record, flavour, 0)
                    ns = rosmsg.seconds_to_ns(start + msg.t) if math.isfinite(msg.t) else None
                    if ns is None or ns < 0:
                        raise rosmsg.MessageError(f"{msg.t}: no time for a bag", "gaze_sample.t")
                    msg.header = flavour.header(ns)
                except rosmsg.MessageError as err:
                    raise record_error(err, source, None) from None
                writer.write(gaze_topic, rosmsg.GAZE_SAMPLE, msg, ns)
            else:
                try:
                    t = record.get("t") if isinstance(record, Mapping) else None
                    if isinstance(t, bool) or not isinstance(t, (int, float)):
                        raise rosmsg.MessageError("missing" if isinstance(record, Mapping) and "t" not in record
                                                  else f"expected a number, got {t!r}", "t")
                    ns = rosmsg.seconds_to_ns(start + t)
                    msg = rosmsg.record_to_scene(record, flavour, ns)
                except rosmsg.MessageError as err:
                    raise record_error(err, source, frames) from None   # frames: this frame's number
                writer.write(scene_topic, rosmsg.SCENE, msg, ns)
                frames += 1
    return frames
