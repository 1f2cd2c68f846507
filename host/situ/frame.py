"""Frames of scene data (paper Table 1, docs/FORMATS.md input), validated.

A source yields records (dicts shaped like the JSON lines of docs/FORMATS.md);
`parse_road` and `parse_frame` turn them into typed, checked objects. Every
problem raises FrameError naming the source, the frame and the field.

A key the format does not name is not an error (docs/FORMATS.md: more keys may be added): it is ignored,
and `on_unknown` receives an UnknownField for it (by default a line on standard error, so that a
misspelt optional field does not go unnoticed; an Assessor says so once per field).

Every number must also lie in the range of LIMITS: the knowledge base computes
in 32-bit integers of cm, cm/s, cm/s² and ms (docs/KB.md: integers only inside the KB), and a value
outside these ranges would overflow there (or in the host's conversion to clingo
symbols) instead of being reported as bad input.
"""

from __future__ import annotations

import difflib
import math
import re
import sys
from dataclasses import dataclass
from typing import Any

DEFAULT_EGO_DIMENSION = (4.8, 1.9, 1.5)

#: The ego car's mirrors (centres of the glass in the ego frame: x forward from the car's centre,
#: y to the left, z up, metres) when the ego record names none (docs/FORMATS.md): a passenger car's
#: exterior mirrors at the A-pillars, the interior mirror at the top of the windscreen. A mirror is
#: a gaze target; what it shows is decided by the KB (kb/ec/mirrors.lp).
DEFAULT_MIRRORS = (("interior", (0.7, 0.0, 1.3)), ("left", (0.5, 1.0, 1.1)), ("right", (0.5, -1.0, 1.1)))
MIRROR_NAMES = tuple(name for name, _ in DEFAULT_MIRRORS)


@dataclass(frozen=True, slots=True)
class Limit:
    """The supported range of one kind of number: low <= value <= high (low < value when low_open)."""
    low: float
    high: float
    unit: str
    low_open: bool = False

    def __contains__(self, value: float) -> bool:
        return (self.low < value if self.low_open else self.low <= value) and value <= self.high

    def text(self) -> str:
        unit = f" {self.unit}" if self.unit else ""
        return f"{'(' if self.low_open else '['}{_number_text(self.low)}, {_number_text(self.high)}]{unit}"


#: The supported range of every number of the input, by kind (documented in docs/FORMATS.md).
#: Why these bounds: the KB works in cm, cm/s, cm/s² and ms with 32-bit integers (|n| < 2^31,
#: about 2.1e9): 1,000,000 m is 1e8 cm, leaving room for the sums and differences of stations and
#: the projections it adds; speed x the 3000 ms horizon at 150 m/s is 15000 x 3000 = 4.5e7 before
#: the division; 150 m/s squared in cm/s is 2.25e8; 1,000,000 s is 1e9 ms. A test assesses a frame
#: with every number at its limit (tests/test_validation.py::test_the_kb_computes_at_the_limits).
LIMITS: dict[str, Limit] = {
    "position": Limit(-1_000_000, 1_000_000, "m"),      # x, y, z of positions, lane-end stations, gaze origin
    "velocity": Limit(-150, 150, "m/s"),                # each component of velocities
    "acceleration": Limit(-100, 100, "m/s^2"),          # ego.acceleration, each component of acceleration
    "dimension": Limit(0.1, 100, "m"),                  # length, width, height (10 cm: nothing on a road is smaller)
    "t": Limit(0, 1_000_000, "s"),
    "time_until_odd_boundary": Limit(-1_000_000, 1_000_000, "s"),
    "fixation_time": Limit(0, 1_000_000, "ms"),
    "fixation_probability": Limit(0, 1, ""),
    "speed_limit": Limit(0, 1000, "km/h"),
    "criticality_level": Limit(0, 100, ""),
    "lane": Limit(-100, 100, ""),                        # OpenDRIVE lane ids (0 is never a lane)
    "gaze_direction": Limit(-1_000_000, 1_000_000, ""),  # any non-zero vector; only its direction counts
    "mirror": Limit(-50, 50, "m"),                       # ego.mirrors, in the ego frame: on the car
}


