"""The report's comparison of a parameter sweep's settings (`situ batch --sweep ...`).

    from situ.report_sweep import sweep_section
    html_text = sweep_section(summary, results_dir)    # "" for a batch without a sweep

Per setting (the summary's ``setting`` column, with its ``c_<name>`` constants): a table of the
drives assessed and failed, the mean L1-L3 at the take-over request (read from the per-frame files
``DIR/drives/<setting>/<drive>.jsonl`` at the row's TOR frame), the mean of the window means
(TOR -> lane change), the take-over time, the time to the first left-lane fixation and the
distinct divergences; and two plots: L1 at the TOR per setting (a box per setting, a dot per
take-over) and the mean L1-L3 per setting.
"""

from __future__ import annotations

import html
import math
import os
from pathlib import Path
from typing import Any

from situ.sources.jsonl import JSONLineError, parse_json_line

SMALL_N = 10    # at most this many take-overs per setting: dots and the median, not a box


def is_sweep(summary) -> bool:
    return "setting" in summary.columns and summary["setting"].notna().any()


def settings_of(summary) -> list[str]:
    """The settings in the summary's order."""
    return list(dict.fromkeys(str(s) for s in summary["setting"].dropna()))


def _levels(summary) -> list[str]:
    return sorted(c[:-4] for c in summary.columns if c.endswith("_min") and f"{c[:-4]}_mean" in summary.columns)


