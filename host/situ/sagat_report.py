"""The SAGAT section of a report: how well situ predicts what people answer at the freezes.

    from situ import sagat_report
    html_section = sagat_report.section("summary.csv", freezes="freezes.csv", fit="fit.csv")
    sagat_report.write_page("sagat.html", "summary.csv", freezes="freezes.csv", fit="fit.csv")

``section`` returns an HTML fragment (``<h2>`` and what follows, plots as embedded PNGs) from the
CSV files of ``situ sagat score --out SUMMARY.csv --freezes FREEZES.csv`` and ``situ sagat fit
--out FIT.csv``; ``write_page`` wraps it in a page of its own (``situ sagat score --report``).
To show it in ``situ report``, append the fragment to the body in ``report.build_report`` (e.g.
behind a ``--sagat SUMMARY.csv`` option) before ``</body>``.
"""

from __future__ import annotations

import csv
import html
import os
from pathlib import Path

from .report import _plt, _png   # the report's figure style

# The table fits a 1400 px window: small type, headers that wrap at their underscores, and a
# scroll bar of its own (never the page's) for a grid of many constants.
_CSS = ("body{font-family:system-ui,sans-serif;margin:2em;max-width:72em}table{border-collapse:collapse;"
        "font-size:12px}.scroll{overflow-x:auto;max-width:100%}"
        "td,th{border:1px solid #ccc;padding:2px 5px;text-align:right}th{background:#f4f4f4;"
        "max-width:7em;word-break:normal;overflow-wrap:anywhere;vertical-align:bottom}"
        "figure{display:inline-block;margin:0 1em 1em 0}figcaption{font-size:90%;color:#444}")


