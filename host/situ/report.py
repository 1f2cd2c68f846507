"""A self-contained HTML report of one drive's assessments or of a whole batch.

    situ report RESULTS --out report.html

RESULTS is a `situ batch` output directory (summary.parquet + drives/*.jsonl) or one assessment
JSON-lines file (the output of `situ run`). The report holds, per drive, L1/L2/L3 over time with
the TOR, the take-over and the lane change marked, and a bird's-eye view of the road at those key
frames (the world's positions filled, the driver's believed positions dashed, the attention target
ringed); for a batch, the distributions across drives (take-over time, L1-L3, divergence kinds).
The plots are PNGs (matplotlib, Agg) embedded as base64, so the file travels alone.
"""

from __future__ import annotations

import base64
import html
import io
import os
from collections import Counter
from pathlib import Path
from typing import Any

from situ import batch as _batch
from situ import scene_view as sv
from situ.messages import ReportWords
from situ.sources.jsonl import JSONLineError, parse_json_line

_WORDS: dict[str, ReportWords] = {}


def words(language: str = "en") -> ReportWords:
    """The report's words (kb/messages/<language>.ini [levels], [causes]), read once."""
    if language not in _WORDS:
        _WORDS[language] = ReportWords(language)
    return _WORDS[language]


SMALL_N = 10   # at most this many drives (per setting): points, not histograms or boxes

KEY_EVENTS = (("tor", "TOR", "#d62728"), ("takeover", "take-over", "#ff7f0e"), ("lane_change", "lane change", "#2ca02c"))
LEVEL_COLOURS = {"l1": "#1f77b4", "l2": "#9467bd", "l3": "#17becf"}
_LEVEL_FALLBACK = ["#8c564b", "#e377c2", "#bcbd22", "#7f7f7f"]


def level_colour(level: str) -> str:
    """The colour of a score level (a level a rule of the KB adds gets one of the fallback colours)."""
    return LEVEL_COLOURS.get(level) or _LEVEL_FALLBACK[sum(map(ord, level)) % len(_LEVEL_FALLBACK)]
DIV_COLOURS = {
    "unperceived_vehicle": "#d62728", "forgotten_vehicle": "#e377c2", "position_error": "#ff7f0e",
    "wrong_lane": "#bcbd22", "phantom_gap": "#8c564b", "impossible_lane_change": "#7f7f7f",
    "missed_lane_change": "#17becf",
}


# --------------------------------------------------------------------------- loading


def read_assessments(path: str | os.PathLike) -> list[dict]:
    out = []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if line.strip():
                try:
                    out.append(parse_json_line(line))
                except JSONLineError as err:
                    raise ValueError(f"{path}:{n}: not an assessment: {err}") from None
    return out


def _assessment_digests(assessments: list[dict], records: list[dict] | None = None) -> list[dict]:
    """batch.digest per frame; the TOR flag from the input records when given, else from the world
    view (fluent takeover_request true, or the event takeover_request_start)."""
    by_t = {}
    for r in records or []:
        if "t" in r:
            by_t[round(float(r["t"]), 6)] = r
    out = []
    for a in assessments:
        rec = by_t.get(round(float(a.get("t", 0.0)), 6))
        d = _batch.digest(rec or {}, a)
        if rec is None:
            world = a.get("world") or {}
            d["tor"] = any(
                f.get("fluent") == "takeover_request" and f.get("value") is True for f in world.get("fluents") or []
            ) or "takeover_request_start" in (world.get("events") or [])
        out.append(d)
    return out


def load_drive(path: str | os.PathLike, records: list[dict] | None = None, name: str | None = None) -> dict:
    """One drive: its assessments and its summary rows."""
    assessments = read_assessments(path)
    rows = _batch.summarise(_assessment_digests(assessments, records))
    name = name or _batch.drive_name(Path(path))
    for r in rows:
        r["drive"], r["path"] = name, str(path)
    return {"name": name, "path": str(path), "assessments": assessments, "rows": rows}


def load_results(results: str | os.PathLike, records: list[dict] | None = None) -> dict:
    """{"kind": "batch"|"drive", "summary": DataFrame, "drives": {name: path}}."""
    p = Path(results)
    if p.is_dir():
        import pandas as pd

        problem = _batch.study_problem(p)
        if problem:
            raise ValueError(problem)
        if (p / "summary.parquet").exists():
            summary = pd.read_parquet(p / "summary.parquet")
        elif (p / "summary.csv").exists():
            summary = pd.read_csv(p / "summary.csv")
        else:
            raise ValueError(f"{p}: no summary.parquet or summary.csv (not a `situ batch` output directory)")
        drives = {}
        settings = summary["setting"].astype(str) if "setting" in summary else None
        for i, name in enumerate(summary["drive"].astype(str)):
            if settings is not None and settings.iloc[i] not in ("", "nan", "None", "<NA>"):
                label, f = f"{settings.iloc[i]}/{name}", p / "drives" / settings.iloc[i] / f"{name}.jsonl"
            else:     # a sweep writes drives/<setting>/<name>.jsonl, a plain batch drives/<name>.jsonl
                label, f = name, p / "drives" / f"{name}.jsonl"
            if label not in drives and f.exists():
                drives[label] = f
            elif label not in drives and "status" in summary and str(summary["status"].iloc[i]) == "ok":
                raise ValueError(f"{p}: the summary lists drive {label} as assessed, but {f} is missing: the "
                                 "directory is inconsistent; assess it again (`situ batch ... --out "
                                 f"{p}`, or --resume)")
        return {"kind": "batch", "dir": p, "summary": summary, "drives": drives}
    if not p.exists():
        raise ValueError(f"{p}: no such file or directory")
    drive = load_drive(p, records)
    return {"kind": "drive", "dir": p.parent, "summary": _batch.summary_frame(drive["rows"]),
            "drives": {drive["name"]: p}, "loaded": {drive["name"]: drive}}


# --------------------------------------------------------------------------- plots


def _plt():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    plt.rcParams.update({"font.size": 9, "axes.titlesize": 10, "figure.dpi": 100,
                         "axes.spines.top": False, "axes.spines.right": False})
    return plt


def _png(fig) -> str:
    plt = _plt()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight", metadata={"Software": None})
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def _key_times(row: dict) -> dict[str, float | None]:
    def f(v):
        try:
            return None if v is None or v != v else float(v)  # NaN -> None
        except (TypeError, ValueError):
            return None
    return {"tor": f(row.get("tor_t")), "takeover": f(row.get("takeover_t")),
            "lane_change": f(row.get("lane_change_t"))}


def plot_levels(assessments: list[dict], rows: list[dict], title: str) -> str:
    """L1/L2/L3 over time with the key events, and the divergences per frame by kind (a PNG)."""
    return _png(levels_figure(assessments, rows, title))


