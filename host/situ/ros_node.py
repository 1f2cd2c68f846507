"""The live ROS 1 node: scene messages in, assessments out (``situ ros``).

Subscribes (topic names are private parameters, defaults below):

- ``~scene_topic`` (``/situ/scene``, ``situ_msgs/Scene``): one frame of scene data each.
- ``~road_topic`` (``/situ/road``, ``situ_msgs/Road``): the road; publish it latched. A road that
  differs from the current one starts a new drive.
- ``~gaze_topic`` (``/situ/gaze``, ``situ_msgs/GazeSample``; ``""``: none): an eye tracker's gaze
  samples at its own rate, merged with the scenes by time through situ.gaze as `situ run --gaze`
  merges a file (see DriveState); ``~gaze_wait`` (0.05 s): how long a scene waits for a sample at
  or past its time once samples came.

Publishes:

- ``~assessment_topic`` (``/situ/assessment``, ``situ_msgs/Assessment``), header stamped like the
  assessed scene;
- ``~attention_topic`` (``/situ/attention_target``, ``std_msgs/String``): the element the HMI
  should direct the driver's attention to, ``""`` when there is none;
- ``~json_topic`` (``/situ/assessment_json``, ``std_msgs/String``): the assessment as the JSON line
  ``situ run`` would write (``""`` disables this topic).

Parameters: ``~wait_for_road`` (false: assess scenes before any road arrives); every KB
``#const`` by its own name (``~fixation_threshold``, ``~retention_ms``, ...) or all of them in a
dict ``~consts``; the host's knobs of situ.config.Config by their names (``~process_noise``, ...).
A private parameter that is none of these (``~fixation_treshold``) is an error, as a name in
``~consts`` that is no ``#const`` of the KB: the node logs it with the close names and exits with
status 2 at start instead of running with the KB's defaults.

The node never queues frames: the subscriber's callback only numbers each scene and puts it into a
one-message slot (situ.mailbox.LatestSlot), and a single worker always assesses the newest scene,
dropping those it could not get to (counted and logged). A message that does not convert or does
not validate is logged and skipped, and changes nothing else (its t is no time for the drive); a
valid scene whose ``t`` goes back in time (a restarted simulator or bag) starts a new drive; a
repeated ``t`` is skipped. The scenes are numbered as they arrive (DriveCounter), dropped and skipped ones
included, so an assessment's ``frame`` is the scene's number in its drive, as `situ run` numbers
the frames of the same recording (``--skip-bad``). The next drive's assessor is started ahead (at
the start and whenever no scene is waiting), so the first scenes of a drive are not dropped while
its child process loads the KB. The message classes are generated at run time from
ros/situ_msgs (genpy), so no catkin build is needed.

With ``situ ros --live`` the node also serves each road and assessed scene over the Foxglove
WebSocket protocol (situ.sinks.foxglove_live; the MCAP replay's /scene, /assessment and /tf): the
worker only hands the frame over, so a slow viewer never delays an assessment.
"""

from __future__ import annotations

import dataclasses
import difflib
import json
import math
import sys
import threading
import time
from typing import Any, Callable, Iterable, Mapping

from situ import rosmsg
from situ.config import Config
from situ.kb import UnknownConstant
from situ.mailbox import LatestSlot  # noqa: F401  (the node's mailbox; also situ.ros_node.LatestSlot)

SCENE_TOPIC = "/situ/scene"
ROAD_TOPIC = "/situ/road"
ASSESSMENT_TOPIC = "/situ/assessment"
ATTENTION_TOPIC = "/situ/attention_target"
JSON_TOPIC = "/situ/assessment_json"
GAZE_TOPIC = "/situ/gaze"

#: The most gaze samples the node holds for scenes still to come (a minute at 250 Hz); beyond it
#: the oldest are dropped (counted) rather than the node's memory growing without a scene.
MAX_BUFFERED_SAMPLES = 15000

#: The node's own private parameters and their defaults.
NODE_PARAMS: dict[str, Any] = {
    "scene_topic": SCENE_TOPIC,
    "road_topic": ROAD_TOPIC,
    "assessment_topic": ASSESSMENT_TOPIC,
    "attention_topic": ATTENTION_TOPIC,
    "json_topic": JSON_TOPIC,
    "gaze_topic": GAZE_TOPIC,
    "gaze_wait": 0.05,
    "wait_for_road": False,
}

