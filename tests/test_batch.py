"""situ batch: a study on a local Dask cluster of two workers, and the summary's definitions."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from situ import batch
from situ.cli import main
from situ.synthetic import takeover_drive, write_study

DURATION = 7.0  # seconds per synthetic drive (70 frames): keeps the study a few seconds long


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    root = tmp_path_factory.mktemp("study")
    inputs = write_study(root / "in", 3, broken=1, duration=DURATION)
    out = root / "out"
    code = main(["batch", str(root / "in"), "--out", str(out), "--workers", "2", "--no-progress"])
    return {"inputs": inputs, "out": out, "code": code}


def _expected(seed: int) -> dict:
    """What the input itself says: TOR, take-over (automation off) and lane change times."""
    frames = [r for r in takeover_drive(seed=seed, duration=DURATION) if "t" in r]
    tor = next(f["t"] for f in frames if f["automation"]["takeover_request"])
    off = next(f["t"] for f in frames if not f["automation"]["ego_automation_state"])
    lc = next(b["t"] for a, b in zip(frames, frames[1:]) if a["ego"]["current_lane"] != b["ego"]["current_lane"])
    return {"frames": len(frames), "tor": tor, "takeover": off, "lane_change": lc}


def test_summary_has_a_row_per_drive_and_the_broken_one_failed(study):
    assert study["code"] == 1  # one drive failed; the others were still assessed
    df = pd.read_parquet(study["out"] / "summary.parquet")
    csv = pd.read_csv(study["out"] / "summary.csv")
    columns, score_columns, kind_columns = batch.summary_columns(
        [{c: None for c in df.columns}])
    assert list(df.columns) == list(csv.columns) == columns
    assert list(df.columns[:len(batch.BASE_COLUMNS)]) == batch.BASE_COLUMNS
    # the KB's three levels, and a column per divergence kind that occurred
    assert score_columns == ["l1_min", "l1_mean", "l2_min", "l2_mean", "l3_min", "l3_mean"]
    assert kind_columns and all(c.startswith("div_") for c in kind_columns)
    assert len(df) == len(csv) == 4
    assert sorted(df["drive"]) == ["broken_000", "drive_000", "drive_001", "drive_002"]
    bad = df[df["drive"] == "broken_000"].iloc[0]
    assert bad["status"] == "error"
    assert "JSON" in bad["error"]
    assert pd.isna(bad["tor_t"])
    ok = df[df["status"] == "ok"]
    assert len(ok) == 3 and ok["error"].isna().all()


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_take_over_metrics_match_the_input(study, seed):
    df = pd.read_parquet(study["out"] / "summary.parquet")
    row = df[df["drive"] == f"drive_{seed:03d}"].iloc[0]
    exp = _expected(seed)
    assert row["frames"] == exp["frames"]
    assert row["tor_index"] == 0
    assert row["tor_t"] == pytest.approx(exp["tor"])
    assert row["takeover_t"] == pytest.approx(exp["takeover"])
    assert row["takeover_time"] == pytest.approx(exp["takeover"] - exp["tor"])
    assert row["lane_change_t"] == pytest.approx(exp["lane_change"])
    assert (row["lane_change_from"], row["lane_change_to"]) == (-3, -2)
    assert row["window_start_t"] == pytest.approx(exp["tor"])
    assert row["window_end_t"] == pytest.approx(exp["lane_change"])
    for level in ("l1", "l2", "l3"):
        assert 0.0 <= row[f"{level}_min"] <= row[f"{level}_mean"] <= 1.0
    # the synthetic driver glances at the left lane shortly after the TOR
    assert 0.0 < row["left_lane_fixation_time"] < exp["lane_change"] - exp["tor"]
    times = json.loads(row["relevant_fixation_times"])
    assert len(times) == row["relevant_vehicles"] >= 1
    assert row["relevant_fixated"] == sum(v is not None for v in times.values())
    kinds = json.loads(row["divergence_kinds"])
    assert sum(kinds.values()) == row["divergences"]
    assert all(row[c] == kinds.get(c[4:], 0) for c in df.columns if c.startswith("div_"))
    assert row["lane_change_in_projection"] in (True, False)


def test_per_frame_files(study):
    drives = study["out"] / "drives"
    for seed in range(3):
        lines = (drives / f"drive_{seed:03d}.jsonl").read_text().splitlines()
        assert len(lines) == _expected(seed)["frames"]
        first = json.loads(lines[0])
        assert {"frame", "t", "world", "driver", "awareness"} <= set(first)
    assert not (drives / "broken_000.jsonl").exists()  # only complete drives; the partial stays aside
    assert (drives / "broken_000.jsonl.partial").exists()
    meta = json.loads((study["out"] / "batch.json").read_text())
    assert meta["workers"] == 2
    assert [d["status"] for d in meta["drives"]] == ["error", "ok", "ok", "ok"]


# --------------------------------------------------------------------------- summarise(), by hand


def _frame(t, tor=False, events=(), lanes=None, fixated=(), world_lc=(), driver_lc=(), levels=(0.5, 0.5, 0.5),
           divs=(), relevant=(), ego_lc=None):
    return {"frame": int(round(t * 10)), "t": t, "tor": tor, "relevant": list(relevant), "ego_lc": ego_lc,
            "events": list(events), "lane": lanes or {}, "world_lc": list(world_lc), "driver_lc": list(driver_lc),
            "fixated": list(fixated), "scores": dict(zip(("l1", "l2", "l3"), levels)), "divs": list(divs)}


def test_summarise_episode_definitions():
    lanes = {"a": "left", "b": "same", "c": "left", "far": None, "away": "right"}
    relevant = ["a", "b", "c"]        # the KB's relevant/2 at the TOR ("away" is out of range)
    lc = (-3, -2, "gap(c,a)")
    frames = [
        _frame(0.0, lanes=lanes, fixated=["a"]),                      # before the TOR: not counted
        _frame(1.0, tor=True, lanes=lanes, relevant=relevant, levels=(0.2, 0.1, 0.0),
               divs=[("unperceived_vehicle", "a"), ("unperceived_vehicle", "c")]),
        _frame(1.5, tor=True, lanes=lanes, fixated=["b"], world_lc=[lc],
               divs=[("unperceived_vehicle", "a")]),
        _frame(2.0, tor=True, lanes=lanes, fixated=["a"], events=["takeover_manual"],
               divs=[("impossible_lane_change", "change_lane(-3,-2,empty(-2))")]),
        _frame(3.0, tor=True, lanes=lanes, ego_lc=lc, levels=(1.0, 0.9, 1.0)),
        _frame(4.0, tor=True, lanes=lanes, fixated=["c"], levels=(0.0, 0.0, 0.0)),  # after the window
    ]
    (row,) = batch.summarise(frames)
    assert row["tor_t"] == 1.0 and row["tor_frame"] == 10
    assert row["takeover_time"] == 1.0
    assert row["lane_change_time"] == 2.0 and row["lane_change_location"] == "gap(c,a)"
    assert row["lane_change_in_projection"] is True
    assert row["lane_change_location_in_projection"] is True
    assert row["lane_change_in_driver_projection"] is False
    assert row["left_lane_fixation_time"] == 1.0  # "a" at t=2.0; the fixation before the TOR does not count
    assert json.loads(row["relevant_fixation_times"]) == {"a": 1.0, "b": 0.5, "c": 3.0}  # "away": 150 m
    assert (row["relevant_vehicles"], row["relevant_fixated"], row["relevant_fixation_max"]) == (3, 3, 3.0)
    assert row["window_frames"] == 4 and row["window_end_t"] == 3.0
    assert row["l1_min"] == 0.2 and row["l1_mean"] == pytest.approx((0.2 + 0.5 + 0.5 + 1.0) / 4)
    assert row["divergences"] == 3 and row["divergence_frames"] == 4
    assert json.loads(row["divergence_kinds"]) == {"impossible_lane_change": 1, "unperceived_vehicle": 2}


def test_summarise_two_take_overs_no_lane_change_and_no_tor():
    frames = [_frame(0.0, tor=True), _frame(0.5, tor=True, events=["takeover_manual"]), _frame(1.0),
              _frame(2.0, tor=True), _frame(2.5, tor=True, world_lc=[(-3, -1, "empty")])]
    rows = batch.summarise(frames)
    assert [r["tor_index"] for r in rows] == [0, 1]
    assert rows[0]["takeover_time"] == 0.5 and rows[1]["takeover_time"] is None
    assert rows[1]["lane_change_t"] is None and rows[1]["lane_change_in_projection"] is None
    assert rows[1]["window_end_t"] == 2.5  # no lane change: to the end of the episode
    (row,) = batch.summarise([_frame(0.0), _frame(0.1)])
    assert row["tor_t"] is None and row["window_frames"] == 2 and row["status"] == "ok"


def test_unique_drive_names(tmp_path):
    paths = [tmp_path / "a" / "drive.jsonl", tmp_path / "b" / "drive.jsonl", tmp_path / "x y.bag"]
    assert batch.drive_names(paths) == ["drive", "drive-2", "x_y"]


def test_digest_reads_the_kb_outputs():
    """The lane change, the relevance and the levels come from the assessment's structured KB output."""
    a = {"frame": 3, "t": 0.3,
         "world": {"events": ["change_lane(car0,-3,-2,empty(-2))"], "relations": [],
                   "ego_lane_change": {"from": -3, "to": -2, "location": {"kind": "empty", "lane": -2}}},
         "driver": {}, "awareness": {"l1": 0.5, "l2": 1.0, "l3": 0.0, "l9": 0.25, "relevant": ["v1"],
                                     "divergences": [], "attention_target": None, "fixated": []}}
    d = batch.digest({"automation": {"takeover_request": True}}, a)
    assert d["ego_lc"] == (-3, -2, "empty(-2)")
    assert d["relevant"] == ["v1"]
    assert d["scores"] == {"l1": 0.5, "l2": 1.0, "l3": 0.0, "l9": 0.25}