def levels_figure(assessments: list[dict], rows: list[dict], title: str):
    """The figure of plot_levels."""
    plt = _plt()
    ts = [float(a.get("t", 0.0)) for a in assessments]
    targets = attention_timeline(assessments)
    names = list(dict.fromkeys(r["target"] for r in targets))
    shown = names[:ATTENTION_ROWS]
    rows_h = 0.32 * max(len(shown) + (len(names) > len(shown)), 1) + 0.35
    gaze = gaze_timeline(assessments)
    gaze_rows = gaze_row_names(gaze) if gaze is not None else []
    gaze_h = 0.3 * max(len(gaze_rows), 1) + 0.35
    if gaze is not None:
        fig, (ax, axg, axd, axa) = plt.subplots(4, 1, figsize=(11, 4.8 + gaze_h + rows_h), sharex=True,
                                                gridspec_kw={"height_ratios": [3, gaze_h, 1.3, rows_h],
                                                             "hspace": 0.12})
        _draw_gaze(axg, gaze, gaze_rows)
        axes = (ax, axg, axd, axa)
    else:   # an output without gaze_targets (written before situ had them): no gaze strip
        fig, (ax, axd, axa) = plt.subplots(3, 1, figsize=(11, 4.8 + rows_h), sharex=True,
                                           gridspec_kw={"height_ratios": [3, 1.3, rows_h], "hspace": 0.1})
        axes = (ax, axd, axa)
    levels = sorted({level for a in assessments for level in sv.scores(a)})
    w = words()
    for level in levels:
        colour = level_colour(level)
        ys = [(a.get("awareness") or {}).get(level) for a in assessments]
        gaps = any(y is None for y in ys)
        ys = [float("nan") if y is None else float(y) for y in ys]
        blank = w.level(level, "blank") or "not defined there"
        ax.plot(ts, ys, color=colour, lw=1.8, label=w.level_name(level) + (f" (blank: {blank})" if gaps else ""))
    ax.set_ylim(-0.03, 1.05)
    ax.set_ylabel("awareness score")
    ax.set_title(title, pad=30)   # room for two rows of event labels
    kinds = sorted({d.get("kind") for a in assessments for d in (a.get("awareness") or {}).get("divergences") or []},
                   key=str)
    if kinds:
        stacks = [[sum(1 for d in (a.get("awareness") or {}).get("divergences") or [] if d.get("kind") == k)
                   for a in assessments] for k in kinds]
        axd.stackplot(ts, stacks, labels=kinds, colors=[DIV_COLOURS.get(k, "#999999") for k in kinds],
                      alpha=0.85, step=None)
        axd.legend(loc="upper left", bbox_to_anchor=(1.0, 1.05), fontsize=7, frameon=False,
                   labels=[k.replace("_", " ") for k in kinds])
    else:
        axd.text(0.5, 0.5, "no divergences", transform=axd.transAxes, ha="center", va="center", color="#777")
    axd.set_ylabel("divergences")
    _draw_attention(axa, targets, shown, ts)
    axa.set_xlabel("t [s]")
    marks = []
    for row in rows:
        kt = _key_times(row)
        for key, label, colour in KEY_EVENTS:
            if kt[key] is not None:
                for a_ in axes:
                    a_.axvline(kt[key], color=colour, ls="--", lw=1.2)
                marks.append((kt[key], label, colour))
        if kt["tor"] is not None:
            end = kt["lane_change"] if kt["lane_change"] is not None else (ts[-1] if ts else kt["tor"])
            ax.axvspan(kt["tor"], end, color="#f2f2f2", zorder=0)
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False, fontsize=8)
    if ts:
        ax.set_xlim(ts[0], ts[-1] if ts[-1] > ts[0] else ts[0] + 1)
    _event_labels(fig, ax, marks)
    return fig


ATTENTION_ROWS = 8   # the attention targets drawn each on a row of their own (the rest: "other")
GAZE_VEHICLE_ROWS = 8   # the vehicles of the gaze timeline drawn each on a row (the rest: "other vehicles")

# The gaze timeline's fixed targets (kb/ec/gaze_targets.lp gaze_target/2), in the order drawn, with
# their words and colours; vehicles follow, by when they were first looked at.
GAZE_PLACES = [("road", "road ahead", "#9e9e9e"),
               ("mirror(interior)", "rear-view mirror", "#1f77b4"),
               ("mirror(left)", "left mirror", "#1f77b4"),
               ("mirror(right)", "right mirror", "#1f77b4"),
               ("shoulder(left)", "shoulder left", "#9467bd"),
               ("shoulder(right)", "shoulder right", "#9467bd")]
GAZE_VEHICLE_COLOUR = "#2ca02c"
OTHER_VEHICLES = "other vehicles"


def gaze_timeline(assessments: list[dict]) -> list[dict] | None:
    """Where the driver looked over the drive (the output's awareness.gaze_targets): intervals
    {from, to, target}, a frame's targets covering the time since the previous frame (the first
    frame's: a tenth of a second, or the next frame's step), consecutive frames merged. None when
    the output has no gaze_targets (written by a situ without them)."""
    if not any("gaze_targets" in (a.get("awareness") or {}) for a in assessments):
        return None
    ts = [float(a.get("t", 0.0)) for a in assessments]
    first_step = (ts[1] - ts[0]) if len(ts) > 1 else 0.1
    open_: dict[str, dict] = {}
    out: list[dict] = []
    for k, a in enumerate(assessments):
        start = ts[k - 1] if k else ts[0] - first_step
        now = set((a.get("awareness") or {}).get("gaze_targets") or [])
        for target in list(open_):
            if target not in now:
                out.append(open_.pop(target))
        for target in now:
            if target in open_:
                open_[target]["to"] = ts[k]
            else:
                open_[target] = {"from": start, "to": ts[k], "target": target}
    out.extend(open_.values())
    return sorted(out, key=lambda i: (i["from"], i["target"]))


def gaze_row_names(gaze: list[dict]) -> list[str]:
    """The rows of the gaze timeline: the fixed targets the driver looked at, in GAZE_PLACES'
    order, then the vehicles by first look (beyond GAZE_VEHICLE_ROWS: one row "other vehicles")."""
    seen = list(dict.fromkeys(i["target"] for i in gaze))
    places = [p for p, _, _ in GAZE_PLACES if p in seen]
    vehicles = [t for t in seen if t not in dict((p, 0) for p, _, _ in GAZE_PLACES)]
    rows = places + vehicles[:GAZE_VEHICLE_ROWS]
    if len(vehicles) > GAZE_VEHICLE_ROWS:
        rows.append(OTHER_VEHICLES)
    return rows


def _draw_gaze(ax, gaze: list[dict], rows: list[str]) -> None:
    """The gaze timeline: a row per target (road ahead, each mirror, the shoulder, each vehicle), a
    bar where the driver looked at it."""
    words_of = {p: (w, c) for p, w, c in GAZE_PLACES}
    for i in gaze:
        target = i["target"] if i["target"] in rows else OTHER_VEHICLES
        y = rows.index(target)
        colour = words_of.get(target, ("", GAZE_VEHICLE_COLOUR))[1]
        ax.broken_barh([(i["from"], max(i["to"] - i["from"], 1e-3))], (y - 0.35, 0.7), facecolors=colour,
                       edgecolors="none")
    ax.set_yticks(range(len(rows)), [words_of.get(r, (r,))[0] for r in rows], fontsize=8)
    ax.set_ylim(len(rows) - 0.5 if rows else 0.5, -0.5)
    ax.set_ylabel("driver looks at", fontsize=8)
    if not gaze:
        ax.set_yticks([])
        ax.text(0.5, 0.5, "no gaze on any target", transform=ax.transAxes, ha="center", va="center", color="#777")


