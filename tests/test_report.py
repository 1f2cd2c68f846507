"""situ report: a self-contained HTML whose plots are real, non-empty PNGs."""

from __future__ import annotations

import base64
import re
import struct

import pytest

from situ import batch, report
from situ.cli import main
from situ.pipeline import Assessor
from situ.synthetic import takeover_drive, write_drive

IMG = re.compile(r'<img [^>]*src="data:image/png;base64,([A-Za-z0-9+/=]+)"')
DURATION = 7.0


def _pngs(html: str) -> list[bytes]:
    return [base64.b64decode(m) for m in IMG.findall(html)]


def _check_png(data: bytes) -> None:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])  # the IHDR chunk
    assert width >= 400 and height >= 150
    assert len(data) > 10_000  # a plot, not a blank image


def _assess(path, records) -> None:
    a = Assessor(source=str(path))
    with open(path, "w", encoding="utf-8") as f:
        for r in records:
            out = a.feed(r)
            if out is not None:
                f.write(out.to_json() + "\n")


@pytest.fixture(scope="module")
def one_drive(tmp_path_factory):
    root = tmp_path_factory.mktemp("report1")
    path = root / "drive.jsonl"
    _assess(path, takeover_drive(seed=4, duration=DURATION))
    return path


def test_single_drive_report(one_drive, tmp_path):
    out = tmp_path / "report.html"
    assert main(["report", str(one_drive), "--out", str(out)]) == 0
    html = out.read_text(encoding="utf-8")
    pngs = _pngs(html)
    assert len(pngs) == 1 + 3  # L1-L3 over time, the bird's-eye view at each key frame (TOR, take-over, lane change)
    assert "What the HMI would show" in html and "not seen yet" in html   # the messages over time
    assert html.count('<div class="causes">') == 3 and "because:" in html   # the causes beside each view
    for png in pngs:
        _check_png(png)
    assert not re.search(r'(src|href)="https?:', html)  # self-contained
    # without the input recording the TOR comes from the world view (fluent takeover_request)
    res = report.load_results(one_drive)
    row = res["summary"].iloc[0]
    assert row["tor_t"] == pytest.approx(1.5)
    assert row["lane_change_from"] == -3


def test_batch_report(tmp_path):
    study = tmp_path / "out"
    rows = []
    for seed in (5, 6):
        rec = write_drive(tmp_path / f"d{seed}.jsonl", takeover_drive(seed=seed, duration=DURATION))
        rows += batch.assess_drive(str(rec), f"d{seed}", str(study))["rows"]
    rows.append(batch.error_row("broken", "broken.jsonl", "FrameError: broken.jsonl:3: not valid JSON"))
    batch.write_summary(rows, study)
    out = tmp_path / "study.html"
    report.write_report(study, out)
    html = out.read_text(encoding="utf-8")
    pngs = _pngs(html)
    assert len(pngs) == 3 + 2 * (1 + 3)  # 3 distribution figures, per drive the levels and 3 key frames
    for png in pngs:
        _check_png(png)
    assert "broken" in html and "not valid JSON" in html
    assert html.count('<h3 id="drive-') == 2


# --------------------------------------------------------------------------- what the pictures show


def _close_frames(t_tor=1.0, t_take=3.0, t_lc=3.4):
    """Three key events, the take-over and the lane change 0.4 s apart (their labels would collide)."""
    frames = []
    for k in range(60):
        t = k * 0.1
        frames.append({"frame": k, "t": t, "world": {"entities": [], "positions": []}, "driver": {},
                       "awareness": {"l1": 1.0, "l2": 1.0, "l3": None, "levels": ["l1", "l2", "l3"],
                                     "divergences": []}})
    row = {"tor_t": t_tor, "takeover_t": t_take, "lane_change_t": t_lc}
    return frames, row


def test_event_labels_never_overlap():
    frames, row = _close_frames()
    fig = report.levels_figure(frames, [row], "close events")
    ax = fig.axes[0]
    renderer = fig.canvas.get_renderer()
    labels = [t for t in ax.texts if t.get_text().strip() in ("TOR", "take-over", "lane change")]
    assert sorted(t.get_text().strip() for t in labels) == ["TOR", "lane change", "take-over"]
    boxes = [t.get_window_extent(renderer) for t in labels]
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            assert not a.overlaps(b), "two event labels overlap"
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "L3 (gaps: no task)" in legend   # L3 without a task is shown as such, not as 1.0


def _birdseye_assessment():
    def pos(i, lane, x, y):
        return {"id": i, "lane": lane, "x": x, "y": y, "speed": 25.0, "length": 4.6, "width": 1.8}

    world = {"entities": ["a", "b"], "positions": [pos("car0", -3, 100.0, -8.75), pos("a", -2, 120.0, -5.25),
                                                    pos("b", -2, 150.0, -5.25)],
             "gaps": [{"lane": -2, "rear": "a", "front": "b", "size": 25.4}]}
    return {"frame": 3, "t": 0.3, "world": world, "driver": {"entities": [], "positions": []},
            "awareness": {"l1": 0.0, "l2": 0.5, "l3": 1.0, "levels": ["l1", "l2", "l3"],
                          "attention_target": "gap(a,b)", "vehicle_status": {"a": "missed", "b": "known"},
                          "divergences": [{"kind": "phantom_gap", "element": "gap(a,b)", "priority": 80}]}}