_CONFIG_KNOBS = {f.name for f in dataclasses.fields(Config)} - {"consts"}


# --------------------------------------------------------------------------------------------
# pieces that need no ROS (unit-testable)


def _close_names(name: str, candidates: Iterable[str]) -> str:
    """``"; did you mean a, b?"`` for the candidates close to ``name``, or ``""``."""
    close = difflib.get_close_matches(name, sorted(set(candidates)), n=5, cutoff=0.6)
    return f"; did you mean {', '.join(close)}?" if close else ""


def settings_from_params(
    params: Mapping[str, Any], base: Config | None = None, known_consts: Mapping[str, int] | None = None
) -> tuple[Config, dict[str, Any], list[str]]:
    """Split private parameters into (Config, node settings, warnings).

    ``params`` maps private names (without ``~``) to values. KB constants are recognised by the
    names in ``known_consts`` (default: situ.kb.kb_constants()); a ``consts`` dict may hold more.
    Raises situ.kb.UnknownConstant (a ValueError) for a ``consts`` entry the KB does not declare
    and for a parameter that is neither the node's, nor a Config knob, nor a KB constant (a
    misspelt constant would otherwise leave the KB's default in force), naming the close names;
    ValueError for a value of the wrong kind.
    """
    if known_consts is None:
        from situ.kb import kb_constants

        known_consts = kb_constants()
    base = base or Config()
    consts = dict(base.consts)
    knobs: dict[str, Any] = {}
    node = dict(NODE_PARAMS)
    warnings: list[str] = []

    def const(name: str, value: Any) -> None:
        if name not in known_consts:
            hint = _close_names(name, known_consts) or f"; the KB's constants: {', '.join(sorted(known_consts))}"
            raise UnknownConstant(f"~consts/{name}: the knowledge base has no #const {name}{hint}")
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and value.is_integer():
                value = int(value)
            else:
                raise ValueError(f"KB constant {name} must be an integer, got {value!r}")
        consts[name] = value

    for name, value in params.items():
        if name in NODE_PARAMS:
            kind = type(NODE_PARAMS[name])
            if kind is bool and not isinstance(value, bool):
                raise ValueError(f"~{name} must be true or false, got {value!r}")
            if kind is str and not isinstance(value, str):
                raise ValueError(f"~{name} must be a string, got {value!r}")
            if kind is float:
                if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value < math.inf:
                    raise ValueError(f"~{name} must be a number of seconds >= 0, got {value!r}")
                value = float(value)
            node[name] = value
        elif name == "consts":
            if not isinstance(value, Mapping):
                raise ValueError(f"~consts must be a dict of KB constants, got {value!r}")
            for k, v in value.items():
                const(str(k), v)
        elif name in known_consts:
            const(name, value)
        elif name in _CONFIG_KNOBS:
            if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))):
                raise ValueError(f"~{name} must be a number, got {value!r}")
            knobs[name] = None if value is None else float(value)
        else:
            hint = _close_names(name, [*known_consts, *_CONFIG_KNOBS, *NODE_PARAMS, "consts"])
            raise UnknownConstant(
                f"~{name}: no parameter of the node, no knob of situ.config.Config and no #const of "
                f"the knowledge base{hint or '; the KB constants: ' + ', '.join(sorted(known_consts))}"
            )
    config = dataclasses.replace(base, consts=consts, **knobs)
    return config, node, warnings