def element_words(element: str | None) -> str:
    """A divergence's element (a KB term) in words: "gap(c10,c8)" -> "gap c10–c8",
    "change_lane(-3,-2,behind(v2))" -> "lane change -3 → -2"; a vehicle stays its id."""
    if not element:
        return "none"
    kind, parts = sv.parse_element(element)
    if kind == "gap" and parts:
        return "gap " + "–".join(parts)
    if kind == "lane_change" and len(parts) >= 2:
        return f"lane change {parts[0]} → {parts[1]}"
    return str(element)


def attention_timeline(assessments: list[dict]) -> list[dict]:
    """What the HMI pointed at over the drive: intervals {from, to, target} of consecutive frames
    with the same attention target (None: nothing), each to the next interval's start."""
    out: list[dict] = []
    for a in assessments:
        target = (a.get("awareness") or {}).get("attention_target")
        t = float(a.get("t", 0.0))
        if out and out[-1]["target"] == target:
            out[-1]["to"] = t
        else:
            if out:
                out[-1]["to"] = t
            out.append({"from": t, "to": t, "target": target})
    return [i for i in out if i["target"]]


def _draw_attention(ax, targets: list[dict], shown: list[str], ts: list[float]) -> None:
    """The attention-target timeline: a row per target, a bar where the HMI pointed at it."""
    from situ import scene_view as _sv

    rows = shown + (["other"] if len({r["target"] for r in targets}) > len(shown) else [])
    for r in targets:
        y = rows.index(r["target"]) if r["target"] in shown else len(rows) - 1
        width = max(r["to"] - r["from"], (ts[1] - ts[0]) if len(ts) > 1 else 0.1)
        ax.broken_barh([(r["from"], width)], (y - 0.35, 0.7), facecolors=_sv.ATTENTION_COLOUR,
                       edgecolors="#8a6d00", linewidth=0.5)
    ax.set_yticks(range(len(rows)), [element_words(t) if t != "other" else "other" for t in rows], fontsize=8)
    ax.set_ylim(len(rows) - 0.5 if rows else 0.5, -0.5)
    ax.set_ylabel("HMI points at", fontsize=8)
    if not targets:
        ax.text(0.5, 0.5, "no attention target", transform=ax.transAxes, ha="center", va="center", color="#777")


def _event_labels(fig, ax, marks: list[tuple[float, str, str]]) -> None:
    """The key events' labels above the plot, each on the first row where it overlaps no label
    already placed (a take-over and a lane change a second apart would write over each other)."""
    renderer = fig.canvas.get_renderer()
    placed: list[list] = []   # per row: the display extents (x0, x1) taken
    for t, label, colour in sorted(marks):
        for row in range(len(placed) + 1):
            text = ax.text(t, 1.0, f" {label}", color=colour, fontsize=8, va="bottom", clip_on=False,
                           transform=ax.get_xaxis_transform())
            text.set_y(1.0 + 0.075 * row)
            box = text.get_window_extent(renderer)
            if row == len(placed):
                placed.append([])
            if all(box.x1 < x0 - 2 or box.x0 > x1 + 2 for x0, x1 in placed[row]):
                placed[row].append((box.x0, box.x1))
                break
            text.remove()


def _frame_at(assessments: list[dict], t: float) -> dict:
    return min(assessments, key=lambda a: abs(float(a.get("t", 0.0)) - t))


# The bird's-eye view shows at least this much road behind and ahead of the ego car (m); it widens
# to take in the attention target and every relevant vehicle (the KB's relevance reaches
# relevance_behind_cm behind and relevance_ahead_cm ahead, tunable with -c, so it is read from
# the frame's own `relevant`, not assumed).
VIEW_BEHIND_M, VIEW_AHEAD_M = 70.0, 130.0
VIEW_MARGIN_M = 15.0   # room for the ring and, at the left edge, the lane labels


def road_window(a: dict, ego: dict | None = None) -> tuple[float, float]:
    """The stretch of road (x0, x1, stations in m) the bird's-eye view of assessment `a` shows:
    from VIEW_BEHIND_M behind the ego car to VIEW_AHEAD_M ahead, widened so that the attention
    target (a vehicle, or both ends of a gap) and every vehicle of `awareness.relevant` are drawn
    whole, at their sensed and at their believed positions, with a margin."""
    world, driver = a.get("world") or {}, a.get("driver") or {}
    wpos, dpos = sv.positions(world), sv.positions(driver)
    if ego is None:
        ego = sv.ego_position(a)
    xs = [p["x"] for p in list(wpos.values()) + list(dpos.values()) if p.get("x") is not None]
    cx = ego["x"] if ego and ego.get("x") is not None else (sum(xs) / len(xs) if xs else 0.0)
    x0, x1 = cx - VIEW_BEHIND_M, cx + VIEW_AHEAD_M
    aw = a.get("awareness") or {}
    wanted = set(aw.get("relevant") or [])
    kind, parts = sv.parse_element(aw.get("attention_target"), set(wpos) | set(dpos))
    if kind in ("vehicle", "gap"):
        wanted.update(parts)
    for vid in sorted(wanted):
        for p in (wpos.get(vid), dpos.get(vid)):
            if p and p.get("x") is not None:
                half = (p.get("length") or 4.6) / 2 + VIEW_MARGIN_M
                x0, x1 = min(x0, p["x"] - half), max(x1, p["x"] + half)
    return x0, x1


