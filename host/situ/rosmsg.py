"""ROS messages of situ: the types of ros/situ_msgs/msg and conversion to and from records.

The message definitions live in the catkin/ament package ``ros/situ_msgs`` (one ``.msg`` file per
type). situ needs no ROS build to use them: this module reads the ``.msg`` files at run time and

- registers them in a `rosbags`_ typestore (ROS 1 Noetic or ROS 2 Humble flavour), for reading
  and writing bags without ROS installed (:func:`typestore`), and
- generates genpy message classes for a live ROS 1 node (:func:`genpy_classes`, needs Debian's
  ``python3-genpy``).

Conversions work with both kinds of message objects through a small *flavour* (how to build a
message, an array, a header):

    ts = typestore(1)
    msg = record_to_scene(record, RosbagsFlavour(ts), stamp_ns=0)
    raw = ts.serialize_ros1(msg, SCENE)
    record == scene_to_record(ts.deserialize_ros1(raw, SCENE))

Records are the dicts of docs/FORMATS.md (docs/INTERFACES.md). Field names follow the format except
where ROS forbids them: ``ID`` → ``id`` (ROS 2 field names are lower case), ``long`` → ``longitudinal``
(a C++ keyword), ``from``/``to`` → ``from_lane``/``to_lane`` (``from`` is a Python keyword). JSON
``null`` travels as ``""`` (strings), ``0`` (a relation's order, which is otherwise >= 1) or NaN
(floats); optional scene fields carry a ``has_*`` flag. A fluent's value travels as JSON text.

An assessment's ``awareness`` holds a number (or null) for every score level the KB defines
(``l1``, ``l2``, ``l3`` and any level a rule adds), and ``levels`` names them: they travel as
``Score[] scores`` (null as NaN; ``levels`` is rebuilt from them), and the paper's three levels
also in the fields ``l1``/``l2``/``l3`` (NaN = null or absent) for consumers that read only those. ``vehicle_status`` (a dict id → status) travels as ``VehicleStatus[]``; a view's
``ego_lane_change`` (null or one lane change without a target) as a ``LaneChange[]`` of 0 or 1
elements. A divergence's causes (``because``: ``{"kind": cause, detail: value, ...}``) travel as
``Cause[]``, each detail's value as JSON text (open vocabulary, like a fluent's value). The SAGAT
queries (``sagat``) travel as ``SagatQuery[]``, a null answer as ``""``.

.. _rosbags: https://gitlab.com/ternaris/rosbags
"""

from __future__ import annotations

import functools
import json
import math
import os
from pathlib import Path
from typing import Any, Iterable, Mapping

PACKAGE = "situ_msgs"

#: The message types, in dependency order (as in ros/situ_msgs/CMakeLists.txt).
TYPE_NAMES = (
    "Ego", "Automation", "Vehicle", "Gaze", "LaneEnd", "Road", "Scene", "GazeSample",
    "Detail", "Cause", "Divergence", "Gap", "Relation", "Fluent", "Location", "LaneChange", "Position",
    "View", "Score", "VehicleStatus", "Awareness", "SagatQuery", "Assessment",
)  # fmt: skip

# rosbags type names (ROS 2 spelling, used by rosbags for both ROS versions)
SCENE = f"{PACKAGE}/msg/Scene"
ROAD = f"{PACKAGE}/msg/Road"
GAZE_SAMPLE = f"{PACKAGE}/msg/GazeSample"
ASSESSMENT = f"{PACKAGE}/msg/Assessment"
STRING = "std_msgs/msg/String"

#: The frame_id written into headers: the road-aligned frame of docs/FORMATS.md.
FRAME_ID = "road"

#: Default for ego.dimension when a frame has none (docs/FORMATS.md).
DEFAULT_EGO_DIMENSION = (4.8, 1.9, 1.5)


class MessageError(ValueError):
    """A record or message that cannot be converted; ``field`` is the dotted path of the culprit."""

    def __init__(self, message: str, field: str | None = None):
        super().__init__(f"{field}: {message}" if field else message)
        self.field = field


# --------------------------------------------------------------------------------------------
# the .msg files


def msg_dir() -> Path:
    """The directory holding the ``.msg`` files.

    ``$SITU_MSG_DIR`` if set, else ``ros/situ_msgs/msg`` of the source tree this module belongs
    to (situ is installed editable, see the Makefile), else the installed ROS package
    ``situ_msgs`` (``rospack find``), for a situ installed next to a catkin workspace.
    """
    env = os.environ.get("SITU_MSG_DIR")
    if env:
        return Path(env)
    here = Path(__file__).resolve().parents[2] / "ros" / PACKAGE / "msg"
    if here.is_dir():
        return here
    try:  # pragma: no cover - only with a catkin workspace
        import rospkg

        return Path(rospkg.RosPack().get_path(PACKAGE)) / "msg"
    except Exception:  # noqa: BLE001
        pass
    raise FileNotFoundError(
        f"cannot find the {PACKAGE} .msg files (looked at {here}); set SITU_MSG_DIR"
    )