class DriveCounter:
    """Numbers the scenes of a publisher as they arrive: ``(drive, index)``, the index-th scene
    (from 0) of the drive-th drive, every scene counted, whether it is assessed later or not (the
    node drops a scene when a newer one waits, skips a bad or repeated one). So frame k of a drive
    is the k-th scene the publisher sent in it, as `situ run` numbers the frames of the same
    recording. A drive starts with a road that differs from the last one and when time goes back
    (a restarted simulator or bag). A rejected scene (one that does not convert or validate, as
    ``frame()`` judges it on arrival) has its number, as `situ run --skip-bad` counts a bad frame,
    and changes nothing else: its t is no time that went back or forward (t = 1e300 or -1 neither
    starts a drive nor makes the next good scene's time go back). Thread-safe (rospy's callbacks
    call it)."""

    def __init__(self, max_vehicles: int | None = None) -> None:
        self.lock = threading.Lock()
        self.max_vehicles = max_vehicles   # the frames' limit (Config.max_vehicles; None: the default)
        self.drive = 0          # 0: the scenes before any road
        self._next = 0          # the index of the next scene of the drive
        self._road: dict | None = None
        self._parsed_road = None   # situ.frame.Road of _road: the lanes a scene's lanes must be on
        self._last_t: float | None = None

    def road(self, record: dict) -> int | None:
        """The drive a (valid) road starts, or None when it is the current road again (a latched
        topic re-delivers it)."""
        from situ.frame import parse_road

        with self.lock:
            if record == self._road:
                return None
            self._road = record
            try:
                self._parsed_road = parse_road(record, on_unknown=None)
            except ValueError:   # the caller has validated it; a bad one checks no lanes
                self._parsed_road = None
            return self._new_drive()

    def frame(self, record: Any) -> tuple[int, int]:
        """The number ``(drive, index)`` of a scene given as a frame record (docs/FORMATS.md),
        validated first (situ.frame.parse_frame, against the current road): a rejected one is
        numbered and changes nothing else (see the class's doc)."""
        return self.scene(record.get("t") if isinstance(record, dict) else None, valid=self.valid(record))

    def valid(self, record: Any) -> bool:
        """Whether the pipeline takes the frame record (its own time aside: that is the drive's)."""
        from situ.frame import parse_frame

        with self.lock:
            road = self._parsed_road
        try:
            parse_frame(record, road=road, on_unknown=None, max_vehicles=self.max_vehicles)
        except Exception:  # noqa: BLE001 - FrameError, or worse: rejected (the worker says why)
            return False
        return True

    def scene(self, t: Any, valid: bool = True) -> tuple[int, int]:
        """The number ``(drive, index)`` of a scene at scenario time ``t`` (seconds); ``valid``:
        False for a scene that is rejected (numbered, nothing else changes)."""
        with self.lock:
            return self._scene(t, valid)

    def _scene(self, t: Any, valid: bool = True) -> tuple[int, int]:
        number = valid and isinstance(t, (int, float)) and not isinstance(t, bool) and math.isfinite(t)
        if number and self._last_t is not None and t < self._last_t:
            self._new_drive()
        if number:
            self._last_t = float(t)
        index, self._next = self._next, self._next + 1
        return self.drive, index

    def _new_drive(self) -> int:
        self.drive += 1
        self._next = 0
        self._last_t = None
        return self.drive


def _finite_time(t: Any) -> float | None:
    """t as a float when it is a finite number (else None: the pipeline or the stream names it)."""
    if isinstance(t, (int, float)) and not isinstance(t, bool) and math.isfinite(t):
        return float(t)
    return None


def _sample_time(record: Any) -> float | None:
    """A gaze sample line's t, when it is a finite number (else None: the stream names the sample)."""
    g = record.get("gaze_sample") if isinstance(record, dict) else None
    return _finite_time(g.get("t") if isinstance(g, dict) else None)