def _draw_birdseye(ax, a: dict, centres: dict[int, float], label: str, records_by_t: dict | None = None,
                   lane_ends: dict[int, float] | None = None) -> None:
    from matplotlib.patches import Rectangle

    world, driver = a.get("world") or {}, a.get("driver") or {}
    wpos, dpos = sv.positions(world), sv.positions(driver)
    rec = (records_by_t or {}).get(round(float(a.get("t", 0.0)), 6))
    ego = sv.ego_position(a, rec)
    ego_id = ego.get("id") if ego else None
    status = sv.vehicle_status(a)
    target = (a.get("awareness") or {}).get("attention_target")
    kind, parts = sv.parse_element(target, set(wpos) | set(dpos))
    x0, x1 = road_window(a, ego)
    # the road: one strip per lane
    w = sv.LANE_WIDTH
    for lane, y in centres.items():
        ax.add_patch(Rectangle((x0, y - w / 2), x1 - x0, w, facecolor="#e6e6e6", edgecolor="none", zorder=0))
        ax.text(x0 + 1, y, f"lane {lane}", fontsize=9, color="#555", va="center", zorder=1, clip_on=True)
    # where a lane ends (from the recording's road line): hatched from its end on
    for lane, end in (lane_ends or {}).items():
        if lane in centres and end < x1:
            start = max(end, x0)
            y = centres[lane]
            ax.add_patch(Rectangle((start, y - w / 2), x1 - start, w, facecolor="#ffffff", edgecolor="#c0392b",
                                   hatch="///", lw=0, zorder=1, label="lane end"))
            if end >= x0:
                ax.axvline(end, ymin=0, ymax=1, color="#c0392b", lw=1.5, zorder=2)
                ax.text(end, y, " lane ends", fontsize=9, color="#c0392b", va="center", ha="left", zorder=8,
                        clip_on=True)
    ys_edges = sorted({round(y + s * w / 2, 3) for y in centres.values() for s in (-1, 1)})
    for i, y in enumerate(ys_edges):
        ax.axhline(y, color="white" if 0 < i < len(ys_edges) - 1 else "#888", lw=1.2,
                   ls=(0, (6, 6)) if 0 < i < len(ys_edges) - 1 else "-", zorder=1)

    def box(p, **kw):
        L, W = p.get("length") or 4.6, p.get("width") or 1.8
        return Rectangle((p["x"] - L / 2, p["y"] - W / 2), L, W, **kw)

    # gaps in the world view, lightly
    for g in sv.gap_boxes(world):
        ax.add_patch(Rectangle((g["x0"], g["y"] - w * 0.35), g["x1"] - g["x0"], w * 0.7,
                               facecolor="#7fd3e8", alpha=0.25, edgecolor="none", zorder=1))
    for vid, p in wpos.items():
        if vid == ego_id or p.get("x") is None:
            continue
        colour = sv.status_colour(status.get(vid))
        ax.add_patch(box(p, facecolor=colour, edgecolor="black", lw=0.6, zorder=3))
        # above the attention ring (zorder 7), on a white ground, so the ring never hides the name
        ax.text(p["x"], p["y"] + (p.get("width") or 1.8) / 2 + 0.25, vid, fontsize=9, ha="center", va="bottom",
                zorder=9, clip_on=True, bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 0.6})
    for vid, p in dpos.items():
        if vid == ego_id or p.get("x") is None:
            continue
        ax.add_patch(box(p, facecolor="none", edgecolor="#1a1a1a", lw=1.3, ls=(0, (3, 2)), zorder=4))
        wp = wpos.get(vid)
        if wp and (abs(wp["x"] - p["x"]) > 0.5 or abs(wp["y"] - p["y"]) > 0.3):
            ax.plot([wp["x"], p["x"]], [wp["y"], p["y"]], color="#1a1a1a", lw=0.8, zorder=4)
    if ego:
        ax.add_patch(box(ego, facecolor=sv.EGO_COLOUR, edgecolor="black", lw=0.8, zorder=5))
        ax.text(ego["x"], ego["y"] - (ego.get("width") or 1.9) / 2 - 0.25, ego_id or "ego", fontsize=9, ha="center",
                va="top", color=sv.EGO_COLOUR, weight="bold", zorder=6, clip_on=True)
    # the attention target
    if kind == "vehicle":
        p = wpos.get(parts[0]) or dpos.get(parts[0])
        if p:
            L, W = (p.get("length") or 4.6) + 3.0, (p.get("width") or 1.8) + 1.4
            ax.add_patch(Rectangle((p["x"] - L / 2, p["y"] - W / 2), L, W, facecolor="none",
                                   edgecolor=sv.ATTENTION_COLOUR, lw=3.0, zorder=7))
    elif kind == "gap":
        rear, front = (wpos.get(parts[0]) or dpos.get(parts[0])), (wpos.get(parts[-1]) or dpos.get(parts[-1]))
        if rear and front:
            gx0, gx1 = sorted((rear["x"], front["x"]))
            ax.add_patch(Rectangle((gx0, (rear["y"] + front["y"]) / 2 - w * 0.45), gx1 - gx0, w * 0.9,
                                   facecolor="none", edgecolor=sv.ATTENTION_COLOUR, lw=3.0, zorder=7))
    elif kind == "lane_change" and ego and len(parts) >= 2:
        try:
            to_lane = int(parts[1])
        except ValueError:
            to_lane = None
        if to_lane in centres:
            ax.annotate("", xy=(ego["x"] + 25.0, centres[to_lane]), xytext=(ego["x"] + 3.0, ego["y"]),
                        arrowprops={"arrowstyle": "-|>", "color": sv.ATTENTION_COLOUR, "lw": 3.0}, zorder=7)
    ax.set_xlim(x0, x1)
    if centres:
        ax.set_ylim(min(centres.values()) - w * 0.75, max(centres.values()) + w * 0.75)
    ax.set_yticks([])

    def fmt(level, v):
        return f"blank ({words().level(level, 'blank') or 'not defined'})" if v is None else f"{v:.2f}"

    levels = "  ".join(f"{k.upper()} {fmt(k, v)}" for k, v in sv.scores(a).items())
    ax.set_title(f"{label}: t = {float(a.get('t', 0.0)):.2f} s (frame {a.get('frame')})   "
                 f"{levels}   the HMI points at: {element_words(target)}", loc="left", fontsize=10)
    if not wpos and not dpos:
        ax.text(0.5, 0.5, "no positions in this assessment", transform=ax.transAxes, ha="center", va="center")
    ax.set_xlabel("x (station along the road) [m]")


def _legend_handles():
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    return [Patch(facecolor=sv.status_colour(k), edgecolor="black", label=v) for k, v in sv.STATUS_LABELS.items()] + [
        Patch(facecolor="none", edgecolor="#1a1a1a", ls="--", label="driver's belief"),
        Patch(facecolor=sv.EGO_COLOUR, edgecolor="black", label="ego"),
        Patch(facecolor="none", edgecolor=sv.ATTENTION_COLOUR, lw=2.5, label="attention target"),
        Line2D([], [], color=sv.ATTENTION_COLOUR, lw=3.0, marker=">", markersize=8,
               label="attention target: a lane change"),
        Patch(facecolor="#7fd3e8", alpha=0.4, label="gap (world)"),
        Patch(facecolor="white", edgecolor="#c0392b", hatch="///", label="lane end"),
    ]


def key_frames(assessments: list[dict], row: dict) -> list[tuple[str, dict]]:
    """(label, assessment) at the TOR, the take-over and the lane change (else the first and last frame)."""
    kt = _key_times(row)
    frames = [(label, _frame_at(assessments, kt[key])) for key, label, _ in KEY_EVENTS if kt[key] is not None]
    if not frames and assessments:
        frames = [("first frame", assessments[0]), ("last frame", assessments[-1])]
    return frames


def plot_birdseye(assessments: list[dict], row: dict, title: str, records: list[dict] | None = None) -> list[tuple[str, dict, str]]:
    """The road from above at each key frame: (label, assessment, PNG) per frame, on one lane layout."""
    frames = key_frames(assessments, row)
    against = sv.against_reference_line(records)
    centres = sv.lane_centres([a for _, a in frames], against) or sv.lane_centres(assessments, against)
    return [(label, a, _png(birdseye_figure(assessments, row, f"{title}: {label}", records, [(label, a)], centres)))
            for label, a in frames]


def lane_ends_of(records: list[dict] | None) -> dict[int, float]:
    """lane -> the nearest station where it ends, from a recording's road line (docs/FORMATS.md)."""
    ends: dict[int, float] = {}
    for r in records or []:
        for e in ((r.get("road") or {}).get("lane_ends") or []) if isinstance(r, dict) else []:
            lane, x = e.get("lane"), e.get("x")
            if isinstance(lane, int) and isinstance(x, (int, float)):
                ends[lane] = min(ends.get(lane, float(x)), float(x))
    return ends


