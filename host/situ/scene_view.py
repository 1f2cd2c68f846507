"""Reading one assessment dict (docs/FORMATS.md, plus `positions`, `fixated` and the KB's
`vehicle_status`) for pictures.

Shared by the HTML report and the MCAP sink, so both colour a vehicle the same way. The status of
each vehicle is the KB's (kb/tasks/awareness.lp, vehicle_status/3), read from the assessment:

- ``known``  (green):  relevant, believed on the right lane at about the right place;
- ``wrong``  (orange): relevant, believed, but with a position error or on the wrong lane;
- ``missed`` (red):    relevant, not in the driver's picture (never perceived, or forgotten);
- ``not_relevant`` (grey): not task-relevant.

A status a rule of the KB adds gets a colour of its own from a fallback palette.
"""

from __future__ import annotations

from statistics import median

from . import terms

STATUS_COLOURS = {  # RGBA, 0..1
    "known": (0.20, 0.70, 0.25, 1.0),
    "wrong": (1.00, 0.55, 0.00, 1.0),
    "missed": (0.85, 0.10, 0.10, 1.0),
    "not_relevant": (0.62, 0.62, 0.62, 1.0),
}
STATUS_LABELS = {
    "known": "known & correct",
    "wrong": "wrong position / lane",
    "missed": "unperceived / forgotten",
    "not_relevant": "not task-relevant",
}
_FALLBACK = [(0.55, 0.35, 0.75, 1.0), (0.10, 0.60, 0.70, 1.0), (0.75, 0.60, 0.10, 1.0), (0.50, 0.30, 0.20, 1.0)]
UNKNOWN_COLOUR = (1.0, 1.0, 1.0, 1.0)   # no status in the assessment
EGO_COLOUR = (0.15, 0.35, 0.90, 1.0)
ATTENTION_COLOUR = (1.00, 0.85, 0.00, 1.0)
LANE_WIDTH = 3.5
DEFAULT_EGO_SIZE = (4.8, 1.9)


def status_colour(status: str | None) -> tuple:
    """The colour of a vehicle status (the KB's vocabulary is open: unknown ones get a stable colour)."""
    if status is None:
        return UNKNOWN_COLOUR
    colour = STATUS_COLOURS.get(status)
    if colour is None:
        colour = _FALLBACK[sum(map(ord, status)) % len(_FALLBACK)]
    return colour