class DriveState:
    """The assessing side of the node, without ROS: roads and scene records in, assessments out.

    Keeps one assessor per drive (see DriveCounter: a new road, time going back); a frame's number
    is the scene's number in its drive (``number=(drive, index)`` from the node's DriveCounter, which
    numbers the scenes as they arrive; by default this state's own, counting the scenes given to
    assess). ``warm_up()`` starts the next drive's assessor ahead (its child process loads the KB
    while nothing waits for it). ``log(level, text)`` receives the node's messages (levels: debug,
    info, warn, error).

    Gaze samples (``add_gaze``, from any thread, in the order they arrive) wait in a buffer; a scene
    at time t takes those up to t into the drive's situ.gaze.GazeStream (the one `situ run` merges a
    gaze file with) before the scene itself, so the scene is assessed with the eye movements since
    the scene before it. A bad sample (NaN, a confidence outside [0, 1], a time that goes back) is
    logged, named as situ run names it, counted in ``gaze_problems`` and skipped; nothing else is lost. With samples
    in the drive, a scene waits up to ``gaze_wait`` seconds for a sample at or past its time (the
    tracker's samples come over a connection of their own). A new drive starts a new stream; the
    samples still buffered past the old drive's last scene are the old drive's and are dropped.
    """

    def __init__(self, config: Config, log: Callable[[str, str], None], source: str = "ros",
                 gaze_settings=None, gaze_wait: float = 0.05):
        self.config = config
        self.log = log
        self.source = source
        self.gaze_settings = gaze_settings
        self.gaze_wait = gaze_wait
        self.gaze_stream = None           # the drive's situ.gaze.GazeStream
        self._gaze: list[dict] = []       # gaze sample records not merged yet, in arrival order
        self._gaze_cond = threading.Condition()
        self._gaze_newest: float | None = None   # the latest t among the buffered and merged samples
        self.gaze_samples = 0             # samples received
        self.gaze_problems = 0            # bad samples (and stops of the stream) skipped
        self.gaze_dropped = 0             # samples dropped unmerged (a full buffer, an ended drive)
        self.road: dict | None = None
        self.assessor = None
        self.drive: int | None = None   # the DriveCounter number of the current drive
        self.last_t: float | None = None
        self.drives = 0
        self.assessed = 0
        self.skipped = 0
        self.counter = DriveCounter(config.max_vehicles)   # numbers the scenes (and roads given without a number)
        self._spare = None              # the next drive's assessor, started ahead (warm_up)
        self._closing: list[threading.Thread] = []   # ended drives' assessors, closing

    def _assessor(self, drive: int):
        # A live node runs for hours: assess in a child process recycled every 1,000 frames, since
        # clingo never frees a symbol (situ/isolated.py).
        from situ.isolated import IsolatedAssessor

        return IsolatedAssessor(config=self.config, source=f"{self.source} drive {drive}", recycle_every=1000)

    def warm_up(self) -> None:
        """Start the next drive's assessor now, unless it runs already: a child process takes a
        moment to load the KB, and the scenes that came meanwhile would be dropped."""
        if self._spare is not None and not self._spare.alive:
            self._spare.close()
            self._spare = None
        if self._spare is None:
            self._spare = self._assessor(self.drives + 1)

    def add_gaze(self, record: dict) -> None:
        """A gaze sample line ({"gaze_sample": {...}}, situ.rosmsg.gaze_sample_to_record), as it
        arrives: buffered for the scene it belongs to. Thread-safe."""
        t = _sample_time(record)
        with self._gaze_cond:
            self.gaze_samples += 1
            if len(self._gaze) >= MAX_BUFFERED_SAMPLES:
                del self._gaze[0]
                self.gaze_dropped += 1
                if self.gaze_dropped == 1 or self.gaze_dropped % 1000 == 0:
                    self.log("warn", f"gaze samples but no scenes: {self.gaze_dropped} dropped (the oldest)")
            self._gaze.append(record)
            if t is not None and (self._gaze_newest is None or t > self._gaze_newest):
                self._gaze_newest = t
            self._gaze_cond.notify_all()

    def _take_gaze(self, t: float) -> list[dict]:
        """The buffered samples up to time t (and those with no usable time, for the stream to name),
        in the order they came; waits up to gaze_wait for a sample at or past t once samples came."""
        with self._gaze_cond:
            gap = (self.gaze_settings.max_gap_ms if self.gaze_settings is not None else 1000) / 1000
            if self.gaze_wait > 0 and self._gaze_newest is not None and t - self._gaze_newest <= gap:
                # a stream that stopped (situ.gaze names it) holds up no scene
                self._gaze_cond.wait_for(lambda: self._gaze_newest >= t, self.gaze_wait)
            take, keep = [], []
            for record in self._gaze:
                st = _sample_time(record)
                (keep if st is not None and st > t else take).append(record)
            self._gaze = keep
        return take

    def _drop_stale_gaze(self, last_t: float | None) -> None:
        """At a new drive: the samples past the old drive's last scene (t > last_t) are its own."""
        if last_t is None:
            return
        with self._gaze_cond:
            keep = [r for r in self._gaze if not ((st := _sample_time(r)) is not None and st > last_t)]
            dropped = len(self._gaze) - len(keep)
            self._gaze = keep
            self.gaze_dropped += dropped
            self._gaze_newest = max((st for r in keep if (st := _sample_time(r)) is not None), default=None)
        if dropped:
            self.log("info", f"dropped {dropped} gaze samples of the drive that ended (past t={last_t})")

    def _with_gaze(self, record: dict, index: int):
        """The frame record with the gaze samples up to its time merged in (a GazeFrame once the
        drive has samples); the bad samples are logged and counted."""
        t = _finite_time(record.get("t"))
        if t is None:
            return record
        out = []
        for sample in self._take_gaze(t):
            out += self.gaze_stream.push(sample)
        out += self.gaze_stream.push(record, index)
        from situ.frame import SkippedRecord

        frame = record
        for item in out:
            if isinstance(item, SkippedRecord):
                self.gaze_problems += 1
                self.log("warn", f"skipping gaze data: {item.error}")
            else:
                frame = item
        return frame

    def _new_drive(self, why: str, drive: int, t: float | None = None) -> None:
        from situ.gaze import GazeStream

        if t is not None and self.last_t is not None and t < self.last_t:
            self._drop_stale_gaze(self.last_t)
        self.gaze_stream = GazeStream(iter(()), settings=self.gaze_settings, source=f"{self.source} drive {drive}",
                                      on_unknown=lambda text: self.log("warn", text))
        self.drives += 1
        if self.assessor is not None:    # its child process exits on its own time, not the new drive's
            closing = threading.Thread(target=self.assessor.close, name="situ-drive-end", daemon=True)
            closing.start()
            self._closing = [t for t in self._closing if t.is_alive()] + [closing]
        self.warm_up()                   # no-op when it was started ahead
        self.assessor, self._spare = self._spare, None
        self.drive = drive
        self.last_t = None
        if self.drives > 1:
            self.log("info", f"new drive ({why})")
        if self.road is not None:
            self.assessor.feed(self.road)

    def set_road(self, record: dict, drive: int | None = None) -> None:
        """A road: a new drive unless it is the current road again. ``drive``: the drive it starts
        (DriveCounter.road of the node's counter, which has judged it new); by default this state's
        own counter judges it. Raises FrameError for a bad road (the old one stays)."""
        from situ.frame import parse_road

        if drive is None and record == self.road and self.assessor is not None:
            return  # the same road again (a latched topic re-delivers it)
        parse_road(record, source=f"{self.source} road")  # raises FrameError: keep the old road
        if drive is None:
            drive = self.counter.road(record)
            if drive is None:      # the counter's last road (the current one): nothing new
                return
        self.road = record
        self.log("info", f"road: {json.dumps(record['road'], sort_keys=True)}")
        self._new_drive("a new road", drive)

    def assess(self, record: dict, number: tuple[int, int] | None = None):
        """The Assessment of one frame record, or None when it is skipped (logged). ``number``:
        ``(drive, index)`` of the scene (DriveCounter.scene); by default this state's counter
        numbers it."""
        from situ.frame import FrameError

        t = record.get("t")
        drive, index = number if number is not None else self.counter.frame(record)
        if self.drive is not None and drive < self.drive:
            self.skipped += 1    # a scene of a drive that has ended (it came before the new road)
            self.log("debug", f"skipping a scene of an earlier drive at t={t}")
            return None
        if self.assessor is None or drive != self.drive:
            if self.assessor is None:
                why = "start"
            elif isinstance(t, (int, float)) and self.last_t is not None and t < self.last_t:
                why = f"time went back from {self.last_t} to {t}"
            else:
                why = "time went back"   # in a scene dropped in between
            self._new_drive(why, drive, t if isinstance(t, (int, float)) and not isinstance(t, bool) else None)
        elif isinstance(t, (int, float)) and t == self.last_t:
            self.skipped += 1
            self.log("debug", f"skipping a repeated frame at t={t}")
            return None
        try:
            assessment = self.assessor.feed(self._with_gaze(record, index), index=index)
        except FrameError as err:
            self.skipped += 1
            self.log("warn", f"skipping a malformed scene: {err}")
            return None
        self.last_t = float(t)
        self.assessed += 1
        return assessment

    def close(self) -> None:
        """End the assessors' child processes (the drive's and the one started ahead)."""
        for assessor in (self.assessor, self._spare):
            if assessor is not None:
                assessor.close()
        self.assessor = self._spare = None
        for closing in self._closing:
            closing.join(timeout=10)
        self._closing = []