# --- an interrupted rerun leaves a consistent directory; --resume finishes it (issue 25) ----------

def _situ(*args: str, timeout: float = 600):
    import subprocess
    import sys

    return subprocess.run([sys.executable, "-m", "situ.cli", *args], capture_output=True, text=True,
                          timeout=timeout)


def test_a_killed_rerun_is_refused_by_report_and_finished_by_resume(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time

    from processes import kill_session

    inputs = write_study(tmp_path / "in", 4, duration=1.5)
    out = tmp_path / "out"
    first = _situ("batch", str(tmp_path / "in"), "--out", str(out), "--workers", "1", "--no-progress")
    assert first.returncode == 0, first.stderr
    results = {p.stem: out / "drives" / f"{p.stem}.result.json" for p in inputs}
    before = {name: f.stat().st_mtime_ns for name, f in results.items()}

    # the same study again into the same directory, SIGKILLed once a drive has finished anew
    err = open(tmp_path / "rerun.err", "wb")
    rerun = subprocess.Popen([sys.executable, "-m", "situ.cli", "batch", str(tmp_path / "in"), "--out", str(out),
                              "--workers", "1", "--no-progress"], stdout=subprocess.DEVNULL, stderr=err,
                             start_new_session=True)
    err.close()
    try:
        deadline = time.monotonic() + 300

        def anew():
            return [n for n, f in results.items() if f.exists() and f.stat().st_mtime_ns != before[n]]

        while not anew():
            assert rerun.poll() is None and time.monotonic() < deadline, (tmp_path / "rerun.err").read_text()
            time.sleep(0.05)
        os.killpg(rerun.pid, signal.SIGKILL)
    finally:
        kill_session(rerun)
    finished = anew()
    assert 0 < len(finished) < len(inputs), finished      # killed midway
    meta = json.loads((out / "batch.json").read_text())
    assert meta["complete"] is False                       # the directory says so
    assert not (out / "summary.csv").exists() and not (out / "summary.parquet").exists()

    report = _situ("report", str(out), "--out", str(tmp_path / "report.html"))
    assert report.returncode == 2 and "Traceback" not in report.stderr, report.stderr
    assert "has not finished" in report.stderr and "--resume" in report.stderr, report.stderr
    assert not (tmp_path / "report.html").exists()

    # --resume: only the drives without a finished result are assessed
    kept = {n: results[n].stat().st_mtime_ns for n in finished}
    kept_frames = {n: (out / "drives" / f"{n}.jsonl").stat().st_mtime_ns for n in finished}
    resumed = _situ("batch", str(tmp_path / "in"), "--out", str(out), "--workers", "1", "--no-progress",
                    "--resume")
    assert resumed.returncode == 0, resumed.stderr
    assert f"({len(finished)} finished before, not assessed again)" in resumed.stderr, resumed.stderr
    assert {n: results[n].stat().st_mtime_ns for n in finished} == kept
    assert {n: (out / "drives" / f"{n}.jsonl").stat().st_mtime_ns for n in finished} == kept_frames
    meta = json.loads((out / "batch.json").read_text())
    assert meta["complete"] is True
    assert sorted(d["drive"] for d in meta["drives"] if d.get("resumed")) == sorted(finished)
    summary = pd.read_csv(out / "summary.csv")
    assert sorted(summary["drive"].unique()) == sorted(results) and (summary["status"] == "ok").all()
    for name in results:   # every drive's file is whole: one line per frame of its input
        frames = sum(1 for line in (tmp_path / "in" / f"{name}.jsonl").read_text().splitlines()
                     if '"road"' not in line[:12])
        assert len((out / "drives" / f"{name}.jsonl").read_text().splitlines()) == frames
    report = _situ("report", str(out), "--out", str(tmp_path / "report.html"))
    assert report.returncode == 0, report.stderr


def test_resume_needs_the_same_study(tmp_path):
    write_study(tmp_path / "in", 1, duration=1.0)
    out = tmp_path / "out"
    none = _situ("batch", str(tmp_path / "in"), "--out", str(out), "--workers", "1", "--no-progress", "--resume")
    assert none.returncode == 2 and "holds no `situ batch` run to resume" in none.stderr, none.stderr
    assert _situ("batch", str(tmp_path / "in"), "--out", str(out), "--workers", "1", "--no-progress").returncode == 0
    other = _situ("batch", str(tmp_path / "in"), "--out", str(out), "--workers", "1", "--no-progress", "--resume",
                  "-c", "fixation_threshold=70")
    assert other.returncode == 2 and "was started with other settings" in other.stderr, other.stderr


def test_report_refuses_a_summary_that_lists_a_missing_drive(tmp_path):
    """A directory whose summary lists an assessed drive whose file is gone (an older situ's
    interrupted rerun) is refused, not reported with the drive silently left out."""
    write_study(tmp_path / "in", 2, duration=1.0)
    out = tmp_path / "out"
    assert _situ("batch", str(tmp_path / "in"), "--out", str(out), "--workers", "1", "--no-progress").returncode == 0
    (out / "drives" / "drive_001.jsonl").unlink()
    report = _situ("report", str(out), "--out", str(tmp_path / "report.html"))
    assert report.returncode == 2 and "Traceback" not in report.stderr, report.stderr
    assert "lists drive drive_001 as assessed" in report.stderr, report.stderr