def birdseye_figure(assessments: list[dict], row: dict, title: str, records: list[dict] | None = None,
                    frames: list[tuple[str, dict]] | None = None, centres: dict[int, float] | None = None):
    """The road from above at the given frames (default: the key frames), one row each; None when
    there is nothing to draw."""
    frames = key_frames(assessments, row) if frames is None else frames
    if not frames:
        return None
    plt = _plt()
    against = sv.against_reference_line(records)
    centres = centres or sv.lane_centres([a for _, a in frames], against) or sv.lane_centres(assessments, against)
    records_by_t = {round(float(r["t"]), 6): r for r in records or [] if "t" in r}
    fig, axes = plt.subplots(len(frames), 1, figsize=(11, 2.3 * len(frames) + 0.9), squeeze=False)
    for ax, (label, a) in zip(axes[:, 0], frames):
        _draw_birdseye(ax, a, centres, label, records_by_t, lane_ends_of(records))
    fig.legend(handles=_legend_handles(), loc="lower center", ncol=5, fontsize=9,
               frameon=False, bbox_to_anchor=(0.5, -0.02))
    fig.suptitle(title, x=0.01, ha="left", fontsize=10)
    fig.tight_layout(rect=(0, 0.16 if len(frames) == 1 else 0.07, 1, 0.97))
    return fig


def message_timeline(assessments: list[dict]) -> list[dict]:
    """What the HMI would show over the drive: the first divergence, as intervals {from, to, kind,
    element, message} of consecutive frames with the same first divergence (its message as it
    read at the start of the interval)."""
    out: list[dict] = []
    for a in assessments:
        divergences = (a.get("awareness") or {}).get("divergences") or []
        top = divergences[0] if divergences else None
        key = None if top is None else (top.get("kind"), top.get("element"))
        t = float(a.get("t", 0.0))
        if out and out[-1]["key"] == key:
            out[-1]["to"] = t
        else:
            out.append({"key": key, "from": t, "to": t, "message": None if top is None else top.get("message")})
    return [{"from": i["from"], "to": i["to"], "kind": i["key"][0], "element": i["key"][1], "message": i["message"]}
            for i in out if i["key"] is not None]


def _causes_html(a: dict, limit: int = 5) -> str:
    """The first divergences of one frame: the HMI's message as the headline, its causes in words
    that need no KB ([causes] of kb/messages/en.ini), and the KB's own terms in a details element."""
    divergences = (a.get("awareness") or {}).get("divergences") or []
    if not divergences:
        return '<p class="meta">no divergences: the driver\'s picture matches the scene</p>'
    w = words()
    items = []
    for d in divergences[:limit]:
        kind, element = str(d.get("kind")), d.get("element")
        because = d.get("because") or []
        why = "; ".join(html.escape(w.cause(kind, c)) for c in because)
        raw = "; ".join(
            html.escape(c.get("kind", "")) + (" (" + ", ".join(f"{html.escape(k)} = {html.escape(str(v))}"
                                                              for k, v in c.items() if k != "kind") + ")"
                                              if len(c) > 1 else "")
            for c in because)
        headline = d.get("message") or f"{kind.replace('_', ' ')}: {element_words(element)}"
        items.append(f"<li><b>{html.escape(str(headline))}</b>"
                     + (f'<br><span class="why">why: {why}</span>' if why else "")
                     + f'<details><summary>KB terms</summary><code>{html.escape(kind)} '
                       f"{html.escape(str(element))}</code> (priority {d.get('priority')})"
                     + (f"<br>because: <code>{raw}</code>" if raw else "") + "</details></li>")
    more = len(divergences) - limit
    return "<ol>" + "".join(items) + "</ol>" + (f'<p class="meta">… and {more} more</p>' if more > 0 else "")


def divergence_line(counts: Any) -> str:
    """A drive's divergence counts ({"phantom_gap": 2, ...}, or its JSON) as a readable line:
    "2 phantom gap, 1 forgotten vehicle", most first."""
    if isinstance(counts, str):
        try:
            counts = parse_json_line(counts)
        except ValueError:   # JSONLineError
            return counts
    if not isinstance(counts, dict) or not counts:
        return "none"
    ranked = sorted(counts.items(), key=lambda kv: (-int(kv[1] or 0), kv[0]))
    return ", ".join(f"{n} {k.replace('_', ' ')}" for k, n in ranked if n)


def legend_html(levels: list[str]) -> str:
    """What the numbers mean: each score level in words (kb/messages/en.ini [levels])."""
    w = words()
    items = []
    for level in levels:
        text = w.level(level)
        note = w.level(level, "note")
        items.append(f"<dt>{html.escape(w.level_name(level))}</dt><dd>{html.escape(text or 'a score of the KB')}"
                     + (f"<br><i>{html.escape(note)}</i>" if note else "") + "</dd>")
    return ('<div class="legend"><h4>What the numbers mean</h4><p class="meta">Each score is between 0 '
            "(the driver's picture has none of it right) and 1 (all of it); a frame with nothing to know "
            f"scores 1.</p><dl>{''.join(items)}</dl></div>")


def _timeline_html(assessments: list[dict]) -> str:
    rows = message_timeline(assessments)
    if not rows:
        return "<p>No message: the driver's picture matched the scene throughout.</p>"
    body = "".join(f"<tr><td>{r['from']:.1f}</td><td>{r['to']:.1f}</td><td class=\"l\">{html.escape(str(r['message']))}</td>"
                   f"<td class=\"l\">{html.escape(str(r['kind']))}</td><td class=\"l\">{html.escape(str(r['element']))}</td></tr>"
                   for r in rows)
    return ("<table class=\"messages\"><thead><tr><th>from [s]</th><th>to [s]</th><th class=\"l\">message (first divergence, at its start)</th>"
            f"<th class=\"l\">kind</th><th class=\"l\">element</th></tr></thead><tbody>{body}</tbody></table>")


def _num(series):
    import pandas as pd

    return pd.to_numeric(series, errors="coerce").dropna()


GROUP_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                 "#bcbd22", "#17becf"]


def _groups(ok) -> list[tuple[str | None, Any]]:
    """(setting, its rows) per setting of a sweep, else [(None, all rows)]."""
    from .report_sweep import is_sweep, settings_of

    if is_sweep(ok):
        return [(setting, ok[ok["setting"].astype(str) == setting]) for setting in settings_of(ok)]
    return [(None, ok)]


def _count(part, values) -> str:
    """"n=3 drives" (a drive counts once, however many settings or take-overs it has)."""
    drives = int(part.loc[values.index, "drive"].nunique()) if len(values) else 0
    rows = len(values)
    return f"n={drives} drive{'s' if drives != 1 else ''}" + (f" ({rows} take-overs)" if rows != drives else "")


def _spread(n: int, width: float = 0.25) -> list[float]:
    """Offsets of n points in a strip (evenly spread, the same every run)."""
    if n <= 1:
        return [0.0] * n       # no point (a level blank in every drive of a group), or one
    return [-width + 2 * width * i / (n - 1) for i in range(n)]