# --------------------------------------------------------------------------------------------
# the ROS node


def _private_params(rospy) -> dict[str, Any]:
    prefix = rospy.get_name().rstrip("/") + "/"
    out = {}
    for full in rospy.get_param_names():
        if full.startswith(prefix):
            rest = full[len(prefix):]
            top = rest.split("/", 1)[0]
            if top not in out:
                out[top] = rospy.get_param(prefix + top)
    return out


class SituNode:
    """``situ ros``: see the module docstring. Call :meth:`spin` after rospy.init_node. ``live``: a
    sink (situ.sinks.foxglove_live.FoxgloveLiveSink) that also gets each road and assessed scene."""

    def __init__(self, base_config: Config | None = None, defaults: Mapping[str, Any] | None = None,
                 live: Any = None, gaze_settings=None):
        import rospy
        from std_msgs.msg import String

        self.rospy = rospy
        params = dict(defaults or {})
        params.update(_private_params(rospy))
        self.config, self.settings, warnings = settings_from_params(params, base_config)
        for w in warnings:
            rospy.logwarn(w)
        classes = rosmsg.genpy_classes()
        self.flavour = rosmsg.GenpyFlavour(classes)
        self.state = DriveState(self.config, self._log, source=rospy.get_name(), gaze_settings=gaze_settings,
                                gaze_wait=self.settings["gaze_wait"])
        self.state.warm_up()   # the first drive's assessor loads the KB before any scene comes
        self.slot = LatestSlot()   # ((drive, index), Scene): the newest scene, numbered as it came
        self._arrival_lock = threading.Lock()
        self._pending_road = None  # (record, drive): a new road, not handled yet
        self.malformed = 0
        self.live = live
        s = self.settings
        self.pub_assessment = rospy.Publisher(s["assessment_topic"], classes["situ_msgs/Assessment"], queue_size=10)
        self.pub_attention = rospy.Publisher(s["attention_topic"], String, queue_size=10)
        self.pub_json = rospy.Publisher(s["json_topic"], String, queue_size=10) if s["json_topic"] else None
        self.sub_road = rospy.Subscriber(s["road_topic"], classes["situ_msgs/Road"], self._on_road, queue_size=1)
        # queue_size=None: rospy hands every scene to _on_scene (with a queue size it would drop the
        # older of a burst unseen), which only numbers it and puts it into the slot, which does the dropping
        self.sub_scene = rospy.Subscriber(
            s["scene_topic"], classes["situ_msgs/Scene"], self._on_scene, queue_size=None, buff_size=1 << 24
        )
        # gaze samples: every one is kept (queue_size=None), buffered until its scene comes
        self.sub_gaze = rospy.Subscriber(s["gaze_topic"], classes["situ_msgs/GazeSample"], self._on_gaze,
                                         queue_size=None) if s["gaze_topic"] else None
        consts = ", ".join(f"{k}={v}" for k, v in sorted(self.config.consts.items())) or "KB defaults"
        rospy.loginfo(
            f"situ: assessing {s['scene_topic']} (road {s['road_topic']}"
            + (f", gaze {s['gaze_topic']}" if s["gaze_topic"] else "") + f") -> {s['assessment_topic']}, "
            f"{s['attention_topic']}" + (f", {s['json_topic']}" if self.pub_json else "") + f"; {consts}"
        )

    def _log(self, level: str, text: str) -> None:
        {"debug": self.rospy.logdebug, "info": self.rospy.loginfo, "warn": self.rospy.logwarn,
         "error": self.rospy.logerr}[level](text)  # fmt: skip

    # callbacks run on rospy's threads: they number the scenes as they come and hand them over
    def _on_scene(self, msg) -> None:
        # validated on arrival, so that a rejected scene (t = 1e300, t < 0, a bad vehicle) is no
        # time going back or forward for the drive: it is numbered and changes nothing else
        try:
            record = rosmsg.scene_to_record(msg)
        except Exception:  # noqa: BLE001 - the worker converts it again and says why it cannot
            record = None
        counter = self.state.counter
        with self._arrival_lock:   # numbered and handed over in one go: the slot keeps their order
            valid = record is not None and counter.valid(record)   # against the road that came before it
            number = counter.scene(getattr(msg, "t", None), valid=valid)
            self.slot.put((number, msg, record))   # converted once: the worker takes the record

    def _on_gaze(self, msg) -> None:
        try:
            record = rosmsg.gaze_sample_to_record(msg)
        except Exception as err:  # noqa: BLE001 - a message object we cannot read
            self.malformed += 1
            self.rospy.logwarn(f"situ: skipping a gaze sample that does not convert: {err!r}")
            return
        self.state.add_gaze(record)

    def _on_road(self, msg) -> None:
        from situ.frame import parse_road

        try:
            record = rosmsg.road_to_record(msg)
            parse_road(record, source=f"{self.rospy.get_name()} road", on_unknown=None)
        except ValueError as err:  # FrameError, MessageError
            self.malformed += 1
            self.rospy.logwarn(f"situ: ignoring a malformed road: {err}")
            return
        with self._arrival_lock:   # a scene numbered in the new drive finds the road waiting
            drive = self.state.counter.road(record)
            if drive is not None:  # not the current road again (latched topics re-deliver it)
                self._pending_road = (record, drive)
        self.slot.wake()

    def _take_road(self):
        with self._arrival_lock:
            road, self._pending_road = self._pending_road, None
        return road

    def spin(self) -> None:
        """Assess until ROS shuts down (the worker runs on the calling thread)."""
        rospy = self.rospy
        rospy.on_shutdown(self.slot.wake)
        last_report = time.monotonic()
        while not rospy.is_shutdown():
            ok, item = self.slot.take(timeout=0.25)
            road = self._take_road()
            if rospy.is_shutdown():
                break
            # a new road goes first, unless the scene came before it (its drive is the one before)
            if road is not None and not (ok and item[0][0] < road[1]):
                self._handle_road(*road)
                road = None
            if ok:
                self._handle_scene(*item)
            if road is not None:
                self._handle_road(*road)
            if not ok and road is None:
                self.state.warm_up()   # idle (a drive has ended?): the next drive's assessor starts now
            if time.monotonic() - last_report > 30.0:
                last_report = time.monotonic()
                self._report(rospy.loginfo)
        # rospy's logging is closed by now: the summary goes to standard error
        self._report(lambda text: print(text, file=sys.stderr, flush=True))
        self.state.close()
        if self.live is not None:
            self.live.close()

    def _report(self, log) -> None:
        st = self.state
        gaze = (f"; {st.gaze_samples} gaze samples received, {st.gaze_problems} gaze data problems skipped"
                + (f", {st.gaze_dropped} samples dropped" if st.gaze_dropped else "")) if st.gaze_samples else ""
        log(
            f"situ: {self.slot.received} scenes received, {st.assessed} assessed, "
            f"{self.slot.dropped} dropped (newer frame waiting), {self.malformed + st.skipped} skipped{gaze}"
        )

    def _handle_road(self, record: dict, drive: int) -> None:
        try:
            self.state.set_road(record, drive)
        except ValueError as err:  # FrameError (checked in _on_road already)
            self.malformed += 1
            self.rospy.logwarn(f"situ: ignoring a malformed road: {err}")
            return
        except Exception as err:  # noqa: BLE001 - keep the node alive, say what happened
            self.rospy.logerr(f"situ: starting a drive for the new road failed: {err!r}")
            return
        if self.live is not None:
            self.live.write(record, None)

    def _handle_scene(self, number: tuple[int, int], msg, record: dict | None = None) -> None:
        rospy = self.rospy
        if self.settings["wait_for_road"] and self.state.road is None:
            rospy.logwarn_throttle(10.0, "situ: waiting for a road on %s" % self.settings["road_topic"])
            return
        try:
            record = rosmsg.scene_to_record(msg) if record is None else record
        except Exception as err:  # noqa: BLE001 - a message object we cannot read
            self.malformed += 1
            rospy.logwarn(f"situ: skipping a scene that does not convert: {err!r}")
            return
        try:
            assessment = self.state.assess(record, number)
        except Exception as err:  # noqa: BLE001 - keep the node alive, say what happened
            self.malformed += 1
            rospy.logerr(f"situ: assessing the scene at t={record.get('t')} failed: {err!r}")
            return
        if assessment is None:
            return
        try:
            out = rosmsg.assessment_to_msg(assessment.to_dict(), self.flavour, stamp_ns=rosmsg.stamp_ns(msg.header))
        except Exception as err:  # noqa: BLE001
            rospy.logerr(f"situ: cannot publish the assessment at t={record.get('t')}: {err!r}")
            return
        self.pub_assessment.publish(out)
        self.pub_attention.publish(data=out.awareness.attention_target)
        if self.pub_json is not None:
            self.pub_json.publish(data=assessment.to_json())
        if self.live is not None:   # hands over only: the live view never holds up the node
            self.live.write(record, assessment)