def _read(path: str | os.PathLike | None) -> list[dict]:
    if not path:
        return []
    with Path(path).open(newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def _num(v) -> float | None:
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def _figure(png: str, caption: str) -> str:
    return (f'<figure><img alt="{html.escape(caption)}" src="data:image/png;base64,{png}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def _levels(rows: list[dict]) -> list[str]:
    return sorted({r["level"] for r in rows if r["level"] != "all"}, key=lambda x: (len(x), x))


def plot_scores(summary: list[dict]) -> str:
    """Per level, pooled over participants: the SAGAT score, situ's agreement and the baseline's."""
    plt = _plt()
    pooled = {r["level"]: r for r in summary if r["participant"] == "all"}
    levels = [lv for lv in _levels(summary) if lv in pooled] + (["all"] if "all" in pooled else [])
    fig, ax = plt.subplots(figsize=(6, 3))
    series = [("sagat_score", "SAGAT score (= truth)", "#999999"), ("agreement", "situ agreement", "#1f77b4"),
              ("baseline_agreement", "baseline: knows everything", "#ff7f0e")]
    width = 0.8 / len(series)
    for k, (key, label, colour) in enumerate(series):
        xs = [i + (k - 1) * width for i in range(len(levels))]
        ys = [_num(pooled[lv].get(key)) or 0.0 for lv in levels]
        ax.bar(xs, ys, width=width, label=label, color=colour)
    ax.set_xticks(range(len(levels)), [f"L{lv}" if lv != "all" else "all" for lv in levels])
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("share of answers")
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title("Answers equal to the truth and to situ's prediction")
    return _png(fig)


def plot_freezes(freezes: list[dict]) -> str:
    """Per level: situ's score at each freeze against the participant's SAGAT score there."""
    plt = _plt()
    levels = _levels(freezes)
    fig, axes = plt.subplots(1, max(len(levels), 1), figsize=(3.2 * max(len(levels), 1), 3), squeeze=False)
    for k, (ax, lv) in enumerate(zip(axes[0], levels)):
        pts = [(_num(f["situ_score"]), _num(f["sagat_score"])) for f in freezes if f["level"] == lv]
        pts = [(x, y) for x, y in pts if x is not None and y is not None]
        ax.scatter([x for x, _ in pts], [y for _, y in pts], s=14, alpha=0.6)
        ax.plot([0, 1], [0, 1], color="#cccccc", lw=1)
        ax.set_xlim(-0.05, 1.05)
        ax.set_ylim(-0.05, 1.05)
        ax.set_xlabel(f"situ L{lv} at the freeze")
        if k == 0:
            ax.set_ylabel("participant's SAGAT score")
        ax.set_title(f"L{lv}: {len(pts)} freezes")
    return _png(fig)


def plot_fit(fit: list[dict]) -> str | None:
    """Agreement over the grid, per participant: a line per participant over the first grid
    constant (the others at their best values for that participant)."""
    if not fit:
        return None
    plt = _plt()
    fixed = {"participant", "n", "agreement", "kappa", "sagat_score", "error_precision", "error_recall", "best"}
    names = [c for c in fit[0] if c not in fixed]
    if not names:
        return None
    first = names[0]
    fig, ax = plt.subplots(figsize=(5, 3))
    for participant in sorted({r["participant"] for r in fit}):
        mine = [r for r in fit if r["participant"] == participant]
        best = next((r for r in mine if r["best"] in ("True", "true", True)), None)
        if best is None:
            continue
        line = sorted(((_num(r[first]), _num(r["agreement"])) for r in mine
                       if all(r[n] == best[n] for n in names[1:])), key=lambda p: p[0])
        ax.plot([x for x, _ in line], [y for _, y in line], marker="o", label=participant,
                lw=2 if participant == "all" else 1)
    ax.set_xlabel(first)
    ax.set_ylabel("agreement")
    ax.set_title("Fit: agreement over the grid")
    ax.legend(fontsize=7)
    return _png(fig)


def _table(rows: list[dict], columns: list[str]) -> str:
    # a header breaks at its underscores ("error_<wbr>precision"), so narrow columns stay narrow
    head = "".join(f"<th>{'_<wbr>'.join(html.escape(part) for part in c.split('_'))}</th>" for c in columns)

    def cell(v):
        x = _num(v)
        return f"{x:.3f}" if x is not None and v not in ("", None) and "." in str(v) else html.escape(str(v or ""))

    body = "".join("<tr>" + "".join(f"<td>{cell(r.get(c))}</td>" for c in columns) + "</tr>" for r in rows)
    return f'<div class="scroll"><table><tr>{head}</tr>{body}</table></div>'


def section(summary: str | os.PathLike, freezes: str | os.PathLike | None = None,
            fit: str | os.PathLike | None = None) -> str:
    """The HTML fragment: the summary table, the plots."""
    rows, points, grid = _read(summary), _read(freezes), _read(fit)
    parts = ["<h2>SAGAT freeze probes</h2>",
             "<p>Answers of the participants at the freezes against the truth (world view) and situ's "
             "prediction (driver view); the baseline predicts that the driver knows everything.</p>"]
    if rows:
        parts.append(_table(rows, list(rows[0])))
        parts.append(_figure(plot_scores(rows), "SAGAT score, situ's agreement and the baseline's, per level"))
    if points:
        parts.append(_figure(plot_freezes(points), "situ's score of the level at each freeze against the "
                                                   "participant's SAGAT score"))
    if grid:
        png = plot_fit(grid)
        if png:
            parts.append(_figure(png, "situ's agreement with each participant over the grid"))
        best = [r for r in grid if r["best"] in ("True", "true")]
        if best:
            parts.append("<h3>Best constants</h3>" + _table(best, list(best[0])))
    return "\n".join(parts) + "\n"


def write_page(out: str | os.PathLike, summary: str | os.PathLike, freezes: str | os.PathLike | None = None,
               fit: str | os.PathLike | None = None, title: str = "situ SAGAT report") -> Path:
    text = (f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
            f"<style>{_CSS}</style></head><body><h1>{html.escape(title)}</h1>\n"
            + section(summary, freezes, fit) + "</body></html>\n")
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    return out