def test_message_timeline_groups_the_first_divergence():
    def frame(t, *divs):
        return {"t": t, "awareness": {"divergences": [{"kind": k, "element": e, "message": m} for k, e, m in divs]}}

    frames = [frame(0.0), frame(0.1, ("a", "v1", "v1 (30)"), ("b", "v2", "x")), frame(0.2, ("a", "v1", "v1 (29)")),
              frame(0.3, ("b", "v2", "v2!")), frame(0.4)]
    assert report.message_timeline(frames) == [
        {"from": 0.1, "to": 0.2, "kind": "a", "element": "v1", "message": "v1 (30)"},
        {"from": 0.3, "to": 0.3, "kind": "b", "element": "v2", "message": "v2!"}]


def test_birdseye_lane_end_labels_above_the_ring_and_the_legend():
    a = _birdseye_assessment()
    records = [{"road": {"lanes": [-1, -2, -3], "lane_ends": [{"lane": -3, "x": 180.0}]}}]
    fig = report.birdseye_figure([a], {"tor_t": 0.3}, "test", records)
    ax = fig.axes[0]
    ends = [p for p in ax.patches if p.get_label() == "lane end"]
    assert len(ends) == 1 and ends[0].get_x() == pytest.approx(180.0)     # drawn where lane -3 ends
    ring = max(p.get_zorder() for p in ax.patches if p.get_edgecolor()[:3] == pytest.approx((1.0, 0.85, 0.0)))
    names = [t for t in ax.texts if t.get_text() in ("a", "b")]
    assert len(names) == 2 and all(t.get_zorder() > ring for t in names)  # the ring never hides a name
    assert any(t.get_text() == "car0" for t in ax.texts)                   # the ego's own id, not "ego"
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "attention target: a lane change" in legend and "lane end" in legend
    # without a road line nothing is hatched
    fig = report.birdseye_figure([a], {"tor_t": 0.3}, "test", None)
    assert not [p for p in fig.axes[0].patches if p.get_label() == "lane end"]


def test_report_renders_in_headless_chromium(one_drive, tmp_path):
    """The page as a browser shows it: every plot decodes and has its size."""
    import shutil
    import subprocess

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        pytest.skip("no chromium (CI installs it: .ci/run)")
    out = tmp_path / "report.html"
    assert main(["report", str(one_drive), "--out", str(out)]) == 0
    probe = tmp_path / "probe.html"
    probe.write_text(out.read_text(encoding="utf-8").replace(
        "</body>", "<script>window.onload=()=>{document.title=[...document.images]"
                   ".map(i=>i.complete&&i.naturalWidth>600?'ok':'bad').join(',')}</script></body>"), encoding="utf-8")
    done = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                           "--disable-background-networking", "--disable-component-update", "--disable-sync",
                           f"--user-data-dir={tmp_path / 'chromium'}", "--dump-dom", probe.as_uri()],
                          capture_output=True, text=True, timeout=120)
    title = re.search(r"<title>(.*?)</title>", done.stdout, re.S)
    assert title and title.group(1).split(",") == ["ok"] * 4, done.stdout[:300]


def test_the_road_view_takes_in_the_attention_target_and_every_relevant_vehicle(handmade_assessments,
                                                                                handmade_records, tmp_path):
    """At the take-over of the hand-made drive (t 3.5 s) the driver should look at v4, 76.5 m behind
    the ego car: the relevance reaches 100 m behind (relevance_behind_cm), so the road view must
    reach that far too, not stop at the default 70 m (the title said "attention: v4", no v4 drawn)."""
    import json

    path = tmp_path / "handmade.jsonl"
    path.write_text("".join(json.dumps(a) + "\n" for a in handmade_assessments), encoding="utf-8")
    drive = report.load_drive(path, handmade_records)
    frames = dict(report.key_frames(drive["assessments"], drive["rows"][0]))
    a = frames["take-over"]
    assert float(a["t"]) == pytest.approx(3.5) and a["awareness"]["attention_target"] == "v4"
    world = {p["id"]: p for p in a["world"]["positions"]}
    assert world["v4"]["x"] - world["ego"]["x"] < -70.0             # outside the default window
    # the figure shows v4's box, its name and the yellow ring inside the axes
    fig = report.birdseye_figure(drive["assessments"], drive["rows"][0], "test", handmade_records,
                                 [("take-over", a)])
    ax = fig.axes[0]
    lo, hi = ax.get_xlim()
    for vid in set(a["awareness"]["relevant"]) | {"v4"}:
        p = world[vid]
        assert lo <= p["x"] - p["length"] / 2 and p["x"] + p["length"] / 2 <= hi, vid
    assert any(t.get_text() == "v4" and lo <= t.get_position()[0] <= hi for t in ax.texts)
    rings = [p for p in ax.patches if p.get_edgecolor()[:3] == pytest.approx((1.0, 0.85, 0.0))]
    assert rings and all(lo <= r.get_x() and r.get_x() + r.get_width() <= hi for r in rings)
    assert hi - lo < 300             # still a road view, not the whole drive
    # the window is road_window's: the default stretch, widened for the target and the relevant
    assert (lo, hi) == pytest.approx(report.road_window(a))
    x0, x1 = report.road_window(a)
    assert x0 < world["ego"]["x"] - report.VIEW_BEHIND_M and x1 >= world["ego"]["x"] + report.VIEW_AHEAD_M


def test_report_refuses_a_missing_output_directory(one_drive, tmp_path):
    """As situ run --out and situ facts --out: no directory is created for the report."""
    import subprocess
    import sys

    out = tmp_path / "nonexist" / "r.html"
    done = subprocess.run([sys.executable, "-m", "situ.cli", "report", str(one_drive), "--out", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 2
    assert done.stderr.strip() == f"situ report: cannot write {out}: no such directory {out.parent}"
    assert not out.parent.exists()
    with pytest.raises(ValueError, match="no such directory"):
        report.write_report(one_drive, out)
    assert not out.parent.exists()