def run_node(
    argv: list[str] | None = None,
    name: str = "situ",
    base_config: Config | None = None,
    defaults: Mapping[str, Any] | None = None,
    live: Any = None,
    gaze_settings=None,
) -> int:
    """Initialise rospy, build the node and spin until shutdown (Ctrl-C). ``live``: a callable
    returning the live view's sink (started once the node's parameters are good), or None."""
    import rospy

    try:
        rospy.init_node(name, argv=argv)
    except rospy.exceptions.ROSInitException as err:  # e.g. a _param:=value that is no YAML
        print(f"situ ros: {err}", file=sys.stderr, flush=True)
        return 2
    try:
        node = SituNode(base_config, defaults, gaze_settings=gaze_settings)
    except ValueError as err:  # UnknownConstant, a parameter of the wrong kind
        rospy.logfatal(f"situ: not started: {err}")
        rospy.signal_shutdown("bad parameters")
        return 2
    if live is not None:
        try:
            node.live = live()
        except RuntimeError as err:  # situ.sinks.foxglove_live.LiveViewError: the port is taken
            rospy.logfatal(f"situ: not started: {err}")
            rospy.signal_shutdown("no live view")
            node.state.close()
            return 2
    node.spin()
    return 0


@dataclasses.dataclass
class Played:
    """What play() has published so far (also when it stops at a bad record)."""
    sent: int = 0