@functools.lru_cache(maxsize=None)
def msg_texts() -> dict[str, str]:
    """``{"situ_msgs/msg/Scene": text of Scene.msg, ...}`` for all types."""
    base = msg_dir()
    return {f"{PACKAGE}/msg/{n}": (base / f"{n}.msg").read_text(encoding="utf-8") for n in TYPE_NAMES}


@functools.lru_cache(maxsize=None)
def typestore(ros_version: int = 1):
    """A rosbags typestore with situ's types: ROS 1 Noetic (1) or ROS 2 Humble (2) flavour.

    The two differ in ``std_msgs/Header`` (ROS 1 has ``seq``) and in serialisation (ROS 1 vs CDR).
    """
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    if ros_version not in (1, 2):
        raise ValueError(f"ros_version must be 1 or 2, not {ros_version!r}")
    store = get_typestore(Stores.ROS1_NOETIC if ros_version == 1 else Stores.ROS2_HUMBLE)
    types: dict = {}
    for name, text in msg_texts().items():
        types.update(get_types_from_msg(text, name))
    store.register(types)
    return store


def ros1_definition(name: str) -> tuple[str, str]:
    """The ROS 1 connection-header definition text (with dependencies) and md5sum of a type.

    ``name`` as ``situ_msgs/Scene`` or ``situ_msgs/msg/Scene``. The md5sum is the one catkin's
    genmsg computes from ros/situ_msgs, so situ talks to nodes built from that package.
    """
    return typestore(1).generate_msgdef(_rosbags_name(name))


@functools.lru_cache(maxsize=None)
def genpy_classes() -> dict[str, type]:
    """genpy (rospy) message classes for situ's types, generated at run time from the .msg files.

    Keys are ROS 1 names: ``situ_msgs/Scene``, ``std_msgs/Header``, ... No catkin build is needed;
    the classes carry the same md5sums as those catkin would generate from ros/situ_msgs.
    """
    import genpy.dynamic

    classes: dict[str, type] = {}
    for top in ("Scene", "Road", "GazeSample", "Assessment"):
        text, _ = ros1_definition(f"{PACKAGE}/{top}")
        for name, cls in genpy.dynamic.generate_dynamic(f"{PACKAGE}/{top}", text).items():
            classes.setdefault(name, cls)
    return classes


def _rosbags_name(name: str) -> str:
    pkg, _, base = name.rpartition("/")
    if "/msg/" in name:
        return name
    return f"{pkg}/msg/{base}"


# --------------------------------------------------------------------------------------------
# flavours: how messages are built for rosbags and for genpy


class RosbagsFlavour:
    """Builds rosbags dataclass messages (numeric arrays as numpy arrays)."""

    def __init__(self, store=None, ros_version: int = 1):
        self.store = store if store is not None else typestore(ros_version)
        self.ros1 = "seq" in self.store.types["std_msgs/msg/Header"].__dataclass_fields__

    def make(self, name: str, **fields: Any):
        return self.store.types[_rosbags_name(name)](**fields)

    def floats(self, values: Iterable[float]):
        import numpy as np

        return np.array(list(values), dtype=np.float64)

    def ints(self, values: Iterable[int]):
        import numpy as np

        return np.array(list(values), dtype=np.int32)

    def header(self, stamp_ns: int, frame_id: str = FRAME_ID):
        sec, nsec = divmod(int(stamp_ns), 1_000_000_000)
        stamp = self.store.types["builtin_interfaces/msg/Time"](sec=sec, nanosec=nsec)
        if self.ros1:
            return self.make("std_msgs/Header", seq=0, stamp=stamp, frame_id=frame_id)
        return self.make("std_msgs/Header", stamp=stamp, frame_id=frame_id)


class GenpyFlavour:
    """Builds genpy (rospy) messages from :func:`genpy_classes`."""

    def __init__(self, classes: Mapping[str, type] | None = None):
        self.classes = classes if classes is not None else genpy_classes()

    def make(self, name: str, **fields: Any):
        return self.classes[name.replace("/msg/", "/")](**fields)

    def floats(self, values: Iterable[float]):
        return [float(v) for v in values]

    def ints(self, values: Iterable[int]):
        return [int(v) for v in values]

    def header(self, stamp_ns: int, frame_id: str = FRAME_ID):
        import genpy

        sec, nsec = divmod(int(stamp_ns), 1_000_000_000)
        return self.make("std_msgs/Header", seq=0, stamp=genpy.Time(sec, nsec), frame_id=frame_id)


