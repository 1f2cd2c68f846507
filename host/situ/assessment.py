"""The assessment of one frame (docs/FORMATS.md, "Output: an assessment per frame") as typed objects,
drained from a model."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, replace
from typing import Any

import clingo

from .reasoner import Model
from .terms import id_text
from .units import metres, score

SymbolType = clingo.SymbolType

# The host knows no kind, level, fluent or event of the KB: every term is decoded generically
# (text/value below), so what a rule adds reaches the output. Reading a symbol's name costs a few
# microseconds through clingo's Python API, a dictionary lookup by symbol a fraction of that:
# term texts are cached (they recur frame after frame).
_TEXTS: dict[clingo.Symbol, str] = {}
TRUE = clingo.Function("true")
FALSE = clingo.Function("false")


def text(symbol: clingo.Symbol) -> str:
    """A term as the output format (docs/FORMATS.md) writes it: a string alone bare (a vehicle id as
    it is), a string inside a term bare when it is a plain word and a JSON string otherwise (so the
    text reads back, situ.terms.parse), e.g. gap(v1,v3), change_lane(-2,-1,gap("v2,v3",v4))."""
    cached = _TEXTS.get(symbol)
    if cached is None:
        if len(_TEXTS) > 50_000:
            _TEXTS.clear()
        cached = _TEXTS[symbol] = _text(symbol)
    return cached


def _text(symbol: clingo.Symbol, inner: bool = False) -> str:
    kind = symbol.type
    if kind == SymbolType.String:
        return id_text(symbol.string) if inner else symbol.string
    if kind == SymbolType.Number:
        return str(symbol.number)
    if kind == SymbolType.Function:
        name, arguments = symbol.name, symbol.arguments
        if not arguments:
            return name
        args = ",".join(_text(a, True) for a in arguments)
        return f"{name}({args})" if name else f"({args})"
    return str(symbol)


# Units of the values the KB tags (tasks/explain.lp): the tag and the factor to SI.
UNITS = {"ms": 1 / 1000, "cm": 1 / 100, "cms": 1 / 100}


def si_value(symbol: clingo.Symbol) -> Any:
    """A detail value: ms(N), cm(N), cms(N) to seconds, metres, m/s; anything else as value()."""
    if symbol.type == SymbolType.Function and len(symbol.arguments) == 1 and symbol.name in UNITS:
        (n,) = symbol.arguments
        if n.type == SymbolType.Number:
            return round(n.number * UNITS[symbol.name], 6)
    return value(symbol)


def value(symbol: clingo.Symbol) -> Any:
    """A term as a JSON value: true/false as booleans, numbers as numbers, other terms as text."""
    if symbol == TRUE:
        return True
    if symbol == FALSE:
        return False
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
    ego_lane_change: dict | None = None    # the ego's change_lane event in this frame, structured

    def to_dict(self) -> dict:
        # Gap, Relation and Position hold scalars only: their fields as they are, in order (what
        # asdict gives, without its deep copy: a third of the JSON's cost at 200 vehicles)
        return {
            "entities": self.entities,
            "gaps": [dict(vars(g)) for g in self.gaps],
            "relations": [dict(vars(r)) for r in self.relations],
            "fluents": self.fluents,
            "events": self.events,
            "lane_changes": [c.to_dict() for c in self.lane_changes],
            "positions": [dict(vars(p)) for p in self.positions],
            "ego_lane_change": self.ego_lane_change,
        }


@dataclass(frozen=True)
class Divergence:
    kind: str
    element: str
    priority: int
    because: list[dict] = field(default_factory=list)   # the KB's causes (tasks/explain.lp), in SI units
    message: str | None = None                          # rendered from the message templates


@dataclass
class Awareness:
    """The comparison: the scores of every level the KB defines (score/3: l1, l2, l3, ...; None
    where a level does not apply, e.g. l3 without a lane-change task), the divergences, the
    attention target, and per vehicle what the driver makes of it. In the JSON each level is a
    key of `awareness` and `levels` names them."""
    scores: dict[str, float] = field(default_factory=dict)
    divergences: list[Divergence] = field(default_factory=list)
    attention_target: str | None = None
    fixated: list[str] = field(default_factory=list)
    relevant: list[str] = field(default_factory=list)
    vehicle_status: dict[str, str] = field(default_factory=dict)
    # where the driver looked since the previous frame (gaze_target/2): vehicle ids, "road",
    # "mirror(left)", "mirror(right)", "mirror(interior)", "shoulder(left)", "shoulder(right)"
    gaze_targets: list[str] = field(default_factory=list)

    # The paper's three levels, for the host API (None when the KB gives no such score).
    @property
    def l1(self) -> float | None:
        return self.scores.get("l1")

    @property
    def l2(self) -> float | None:
        return self.scores.get("l2")

    @property
    def l3(self) -> float | None:
        return self.scores.get("l3")

    def to_dict(self) -> dict:
        return {**self.scores, "levels": list(self.scores),
                "divergences": [asdict(d) for d in self.divergences],
                "attention_target": self.attention_target, "fixated": self.fixated,
                "relevant": self.relevant, "vehicle_status": self.vehicle_status,
                "gaze_targets": self.gaze_targets}


@dataclass
class Assessment:
    frame: int
    t: float
    world: View
    driver: View
    awareness: Awareness
    stale: bool = False        # True: the previous assessment, carried because this frame was late
    late: bool = False
    # The KB's SAGAT queries (sagat/5): {"query", "level", "truth" (world), "predicted" (driver)};
    # None (no `sagat` key in the output) when they were not asked for (Config.sagat)
    sagat: list[dict] | None = None

    def to_dict(self) -> dict:
        out = {"frame": self.frame, "t": self.t, "world": self.world.to_dict(),
               "driver": self.driver.to_dict(), "awareness": self.awareness.to_dict()}
        if self.sagat is not None:
            out["sagat"] = self.sagat
        if self.stale or self.late:
            out["stale"] = self.stale
            out["late"] = self.late
        return out

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), ensure_ascii=False, separators=(",", ":"), allow_nan=False)


# ---------------------------------------------------------------------------
# Draining a model.

# The contract's names of the arguments of each location kind (docs/FORMATS.md); a kind that a
# rule of the KB adds keeps its arguments as a list.
LOCATION_FIELDS = {"gap": ("rear", "front"), "behind": ("rear",), "ahead": ("front",), "empty": ("lane",)}


def _location(loc: clingo.Symbol) -> dict:
    fields = LOCATION_FIELDS.get(loc.name)
    if fields is None or len(fields) != len(loc.arguments):
        return {"kind": text(loc) if not loc.arguments else loc.name, "args": [value(a) for a in loc.arguments]}
    return {"kind": loc.name, **{f: value(a) for f, a in zip(fields, loc.arguments)}}


def element_text(element: clingo.Symbol) -> str:
    """A divergence element as the output format (docs/FORMATS.md) writes it: a vehicle id (as it is),
    gap(v1,v3), change_lane(-2,-1,gap(v1,v3)); an id inside a gap or lane change that is not a plain
    word as a JSON string: gap("v2,v3",v4)."""
    return text(element)


def causes(model: Model) -> dict[tuple[clingo.Symbol, clingo.Symbol], list[dict]]:
    """(kind, element) -> its causes, each {"kind": cause, detail: value, ...}, sorted by cause; a
    detail with several values (e.g. both vehicles of a gap) is a sorted list."""
    found: dict[tuple[clingo.Symbol, clingo.Symbol], dict[clingo.Symbol, dict]] = {}
    for kind, element, cause in model.get("because"):
        found.setdefault((kind, element), {}).setdefault(cause, {})
    for kind, element, cause, key, val in model.get("detail"):
        entry = found.get((kind, element), {}).get(cause)
        if entry is not None:
            entry.setdefault(text(key), []).append(si_value(val))
    out = {}
    for k, by_cause in found.items():
        out[k] = [{"kind": text(cause),
                   **{key: vals[0] if len(vals) == 1 else sorted(vals, key=lambda v: (str(type(v)), v))
                      for key, vals in sorted(details.items())}}
                  for cause, details in sorted(by_cause.items())]
    return out


def drain(model: Model, frame: int, t: float, ego: str, dimensions: dict[str, tuple[float, float]],
          messages=None, sagat: bool = True) -> Assessment:
    """The assessment from a model's shown atoms (kb.HOST_SHOW), decoded by position: the view is
    the first argument of a scene atom; kinds, levels, fluents and events are decoded generically.
    With sagat False, the assessment has no SAGAT answers (`sagat` None: not asked for)."""
    views: dict[str, View] = {"world": View(), "driver": View()}

    def view_of(w: clingo.Symbol) -> View:
        name = text(w)
        view = views.get(name)
        if view is None:
            view = views[name] = View()
        return view

    frame_symbol = clingo.Number(frame)
    stations: dict[tuple[str, str], int] = {}
    for w, e, lane, x, y, v in model.get("at"):
        eid = e.string
        stations[(text(w), eid)] = x.number
        length, width = dimensions.get(eid, (0.0, 0.0))
        view = view_of(w)
        view.positions.append(Position(eid, lane.number, metres(x.number), metres(y.number),
                                       metres(v.number), length, width))
        if eid != ego:
            view.entities.append(eid)

    lanes: dict[tuple[str, clingo.Symbol], int] = {}
    for w, g, lane in model.get("gap_lane"):
        lanes[(text(w), g)] = lane.number
    for w, g, size in model.get("gap_size"):
        rear, front = g.arguments
        wn = text(w)
        view_of(w).gaps.append(Gap(lanes[(wn, g)], rear.string, front.string, metres(size.number)))

    rel: dict[tuple[str, str], dict] = {}
    for name in ("rel_long", "rel_lane", "rel_order"):
        key = name[4:]
        for w, e, r in model.get(name):
            entry = rel.setdefault((text(w), e.string), {"long": None, "lane": None, "order": None})
            entry[key] = r.number if key == "order" else text(r)
    for (w, eid), entry in rel.items():
        views[w].relations.append(Relation(eid, entry["long"], entry["lane"], entry["order"]))

    # a fluent whose values the KB declares with a unit (value_unit/3: ms, cm, cms) gets them in SI
    factors = {f.name: UNITS[u.name] for f, u in model.get("value_unit") if u.name in UNITS}
    for w, f, v in model.get("holds_at"):
        factor = factors.get(f.name) if f.type == SymbolType.Function else None
        shown = round(v.number * factor, 6) if factor is not None and v.type == SymbolType.Number else value(v)
        view_of(w).fluents.append({"fluent": text(f), "value": shown})
    for w, e in model.get("occurs_at"):
        view_of(w).events.append(text(e))
    for w, l1, l2, loc in model.get("ego_lane_change"):
        view_of(w).ego_lane_change = {"from": l1.number, "to": l2.number, "location": _location(loc)}
    fixated = sorted(e.string for (e,) in model.get("sense"))

    for w, c in model.get("possible"):
        _, l1, l2, loc = c.arguments
        target = model.assignment.get(clingo.Function("target", [w, c, frame_symbol]))
        view_of(w).lane_changes.append(LaneChange(
            l1.number, l2.number, _location(loc), None if target is None else metres(target)))

    # Highest priority first; equal priorities in clingo's term order of (kind, element), the
    # order in which the KB's attention_target/2 takes the first.
    found = sorted(model.get("divergence"), key=lambda d: (-d[2].number, d[0], d[1]))
    why = causes(model)
    divergences = []
    for kind, element, priority in found:
        because = why.get((kind, element), [])
        d = Divergence(text(kind), element_text(element), priority.number, because)
        if messages is not None:
            d = replace(d, message=messages.render(d.kind, d.element, because))
        divergences.append(d)
    # A score that is no number (the KB's `none`) does not apply in this frame: null.
    scores = dict(sorted((text(level), score(p.number if p.type == SymbolType.Number else None))
                         for level, p in model.get("score")))
    targets = [element_text(x) for (x,) in model.get("attention_target")]
    relevant = sorted(e.string for (e,) in model.get("relevant"))
    status = dict(sorted((e.string, text(s)) for e, s in model.get("vehicle_status")))
    gaze_targets = sorted(text(x) for (x,) in model.get("gaze_target"))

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
        scores=scores, divergences=divergences,
        attention_target=targets[0] if targets else None,
        fixated=fixated, relevant=relevant, vehicle_status=status, gaze_targets=gaze_targets,
    )
    # SAGAT queries: the world view's answer is the truth, the driver view's the prediction (a view
    # with several answers to one query gets them all, sorted, joined by "|").
    probes: dict[str, dict] = {}
    for query, level, w, answer in sorted(model.get("sagat")):
        entry = probes.setdefault(text(query), {"query": text(query), "level": value(level),
                                                "truth": None, "predicted": None})
        key = {"world": "truth", "driver": "predicted"}.get(text(w))
        if key is not None:
            entry[key] = text(answer) if entry[key] is None else f"{entry[key]}|{text(answer)}"
    return Assessment(frame, t, views["world"], views["driver"], awareness,
                      sagat=[probes[q] for q in sorted(probes)] if sagat else None)