def scores(assessment: dict) -> dict[str, float | None]:
    """The score levels of an assessment (`awareness.levels`: l1, l2, l3, and any level a rule of
    the KB adds; None where a level does not apply), sorted by name."""
    aw = assessment.get("awareness") or {}
    levels = aw.get("levels")
    if levels is None:   # files written before `levels`: the numeric entries
        levels = [k for k, v in aw.items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
    return {k: aw.get(k) for k in sorted(levels)}


def positions(view: dict | None) -> dict[str, dict]:
    """id -> {id, lane, x, y, length, width} of a view (world or driver)."""
    return {p["id"]: p for p in (view or {}).get("positions") or [] if p.get("id") is not None}


def vehicle_status(assessment: dict) -> dict[str, str]:
    """id -> the KB's status (known / wrong / missed / not_relevant, or what a rule adds) of every
    sensed vehicle."""
    return dict((assessment.get("awareness") or {}).get("vehicle_status") or {})


def ego_id(assessment: dict, record: dict | None = None) -> str | None:
    """The ego car's id: the world position that is no entity (entities are the other vehicles),
    else the input record's."""
    world = assessment.get("world") or {}
    others = set(world.get("entities") or [])
    for p in world.get("positions") or []:
        if p.get("id") is not None and p["id"] not in others:
            return p["id"]
    ego = (record or {}).get("ego") or {}
    return ego.get("ID")


def ego_position(assessment: dict, record: dict | None = None) -> dict | None:
    """The ego car as a positions entry: from the world view or the input record."""
    eid = ego_id(assessment, record)
    p = positions(assessment.get("world")).get(eid) if eid is not None else None
    if p:
        return p
    ego = (record or {}).get("ego") if record else None
    if ego and ego.get("position"):
        dim = ego.get("dimension") or DEFAULT_EGO_SIZE
        return {"id": ego.get("ID"), "lane": ego.get("current_lane"), "x": ego["position"][0],
                "y": ego["position"][1], "length": dim[0], "width": dim[1]}
    return None


def parse_element(element: str | None, ids=None) -> tuple[str, list[str]]:
    """An attention target / divergence element: ("vehicle", [id]), ("gap", [rear, front]),
    ("lane_change", [from, to, location]) or ("none", []). The ids come back as they are (an id
    written as a JSON string inside the element is unquoted, docs/FORMATS.md); the location is its
    text as the element writes it. A vehicle's element is its id as it is: an element among `ids`
    (the frame's vehicle ids, when given) is that vehicle even if it reads as a gap."""
    if element is None or element == "":
        return "none", []
    e = str(element)
    if ids is not None and e in ids:
        return "vehicle", [e]
    term = terms.try_parse(e)
    if isinstance(term, terms.Term):
        if term.name == "gap" and len(term.args) == 2:
            return "gap", [str(a) for a in term.args]
        if term.name == "change_lane" and len(term.args) == 3:
            l1, l2, loc = term.args
            return "lane_change", [str(l1), str(l2), terms.write(loc)]
    return "vehicle", [e]


def against_reference_line(records: list[dict] | None) -> bool:
    """Whether a recording's road line says the ego car drives against the reference line
    (``"driving": "against_reference_line"``, docs/FORMATS.md): its lanes are then ordered mirrored."""
    for r in records or []:
        road = r.get("road") if isinstance(r, dict) else None
        if isinstance(road, dict):
            return road.get("driving") == "against_reference_line"
    return False


def lane_centres(assessments: list[dict], against: bool = False) -> dict[int, float]:
    """lane id -> centre offset y (the median of the positions seen on it, both views); lanes
    seen on neither side of a known one are filled in at LANE_WIDTH spacing, in the order of
    kb/domain/lanes.lp as the driver sees it (y to the driver's left; along the reference line 2 is
    left of 1 and -2 right of -1; `against` it mirrored: 2 right of 1, -2 left of -1)."""
    ys: dict[int, list[float]] = {}
    for a in assessments:
        for view in ("world", "driver"):
            for p in (a.get(view) or {}).get("positions") or []:
                if p.get("lane") is not None and p.get("y") is not None:
                    ys.setdefault(int(p["lane"]), []).append(float(p["y"]))
    centres = {lane: median(v) for lane, v in ys.items()}
    if centres:
        lanes = sorted(centres)
        # fill gaps between observed lanes (same sign) so the road has no holes
        for lane in range(min(lanes), max(lanes) + 1):
            if lane == 0 or lane in centres:
                continue
            ref = min(centres, key=lambda l: abs(l - lane))
            outward = (1 if lane < 0 else -1) * (-1 if against else 1)   # 1: a higher |id| lies right
            centres[lane] = centres[ref] - (abs(lane) - abs(ref)) * LANE_WIDTH * outward
    return dict(sorted(centres.items()))


def gap_boxes(view: dict | None) -> list[dict]:
    """Each gap of a view as a box {lane, rear, front, x0, x1, y, size} from the positions."""
    pos = positions(view)
    out = []
    for g in (view or {}).get("gaps") or []:
        rear, front = pos.get(g.get("rear")), pos.get(g.get("front"))
        if not rear or not front:
            continue
        x0 = rear["x"] + rear.get("length", 0) / 2
        x1 = front["x"] - front.get("length", 0) / 2
        if x1 <= x0:
            continue
        out.append({"lane": g.get("lane"), "rear": g.get("rear"), "front": g.get("front"),
                    "x0": x0, "x1": x1, "y": (rear["y"] + front["y"]) / 2, "size": g.get("size")})
    return out