def levels_at_tor(summary, results_dir: str | os.PathLike) -> dict[tuple[str, str, int], dict[str, Any]]:
    """{(setting, drive, tor_frame): {level: score}} from the per-frame files (each file read only
    up to its last TOR frame)."""
    out: dict[tuple[str, str, int], dict[str, Any]] = {}
    ok = summary[(summary["status"] == "ok") & summary["tor_frame"].notna()]
    wanted: dict[tuple[str, str], set[int]] = {}
    for _, row in ok.iterrows():
        wanted.setdefault((str(row["setting"]), str(row["drive"])), set()).add(int(row["tor_frame"]))
    for (setting, drive), frames in wanted.items():
        path = Path(results_dir) / "drives" / setting / f"{drive}.jsonl"
        if not path.exists():
            continue
        last = max(frames)
        with path.open(encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                if '"frame"' not in line:
                    continue
                try:
                    a = parse_json_line(line)
                except JSONLineError as err:
                    raise ValueError(f"{path}:{n}: not an assessment: {err}") from None
                frame = a.get("frame")
                if frame in frames:
                    aw = a.get("awareness") or {}
                    names = aw.get("levels") or [k for k in ("l1", "l2", "l3") if k in aw]
                    out[(setting, drive, frame)] = {k: aw.get(k) for k in names}
                if isinstance(frame, int) and frame >= last:
                    break
    return out


def _mean(values) -> float | None:
    vals = [float(v) for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]
    return sum(vals) / len(vals) if vals else None


def _fmt(v: Any) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return ""
    return f"{v:.2f}" if isinstance(v, float) else html.escape(str(v))


def sweep_table(summary, results_dir: str | os.PathLike) -> tuple[list[str], list[dict[str, Any]]]:
    """(columns, one dict per setting) of the comparison."""
    at_tor = levels_at_tor(summary, results_dir)
    levels = _levels(summary)
    consts = [c for c in summary.columns if c.startswith("c_")]
    rows = []
    for setting in settings_of(summary):
        part = summary[summary["setting"] == setting]
        ok = part[part["status"] == "ok"]
        row: dict[str, Any] = {"setting": setting}
        for c in consts:
            row[c[2:]] = part[c].dropna().iloc[0] if part[c].notna().any() else None
        row["drives"] = int(part["drive"].nunique())
        row["failed"] = int(part.loc[part["status"] != "ok", "drive"].nunique())
        tors = [(setting, str(r["drive"]), int(r["tor_frame"]))
                for _, r in ok[ok["tor_frame"].notna()].iterrows()]
        for level in levels:
            row[f"{level.upper()} at TOR"] = _mean(at_tor.get(k, {}).get(level) for k in tors)
        for level in levels:
            row[f"{level.upper()} mean"] = _mean(ok[f"{level}_mean"].tolist())
        row["take-over [s]"] = _mean(ok["takeover_time"].tolist())
        row["left-lane fix. [s]"] = _mean(ok["left_lane_fixation_time"].tolist())
        row["divergences per drive"] = _mean(ok["divergences"].astype("float64").tolist())
        row["_l1_at_tor"] = [at_tor[k].get("l1") for k in tors if k in at_tor]
        rows.append(row)
    columns = [c for c in (rows[0] if rows else {}) if not c.startswith("_")]
    return columns, rows


def plot_sweep(rows: list[dict[str, Any]], levels: list[str]) -> list[tuple[str, str]]:
    """(caption, base64 PNG) of the comparison plots."""
    from situ.report import _plt, _png, level_colour

    plt = _plt()
    labels = [r["setting"].replace(",", "\n") for r in rows]
    out = []
    width = max(6.0, 1.3 * len(rows) + 2)
    fig, ax = plt.subplots(figsize=(min(width, 14.0), 3.6))
    data = [[v for v in r["_l1_at_tor"] if v is not None] for r in rows]
    if any(data):
        if max(len(d) for d in data) > SMALL_N:
            ax.boxplot([d if d else [float("nan")] for d in data], tick_labels=labels, widths=0.5)
        else:       # few take-overs: a dot each and the median, not a box of three points
            ax.set_xticks(range(1, len(rows) + 1), labels)
            for i, d in enumerate(data, 1):
                if d:
                    med = sorted(d)[len(d) // 2] if len(d) % 2 else sum(sorted(d)[len(d) // 2 - 1:len(d) // 2 + 1]) / 2
                    ax.plot([i - 0.2, i + 0.2], [med, med], color="black", lw=1.4, zorder=2)
        for i, d in enumerate(data, 1):
            xs = [i + (-0.12 + 0.24 * k / (len(d) - 1) if len(d) > 1 else 0.0) for k in range(len(d))]
            ax.scatter(xs, d, s=30, color=level_colour("l1"), edgecolor="black", lw=0.5, zorder=3)
        ax.set_xlim(0.4, len(rows) + 0.6)
    else:
        ax.text(0.5, 0.5, "no take-over request", transform=ax.transAxes, ha="center", va="center", color="#777")
    ax.set_ylim(-0.03, 1.05)
    ax.set_ylabel("L1 at the TOR")
    ax.tick_params(axis="x", labelsize=7)
    fig.tight_layout()
    out.append(("L1 (perception) at the take-over request, per setting (a dot per take-over; the bar or the box: "
                "the median)", _png(fig)))

    fig, ax = plt.subplots(figsize=(min(width, 14.0), 3.6))
    n = max(len(levels), 1)
    bar = 0.8 / n
    for j, level in enumerate(levels):
        xs = [i + (j - (n - 1) / 2) * bar for i in range(len(rows))]
        ys = [r.get(f"{level.upper()} mean") for r in rows]
        ax.bar(xs, [0.0 if y is None else y for y in ys], width=bar, color=level_colour(level), label=level.upper())
    ax.set_xticks(range(len(rows)), labels, fontsize=7)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("mean over TOR -> lane change")
    ax.legend(fontsize=8, ncols=n, loc="upper right")
    fig.tight_layout()
    out.append(("Mean awareness levels between the TOR and the lane change, per setting", _png(fig)))
    return out


def sweep_section(summary, results_dir: str | os.PathLike) -> str:
    """The HTML section comparing the settings of a sweep ("" when the batch had no sweep)."""
    if not is_sweep(summary):
        return ""
    from situ.report import _img

    columns, rows = sweep_table(summary, results_dir)
    head = "".join(f'<th class="{"l" if c == "setting" else ""}">{html.escape(c)}</th>' for c in columns)
    body = "".join(
        "<tr>" + "".join(f'<td class="{"l" if c == "setting" else ""}">{_fmt(r.get(c))}</td>' for c in columns)
        + "</tr>" for r in rows)
    parts = ["<h2>Parameter sweep: the settings compared</h2>",
             f'<p class="meta">{len(rows)} settings of '
             f'{html.escape(", ".join(c[2:] for c in summary.columns if c.startswith("c_")))}; '
             "means over the take-overs of the drives that were assessed</p>",
             f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"]
    parts.append('<div class="pair">' + "".join(
        f"<figure>{_img(png, caption)}<figcaption>{html.escape(caption)}</figcaption></figure>"
        for caption, png in plot_sweep(rows, _levels(summary))) + "</div>")
    return "\n".join(parts)
