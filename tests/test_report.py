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
    # L3 without a task is shown as blank, in the words of kb/messages/en.ini, not as 1.0
    w = report.words()
    assert f"{w.level_name('l3')} (blank: {w.level('l3', 'blank')})" in legend
    assert "L3 projection (blank: no lane change to project)" in legend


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


# --------------------------------------------------------------------------- reports a researcher reads without us


def test_the_report_says_what_the_numbers_mean(one_drive):
    html = report.build_report(one_drive)
    legend = html[html.index("What the numbers mean"):html.index("<h2>Summary")]
    # Endsley's levels as the paper names them, each with what situ measures
    for name, words in (("L1 perception", "looked at"), ("L2 interpretation", "gaps"),
                        ("L3 projection", "lane changes")):
        assert name in legend and words in legend
    assert "the environment that build the current situation are perceived" in legend    # the paper's words
    assert "L3 exists only while there is a lane change to make" in legend              # why it is blank / 0
    assert "gaps: no task" not in html


def _divergence(message, kind, element, *causes):
    return {"kind": kind, "element": element, "priority": 60, "message": message, "because": list(causes)}


def test_causes_in_plain_words_under_the_hmi_message():
    a = {"awareness": {"divergences": [
        _divergence("Car c8 behind you on the left lane — not seen yet", "unperceived_vehicle", "c8",
                    {"kind": "never_fixated", "in_range_for": 12.6, "position": "behind", "side": "left",
                     "since": 0.2, "type": "car"}),
        _divergence(None, "impossible_lane_change", "change_lane(-3,-2,behind(v2))",
                    {"kind": "location_taken", "direction": "left", "from_lane": -3, "to_lane": -2, "vehicle": "v2"}),
        _divergence(None, "a_kind_of_a_rule", "v9", {"kind": "some_new_cause", "gap_m": 1.25, "side": "left"}),
    ]}}
    html = report._causes_html(a)
    items = html.split("<li>")[1:]
    assert items[0].startswith("<b>Car c8 behind you on the left lane — not seen yet</b>")   # the message first
    assert "why: the driver has not looked at it since it appeared (0.2 s), and it has been in range for 12.6 s" \
        in items[0]
    assert "why: changing from lane -3 to lane -2 (to the left): v2 is where the driver would go" in items[1]
    assert "<b>impossible lane change: lane change -3 → -2</b>" in items[1]     # no message: the kind in words
    # a cause no line of [causes] knows: its name and details in words ([words]: side.left)
    assert "why: some new cause (gap m 1.2, side on the left lane)" in items[2]
    for item in items:   # the KB's terms only inside the details element
        plain, details = item.split("<details>")
        assert "_" not in plain.replace("&#x27;", "") and "change_lane(" not in plain
        assert "<summary>KB terms</summary>" in details
    assert "never_fixated" in items[0].split("<details>")[1] and "change_lane(-3,-2,behind(v2))" in items[1]


def test_the_attention_target_over_the_drive():
    def frame(t, target):
        return {"t": t, "awareness": {"attention_target": target, "l1": 1.0, "levels": ["l1"]}}

    frames = [frame(0.0, None), frame(0.1, "v1"), frame(0.2, "v1"), frame(0.3, "gap(a,b)"), frame(0.4, None)]
    assert report.attention_timeline(frames) == [{"from": 0.1, "to": 0.3, "target": "v1"},
                                                 {"from": 0.3, "to": 0.4, "target": "gap(a,b)"}]
    fig = report.levels_figure(frames, [], "targets")
    rows = [t.get_text() for t in fig.axes[2].get_yticklabels()]
    assert rows == ["v1", "gap a–b"]      # a row per target, in words, under the levels
    bars = fig.axes[2].collections
    assert len(bars) == 2


def test_a_drives_divergence_counts_are_a_readable_line():
    assert report.divergence_line('{"forgotten_vehicle": 1, "phantom_gap": 2}') == "2 phantom gap, 1 forgotten vehicle"
    assert report.divergence_line("{}") == "none"


def _figures(monkeypatch):
    figs = []
    monkeypatch.setattr(report, "_png", lambda fig: figs.append(fig) or "")
    return figs


def test_a_small_study_shows_each_drive_as_a_point(monkeypatch):
    rows = [{**batch._empty_row(), "drive": f"d{i}", "path": "x", "status": "ok", "takeover_time": 2.0 + i,
             "lane_change_time": 4.0 + i, "left_lane_fixation_time": 1.0, "l1_min": 0.2, "l1_mean": 0.5 + i / 10,
             "divergence_kinds": "{}"} for i in range(3)]
    figs = _figures(monkeypatch)
    report.plot_distributions(batch.summary_frame(rows))
    timing = figs[0]
    for ax in timing.axes:
        assert not [p for p in ax.patches if p.get_height() > 0.0]                 # no histogram bars
        assert sum(len(c.get_offsets()) for c in ax.collections) == 3              # a point per drive
        assert ax.get_title(loc="left").startswith("n=3 drives, median")           # above the plot, not on it
        assert not [t for t in ax.texts if "median" in t.get_text()]
    assert sorted(t.get_text() for t in timing.axes[0].texts) == ["d0", "d1", "d2"]   # which drive each is
    assert not figs[1].axes[0].patches                                              # no boxes of three points
    assert sum(len(c.get_offsets()) for c in figs[1].axes[0].collections) == 3 * 2  # L1 min and mean, a point each