def _number_text(value: float) -> str:
    """A number as a person writes it: 150, 1000000, 0.5, 1e+30 (a huge integer: its first digits)."""
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e16:
        return str(int(value))
    if isinstance(value, float):
        return repr(value)
    digits = str(value)
    return digits if len(digits) <= 24 else f"{digits[:12]}... (an integer of {len(digits.lstrip('-'))} digits)"


class FrameError(ValueError):
    """A record that does not follow the input format."""

    def __init__(self, source: str, frame: int | None, field: str, problem: str):
        self.source = source
        self.frame = frame
        self.field = field
        self.problem = problem
        where = f"frame {frame}" if frame is not None else "road"
        what = f"field '{field}': " if field else ""     # "": the line or record as a whole
        super().__init__(f"{source}: {where}: {what}{problem}")

    def __reduce__(self):   # picklable, for the isolated assessor's child process
        return (FrameError, (self.source, self.frame, self.field, self.problem))


@dataclass(frozen=True, slots=True)
class UnknownField:
    """A key of a record that the format does not name: ignored, and reported (not an error)."""
    source: str
    frame: int | None          # None: the road line
    field: str                 # its dotted path, e.g. "vehicles[2].speed"
    close: str | None = None   # the format's field it may be a misspelling of

    @property
    def pattern(self) -> str:
        """The field without list positions ("vehicles[].speed"): one report per pattern is enough."""
        return re.sub(r"\[\d+\]", "[]", self.field)

    def __str__(self) -> str:
        where = f"frame {self.frame}" if self.frame is not None else "road"
        hint = f" (did you mean '{self.close}'?)" if self.close else ""
        return f"{self.source}: {where}: field '{self.field}' is not part of the input format: ignored{hint}"


def unknown_on_stderr(unknown: UnknownField) -> None:
    print(f"situ: {unknown}", file=sys.stderr)


@dataclass(frozen=True, slots=True)
class LaneEnd:
    lane: int
    x: float


#: The values of the road line's `driving` key: how the ego car drives relative to the OpenDRIVE
#: reference line of its road (docs/FORMATS.md). Along it (the default) lane -1 is next to the
#: reference line on the driver's left; against it (its lanes have positive ids) left and right
#: are mirrored: lane 1 is next to the reference line on the driver's left, lane 2 right of it.
DRIVING_ALONG = "along_reference_line"
DRIVING_AGAINST = "against_reference_line"
DRIVING = (DRIVING_ALONG, DRIVING_AGAINST)


@dataclass(frozen=True, slots=True)
class Road:
    lanes: tuple[int, ...] | None  # None: the lanes the vehicles use
    lane_ends: tuple[LaneEnd, ...] = ()
    against_reference_line: bool = False  # `driving`: the ego car drives against the reference line


@dataclass(frozen=True, slots=True)
class Ego:
    id: str
    type: str
    position: tuple[float, float, float]
    orientation: tuple[float, float, float]
    velocities: tuple[float, float, float]
    indicator_left: bool
    indicator_right: bool
    acceleration: float
    current_speed_limit: float
    current_lane: int
    dimension: tuple[float, float, float]
    # (name, (x, y, z)) of each mirror in the ego frame, by name: interior, left, right
    mirrors: tuple[tuple[str, tuple[float, float, float]], ...] = DEFAULT_MIRRORS


@dataclass(frozen=True, slots=True)
class Automation:
    takeover_request: bool
    time_until_odd_boundary: float
    criticality_level: int
    takeover_reason: str
    ego_automation_state: bool