def plot_distributions(summary) -> list[tuple[str, str]]:
    """The batch plots: (caption, base64 PNG). A drive counts once (n = drives, not runs); a
    sweep's plots have a row or a colour per setting; with few drives (SMALL_N) each drive is a
    point, not part of a histogram or a box."""
    plt = _plt()
    from matplotlib.ticker import MaxNLocator

    ok = summary[summary["status"] == "ok"]
    groups = _groups(ok)
    sweep = groups[0][0] is not None
    small = sweep or all(part["drive"].nunique() <= SMALL_N for _, part in groups)
    out = []

    labels_y = [str(g) for g, _ in groups]
    fig, axes = plt.subplots(1, 3, figsize=(12, 1.9 + 0.45 * len(groups) if sweep else (2.6 if small else 3.4)),
                             sharey=sweep)
    for ax, col, label, colour in (
        (axes[0], "takeover_time", "take-over time (TOR -> take-over) [s]", "#ff7f0e"),
        (axes[1], "lane_change_time", "TOR -> lane change [s]", "#2ca02c"),
        (axes[2], "left_lane_fixation_time", "TOR -> first fixation on the left lane [s]", "#1f77b4"),
    ):
        notes = []
        for i, (_, part) in enumerate(groups):
            vals = _num(part[col]) if col in part else _num(part["drive"].iloc[:0])
            if not len(vals):
                notes.append("no data")
                continue
            med = float(vals.median())
            notes.append(f"{_count(part, vals)}, median {med:.2f} s")
            if small:
                order = vals.sort_values()
                ys = [i + d for d in _spread(len(vals))]
                ax.scatter(list(order), ys, s=36, color=colour if not sweep else GROUP_COLOURS[i % 10],
                           edgecolor="black", lw=0.5, zorder=3)
                if not sweep:   # few drives: each point says which drive it is
                    for x, y, idx in zip(order, ys, order.index):
                        ax.annotate(str(part.loc[idx, "drive"]), (x, y), xytext=(5, 0), textcoords="offset points",
                                    va="center", fontsize=7, color="#444")
                ax.plot([med, med], [i - 0.38, i + 0.38], color="black", lw=1.4, zorder=2)
            else:
                ax.hist(vals, bins=min(max(len(vals), 3), 20), color=colour, edgecolor="white")
                ax.axvline(med, color="black", lw=1, ls="--")
                ax.yaxis.set_major_locator(MaxNLocator(integer=True))
                ax.set_ylabel("drives")
        if small:
            ax.set_ylim(len(groups) - 0.5, -0.5)
            if sweep:
                ax.set_yticks(range(len(groups)), labels_y, fontsize=8)
                ax.tick_params(labelleft=ax is axes[0])
            else:
                ax.set_yticks([])
        # the count and the median above the plot, where they overlap no point and no line
        if sweep:
            notes = [f"{g}: {note}" for g, note in zip(labels_y, notes)]
        ax.set_title("\n".join(notes), fontsize=7 if sweep else 8, loc="left")
        ax.set_xlabel(label)
    fig.tight_layout()
    what = "a dot per drive, the bar: the median" if small else "dashed: median"
    out.append((f"Take-over timing across drives{' per setting' if sweep else ''} ({what})", _png(fig)))

    levels = sorted(c[:-4] for c in summary.columns if c.endswith("_min") and f"{c[:-4]}_mean" in summary.columns)
    stats = [(level, stat) for level in levels for stat in ("min", "mean")]
    fig, ax = plt.subplots(figsize=(12, 3.6))
    w = words()
    if small:
        for j, (level, stat) in enumerate(stats):
            for i, (g, part) in enumerate(groups):
                vals = _num(part[f"{level}_{stat}"])
                x0 = j + (i - (len(groups) - 1) / 2) * (0.7 / len(groups))
                xs = [x0 + d for d in _spread(len(vals), 0.25 / len(groups))]
                colour = GROUP_COLOURS[i % 10] if sweep else level_colour(level)
                ax.scatter(xs, list(vals), s=30, color=colour, edgecolor="black", lw=0.5, zorder=3,
                           alpha=0.55 if stat == "min" and not sweep else 1.0,
                           label=g if (sweep and j == 0) else None)
                if len(vals):
                    med = float(vals.median())
                    ax.plot([x0 - 0.3 / len(groups), x0 + 0.3 / len(groups)], [med, med], color="black", lw=1.4)
        ax.set_xticks(range(len(stats)), [f"{level.upper()} {stat}" for level, stat in stats])
        if sweep:
            ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False, title="setting")
    else:
        data = [_num(ok[f"{level}_{stat}"]).tolist() for level, stat in stats]
        if any(data):
            bp = ax.boxplot([d if d else [float("nan")] for d in data],
                            tick_labels=[f"{level.upper()} {stat}" for level, stat in stats], patch_artist=True,
                            widths=0.55)
            for patch, (level, stat) in zip(bp["boxes"], stats):
                patch.set_facecolor(level_colour(level))
                patch.set_alpha(0.45 if stat == "min" else 0.85)
    ax.set_ylim(-0.03, 1.05)
    ax.set_ylabel("score over TOR -> lane change")
    fig.tight_layout()
    notes = [w.level(level, "note") for level in levels if w.level(level, "note")]
    out.append((f"Awareness {', '.join(w.level_name(l) for l in levels)} between the TOR and the lane change, "
                f"across drives{' per setting' if sweep else ''} (the lowest and the mean in that window; "
                f"{'a dot per drive, the bar: the median' if small else 'boxes: quartiles'}). "
                + " ".join(notes), _png(fig)))

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 3.6), gridspec_kw={"width_ratios": [2, 1]})
    per_group = []
    for g, part in groups:
        totals = Counter()
        for js in part["divergence_kinds"].dropna():
            try:
                totals.update(parse_json_line(js))
            except (TypeError, ValueError):   # JSONLineError, or not a dict of counts
                pass
        per_group.append(totals)
    kinds = sorted({k for t in per_group for k in t if t[k]})
    if kinds:
        height = 0.7 / len(groups)
        for i, ((g, part), totals) in enumerate(zip(groups, per_group)):
            ys = [y + (i - (len(groups) - 1) / 2) * height for y in range(len(kinds))]
            colours = [DIV_COLOURS.get(k, "#999") for k in kinds] if not sweep else GROUP_COLOURS[i % 10]
            ax1.barh(ys, [totals[k] for k in kinds], height=height * 0.9, color=colours, label=g)
            for y, k in zip(ys, kinds):
                n_d = int(part.loc[_num(part[f"div_{k}"]).loc[lambda v: v > 0].index, "drive"].nunique()) \
                    if f"div_{k}" in part else 0
                ax1.text(totals[k], y, f"  {totals[k]} ({n_d} drive{'s' if n_d != 1 else ''})", va="center",
                         fontsize=7 if sweep else 8)
        ax1.set_ylim(max(len(kinds), 4) - 0.5, -0.5)
        ax1.set_yticks(list(range(len(kinds))), [k.replace("_", " ") for k in kinds])
        ax1.set_xlabel("distinct divergences between TOR and lane change" + (" (per setting)" if sweep else " (all drives)"))
        if sweep:
            ax1.legend(fontsize=7, loc="lower right", frameon=False, title="setting")
    else:
        ax1.text(0.5, 0.5, "no divergences", transform=ax1.transAxes, ha="center", va="center", color="#777")
    cats = ["in\nprojection", "not in\nprojection", "no lane\nchange"]
    width = 0.8 / len(groups)
    for i, (g, part) in enumerate(groups):
        proj = part["lane_change_in_projection"].dropna().astype(bool) if "lane_change_in_projection" in part else []
        n_yes = int(sum(proj))
        counts = [n_yes, len(proj) - n_yes, len(part) - len(proj)]
        xs = [x + (i - (len(groups) - 1) / 2) * width for x in range(3)]
        ax2.bar(xs, counts, width=width * 0.9, label=g,
                color=GROUP_COLOURS[i % 10] if sweep else ["#2ca02c", "#d62728", "#bbbbbb"])
    ax2.set_xticks(range(3), cats)
    ax2.set_ylabel("take-overs")
    ax2.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax2.set_title("executed lane change vs. world projection", fontsize=9)
    fig.tight_layout()
    out.append(("Divergence kinds and the executed lane change" + (" per setting" if sweep else ""), _png(fig)))
    return out


