"""Reading one assessment dict (CONTRACT.md, plus `positions` and `fixated`) for pictures.

Shared by the HTML report and the MCAP sink, so both colour a vehicle the same way:

- ``known``  (green):  in the driver's picture, believed on the right lane at about the right place;
- ``wrong``  (orange): in the driver's picture, but with a position error or on the wrong lane;
- ``missed`` (red):    not in the driver's picture (never perceived, or forgotten) and flagged by
  the comparison (an unperceived_vehicle or forgotten_vehicle divergence);
- ``ignored`` (grey):  not in the driver's picture, but not task-relevant (no divergence for it).
"""

from __future__ import annotations

from statistics import median

STATUS_COLOURS = {  # RGBA, 0..1
    "known": (0.20, 0.70, 0.25, 1.0),
    "wrong": (1.00, 0.55, 0.00, 1.0),
    "missed": (0.85, 0.10, 0.10, 1.0),
    "ignored": (0.62, 0.62, 0.62, 1.0),
}
STATUS_LABELS = {
    "known": "known & correct",
    "wrong": "wrong position / lane",
    "missed": "unperceived / forgotten",
    "ignored": "not known, not task-relevant",
}
EGO_COLOUR = (0.15, 0.35, 0.90, 1.0)
ATTENTION_COLOUR = (1.00, 0.85, 0.00, 1.0)
LANE_WIDTH = 3.5
DEFAULT_EGO_SIZE = (4.8, 1.9)


def positions(view: dict | None) -> dict[str, dict]:
    """id -> {id, lane, x, y, length, width} of a view (world or driver)."""
    return {p["id"]: p for p in (view or {}).get("positions") or [] if p.get("id") is not None}


def divergence_kinds_by_element(assessment: dict) -> dict[str, set[str]]:
    out: dict[str, set[str]] = {}
    for d in (assessment.get("awareness") or {}).get("divergences") or []:
        out.setdefault(str(d.get("element")), set()).add(d.get("kind"))
    return out


def vehicle_status(assessment: dict) -> dict[str, str]:
    """id -> known / wrong / missed / ignored for every vehicle of the world view."""
    world = assessment.get("world") or {}
    driver = assessment.get("driver") or {}
    believed = set(driver.get("entities") or []) | set(positions(driver))
    kinds = divergence_kinds_by_element(assessment)
    ids = set(world.get("entities") or []) | set(positions(world))
    ids.discard("ego")
    status = {}
    for vid in sorted(ids):
        k = kinds.get(vid, set())
        if k & {"unperceived_vehicle", "forgotten_vehicle"}:
            status[vid] = "missed"
        elif vid not in believed:
            status[vid] = "ignored"
        elif k & {"position_error", "wrong_lane"}:
            status[vid] = "wrong"
        else:
            status[vid] = "known"
    return status


def ego_position(assessment: dict, record: dict | None = None) -> dict | None:
    """The ego car as a positions entry: from the world view (id "ego") or the input record."""
    world = assessment.get("world") or {}
    for key in ("ego",):
        p = positions(world).get(key)
        if p:
            return p
    ego = (record or {}).get("ego") if record else None
    if ego and ego.get("position"):
        dim = ego.get("dimension") or DEFAULT_EGO_SIZE
        return {"id": "ego", "lane": ego.get("current_lane"), "x": ego["position"][0],
                "y": ego["position"][1], "length": dim[0], "width": dim[1]}
    return None


def parse_element(element: str | None) -> tuple[str, list[str]]:
    """An attention target / divergence element: ("vehicle", [id]), ("gap", [rear, front]),
    ("lane_change", [from, to, location]) or ("none", [])."""
    if not element:
        return "none", []
    e = str(element).replace(" ", "")
    if e.startswith("gap(") and e.endswith(")"):
        return "gap", e[4:-1].split(",")
    if e.startswith("change_lane(") and e.endswith(")"):
        inner = e[len("change_lane("):-1]
        parts = inner.split(",", 2)
        return "lane_change", parts
    return "vehicle", [e]


def lane_centres(assessments: list[dict]) -> dict[int, float]:
    """lane id -> centre offset y (the median of the positions seen on it, both views); lanes
    seen on neither side of a known one are filled in at LANE_WIDTH spacing."""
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
            centres[lane] = centres[ref] - (abs(lane) - abs(ref)) * LANE_WIDTH * (1 if lane < 0 else -1)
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
