"""The assessment of one frame (CONTRACT.md output) as typed objects, drained from a model."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from typing import Any

import clingo

from .reasoner import Model
from .units import metres, score

SymbolType = clingo.SymbolType

# Reading a symbol's name costs a few microseconds through clingo's Python API, comparing two
# symbols a fraction of that: the constants of the output vocabulary are looked up by symbol.
CONSTANTS = {clingo.Function(n): n for n in (
    "world", "driver", "ahead", "behind", "overlapping", "same", "left", "right", "true", "false",
    "l1", "l2", "l3", "unperceived_vehicle", "forgotten_vehicle", "position_error", "wrong_lane",
    "phantom_gap", "impossible_lane_change", "missed_lane_change")}
_TEXTS: dict[clingo.Symbol, str] = {}   # fluents and events recur frame after frame


def text(symbol: clingo.Symbol) -> str:
    """A term as the contract writes it: strings bare, e.g. gap(v1,v3), change_lane(-2,-1,gap(v1,v3))."""
    cached = _TEXTS.get(symbol)
    if cached is None:
        if len(_TEXTS) > 50_000:
            _TEXTS.clear()
        cached = _TEXTS[symbol] = _text(symbol)
    return cached


def _text(symbol: clingo.Symbol) -> str:
    kind = symbol.type
    if kind == SymbolType.String:
        return symbol.string
    if kind == SymbolType.Number:
        return str(symbol.number)
    if kind == SymbolType.Function:
        name, arguments = symbol.name, symbol.arguments
        if not arguments:
            return name
        args = ",".join(_text(a) for a in arguments)
        return f"{name}({args})" if name else f"({args})"
    return str(symbol)


def value(symbol: clingo.Symbol) -> Any:
    constant = CONSTANTS.get(symbol)
    if constant in ("true", "false"):
        return constant == "true"
    if symbol.type == SymbolType.Number:
        return symbol.number
    return text(symbol)


@dataclass(frozen=True)
class Gap:
    lane: int
    rear: str
    front: str
    size: float


@dataclass(frozen=True)
class Relation:
    id: str
    long: str
    lane: str | None
    order: int | None


@dataclass(frozen=True)
class LaneChange:
    from_lane: int
    to_lane: int
    location: dict
    target_position: float | None

    def to_dict(self) -> dict:
        return {"from": self.from_lane, "to": self.to_lane, "location": self.location,
                "target_position": self.target_position}


@dataclass(frozen=True)
class Position:
    id: str
    lane: int
    x: float
    y: float
    speed: float
    length: float
    width: float


@dataclass
class View:
    entities: list[str] = field(default_factory=list)
    gaps: list[Gap] = field(default_factory=list)
    relations: list[Relation] = field(default_factory=list)
    fluents: list[dict] = field(default_factory=list)
    events: list[str] = field(default_factory=list)
    lane_changes: list[LaneChange] = field(default_factory=list)
    positions: list[Position] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {
            "entities": self.entities,
            "gaps": [asdict(g) for g in self.gaps],
            "relations": [asdict(r) for r in self.relations],
            "fluents": self.fluents,
            "events": self.events,
            "lane_changes": [c.to_dict() for c in self.lane_changes],
            "positions": [asdict(p) for p in self.positions],
        }


@dataclass(frozen=True)
class Divergence:
    kind: str
    element: str
    priority: int


@dataclass
class Awareness:
    l1: float = 1.0
    l2: float = 1.0
    l3: float = 1.0
    divergences: list[Divergence] = field(default_factory=list)
    attention_target: str | None = None
    fixated: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"l1": self.l1, "l2": self.l2, "l3": self.l3,
                "divergences": [asdict(d) for d in self.divergences],
                "attention_target": self.attention_target, "fixated": self.fixated}


@dataclass
class Assessment:
    frame: int
    t: float
    world: View
    driver: View
    awareness: Awareness
    stale: bool = False        # True: the previous assessment, carried because this frame was late
    late: bool = False

    def to_dict(self) -> dict:
        out = {"frame": self.frame, "t": self.t, "world": self.world.to_dict(),
               "driver": self.driver.to_dict(), "awareness": self.awareness.to_dict()}
        if self.stale or self.late:
            out["stale"] = self.stale
            out["late"] = self.late
        return out

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), ensure_ascii=False, separators=(",", ":"), allow_nan=False)


# ---------------------------------------------------------------------------
# Draining a model.

def _location(loc: clingo.Symbol) -> dict:
    kind = loc.name
    args = loc.arguments
    if kind == "gap":
        return {"kind": "gap", "rear": text(args[0]), "front": text(args[1])}
    if kind == "behind":
        return {"kind": "behind", "rear": text(args[0])}
    if kind == "ahead":
        return {"kind": "ahead", "front": text(args[0])}
    return {"kind": "empty", "lane": args[0].number}


def element_text(element: clingo.Symbol) -> str:
    if element.type == SymbolType.String:
        return element.string
    if element.name == "change_lane":   # change_lane(ego,L1,L2,Loc) -> change_lane(L1,L2,Loc)
        _, l1, l2, loc = element.arguments
        return f"change_lane({text(l1)},{text(l2)},{text(loc)})"
    return text(element)


def drain(model: Model, frame: int, t: float, ego: str, dimensions: dict[str, tuple[float, float]]) -> Assessment:
    views = {"world": View(), "driver": View()}
    frame_symbol = clingo.Number(frame)
    stations: dict[tuple[str, str], int] = {}
    for w, e, lane, x, y, v in model.get("at"):
        eid = e.string
        wn = CONSTANTS[w]
        stations[(wn, eid)] = x.number
        length, width = dimensions.get(eid, (0.0, 0.0))
        view = views[wn]
        view.positions.append(Position(eid, lane.number, metres(x.number), metres(y.number),
                                       metres(v.number), length, width))
        if eid != ego:
            view.entities.append(eid)

    lanes: dict[tuple[str, clingo.Symbol], int] = {}
    for w, g, lane in model.get("gap_lane"):
        lanes[(CONSTANTS[w], g)] = lane.number
    for w, g, size in model.get("gap_size"):
        rear, front = g.arguments
        wn = CONSTANTS[w]
        views[wn].gaps.append(Gap(lanes[(wn, g)], rear.string, front.string, metres(size.number)))

    rel: dict[tuple[str, str], dict] = {}
    for name in ("rel_long", "rel_lane", "rel_order"):
        for w, e, r in model.get(name):
            entry = rel.setdefault((CONSTANTS[w], e.string), {"long": None, "lane": None, "order": None})
            key = name[4:]
            entry[key] = r.number if key == "order" else CONSTANTS[r]
    for (w, eid), entry in rel.items():
        views[w].relations.append(Relation(eid, entry["long"], entry["lane"], entry["order"]))

    for w, f, v in model.get("holds_at"):
        views[CONSTANTS[w]].fluents.append({"fluent": text(f), "value": value(v)})
    fixated = []
    for w, e in model.get("occurs_at"):
        event = text(e)
        views[CONSTANTS[w]].events.append(event)
        if CONSTANTS[w] == "driver" and event.startswith("sense("):
            fixated.append(e.arguments[0].string)

    for w, c in model.get("possible"):
        _, l1, l2, loc = c.arguments
        target = model.assignment.get(clingo.Function("target", [w, c, frame_symbol]))
        views[CONSTANTS[w]].lane_changes.append(LaneChange(
            l1.number, l2.number, _location(loc), None if target is None else metres(target)))

    divergences = [Divergence(CONSTANTS[kind], element_text(element), priority.number)
                   for kind, element, priority in model.get("divergence")]
    divergences.sort(key=lambda d: (-d.priority, d.kind, d.element))
    scores = {CONSTANTS[level]: score(permille.number) for level, permille in model.get("score")}

    for w, view in views.items():
        view.entities.sort()
        view.gaps.sort(key=lambda g: (g.lane, stations.get((w, g.rear), 0), g.rear, g.front))
        view.relations.sort(key=lambda r: r.id)
        view.fluents.sort(key=lambda f: f["fluent"])
        view.events.sort()
        view.lane_changes.sort(key=lambda c: (c.to_lane, c.target_position if c.target_position is not None else 0.0,
                                              json.dumps(c.location, sort_keys=True)))
        view.positions.sort(key=lambda p: p.id)

    awareness = Awareness(
        l1=scores.get("l1", 1.0), l2=scores.get("l2", 1.0), l3=scores.get("l3", 1.0),
        divergences=divergences,
        attention_target=divergences[0].element if divergences else None,
        fixated=sorted(fixated),
    )
    return Assessment(frame, t, views["world"], views["driver"], awareness)