# --------------------------------------------------------------------------- HTML

_CSS = """
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,Helvetica,Arial,sans-serif;margin:24px auto;
max-width:1180px;color:#222;padding:0 12px}
h1{font-size:22px;margin-bottom:4px}h2{font-size:18px;margin-top:32px;border-bottom:1px solid #ddd;padding-bottom:4px}
h3{font-size:15px;margin-top:22px}.meta{color:#666;font-size:13px}
table{border-collapse:collapse;font-size:12px;margin:8px 0}th,td{border:1px solid #ddd;padding:3px 6px;text-align:right}
th{background:#f4f4f4}td.l,th.l{text-align:left}tr.err td{background:#fdecea}
img{max-width:100%;display:block;margin:6px 0 2px}figure{margin:10px 0}figcaption{font-size:12px;color:#555}
.kv{display:flex;flex-wrap:wrap;gap:6px 18px;font-size:13px}.kv span b{color:#000}
.frame{display:flex;gap:14px;align-items:flex-start}.frame figure{flex:0 0 68%}.causes{font-size:12px}
.causes ol{padding-left:18px;margin:4px 0}.causes li{margin-bottom:6px}.why{color:#444}h4{font-size:13px;margin:14px 0 4px}
.scroll{overflow-x:auto;max-width:100%}details{color:#666;font-size:11px}summary{cursor:pointer}code{font-size:11px}
.legend{font-size:13px;background:#fafafa;border:1px solid #e4e4e4;padding:4px 14px;margin:12px 0}
.pair{display:flex;gap:12px;align-items:flex-start}.pair figure{flex:1 1 0;min-width:0}
.legend dt{font-weight:bold;margin-top:6px}.legend dd{margin:2px 0 4px 16px}
"""

_TABLE_COLS = [
    ("drive", "drive"), ("setting", "setting"), ("status", "status"), ("frames", "frames"), ("tor_t", "TOR t [s]"),
    ("takeover_time", "take-over [s]"), ("lane_change_time", "lane change [s]"),
    ("left_lane_fixation_time", "left-lane fix. [s]"), ("relevant_fixated", "relevant fixated"),
    ("relevant_vehicles", "relevant"), ("<levels>", ""),
    ("divergences", "divergences"), ("lane_change_in_projection", "LC in proj."), ("error", "error"),
]


def _cell(v: Any) -> str:
    if v is None:
        return ""
    try:
        import pandas as pd

        if pd.isna(v):
            return ""
    except (TypeError, ValueError):
        pass
    if isinstance(v, float):
        return f"{v:.2f}"
    return html.escape(str(v))


def _summary_table(summary) -> str:
    levels = sorted(c[:-5] for c in summary.columns if c.endswith("_mean") and f"{c[:-5]}_min" in summary.columns)
    cols = []
    for c, t in _TABLE_COLS:   # every score level of the KB: a mean column each
        if c == "setting" and c not in summary.columns:
            continue
        cols.extend([(f"{level}_mean", f"{level.upper()} mean") for level in levels] if c == "<levels>" else [(c, t)])
    left = ("drive", "setting", "status", "error")
    head = "".join(f'<th class="{"l" if c in left else ""}">{html.escape(t)}</th>' for c, t in cols)
    body = []
    for _, row in summary.iterrows():
        cls = ' class="err"' if row.get("status") != "ok" else ""
        tds = "".join(f'<td class="{"l" if c in left else ""}">{_cell(row.get(c))}</td>' for c, _ in cols)
        body.append(f"<tr{cls}>{tds}</tr>")
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def _img(b64: str, alt: str) -> str:
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{b64}">'


def _levels_caption(assessments: list[dict]) -> str:
    w = words()
    levels = sorted({level for a in assessments for level in sv.scores(a)})
    text = ", ".join(w.level_name(level) for level in levels) + " per frame (see What the numbers mean)."
    blank = [level for level in levels if any((a.get("awareness") or {}).get(level) is None for a in assessments)]
    notes = [w.level(level, "note") for level in blank if w.level(level, "note")]
    return " ".join([text, *notes])


def _drive_section(drive: dict, records: list[dict] | None = None, on_map: dict | None = None) -> str:
    name, assessments, rows = drive["name"], drive["assessments"], drive["rows"]
    parts = [f'<h3 id="drive-{html.escape(name)}">{html.escape(name)}</h3>']
    if not assessments:
        return parts[0] + "<p>no frames</p>"
    for row in rows:
        lc = (f"{row.get('lane_change_from')} → {row.get('lane_change_to')} into {row.get('lane_change_location')}"
              if _cell(row.get("lane_change_from")) else None)
        rel = (f"{row.get('relevant_fixated')} of {row.get('relevant_vehicles')}"
               if _cell(row.get("relevant_vehicles")) else None)
        kv = [("TOR", row.get("tor_t"), "s"), ("take-over time", row.get("takeover_time"), "s"),
              ("TOR → lane change", row.get("lane_change_time"), "s"), ("lane change", lc, ""),
              ("in projection", row.get("lane_change_in_projection"), ""),
              ("first left-lane fixation", row.get("left_lane_fixation_time"), "s"),
              ("relevant vehicles fixated", rel, ""),
              ("distinct divergences TOR → lane change", divergence_line(row.get("divergence_kinds"))
               if _cell(row.get("divergence_kinds")) else None, "")]
        parts.append('<div class="kv">' + "".join(
            f"<span>{html.escape(k)}: <b>{_cell(v)}</b> {u}</span>" for k, v, u in kv if _cell(v) != "") + "</div>")
    parts.append(f"<figure>{_img(plot_levels(assessments, rows, f'{name}: awareness over time'), f'{name} levels')}"
                 f"<figcaption>{html.escape(_levels_caption(assessments))} Below: where the driver looked "
                 "(road ahead, each mirror, over the shoulder, each vehicle; from a gaze stream, else the vehicles "
                 "looked at), the divergences per frame by kind, and what the HMI pointed at (the attention target). Shaded: the window TOR → lane "
                 "change.</figcaption></figure>")
    parts.append(f"<h4>What the HMI would show</h4>{_timeline_html(assessments)}")
    for row in rows:
        for label, a, png in plot_birdseye(assessments, row, f"{name}: the road from above", records):
            parts.append(f'<div class="frame"><figure>{_img(png, f"{name} bird view at the {label}")}'
                         "<figcaption>Filled: the sensed (world) positions, coloured by the driver's awareness of "
                         "each vehicle; dashed: where the driver believes them; yellow ring: the attention "
                         f'target.</figcaption></figure><div class="causes"><h4>At the {html.escape(label)} '
                         f"(t = {float(a.get('t', 0.0)):.1f} s)</h4>{_causes_html(a)}</div></div>")
            if on_map:
                raw = on_map["frames"].get(round(float(a.get("t", 0.0)), 6))
                if raw is not None:
                    fig = map_figure(on_map["outline"], raw, a, f"{name}: the road on the map at the {label}")
                    parts.append(f"<figure>{_img(_png(fig), f'{name} map at the {label}')}<figcaption>The real "
                                 "road shape (the map's lanes) with the sensed positions in map coordinates, "
                                 "coloured as above.</figcaption></figure>")
    return "\n".join(parts)