def stamp_ns(header) -> int:
    """The stamp of a header of either flavour, in nanoseconds."""
    stamp = header.stamp
    if hasattr(stamp, "nanosec"):  # rosbags
        return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)
    return int(stamp.secs) * 1_000_000_000 + int(stamp.nsecs)  # genpy


def seconds_to_ns(t: float) -> int:
    """SI seconds to integer nanoseconds (rounded, not truncated)."""
    return int(round(float(t) * 1e9))


# --------------------------------------------------------------------------------------------
# value checks (records → messages)


def _get(obj: Mapping, key: str, path: str):
    if not isinstance(obj, Mapping):
        raise MessageError("expected an object", path)
    if key not in obj:
        raise MessageError("missing", f"{path}.{key}" if path else key)
    return obj[key]


def _float(value: Any, path: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise MessageError(f"expected a number, got {value!r}", path)
    return float(value)


def _int(value: Any, path: str, lo: int = -(2**31), hi: int = 2**31 - 1) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise MessageError(f"expected an integer, got {value!r}", path)
    if isinstance(value, float) and not value.is_integer():
        raise MessageError(f"expected an integer, got {value!r}", path)
    value = int(value)
    if not lo <= value <= hi:
        raise MessageError(f"{value} out of range [{lo}, {hi}]", path)
    return value


def _bool(value: Any, path: str) -> bool:
    if not isinstance(value, bool):
        raise MessageError(f"expected true or false, got {value!r}", path)
    return value


def _str(value: Any, path: str) -> str:
    if not isinstance(value, str):
        raise MessageError(f"expected a string, got {value!r}", path)
    return value


def _vec3(value: Any, path: str) -> list[float]:
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise MessageError(f"expected 3 numbers, got {value!r}", path)
    return [_float(v, f"{path}[{i}]") for i, v in enumerate(value)]


def _list(value: Any, path: str) -> list:
    if not isinstance(value, (list, tuple)):
        raise MessageError(f"expected a list, got {value!r}", path)
    return list(value)


def _opt_str(value: Any, path: str) -> str:
    return "" if value is None else _str(value, path)


def _opt_float(value: Any, path: str) -> float:
    return math.nan if value is None else _float(value, path)


# values back (messages → records)


def _vec(arr) -> list[float]:
    return [float(v) for v in arr]


def _number(x: float) -> int | float:
    """An integral float as int (340.0 -> 340), so JSON output reads like the input."""
    x = float(x)
    return int(x) if x.is_integer() and abs(x) < 2**53 else x


def _none_if_empty(s: str) -> str | None:
    return s if s else None


def _none_if_nan(x: float) -> float | None:
    x = float(x)
    return None if math.isnan(x) else x


# --------------------------------------------------------------------------------------------
# scene data: records ↔ Scene / Road


def record_to_scene(record: Mapping, flavour, stamp_ns: int | None = None, frame_id: str = FRAME_ID):
    """A frame record (docs/FORMATS.md) as a ``situ_msgs/Scene``; ``stamp_ns`` defaults to ``t``."""
    t = _float(_get(record, "t", ""), "t")
    ego = _get(record, "ego", "")
    auto = _get(record, "automation", "")
    dim = ego.get("dimension") if isinstance(ego, Mapping) else None
    ego_msg = flavour.make(
        f"{PACKAGE}/Ego",
        id=_str(_get(ego, "ID", "ego"), "ego.ID"),
        type=_str(_get(ego, "type", "ego"), "ego.type"),
        position=flavour.floats(_vec3(_get(ego, "position", "ego"), "ego.position")),
        orientation=flavour.floats(_vec3(_get(ego, "orientation", "ego"), "ego.orientation")),
        velocities=flavour.floats(_vec3(_get(ego, "velocities", "ego"), "ego.velocities")),
        indicator_left=_bool(_get(ego, "indicator_left", "ego"), "ego.indicator_left"),
        indicator_right=_bool(_get(ego, "indicator_right", "ego"), "ego.indicator_right"),
        acceleration=_float(_get(ego, "acceleration", "ego"), "ego.acceleration"),
        current_speed_limit=_float(_get(ego, "current_speed_limit", "ego"), "ego.current_speed_limit"),
        current_lane=_int(_get(ego, "current_lane", "ego"), "ego.current_lane"),
        has_dimension=dim is not None,
        dimension=flavour.floats(
            _vec3(dim, "ego.dimension") if dim is not None else DEFAULT_EGO_DIMENSION
        ),
    )
    auto_msg = flavour.make(
        f"{PACKAGE}/Automation",
        takeover_request=_bool(_get(auto, "takeover_request", "automation"), "automation.takeover_request"),
        time_until_odd_boundary=_float(
            _get(auto, "time_until_odd_boundary", "automation"), "automation.time_until_odd_boundary"
        ),
        criticality_level=_int(_get(auto, "criticality_level", "automation"), "automation.criticality_level"),
        takeover_reason=_opt_str(_get(auto, "takeover_reason", "automation"), "automation.takeover_reason"),
        ego_automation_state=_bool(
            _get(auto, "ego_automation_state", "automation"), "automation.ego_automation_state"
        ),
    )
    vehicles = []
    for i, v in enumerate(_list(_get(record, "vehicles", ""), "vehicles")):
        p = f"vehicles[{i}]"
        vehicles.append(
            flavour.make(
                f"{PACKAGE}/Vehicle",
                id=_str(_get(v, "ID", p), f"{p}.ID"),
                type=_str(_get(v, "type", p), f"{p}.type"),
                position=flavour.floats(_vec3(_get(v, "position", p), f"{p}.position")),
                orientation=flavour.floats(_vec3(_get(v, "orientation", p), f"{p}.orientation")),
                velocities=flavour.floats(_vec3(_get(v, "velocities", p), f"{p}.velocities")),
                acceleration=flavour.floats(_vec3(_get(v, "acceleration", p), f"{p}.acceleration")),
                dimension=flavour.floats(_vec3(_get(v, "dimension", p), f"{p}.dimension")),
                lane=_int(_get(v, "lane", p), f"{p}.lane"),
                fixation_probability=_opt_float(v.get("fixation_probability"), f"{p}.fixation_probability"),
                fixation_time=_opt_float(v.get("fixation_time"), f"{p}.fixation_time"),
            )
        )
    audio = record.get("audio_signal")
    gaze = record.get("gaze")
    if gaze is not None:
        gaze_msg = flavour.make(
            f"{PACKAGE}/Gaze",
            origin=flavour.floats(_vec3(_get(gaze, "origin", "gaze"), "gaze.origin")),
            direction=flavour.floats(_vec3(_get(gaze, "direction", "gaze"), "gaze.direction")),
        )
    else:
        gaze_msg = flavour.make(f"{PACKAGE}/Gaze", origin=flavour.floats([0.0] * 3), direction=flavour.floats([0.0] * 3))
    return flavour.make(
        f"{PACKAGE}/Scene",
        header=flavour.header(seconds_to_ns(t) if stamp_ns is None else stamp_ns, frame_id),
        t=t,
        ego=ego_msg,
        automation=auto_msg,
        vehicles=vehicles,
        has_audio_signal=audio is not None,
        audio_signal=_bool(audio, "audio_signal") if audio is not None else False,
        has_gaze=gaze is not None,
        gaze=gaze_msg,
    )


def scene_to_record(msg) -> dict:
    """A ``situ_msgs/Scene`` (either flavour) as a frame record, keys in the order of docs/FORMATS.md.

    The values are converted, not validated: the pipeline's frame parser judges them.
    """
    e, a = msg.ego, msg.automation
    ego = {
        "ID": str(e.id),
        "type": str(e.type),
        "position": _vec(e.position),
        "orientation": _vec(e.orientation),
        "velocities": _vec(e.velocities),
        "indicator_left": bool(e.indicator_left),
        "indicator_right": bool(e.indicator_right),
        "acceleration": float(e.acceleration),
        "current_speed_limit": _number(e.current_speed_limit),
        "current_lane": int(e.current_lane),
    }
    if e.has_dimension:
        ego["dimension"] = _vec(e.dimension)
    record: dict[str, Any] = {
        "t": float(msg.t),
        "ego": ego,
        "automation": {
            "takeover_request": bool(a.takeover_request),
            "time_until_odd_boundary": float(a.time_until_odd_boundary),
            "criticality_level": int(a.criticality_level),
            "takeover_reason": str(a.takeover_reason),
            "ego_automation_state": bool(a.ego_automation_state),
        },
        "vehicles": [_vehicle_to_record(v) for v in msg.vehicles],
    }
    if msg.has_audio_signal:
        record["audio_signal"] = bool(msg.audio_signal)
    if msg.has_gaze:
        record["gaze"] = {"origin": _vec(msg.gaze.origin), "direction": _vec(msg.gaze.direction)}
    return record


def _vehicle_to_record(v) -> dict:
    out: dict[str, Any] = {
        "ID": str(v.id),
        "type": str(v.type),
        "position": _vec(v.position),
        "orientation": _vec(v.orientation),
        "velocities": _vec(v.velocities),
        "acceleration": _vec(v.acceleration),
        "dimension": _vec(v.dimension),
        "lane": int(v.lane),
    }
    p, d = float(v.fixation_probability), float(v.fixation_time)
    if not math.isnan(p):
        out["fixation_probability"] = p
    if not math.isnan(d):
        out["fixation_time"] = _number(d)
    return out


def record_to_road(record: Mapping, flavour, stamp_ns: int = 0, frame_id: str = FRAME_ID):
    """A road record ``{"road": {...}}`` as a ``situ_msgs/Road``."""
    road = _get(record, "road", "")
    if not isinstance(road, Mapping):
        raise MessageError("expected an object", "road")
    if road.get("driving", "along_reference_line") != "along_reference_line":
        # dropping it would turn left and right round (kb/domain/lanes.lp): refuse instead
        raise MessageError(f"{road.get('driving')!r}: situ_msgs/Road has no field for the driving direction "
                           "(only roads driven along the reference line can be sent)", "road.driving")
    lanes = [_int(x, f"road.lanes[{i}]") for i, x in enumerate(_list(road.get("lanes") or [], "road.lanes"))]
    ends = []
    for i, le in enumerate(_list(road.get("lane_ends", []), "road.lane_ends")):
        p = f"road.lane_ends[{i}]"
        ends.append(
            flavour.make(
                f"{PACKAGE}/LaneEnd",
                lane=_int(_get(le, "lane", p), f"{p}.lane"),
                x=_float(_get(le, "x", p), f"{p}.x"),
            )
        )
    return flavour.make(
        f"{PACKAGE}/Road", header=flavour.header(stamp_ns, frame_id), lanes=flavour.ints(lanes), lane_ends=ends
    )


def road_to_record(msg) -> dict:
    """A ``situ_msgs/Road`` as a road record."""
    road: dict[str, Any] = {}
    if len(msg.lanes):
        road["lanes"] = [int(x) for x in msg.lanes]
    road["lane_ends"] = [{"lane": int(le.lane), "x": float(le.x)} for le in msg.lane_ends]
    return {"road": road}


# --------------------------------------------------------------------------------------------
# gaze samples: records ↔ GazeSample


def record_to_gaze_sample(record: Mapping, flavour, stamp_ns: int | None = None, frame_id: str = FRAME_ID):
    """A gaze sample line ``{"gaze_sample": {...}}`` (docs/FORMATS.md) as a ``situ_msgs/GazeSample``;
    ``stamp_ns`` defaults to ``t``. Only the types are checked (a NaN, a confidence of 0, a time
    that goes back travel as they are: the receiver's situ.gaze judges them, as for a file)."""
    g = _get(record, "gaze_sample", "")
    t = _float(_get(g, "t", "gaze_sample"), "gaze_sample.t")
    return flavour.make(
        f"{PACKAGE}/GazeSample",
        header=flavour.header(seconds_to_ns(t) if stamp_ns is None and math.isfinite(t) else (stamp_ns or 0),
                              frame_id),
        t=t,
        frame=_str(_get(g, "frame", "gaze_sample"), "gaze_sample.frame"),
        origin=flavour.floats(_vec3(_get(g, "origin", "gaze_sample"), "gaze_sample.origin")),
        direction=flavour.floats(_vec3(_get(g, "direction", "gaze_sample"), "gaze_sample.direction")),
        confidence=_float(_get(g, "confidence", "gaze_sample"), "gaze_sample.confidence"),
    )


def gaze_sample_to_record(msg) -> dict:
    """A ``situ_msgs/GazeSample`` (either flavour) as a gaze sample line; converted, not validated."""
    return {"gaze_sample": {"t": float(msg.t), "frame": str(msg.frame), "origin": _vec(msg.origin),
                            "direction": _vec(msg.direction), "confidence": float(msg.confidence)}}


# --------------------------------------------------------------------------------------------
# assessments: dicts ↔ Assessment


def _lane_change_to_msg(lc: Mapping, flavour, p: str, target: bool = True):
    """A lane change ``{"from", "to", "location"[, "target_position"]}``; without ``target`` (the
    ego's lane change) its target_position is NaN."""
    if not isinstance(lc, Mapping):
        raise MessageError(f"expected an object, got {lc!r}", p)
    loc = lc.get("location") or {}
    if not isinstance(loc, Mapping):
        raise MessageError("expected an object", f"{p}.location")
    return flavour.make(
        f"{PACKAGE}/LaneChange",
        from_lane=_int(_get(lc, "from", p), f"{p}.from"),
        to_lane=_int(_get(lc, "to", p), f"{p}.to"),
        location=flavour.make(
            f"{PACKAGE}/Location",
            kind=_str(loc.get("kind", ""), f"{p}.location.kind"),
            rear=_opt_str(loc.get("rear"), f"{p}.location.rear"),
            front=_opt_str(loc.get("front"), f"{p}.location.front"),
            lane=0 if loc.get("lane") is None else _int(loc["lane"], f"{p}.location.lane"),
        ),
        target_position=_opt_float(lc.get("target_position"), f"{p}.target_position") if target else math.nan,
    )


def _view_to_msg(view: Mapping, flavour, path: str):
    gaps = [
        flavour.make(
            f"{PACKAGE}/Gap",
            lane=_int(g["lane"], f"{path}.gaps[{i}].lane"),
            rear=_str(g["rear"], f"{path}.gaps[{i}].rear"),
            front=_str(g["front"], f"{path}.gaps[{i}].front"),
            size=_float(g["size"], f"{path}.gaps[{i}].size"),
        )
        for i, g in enumerate(view.get("gaps", []))
    ]
    relations = [
        flavour.make(
            f"{PACKAGE}/Relation",
            id=_str(r["id"], f"{path}.relations[{i}].id"),
            longitudinal=_str(r["long"], f"{path}.relations[{i}].long"),
            lane=_opt_str(r.get("lane"), f"{path}.relations[{i}].lane"),
            order=0 if r.get("order") is None else _int(r["order"], f"{path}.relations[{i}].order", lo=1),
        )
        for i, r in enumerate(view.get("relations", []))
    ]
    fluents = [
        flavour.make(
            f"{PACKAGE}/Fluent",
            fluent=_str(f["fluent"], f"{path}.fluents[{i}].fluent"),
            value=json.dumps(f.get("value", True), sort_keys=True, separators=(",", ":")),
        )
        for i, f in enumerate(view.get("fluents", []))
    ]
    changes = [
        _lane_change_to_msg(lc, flavour, f"{path}.lane_changes[{i}]")
        for i, lc in enumerate(_list(view.get("lane_changes", []), f"{path}.lane_changes"))
    ]
    ego_change = view.get("ego_lane_change")
    ego_changes = [] if ego_change is None else [
        _lane_change_to_msg(ego_change, flavour, f"{path}.ego_lane_change", target=False)
    ]
    positions = [
        flavour.make(
            f"{PACKAGE}/Position",
            id=_str(q["id"], f"{path}.positions[{i}].id"),
            lane=_int(q["lane"], f"{path}.positions[{i}].lane"),
            x=_float(q["x"], f"{path}.positions[{i}].x"),
            y=_float(q["y"], f"{path}.positions[{i}].y"),
            speed=_float(q["speed"], f"{path}.positions[{i}].speed"),
            length=_float(q["length"], f"{path}.positions[{i}].length"),
            width=_float(q["width"], f"{path}.positions[{i}].width"),
        )
        for i, q in enumerate(view.get("positions", []))
    ]
    return flavour.make(
        f"{PACKAGE}/View",
        entities=[_str(e, f"{path}.entities[{i}]") for i, e in enumerate(view.get("entities", []))],
        gaps=gaps,
        relations=relations,
        fluents=fluents,
        events=[_str(e, f"{path}.events[{i}]") for i, e in enumerate(view.get("events", []))],
        lane_changes=changes,
        positions=positions,
        ego_lane_change=ego_changes,
    )


#: The parts of an assessment's awareness that are not score levels (Awareness.to_dict order).
AWARENESS_PARTS = ("levels", "divergences", "attention_target", "fixated", "relevant", "vehicle_status",
                   "gaze_targets")


def _json_text(value: Any, path: str) -> str:
    try:
        return json.dumps(value, separators=(",", ":"), allow_nan=False)
    except (TypeError, ValueError) as err:
        raise MessageError(f"not a JSON value ({err}): {value!r}", path) from None


def _divergence_to_msg(d: Mapping, flavour, p: str):
    if not isinstance(d, Mapping):
        raise MessageError(f"expected an object, got {d!r}", p)
    causes = []
    for j, cause in enumerate(_list(d.get("because", []), f"{p}.because")):
        q = f"{p}.because[{j}]"
        if not isinstance(cause, Mapping):
            raise MessageError(f"expected an object, got {cause!r}", q)
        details = [
            flavour.make(f"{PACKAGE}/Detail", key=_str(key, q), value=_json_text(v, f"{q}.{key}"))
            for key, v in cause.items()
            if key != "kind"
        ]
        causes.append(
            flavour.make(f"{PACKAGE}/Cause", kind=_str(_get(cause, "kind", q), f"{q}.kind"), details=details)
        )
    return flavour.make(
        f"{PACKAGE}/Divergence",
        kind=_str(_get(d, "kind", p), f"{p}.kind"),
        element=_str(_get(d, "element", p), f"{p}.element"),
        priority=_int(_get(d, "priority", p), f"{p}.priority"),
        because=causes,
        message=_opt_str(d.get("message"), f"{p}.message"),
    )


def _scores_of(aw: Mapping) -> dict[str, float]:
    """``{level: score or NaN}`` sorted by level: the levels ``awareness.levels`` names (without
    it, every key that is not one of the other parts). A key the message could not carry fails."""
    if not isinstance(aw, Mapping):
        raise MessageError("expected an object", "awareness")
    if "levels" in aw:
        levels = [_str(x, f"awareness.levels[{i}]") for i, x in enumerate(_list(aw["levels"], "awareness.levels"))]
        for key in aw:
            if key not in AWARENESS_PARTS and key not in levels:
                raise MessageError("not a score level (awareness.levels does not name it)", f"awareness.{key}")
        for level in levels:
            if level in AWARENESS_PARTS:
                raise MessageError(f"a score level may not be called {level!r}", "awareness.levels")
    else:
        levels = [str(k) for k in aw if k not in AWARENESS_PARTS]
    return {level: _opt_float(_get(aw, level, "awareness"), f"awareness.{level}") for level in sorted(set(levels))}


def assessment_to_msg(assessment: Mapping, flavour, stamp_ns: int | None = None, frame_id: str = FRAME_ID):
    """An assessment (``Assessment.to_dict()``, docs/FORMATS.md output) as a ``situ_msgs/Assessment``.

    ``stamp_ns`` (the header stamp) defaults to the assessment's ``t``; the live node passes the
    stamp of the Scene message it assessed.
    """
    if hasattr(assessment, "to_dict"):
        assessment = assessment.to_dict()
    aw = assessment.get("awareness", {})
    t = _float(assessment["t"], "t")
    divergences = [
        _divergence_to_msg(d, flavour, f"awareness.divergences[{i}]")
        for i, d in enumerate(_list(aw.get("divergences", []), "awareness.divergences"))
    ]
    scores = _scores_of(aw)
    status = aw.get("vehicle_status") or {}
    if not isinstance(status, Mapping):
        raise MessageError(f"expected an object, got {status!r}", "awareness.vehicle_status")
    awareness = flavour.make(
        f"{PACKAGE}/Awareness",
        l1=scores.get("l1", math.nan),
        l2=scores.get("l2", math.nan),
        l3=scores.get("l3", math.nan),
        divergences=divergences,
        attention_target=_opt_str(aw.get("attention_target"), "awareness.attention_target"),
        fixated=[_str(e, f"awareness.fixated[{i}]") for i, e in enumerate(aw.get("fixated", []))],
        gaze_targets=[_str(e, f"awareness.gaze_targets[{i}]")
                      for i, e in enumerate(_list(aw.get("gaze_targets", []), "awareness.gaze_targets"))],
        scores=[flavour.make(f"{PACKAGE}/Score", level=level, value=v) for level, v in scores.items()],
        relevant=[
            _str(e, f"awareness.relevant[{i}]")
            for i, e in enumerate(_list(aw.get("relevant", []), "awareness.relevant"))
        ],
        vehicle_status=[
            flavour.make(
                f"{PACKAGE}/VehicleStatus",
                id=_str(vid, "awareness.vehicle_status"),
                status=_str(s, f"awareness.vehicle_status.{vid}"),
            )
            for vid, s in status.items()
        ],
    )
    return flavour.make(
        f"{PACKAGE}/Assessment",
        header=flavour.header(seconds_to_ns(t) if stamp_ns is None else stamp_ns, frame_id),
        frame=_int(assessment["frame"], "frame", lo=0, hi=2**32 - 1),
        t=t,
        world=_view_to_msg(assessment.get("world", {}), flavour, "world"),
        driver=_view_to_msg(assessment.get("driver", {}), flavour, "driver"),
        awareness=awareness,
        sagat=[
            flavour.make(
                f"{PACKAGE}/SagatQuery",
                query=_str(_get(q, "query", f"sagat[{i}]"), f"sagat[{i}].query"),
                level=_int(_get(q, "level", f"sagat[{i}]"), f"sagat[{i}].level"),
                truth=_opt_str(q.get("truth"), f"sagat[{i}].truth"),
                predicted=_opt_str(q.get("predicted"), f"sagat[{i}].predicted"),
            )
            for i, q in enumerate(_list(assessment.get("sagat", []), "sagat"))
        ],
        stale=bool(assessment.get("stale", False)),
        late=bool(assessment.get("late", False)),
    )


def _location_to_dict(loc) -> dict:
    out: dict[str, Any] = {"kind": str(loc.kind)}
    if loc.rear:
        out["rear"] = str(loc.rear)
    if loc.front:
        out["front"] = str(loc.front)
    if loc.lane:
        out["lane"] = int(loc.lane)
    return out


def _lane_change_to_dict(lc, target: bool = True) -> dict:
    out: dict[str, Any] = {
        "from": int(lc.from_lane),
        "to": int(lc.to_lane),
        "location": _location_to_dict(lc.location),
    }
    if target:
        out["target_position"] = _none_if_nan(lc.target_position)
    return out


def _view_to_dict(v, path: str) -> dict:
    if len(v.ego_lane_change) > 1:
        raise MessageError(f"at most one element, got {len(v.ego_lane_change)}", f"{path}.ego_lane_change")
    return {
        "entities": [str(e) for e in v.entities],
        "gaps": [
            {"lane": int(g.lane), "rear": str(g.rear), "front": str(g.front), "size": float(g.size)}
            for g in v.gaps
        ],
        "relations": [
            {
                "id": str(r.id),
                "long": str(r.longitudinal),
                "lane": _none_if_empty(str(r.lane)),
                "order": int(r.order) or None,
            }
            for r in v.relations
        ],
        "fluents": [{"fluent": str(f.fluent), "value": json.loads(f.value)} for f in v.fluents],
        "events": [str(e) for e in v.events],
        "lane_changes": [_lane_change_to_dict(lc) for lc in v.lane_changes],
        "positions": [
            {
                "id": str(q.id),
                "lane": int(q.lane),
                "x": float(q.x),
                "y": float(q.y),
                "speed": float(q.speed),
                "length": float(q.length),
                "width": float(q.width),
            }
            for q in v.positions
        ],
        "ego_lane_change": _lane_change_to_dict(v.ego_lane_change[0], target=False) if len(v.ego_lane_change) else None,
    }


def _divergence_to_dict(d) -> dict:
    return {
        "kind": str(d.kind),
        "element": str(d.element),
        "priority": int(d.priority),
        "because": [
            {"kind": str(c.kind), **{str(x.key): json.loads(x.value) for x in c.details}} for c in d.because
        ],
        "message": _none_if_empty(str(d.message)),
    }


def _scores_to_dict(aw) -> dict[str, float | None]:
    """The score levels, sorted by name; from ``scores``, or, when a producer left that empty,
    from the fields l1/l2/l3 (NaN = absent)."""
    if len(aw.scores):
        pairs = [(str(s.level), _none_if_nan(s.value)) for s in aw.scores]
    else:
        pairs = [(k, float(getattr(aw, k))) for k in ("l1", "l2", "l3")]
        pairs = [(k, x) for k, x in pairs if not math.isnan(x)]
    for level, _ in pairs:
        if level in AWARENESS_PARTS:
            raise MessageError(f"a score level may not be called {level!r}", "awareness.scores")
    return dict(sorted(pairs, key=lambda kv: kv[0]))


def msg_to_assessment(msg) -> dict:
    """A ``situ_msgs/Assessment`` (either flavour) as the assessment dict (the keys of docs/FORMATS.md)."""
    aw = msg.awareness
    scores = _scores_to_dict(aw)
    out = {
        "frame": int(msg.frame),
        "t": float(msg.t),
        "world": _view_to_dict(msg.world, "world"),
        "driver": _view_to_dict(msg.driver, "driver"),
        "awareness": {
            **scores,
            "levels": list(scores),
            "divergences": [_divergence_to_dict(d) for d in aw.divergences],
            "attention_target": _none_if_empty(str(aw.attention_target)),
            "fixated": [str(e) for e in aw.fixated],
            "relevant": [str(e) for e in aw.relevant],
            "vehicle_status": {str(s.id): str(s.status) for s in aw.vehicle_status},
            "gaze_targets": [str(e) for e in aw.gaze_targets],
        },
    }
    if len(msg.sagat):      # SAGAT answers only when asked for (situ run --sagat)
        out["sagat"] = [
            {
                "query": str(q.query),
                "level": int(q.level),
                "truth": _none_if_empty(str(q.truth)),
                "predicted": _none_if_empty(str(q.predicted)),
            }
            for q in msg.sagat
        ]
    if msg.stale or msg.late:
        out["stale"] = bool(msg.stale)
        out["late"] = bool(msg.late)
    return out