@dataclass(frozen=True, slots=True)
class Vehicle:
    id: str
    type: str
    position: tuple[float, float, float]
    orientation: tuple[float, float, float]
    velocities: tuple[float, float, float]
    acceleration: tuple[float, float, float]
    dimension: tuple[float, float, float]
    lane: int
    fixation_probability: float | None  # None: no eye-tracking data for it
    fixation_time: float | None


@dataclass(frozen=True, slots=True)
class Gaze:
    origin: tuple[float, float, float]
    direction: tuple[float, float, float]


@dataclass(frozen=True, slots=True)
class Frame:
    index: int
    t: float
    ego: Ego
    automation: Automation
    vehicles: tuple[Vehicle, ...]
    audio_signal: bool | None = None  # None: the input has no audio channel
    gaze: Gaze | None = None
    gaze_window: Any = None           # situ.gaze.GazeWindow: the gaze stream since the previous frame


# ---------------------------------------------------------------------------
# Validation helpers: each takes the value, the dotted field path, and a
# context that raises FrameError.

class _Checker:
    def __init__(self, source: str, frame: int | None, on_unknown=None):
        self.source = source
        self.frame = frame
        self.on_unknown = on_unknown

    def fail(self, field: str, problem: str):
        raise FrameError(self.source, self.frame, field, problem)

    def obj(self, value: Any, field: str, required: set[str], optional: set[str] = frozenset()) -> dict:
        if not isinstance(value, dict):
            self.fail(field, f"expected an object, got {_kind(value)}")
        missing = sorted(required - value.keys())
        if missing:
            self.fail(_join(field, missing[0]), "missing")
        if self.on_unknown is not None:
            known = sorted(required | optional)
            for key in sorted(value.keys() - required - optional, key=str):
                close = difflib.get_close_matches(str(key), known, n=1, cutoff=0.75)
                self.on_unknown(UnknownField(self.source, self.frame, _join(field, str(key)),
                                             close[0] if close else None))
        return value

    def number(self, value: Any, field: str, *, limit: str | None = None) -> float:
        """A finite number; with `limit`, also inside LIMITS[limit]."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(field, f"expected a number, got {_kind(value)}")
        if isinstance(value, int) and abs(value) > 2 ** 53:   # float() would round it (or overflow)
            self.fail(field, f"{_number_text(value)} is outside the supported range "
                             f"{LIMITS[limit].text() if limit else '[-2^53, 2^53]'}")
        if not math.isfinite(value):
            self.fail(field, f"expected a finite number, got {value}")
        if limit is not None and value not in LIMITS[limit]:
            self.fail(field, f"{_number_text(value)} is outside the supported range {LIMITS[limit].text()}")
        return float(value)

    def integer(self, value: Any, field: str, *, limit: str | None = None) -> int:
        number = self.number(value, field, limit=limit)
        if number != int(number):
            self.fail(field, f"expected an integer, got {value}")
        return int(number)

    def lane(self, value: Any, field: str, lanes: frozenset[int] | None) -> int:
        lane = self.integer(value, field, limit="lane")
        if lane == 0:
            self.fail(field, "0 is the reference line, not a lane")
        if lanes is not None and lane not in lanes:
            self.fail(field, f"unknown lane {lane} (the road has {sorted(lanes)})")
        return lane

    def boolean(self, value: Any, field: str) -> bool:
        if not isinstance(value, bool):
            self.fail(field, f"expected true or false, got {_kind(value)}")
        return value

    def string(self, value: Any, field: str) -> str:
        if not isinstance(value, str):
            self.fail(field, f"expected a string, got {_kind(value)}")
        if value == "":
            self.fail(field, "must not be empty")
        if "\x00" in value:   # clingo strings end at NUL: "a\x00b" would become "a"
            self.fail(field, "must not contain NUL characters")
        return value

    def vector(self, value: Any, field: str, *, limit: str | None = None) -> tuple[float, float, float]:
        if not isinstance(value, (list, tuple)) or len(value) != 3:
            self.fail(field, f"expected a list of 3 numbers, got {_kind(value)}")
        return tuple(self.number(v, f"{field}[{i}]", limit=limit) for i, v in enumerate(value))


def _join(field: str, key: str) -> str:
    return f"{field}.{key}" if field else key


def _kind(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return f"the number {value}"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    if isinstance(value, dict):
        return "an object"
    return type(value).__name__


# ---------------------------------------------------------------------------

def is_road_record(record: Any) -> bool:
    return isinstance(record, dict) and "road" in record


def is_assessment_record(record: Any) -> bool:
    """An output line (`situ run`'s assessment of a frame), not an input record."""
    return isinstance(record, dict) and "frame" in record and "awareness" in record


def is_frame_record(record: Any) -> bool:
    """An input frame (it has the ego car and the automation), valid or not."""
    return isinstance(record, dict) and "ego" in record and "automation" in record


class UnreadableRecord(dict):
    """Stands in a stream of records for a line that could not be read (not JSON, not an object).

    Fed to an Assessor, it takes the frame number that line would have had and raises its FrameError,
    so a run that skips bad frames numbers the frames after it as the input does."""

    __slots__ = ("error",)

    def __init__(self, error: FrameError):
        super().__init__()
        self.error = error

    def __reduce__(self):   # picklable, for the isolated assessor's child process
        return (UnreadableRecord, (self.error,))


class SkippedRecord(dict):
    """Stands in a stream of records for a bad line that is no frame (a bad gaze sample, a gaze
    stream that stopped: situ.gaze). Fed to an Assessor, it raises its FrameError without taking a
    frame number, so skipping it loses nothing else."""

    __slots__ = ("error",)

    def __init__(self, error: FrameError):
        super().__init__()
        self.error = error

    def __reduce__(self):   # picklable, for the isolated assessor's child process
        return (SkippedRecord, (self.error,))


def parse_road(record: dict, *, source: str = "<input>", on_unknown=unknown_on_stderr) -> Road:
    """Validate the road line and return it typed. Raises FrameError; keys the format does not
    name go to on_unknown (None: ignored silently)."""
    check = _Checker(source, None, on_unknown)
    check.obj(record, "", {"road"})
    if isinstance(record["road"], dict) and "map" in record["road"]:
        # Frames in map coordinates are projected at the source (situ.sources.maps), which replaces
        # this line by the road line of the ego car's route: a map line that gets here was not.
        check.fail("road.map", "parse_road and the Assessor take road-aligned records only: input in map "
                               "coordinates is not supported yet here; read the recording with "
                               "situ.sources.read_records (as `situ run` does), which projects it onto the "
                               "map's lanes (docs/FORMATS.md)")
    road = check.obj(record["road"], "road", set(), {"lanes", "lane_ends", "driving"})
    driving = road.get("driving", DRIVING_ALONG)
    if not isinstance(driving, str) or driving not in DRIVING:
        got = repr(driving) if isinstance(driving, str) else _kind(driving)
        check.fail("road.driving", f"expected \"{DRIVING_ALONG}\" or \"{DRIVING_AGAINST}\", got {got}")
    lanes = None
    if "lanes" in road:
        raw = road["lanes"]
        if not isinstance(raw, list) or not raw:
            check.fail("road.lanes", "expected a non-empty list of lane ids")
        lanes = tuple(check.lane(v, f"road.lanes[{i}]", None) for i, v in enumerate(raw))
        if len(set(lanes)) != len(lanes):
            check.fail("road.lanes", "duplicate lane id")
    known = frozenset(lanes) if lanes is not None else None
    ends = []
    raw_ends = road.get("lane_ends", [])
    if not isinstance(raw_ends, list):
        check.fail("road.lane_ends", f"expected a list, got {_kind(raw_ends)}")
    for i, end in enumerate(raw_ends):
        field = f"road.lane_ends[{i}]"
        check.obj(end, field, {"lane", "x"})
        ends.append(LaneEnd(check.lane(end["lane"], f"{field}.lane", known),
                            check.number(end["x"], f"{field}.x", limit="position")))
    return Road(lanes=lanes, lane_ends=tuple(ends), against_reference_line=driving == DRIVING_AGAINST)


EGO_FIELDS = {"ID", "type", "position", "orientation", "velocities", "indicator_left",
              "indicator_right", "acceleration", "current_speed_limit", "current_lane"}
AUTOMATION_FIELDS = {"takeover_request", "time_until_odd_boundary", "criticality_level",
                     "takeover_reason", "ego_automation_state"}
VEHICLE_FIELDS = {"ID", "type", "position", "orientation", "velocities", "acceleration",
                  "dimension", "lane"}
VEHICLE_OPTIONAL = {"fixation_probability", "fixation_time"}
FRAME_FIELDS = {"t", "ego", "automation", "vehicles"}
FRAME_OPTIONAL = {"audio_signal", "gaze"}


def parse_frame(record: dict, *, source: str = "<input>", index: int = 0,
                road: Road | None = None, previous_t: float | None = None,
                on_unknown=unknown_on_stderr, max_vehicles: int | None = None) -> Frame:
    """Validate one frame record and return it typed. Raises FrameError; keys the format does not
    name go to on_unknown (None: ignored silently). ``max_vehicles``: the most vehicles the frame
    may list (situ.config.MAX_VEHICLES by default; checked before any vehicle is looked at)."""
    if isinstance(record, UnreadableRecord):
        err = record.error
        raise FrameError(err.source, index, err.field, err.problem)
    check = _Checker(source, index, on_unknown)
    if is_assessment_record(record) and not is_frame_record(record):
        check.fail("", "this line is an assessment (the output of `situ run` or `situ simulate`), "
                       "not an input frame")
    check.obj(record, "", FRAME_FIELDS, FRAME_OPTIONAL)
    lanes = frozenset(road.lanes) if road is not None and road.lanes is not None else None

    t = check.number(record["t"], "t", limit="t")
    if previous_t is not None and t <= previous_t:
        check.fail("t", f"timestamps must increase: {t} after {previous_t}")

    e = check.obj(record["ego"], "ego", EGO_FIELDS, {"dimension", "mirrors"})
    ego = Ego(
        id=check.string(e["ID"], "ego.ID"),
        type=check.string(e["type"], "ego.type"),
        position=check.vector(e["position"], "ego.position", limit="position"),
        orientation=check.vector(e["orientation"], "ego.orientation"),
        velocities=check.vector(e["velocities"], "ego.velocities", limit="velocity"),
        indicator_left=check.boolean(e["indicator_left"], "ego.indicator_left"),
        indicator_right=check.boolean(e["indicator_right"], "ego.indicator_right"),
        acceleration=check.number(e["acceleration"], "ego.acceleration", limit="acceleration"),
        current_speed_limit=check.number(e["current_speed_limit"], "ego.current_speed_limit",
                                          limit="speed_limit"),
        current_lane=check.lane(e["current_lane"], "ego.current_lane", lanes),
        dimension=(check.vector(e["dimension"], "ego.dimension", limit="dimension")
                   if "dimension" in e else DEFAULT_EGO_DIMENSION),
        mirrors=_mirrors(check, e["mirrors"]) if "mirrors" in e else DEFAULT_MIRRORS,
    )

    a = check.obj(record["automation"], "automation", AUTOMATION_FIELDS)
    automation = Automation(
        takeover_request=check.boolean(a["takeover_request"], "automation.takeover_request"),
        time_until_odd_boundary=check.number(a["time_until_odd_boundary"], "automation.time_until_odd_boundary",
                                             limit="time_until_odd_boundary"),
        criticality_level=check.integer(a["criticality_level"], "automation.criticality_level",
                                        limit="criticality_level"),
        takeover_reason=_reason(check, a["takeover_reason"]),
        ego_automation_state=check.boolean(a["ego_automation_state"], "automation.ego_automation_state"),
    )

    raw_vehicles = record["vehicles"]
    if not isinstance(raw_vehicles, list):
        check.fail("vehicles", f"expected a list, got {_kind(raw_vehicles)}")
    if max_vehicles is None:
        from .config import MAX_VEHICLES as max_vehicles
    if len(raw_vehicles) > max_vehicles:
        check.fail("vehicles", f"{len(raw_vehicles)} vehicles, more than the limit of {max_vehicles} per frame "
                               "(a car's sensors see far fewer; raise it with --max-vehicles)")
    vehicles = []
    seen: set[str] = set()
    for i, v in enumerate(raw_vehicles):
        field = f"vehicles[{i}]"
        check.obj(v, field, VEHICLE_FIELDS, VEHICLE_OPTIONAL)
        vid = check.string(v["ID"], f"{field}.ID")
        if vid == ego.id:
            check.fail(f"{field}.ID", f"the ego vehicle {vid!r} is listed as traffic")
        if vid in seen:
            check.fail(f"{field}.ID", f"duplicate vehicle id {vid!r}")
        seen.add(vid)
        probability = v.get("fixation_probability")
        duration = v.get("fixation_time")
        if probability is not None:
            probability = check.number(probability, f"{field}.fixation_probability", limit="fixation_probability")
        if duration is not None:
            duration = check.number(duration, f"{field}.fixation_time", limit="fixation_time")
        vehicles.append(Vehicle(
            id=vid,
            type=check.string(v["type"], f"{field}.type"),
            position=check.vector(v["position"], f"{field}.position", limit="position"),
            orientation=check.vector(v["orientation"], f"{field}.orientation"),
            velocities=check.vector(v["velocities"], f"{field}.velocities", limit="velocity"),
            acceleration=check.vector(v["acceleration"], f"{field}.acceleration", limit="acceleration"),
            dimension=check.vector(v["dimension"], f"{field}.dimension", limit="dimension"),
            lane=check.lane(v["lane"], f"{field}.lane", lanes),
            fixation_probability=probability,
            fixation_time=duration,
        ))

    audio = record.get("audio_signal")
    if audio is not None:
        audio = check.boolean(audio, "audio_signal")
    gaze = None
    if record.get("gaze") is not None:
        g = check.obj(record["gaze"], "gaze", {"origin", "direction"})
        direction = check.vector(g["direction"], "gaze.direction", limit="gaze_direction")
        if not any(direction):
            check.fail("gaze.direction", "must not be the zero vector")
        gaze = Gaze(origin=check.vector(g["origin"], "gaze.origin", limit="position"), direction=direction)

    return Frame(index=index, t=t, ego=ego, automation=automation, vehicles=tuple(vehicles),
                 audio_signal=audio, gaze=gaze, gaze_window=getattr(record, "window", None))


def _mirrors(check: _Checker, value: Any) -> tuple[tuple[str, tuple[float, float, float]], ...]:
    """ego.mirrors: an object naming some of interior, left, right, each [x, y, z] in the ego frame
    (metres); a mirror it does not name stays at its default."""
    if not isinstance(value, dict):
        check.fail("ego.mirrors", f"expected an object naming {', '.join(MIRROR_NAMES)}, got {_kind(value)}")
    for key in value:
        if key not in MIRROR_NAMES:
            close = difflib.get_close_matches(str(key), MIRROR_NAMES, n=1, cutoff=0.6)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            check.fail(f"ego.mirrors.{key}", f"unknown mirror: expected one of {', '.join(MIRROR_NAMES)}{hint}")
    return tuple((name, check.vector(value[name], f"ego.mirrors.{name}", limit="mirror") if name in value else default)
                 for name, default in DEFAULT_MIRRORS)


def _reason(check: _Checker, value: Any) -> str:
    # A take-over reason may be empty or null when there is no request.
    if value is None or value == "":
        return ""
    return check.string(value, "automation.takeover_reason")
