"""Frame -> facts: the typed input vocabulary of kb/inputs.lp.

The clorm predicates below are the typed schema of every input fact (used by
`frame_factbase` for inspection, export and tests). The per-frame hot path
builds the same atoms as clingo symbols directly (clorm's per-instance cost is
several microseconds), with string symbols cached: input strings only ever
become clingo.String symbols, never program text.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import clingo
from clorm import ConstantField, FactBase, IntegerField, Predicate, RawField, StringField, SymbolPredicateUnifier

from .frame import Frame, Road
from .units import cm, ms, ms_down, ppm

# ---------------------------------------------------------------------------
# The typed schema (clorm).


class Now(Predicate, name="now"):
    t = IntegerField


class Step(Predicate, name="step"):
    p = IntegerField
    t = IntegerField


class Clock(Predicate, name="clock"):
    t = IntegerField
    ms = IntegerField


class Lane(Predicate, name="lane"):
    lane = IntegerField


class LaneEndFact(Predicate, name="lane_end"):
    lane = IntegerField
    station = IntegerField


class AgainstReferenceLine(Predicate, name="against_reference_line"):
    """The ego car drives against the reference line of its road (the road line's `driving`)."""


class EgoFact(Predicate, name="ego"):
    id = StringField


class Entity(Predicate, name="entity"):
    id = StringField
    type = StringField


class Dimension(Predicate, name="dimension"):
    id = StringField
    length = IntegerField
    width = IntegerField


class Sensed(Predicate, name="sensed"):
    id = StringField
    lane = IntegerField
    x = IntegerField
    y = IntegerField
    v = IntegerField
    t = IntegerField


class Predicted(Predicate, name="predicted"):
    id = StringField
    lane = IntegerField
    x = IntegerField
    y = IntegerField
    v = IntegerField
    t = IntegerField


class RowNext(Predicate, name="row_next"):
    lane = IntegerField
    r1 = RawField
    r2 = RawField
    t = IntegerField


class RowFirst(Predicate, name="row_first"):
    lane = IntegerField
    r = RawField
    t = IntegerField


class Fixation(Predicate, name="fixation"):
    id = StringField
    probability = IntegerField    # ppm, rounded up
    t = IntegerField


class FixationTime(Predicate, name="fixation_time"):
    id = StringField
    duration = IntegerField       # ms, rounded down
    t = IntegerField


class GazeSegment(Predicate, name="gaze_segment"):
    number = IntegerField
    kind = ConstantField          # fixation or pursuit
    duration = IntegerField       # ms, rounded down
    t = IntegerField


class GazeAngle(Predicate, name="gaze_angle"):
    number = IntegerField
    id = StringField
    angle = IntegerField          # millidegrees, rounded up
    t = IntegerField


class GazeStreamFact(Predicate, name="gaze_stream"):
    t = IntegerField


class GazeMirrorAngle(Predicate, name="gaze_mirror_angle"):
    number = IntegerField
    mirror = ConstantField        # interior, left or right
    angle = IntegerField          # millidegrees, rounded up
    t = IntegerField


class GazeYaw(Predicate, name="gaze_yaw"):
    number = IntegerField
    yaw = IntegerField            # millidegrees to the left in the ego frame, rounded toward 0
    t = IntegerField


class AutomationState(Predicate, name="automation_state"):
    value = ConstantField
    t = IntegerField


class TakeoverRequest(Predicate, name="takeover_request"):
    value = ConstantField
    t = IntegerField


class TimeUntilOddBoundary(Predicate, name="time_until_odd_boundary"):
    ms = IntegerField
    t = IntegerField


class CriticalityLevel(Predicate, name="criticality_level"):
    level = IntegerField
    t = IntegerField


class TakeoverReason(Predicate, name="takeover_reason"):
    reason = StringField
    t = IntegerField


class Audio(Predicate, name="audio"):
    value = ConstantField
    t = IntegerField


class Indicator(Predicate, name="indicator"):
    side = ConstantField
    value = ConstantField
    t = IntegerField


class SpeedLimit(Predicate, name="speed_limit"):
    kmh = IntegerField
    t = IntegerField


class Was(Predicate, name="was"):
    view = ConstantField
    fluent = RawField
    value = RawField
    t = IntegerField


INPUT_PREDICATES = [Now, Step, Clock, Lane, LaneEndFact, AgainstReferenceLine, EgoFact, Entity, Dimension,
                    Sensed, Predicted, RowNext, RowFirst, Fixation, FixationTime, GazeSegment, GazeAngle,
                    GazeStreamFact, GazeMirrorAngle, GazeYaw, AutomationState, TakeoverRequest,
                    TimeUntilOddBoundary, CriticalityLevel, TakeoverReason, Audio, Indicator,
                    SpeedLimit, Was]
_UNIFIER = SymbolPredicateUnifier(predicates=INPUT_PREDICATES)


def to_factbase(symbols: Iterable[clingo.Symbol]) -> FactBase:
    """The facts as typed clorm objects (raises if any does not match the schema)."""
    return FactBase(_UNIFIER.unify(symbols=list(symbols), raise_on_empty=False))


# ---------------------------------------------------------------------------
# The hot path.

Function = clingo.Function
Number = clingo.Number
TRUE = Function("true")
FALSE = Function("false")
SENSED = Function("sensed")
PREDICTED = Function("predicted")
LEFT = Function("left")
RIGHT = Function("right")


class Symbols:
    """Caches the clingo symbols of strings and small integers across frames."""

    def __init__(self):
        self._strings: dict[str, clingo.Symbol] = {}
        self._numbers: dict[int, clingo.Symbol] = {}
        self._rows: dict[tuple[str, bool], clingo.Symbol] = {}

    def string(self, text: str) -> clingo.Symbol:
        symbol = self._strings.get(text)
        if symbol is None:
            if len(self._strings) > 100_000:  # a long drive meets many ids
                self._strings.clear()
                self._rows.clear()
            symbol = self._strings[text] = clingo.String(text)
        return symbol

    def number(self, value: int) -> clingo.Symbol:
        if -64 <= value <= 4096:
            symbol = self._numbers.get(value)
            if symbol is None:
                symbol = self._numbers[value] = Number(value)
            return symbol
        return Number(value)

    def row(self, entity: str, predicted: bool) -> clingo.Symbol:
        key = (entity, predicted)
        symbol = self._rows.get(key)
        if symbol is None:
            symbol = self._rows[key] = Function("r", [self.string(entity), PREDICTED if predicted else SENSED])
        return symbol


def boolean(value: bool) -> clingo.Symbol:
    return TRUE if value else FALSE


@dataclass(slots=True)
class MemoryRow:
    """An entity in the driver's memory, predicted to the current frame."""
    id: str
    type: str
    lane: int          # the lane the driver believes it is on
    x: float           # metres, centre station
    y: float
    vx: float          # m/s along the road
    length: float
    width: float


class Facts(list):
    """A frame's input facts (clingo symbols), and the predicates they hold (`signatures`, each
    (name, arity)): the reasoner leaves out of the frame's program the statements that need an
    input predicate the frame has no fact of (stages.Inputs)."""

    __slots__ = ("signatures",)

    def __init__(self):
        super().__init__()
        self.signatures: set[tuple[str, int]] = set()

    def put(self, name: str, arguments: list) -> None:
        self.append(Function(name, arguments))
        self.signatures.add((name, len(arguments)))


def frame_symbols(frame: Frame, road: Road | None, t: int, previous: int | None,
                  memory: Sequence[MemoryRow], fixations: dict[str, tuple[float, float | None]],
                  carried: Sequence[Sequence[clingo.Symbol]], cache: Symbols,
                  previous_t: float | None = None) -> "Facts":
    """All input facts of one frame. `fixations` maps vehicle id -> (probability, ms or None);
    `carried` are the (view, fluent, value) of the holds_at/4 atoms of the previous frame's model;
    `previous_t` is the previous frame's time (s)."""
    S = cache.string
    N = cache.number
    T = N(t)
    out = Facts()
    put = out.put
    put("now", [T])
    put("clock", [T, Number(ms(frame.t))])
    if previous is not None:
        put("step", [N(previous), T])
        if previous_t is not None:
            put("clock", [N(previous), Number(ms(previous_t))])
        # holds_at(W,F,V,P) of the previous solve -> was(W,F,V,T)
        for w, f, v in carried:
            put("was", [w, f, v, T])

    ego = frame.ego
    lanes = set(road.lanes) if road is not None and road.lanes is not None else None
    used = {ego.current_lane}
    rows: dict[int, list[tuple[int, int, str, clingo.Symbol]]] = {}

    def add_entity(eid, etype, length, width):
        sid = S(eid)
        put("entity", [sid, S(etype)])
        put("dimension", [sid, N(cm(length)), N(cm(width))])
        return sid

    sid = add_entity(ego.id, ego.type, ego.dimension[0], ego.dimension[1])
    put("ego", [sid])
    x = cm(ego.position[0])
    put("sensed", [sid, N(ego.current_lane), Number(x), N(cm(ego.position[1])), N(cm(ego.velocities[0])), T])
    rows.setdefault(ego.current_lane, []).append((x, 0, ego.id, cache.row(ego.id, False)))

    for v in frame.vehicles:
        sid = add_entity(v.id, v.type, v.dimension[0], v.dimension[1])
        x = cm(v.position[0])
        put("sensed", [sid, N(v.lane), Number(x), N(cm(v.position[1])), N(cm(v.velocities[0])), T])
        rows.setdefault(v.lane, []).append((x, 0, v.id, cache.row(v.id, False)))
        used.add(v.lane)
        fix = fixations.get(v.id)
        if fix is not None:
            put("fixation", [sid, Number(ppm(fix[0])), T])
            if fix[1] is not None:
                put("fixation_time", [sid, Number(ms_down(fix[1])), T])

    window = frame.gaze_window
    if window is not None:   # a gaze stream's fixations and pursuits since the previous frame (situ.gaze)
        for number, (kind, duration) in enumerate(window.segments, 1):
            put("gaze_segment", [N(number), Function(kind), Number(duration), T])
        put("gaze_stream", [T])
        for number, vid, mdeg in window.angles:
            put("gaze_angle", [N(number), S(vid), Number(mdeg), T])
        for number, name, mdeg in window.mirrors:
            put("gaze_mirror_angle", [N(number), Function(name), Number(mdeg), T])
        for number, mdeg in window.yaws:
            put("gaze_yaw", [N(number), Number(mdeg), T])

    present = {v.id for v in frame.vehicles}
    for m in memory:
        sid = S(m.id)
        if m.id not in present:
            put("entity", [sid, S(m.type)])
            put("dimension", [sid, N(cm(m.length)), N(cm(m.width))])
        x = cm(m.x)
        put("predicted", [sid, N(m.lane), Number(x), N(cm(m.y)), N(cm(m.vx)), T])
        rows.setdefault(m.lane, []).append((x, 1, m.id, cache.row(m.id, True)))
        used.add(m.lane)

    if lanes is None and road is not None:   # a lane that ends is a lane, used or not
        used.update(end.lane for end in road.lane_ends)
    for lane in sorted(lanes if lanes is not None else used):
        put("lane", [N(lane)])
    if road is not None:
        for end in road.lane_ends:
            put("lane_end", [N(end.lane), Number(cm(end.x))])
        if road.against_reference_line:   # the KB orders the lanes mirrored (domain/lanes.lp)
            put("against_reference_line", [])

    # The candidate rows of each lane in station order (ties: sensed first, then by id).
    for lane, lane_rows in rows.items():
        lane_rows.sort(key=lambda r: (r[0], r[1], r[2]))
        L = N(lane)
        put("row_first", [L, lane_rows[0][3], T])
        for (_, _, _, a), (_, _, _, b) in zip(lane_rows, lane_rows[1:]):
            put("row_next", [L, a, b, T])

    a = frame.automation
    put("automation_state", [boolean(a.ego_automation_state), T])
    put("takeover_request", [boolean(a.takeover_request), T])
    put("time_until_odd_boundary", [Number(ms(a.time_until_odd_boundary)), T])
    put("criticality_level", [N(a.criticality_level), T])
    if a.takeover_reason:
        put("takeover_reason", [S(a.takeover_reason), T])
    # Without an audio channel in the input the chime is unknown: no audio/2 (the KB decides).
    if frame.audio_signal is not None:
        put("audio", [boolean(frame.audio_signal), T])
    put("indicator", [LEFT, boolean(ego.indicator_left), T])
    put("indicator", [RIGHT, boolean(ego.indicator_right), T])
    put("speed_limit", [N(int(round(ego.current_speed_limit))), T])
    return out