def test_a_level_blank_in_every_drive_of_a_small_study_has_no_point(monkeypatch):
    """L3 is blank in a drive without a lane-change task: with every drive so, its strip has no
    point (the report failed with "x and y must be the same size")."""
    rows = [{**batch._empty_row(), "drive": f"d{i}", "path": "x", "status": "ok", "takeover_time": 2.0 + i,
             "l1_min": 0.2, "l1_mean": 0.5, "l3_min": None, "l3_mean": None, "divergence_kinds": "{}"}
            for i in range(3)]
    figs = _figures(monkeypatch)
    report.plot_distributions(batch.summary_frame(rows))
    assert sum(len(c.get_offsets()) for c in figs[1].axes[0].collections) == 3 * 2  # L1 min and mean; no L3


def test_many_drives_get_a_histogram(monkeypatch):
    rows = [{**batch._empty_row(), "drive": f"d{i}", "path": "x", "status": "ok", "takeover_time": 2.0 + i % 5,
             "divergence_kinds": "{}"} for i in range(report.SMALL_N + 5)]
    figs = _figures(monkeypatch)
    report.plot_distributions(batch.summary_frame(rows))
    assert [p for p in figs[0].axes[0].patches if p.get_height() > 0.0]
    assert figs[0].axes[0].get_title(loc="left").startswith(f"n={report.SMALL_N + 5} drives")


def test_road_view_labels_are_readable():
    a = _birdseye_assessment()
    fig = report.birdseye_figure([a], {"tor_t": 0.3}, "test", None)
    texts = [t for t in fig.axes[0].texts if t.get_text().strip()]
    assert texts and all(t.get_fontsize() >= 9 for t in texts)
    assert "the HMI points at: gap a–b" in fig.axes[0].get_title(loc="left")


def test_the_sagat_page_fits_a_1400_px_window(tmp_path):
    """The SAGAT page's table, with every column `situ sagat score` writes, in a 1400 px browser
    window: the page needs no horizontal scrolling."""
    import shutil
    import subprocess

    from situ import sagat, sagat_report

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        pytest.skip("no chromium (CI installs it: .ci/run)")
    columns = sagat.SUMMARY_COLUMNS + sagat.EXTRA_COLUMNS
    rows = [{c: (f"participant_{p:02d}" if c == "participant" else 0.123456) for c in columns} for p in range(4)]
    summary = tmp_path / "summary.csv"
    sagat.write_csv(summary, rows, columns)
    page = sagat_report.write_page(tmp_path / "sagat.html", summary)
    probe = tmp_path / "probe.html"
    probe.write_text(page.read_text(encoding="utf-8").replace(
        "</body>", "<script>document.title=document.documentElement.scrollWidth</script></body>"), encoding="utf-8")
    done = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                           "--window-size=1400,1000", f"--user-data-dir={tmp_path / 'chromium'}", "--dump-dom",
                           probe.as_uri()], capture_output=True, text=True, timeout=120)
    title = re.search(r"<title>(\d+)</title>", done.stdout)
    assert title and int(title.group(1)) <= 1400, done.stdout[:300]


def test_the_gaze_timeline_by_target():
    frames = [{"t": 0.1, "awareness": {"gaze_targets": ["road"]}},
              {"t": 0.2, "awareness": {"gaze_targets": ["mirror(left)", "road"]}},
              {"t": 0.3, "awareness": {"gaze_targets": ["mirror(left)"]}},
              {"t": 0.4, "awareness": {"gaze_targets": []}},
              {"t": 0.5, "awareness": {"gaze_targets": ["v3", "shoulder(left)"]}}]
    gaze = report.gaze_timeline(frames)
    # a frame's targets cover the time since the previous frame (the first frame's: one step)
    assert [(round(i["from"], 6), round(i["to"], 6), i["target"]) for i in gaze] == [
        (0.0, 0.2, "road"), (0.1, 0.3, "mirror(left)"), (0.4, 0.5, "shoulder(left)"), (0.4, 0.5, "v3")]
    assert report.gaze_row_names(gaze) == ["road", "mirror(left)", "shoulder(left)", "v3"]
    assert report.gaze_timeline([{"t": 0.1, "awareness": {}}]) is None   # an output from before gaze_targets
    many = [{"from": k, "to": k + 1, "target": f"c{k}"} for k in range(report.GAZE_VEHICLE_ROWS + 2)]
    assert report.gaze_row_names(many)[-1] == report.OTHER_VEHICLES


def test_the_levels_plot_has_the_gaze_strip(one_drive):
    import matplotlib
    assessments = report.read_assessments(one_drive)
    assert any(a["awareness"]["gaze_targets"] for a in assessments)   # the vehicles looked at
    fig = report.levels_figure(assessments, [], "drive")
    labels = {t.get_text() for ax in fig.axes for t in ax.get_yticklabels()}
    assert "driver looks at" in {ax.get_ylabel() for ax in fig.axes}
    assert labels & {a for x in assessments for a in x["awareness"]["gaze_targets"]}
    matplotlib.pyplot.close(fig)
