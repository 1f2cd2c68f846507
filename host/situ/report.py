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
from situ.sources.jsonl import JSONLineError, parse_json_line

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
    fig, (ax, axd) = plt.subplots(2, 1, figsize=(11, 4.8), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1.3], "hspace": 0.08})
    levels = sorted({level for a in assessments for level in sv.scores(a)})
    for level in levels:
        colour = level_colour(level)
        ys = [(a.get("awareness") or {}).get(level) for a in assessments]
        gaps = any(y is None for y in ys)
        ys = [float("nan") if y is None else float(y) for y in ys]
        ax.plot(ts, ys, color=colour, lw=1.8, label=level.upper() + (" (gaps: no task)" if gaps else ""))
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
        axd.legend(loc="upper left", fontsize=7, ncol=min(len(kinds), 4), frameon=False)
    else:
        axd.text(0.5, 0.5, "no divergences", transform=axd.transAxes, ha="center", va="center", color="#777")
    axd.set_ylabel("divergences")
    axd.set_xlabel("t [s]")
    marks = []
    for row in rows:
        kt = _key_times(row)
        for key, label, colour in KEY_EVENTS:
            if kt[key] is not None:
                for a_ in (ax, axd):
                    a_.axvline(kt[key], color=colour, ls="--", lw=1.2)
                marks.append((kt[key], label, colour))
        if kt["tor"] is not None:
            end = kt["lane_change"] if kt["lane_change"] is not None else (ts[-1] if ts else kt["tor"])
            ax.axvspan(kt["tor"], end, color="#f2f2f2", zorder=0)
    ax.legend(loc="lower right", ncol=3, frameon=False)
    if ts:
        ax.set_xlim(ts[0], ts[-1] if ts[-1] > ts[0] else ts[0] + 1)
    _event_labels(fig, ax, marks)
    return fig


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
    kind, parts = sv.parse_element(aw.get("attention_target"))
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
    kind, parts = sv.parse_element(target)
    x0, x1 = road_window(a, ego)
    # the road: one strip per lane
    w = sv.LANE_WIDTH
    for lane, y in centres.items():
        ax.add_patch(Rectangle((x0, y - w / 2), x1 - x0, w, facecolor="#e6e6e6", edgecolor="none", zorder=0))
        ax.text(x0 + 1, y, f"lane {lane}", fontsize=7, color="#666", va="center", zorder=1, clip_on=True)
    # where a lane ends (from the recording's road line): hatched from its end on
    for lane, end in (lane_ends or {}).items():
        if lane in centres and end < x1:
            start = max(end, x0)
            y = centres[lane]
            ax.add_patch(Rectangle((start, y - w / 2), x1 - start, w, facecolor="#ffffff", edgecolor="#c0392b",
                                   hatch="///", lw=0, zorder=1, label="lane end"))
            if end >= x0:
                ax.axvline(end, ymin=0, ymax=1, color="#c0392b", lw=1.5, zorder=2)
                ax.text(end, y, " lane ends", fontsize=7, color="#c0392b", va="center", ha="left", zorder=8,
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
        ax.text(p["x"], p["y"] + (p.get("width") or 1.8) / 2 + 0.25, vid, fontsize=7, ha="center", va="bottom",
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
        ax.text(ego["x"], ego["y"] - (ego.get("width") or 1.9) / 2 - 0.25, ego_id or "ego", fontsize=7, ha="center",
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
    aw = a.get("awareness") or {}

    def fmt(v):
        return "no task" if v is None else f"{v:.2f}"

    levels = "  ".join(f"{k.upper()} {fmt(v)}" for k, v in sv.scores(a).items())
    ax.set_title(f"{label}: t = {float(a.get('t', 0.0)):.2f} s (frame {a.get('frame')})   "
                 f"{levels}   attention: {target or 'none'}", loc="left")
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
    fig.legend(handles=_legend_handles(), loc="lower center", ncol=5, fontsize=8,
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
    """The first divergences of one frame with their messages and causes."""
    divergences = (a.get("awareness") or {}).get("divergences") or []
    if not divergences:
        return '<p class="meta">no divergences: the driver\'s picture matches the scene</p>'
    items = []
    for d in divergences[:limit]:
        causes = "; ".join(
            html.escape(c.get("kind", "")) + (" (" + ", ".join(f"{html.escape(k)} = {html.escape(str(v))}"
                                                              for k, v in c.items() if k != "kind") + ")"
                                              if len(c) > 1 else "")
            for c in d.get("because") or [])
        items.append(f"<li><b>{html.escape(str(d.get('message') or d.get('kind')))}</b><br>"
                     f"<span class=\"meta\">{html.escape(str(d.get('kind')))} {html.escape(str(d.get('element')))} "
                     f"(priority {d.get('priority')})</span>"
                     + (f"<br><span class=\"why\">because: {causes}</span>" if causes else "") + "</li>")
    more = len(divergences) - limit
    return "<ol>" + "".join(items) + "</ol>" + (f'<p class="meta">… and {more} more</p>' if more > 0 else "")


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


def plot_distributions(summary) -> list[tuple[str, str]]:
    """The batch plots: (caption, base64 PNG)."""
    plt = _plt()
    from matplotlib.ticker import MaxNLocator

    ok = summary[summary["status"] == "ok"]
    out = []

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.4))
    for ax, col, label, colour in (
        (axes[0], "takeover_time", "take-over time (TOR -> take-over) [s]", "#ff7f0e"),
        (axes[1], "lane_change_time", "TOR -> lane change [s]", "#2ca02c"),
        (axes[2], "left_lane_fixation_time", "TOR -> first fixation on the left lane [s]", "#1f77b4"),
    ):
        vals = _num(ok[col])
        if len(vals):
            ax.hist(vals, bins=min(max(len(vals), 3), 20), color=colour, edgecolor="white")
            ax.yaxis.set_major_locator(MaxNLocator(integer=True))
            ax.axvline(vals.median(), color="black", lw=1, ls="--")
            ax.text(0.98, 0.95, f"n={len(vals)}\nmedian {vals.median():.2f} s", transform=ax.transAxes,
                    ha="right", va="top", fontsize=8)
        else:
            ax.text(0.5, 0.5, "no data", transform=ax.transAxes, ha="center", va="center", color="#777")
        ax.set_xlabel(label)
        ax.set_ylabel("drives")
    fig.tight_layout()
    out.append(("Take-over timing across drives (dashed: median)", _png(fig)))

    fig, ax = plt.subplots(figsize=(12, 3.6))
    data, labels, colours = [], [], []
    levels = sorted(c[:-4] for c in summary.columns if c.endswith("_min") and f"{c[:-4]}_mean" in summary.columns)
    for level in levels:
        for stat in ("min", "mean"):
            data.append(_num(ok[f"{level}_{stat}"]).tolist())
            labels.append(f"{level.upper()} {stat}")
            colours.append(level_colour(level))
    if any(data):
        bp = ax.boxplot([d if d else [float("nan")] for d in data], tick_labels=labels, patch_artist=True,
                        widths=0.55)
        for patch, c, lab in zip(bp["boxes"], colours, labels):
            patch.set_facecolor(c)
            patch.set_alpha(0.45 if lab.endswith("min") else 0.85)
        for i, d in enumerate(data, 1):
            ax.scatter([i] * len(d), d, s=10, color="black", zorder=3, alpha=0.6)
    ax.set_ylim(-0.03, 1.05)
    ax.set_ylabel("score over TOR -> lane change")
    fig.tight_layout()
    out.append((f"Awareness {', '.join(l.upper() for l in levels)} between the TOR and the lane change, "
                "across drives", _png(fig)))

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 3.6), gridspec_kw={"width_ratios": [2, 1]})
    totals = Counter()
    for js in ok["divergence_kinds"].dropna():
        try:
            totals.update(parse_json_line(js))
        except (TypeError, ValueError):   # JSONLineError, or not a dict of counts
            pass
    kinds = sorted(k for k in totals if totals[k])
    if kinds:
        drives_with = [int((_num(ok[f"div_{k}"]) > 0).sum()) if f"div_{k}" in ok else 0 for k in kinds]
        y = range(len(kinds))
        ax1.barh(list(y), [totals[k] for k in kinds], height=0.6, color=[DIV_COLOURS.get(k, "#999") for k in kinds])
        ax1.set_ylim(max(len(kinds), 4) - 0.5, -0.5)
        ax1.set_yticks(list(y), kinds)
        for i, (k, n_d) in enumerate(zip(kinds, drives_with)):
            ax1.text(totals[k], i, f"  {totals[k]} ({n_d} drives)", va="center", fontsize=8)
        ax1.set_xlabel("distinct divergences between TOR and lane change (all drives)")
    else:
        ax1.text(0.5, 0.5, "no divergences", transform=ax1.transAxes, ha="center", va="center", color="#777")
    proj = ok["lane_change_in_projection"].dropna().astype(bool) if "lane_change_in_projection" in ok else []
    n_yes = int(sum(proj))
    n_no = len(proj) - n_yes
    n_none = len(ok) - len(proj)
    ax2.bar(["in\nprojection", "not in\nprojection", "no lane\nchange"], [n_yes, n_no, n_none],
            color=["#2ca02c", "#d62728", "#bbbbbb"])
    ax2.set_ylabel("take-overs")
    ax2.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax2.set_title("executed lane change vs. world projection", fontsize=9)
    fig.tight_layout()
    out.append(("Divergence kinds and the executed lane change", _png(fig)))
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
"""

_TABLE_COLS = [
    ("drive", "drive"), ("status", "status"), ("frames", "frames"), ("tor_t", "TOR t [s]"),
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
        cols.extend([(f"{level}_mean", f"{level.upper()} mean") for level in levels] if c == "<levels>" else [(c, t)])
    head = "".join(f'<th class="{"l" if c in ("drive", "status", "error") else ""}">{html.escape(t)}</th>'
                   for c, t in cols)
    body = []
    for _, row in summary.iterrows():
        cls = ' class="err"' if row.get("status") != "ok" else ""
        tds = "".join(f'<td class="{"l" if c in ("drive", "status", "error") else ""}">{_cell(row.get(c))}</td>'
                      for c, _ in cols)
        body.append(f"<tr{cls}>{tds}</tr>")
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def _img(b64: str, alt: str) -> str:
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{b64}">'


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
              ("relevant vehicles fixated", rel, ""), ("divergences", row.get("divergence_kinds"), "")]
        parts.append('<div class="kv">' + "".join(
            f"<span>{html.escape(k)}: <b>{_cell(v)}</b> {u}</span>" for k, v, u in kv if _cell(v) != "") + "</div>")
    parts.append(f"<figure>{_img(plot_levels(assessments, rows, f'{name}: awareness over time'), f'{name} levels')}"
                 "<figcaption>L1 perception, L2 interpretation, L3 projection per frame; below, the divergences "
                 "per frame by kind. Shaded: the window TOR → lane change.</figcaption></figure>")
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
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           f"<title>{html.escape(title)}</title><style>{_CSS}</style></head><body>",
           f"<h1>{html.escape(title)}</h1>",
           f'<p class="meta">{html.escape(str(results))} · {n_drives} drive(s), {n_failed} failed, '
           f"{len(summary)} take-over row(s)</p>"]
    out.append("<h2>Summary</h2>")
    out.append(_summary_table(summary))
    if res["kind"] == "batch":
        out.append("<h2>Across drives</h2>")
        for caption, png in plot_distributions(summary):
            out.append(f"<figure>{_img(png, caption)}<figcaption>{html.escape(caption)}</figcaption></figure>")
        from .report_sweep import sweep_section

        out.append(sweep_section(summary, res["dir"]))   # "" for a batch without a sweep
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