def map_of_recording(path: str | os.PathLike) -> dict | None:
    """For a recording in map coordinates: {"outline": the map's lanes as polylines, "frames": raw
    frame records by t}, else None (the bird's-eye views are in road coordinates either way)."""
    from .sources.jsonl import read_jsonl_records

    p = Path(path)
    if not p.is_file() or not p.name.endswith((".jsonl", ".json", ".ndjson")):
        return None
    frames, outline = {}, None
    for record in read_jsonl_records(p):
        road = record.get("road") if isinstance(record, dict) else None
        if road is not None:
            if not isinstance(road, dict) or "map" not in road:
                return None
            from .maps import road_outline

            outline = road_outline(p.parent / road["map"])
        elif outline is not None and "t" in record:
            frames[round(float(record["t"]), 6)] = record
        elif outline is None:
            return None
    return {"outline": outline, "frames": frames} if outline is not None else None


def map_figure(outline: list, raw: dict, a: dict, title: str, radius: float = 150.0):
    """The real road shape around the ego car: the map's lanes and the vehicles of one raw (map
    coordinate) frame record, coloured by the KB's status."""
    from matplotlib.patches import Circle

    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 5))
    ego = raw.get("ego") or {}
    ex, ey = (ego.get("position") or [0.0, 0.0])[:2]
    for line in outline:
        xs, ys = zip(*line)
        ax.plot(xs, ys, color="#9a9a9a", lw=0.6, zorder=1)
    status = sv.vehicle_status(a)
    for v in raw.get("vehicles") or []:
        x, y = v["position"][:2]
        ax.add_patch(Circle((x, y), 1.6, facecolor=sv.status_colour(status.get(v.get("ID"))), edgecolor="black",
                            lw=0.5, zorder=3))
        ax.text(x, y + 2.2, str(v.get("ID")), fontsize=6, ha="center", zorder=4, clip_on=True)
    ax.add_patch(Circle((ex, ey), 1.8, facecolor=sv.EGO_COLOUR, edgecolor="black", lw=0.6, zorder=5))
    ax.set_xlim(ex - radius, ex + radius)
    ax.set_ylim(ey - radius * 0.7, ey + radius * 0.7)
    ax.set_aspect("equal")
    ax.set_title(title, loc="left", fontsize=9)
    ax.set_xlabel("x (map) [m]")
    ax.set_ylabel("y (map) [m]")
    fig.tight_layout()
    return fig


def build_report(results: str | os.PathLike, *, records: list[dict] | None = None, max_drives: int = 12,
                 title: str | None = None, sagat: str | os.PathLike | None = None,
                 on_map: dict | None = None) -> str:
    """The report as one HTML string."""
    res = load_results(results, records)
    summary = res["summary"]
    title = title or ("situ study report" if res["kind"] == "batch" else "situ drive report")
    n_drives = summary["drive"].nunique()
    n_failed = summary.loc[summary["status"] != "ok", "drive"].nunique()
    from .report_sweep import is_sweep, settings_of, sweep_section

    sweep_meta = f" × {len(settings_of(summary))} settings" if is_sweep(summary) else ""
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           f"<title>{html.escape(title)}</title><style>{_CSS}</style></head><body>",
           f"<h1>{html.escape(title)}</h1>",
           f'<p class="meta">{html.escape(str(results))} · {n_drives} drive(s){sweep_meta}, {n_failed} failed, '
           f"{len(summary)} take-over row(s)</p>"]
    levels = sorted(c[:-5] for c in summary.columns if c.endswith("_mean") and f"{c[:-5]}_min" in summary.columns)
    out.append(legend_html(levels))
    if res["kind"] == "batch":    # a sweep's comparison of its settings comes first
        out.append(sweep_section(summary, res["dir"]))   # "" for a batch without a sweep
    out.append("<h2>Summary</h2>")
    out.append(_summary_table(summary))
    if res["kind"] == "batch":
        out.append("<h2>Across drives</h2>")
        for caption, png in plot_distributions(summary):
            out.append(f"<figure>{_img(png, caption)}<figcaption>{html.escape(caption)}</figcaption></figure>")
    out.append("<h2>Drives</h2>")
    names = list(res["drives"])
    shown = names[:max_drives] if max_drives >= 0 else names
    if len(shown) < len(names):
        out.append(f'<p class="meta">showing {len(shown)} of {len(names)} drives (--max-drives)</p>')
    for name in shown:
        drive = (res.get("loaded") or {}).get(name)
        if drive is None:
            drive = load_drive(res["drives"][name], name=name)
            rows = summary[summary["drive"] == name].to_dict("records")
            if rows:  # the batch's rows (from the input records) know the TOR exactly
                drive["rows"] = rows
        out.append(_drive_section(drive, records, on_map))
    if sagat is not None:   # `situ sagat score --out SUMMARY.csv`: the validation against people
        from .sagat_report import section

        out.append(section(sagat))
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def output_problem(out: str | os.PathLike) -> str | None:
    """Why the report cannot be written to `out` (its directory is missing, or it is a
    directory), or None. Like `situ run --out`, situ report creates no directory."""
    out = Path(out)
    if out.is_dir():
        return f"cannot write {out}: it is a directory"
    if not out.parent.is_dir():
        return f"cannot write {out}: no such directory {out.parent}"
    return None


def write_report(results: str | os.PathLike, out: str | os.PathLike, **kwargs) -> Path:
    """Build the report and write it to `out`; a ValueError when `out` cannot be written (its
    directory must exist, see output_problem), before the report is built."""
    problem = output_problem(out)
    if problem:
        raise ValueError(problem)
    text = build_report(results, **kwargs)
    out = Path(out)
    try:
        out.write_text(text, encoding="utf-8")
    except OSError as err:
        raise ValueError(f"cannot write {out}: {err.strerror}") from None
    return out