def play(
    records,
    *,
    rate: float = 1.0,
    scene_topic: str = SCENE_TOPIC,
    road_topic: str = ROAD_TOPIC,
    gaze_topic: str = GAZE_TOPIC,
    name: str = "situ_play",
    argv: list[str] | None = None,
    wait: float = 1.0,
    source: str = "<input>",
    played: Played | None = None,
) -> int:
    """Publish records (a scenario or a recording) on the scene and road topics in scene time
    scaled by ``rate`` (0: as fast as possible). The road is latched. Returns the frames sent.
    Gaze sample lines (``{"gaze_sample": ...}``, situ.sources.read_raw_records keeps them) go out on
    ``gaze_topic`` as situ_msgs/GazeSample in their turn, as they are (the node judges them).

    A record that does not fit the messages raises situ.frame.FrameError naming ``source``, the
    frame (numbered as `situ run` numbers them) and the field, as does a line ``records`` cannot
    read; what was published before it goes out first (``played.sent`` frames)."""
    import rospy

    from situ.sources.bags import record_error

    rospy.init_node(name, argv=argv, anonymous=True)
    classes = rosmsg.genpy_classes()
    flavour = rosmsg.GenpyFlavour(classes)
    pub_scene = rospy.Publisher(scene_topic, classes["situ_msgs/Scene"], queue_size=100)
    pub_road = rospy.Publisher(road_topic, classes["situ_msgs/Road"], queue_size=1, latch=True)
    pub_gaze = rospy.Publisher(gaze_topic, classes["situ_msgs/GazeSample"], queue_size=1000)
    deadline = time.monotonic() + wait  # let subscribers connect
    while time.monotonic() < deadline and not rospy.is_shutdown():
        time.sleep(0.05)
    played = played if played is not None else Played()
    frame = 0  # the number of the next frame (the road line is none)
    t0 = wall0 = None
    try:
        for record in records:
            if rospy.is_shutdown():
                break
            now_ns = rospy.Time.now().to_nsec()
            if isinstance(record, Mapping) and "road" in record:
                try:
                    road = rosmsg.record_to_road(record, flavour, now_ns)
                except rosmsg.MessageError as err:
                    raise record_error(err, source, None) from None
                pub_road.publish(road)
                # the road and the scenes go over separate connections: give the road a head start, or a
                # node that does not wait for the road assesses the first scene without it
                time.sleep(min(wait, 0.5))
                continue
            if isinstance(record, Mapping) and "gaze_sample" in record:
                try:
                    sample = rosmsg.record_to_gaze_sample(record, flavour, 0)
                except rosmsg.MessageError as err:
                    raise record_error(err, source, None) from None
                if t0 is not None and rate > 0 and math.isfinite(sample.t):
                    delay = wall0 + (sample.t - t0) / rate - time.monotonic()
                    if delay > 0:
                        time.sleep(delay)
                sample.header = flavour.header(rospy.Time.now().to_nsec())
                pub_gaze.publish(sample)
                continue
            try:
                scene = rosmsg.record_to_scene(record, flavour, 0)   # checks t, the fields, the values
            except rosmsg.MessageError as err:
                raise record_error(err, source, frame) from None
            t = float(record["t"])
            if t0 is None:
                t0, wall0 = t, time.monotonic()
            elif rate > 0:
                delay = wall0 + (t - t0) / rate - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
            scene.header = flavour.header(rospy.Time.now().to_nsec())   # stamped as it goes out
            pub_scene.publish(scene)
            played.sent += 1
            frame += 1
    finally:
        time.sleep(0.2)  # let the last messages go out (also before a bad record stops the play)
    return played.sent
