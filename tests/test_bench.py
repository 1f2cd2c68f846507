"""`situ bench` prints every figure issue 8 asks for (a short run: the figures themselves are noisy)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from processes import alive_in_session, kill_session, wait_gone

import re

from situ.bench import TARGETS, bench, summary

FIGURES = {"vehicles", "frames", "median_ms", "p95_ms", "fps", "stages_ms", "ground_atoms", "ground_rules",
           "peak_rss_mb", "reasoner_ms", "host_ms", "baseline_median_ms", "speedup_vs_baseline", "cli_median_ms"}


def test_bench_reports_every_figure_for_each_size():
    results = bench((20, 200), frames=14, baseline_frames=10)
    assert [r["vehicles"] for r in results] == [20, 200]
    for r in results:
        assert FIGURES <= set(r)
        assert set(r["stages_ms"]) == {"host_before", "load", "ground", "solve", "free", "drain"}
        assert 0 < r["reasoner_ms"] < r["median_ms"] <= r["p95_ms"]
        assert 0 < r["host_ms"] < r["median_ms"] - r["reasoner_ms"]
        assert r["fps"] == pytest.approx(1000 / r["median_ms"])
        assert r["ground_atoms"] > 0 and r["cli_median_ms"] > 0 and r["baseline_median_ms"] > 0
    assert results[1]["ground_atoms"] > 5 * results[0]["ground_atoms"]
    text = summary(results)
    for line in ("time per frame at 200 vs 20 vehicles", "20 vehicles:", "host share", "200 vehicles:",
                 "with no host work at all"):
        assert line in text
    assert_every_target_is_judged(text, 4)


def assert_every_target_is_judged(text: str, count: int) -> list[str]:
    """Beside each target of the summary: "met" or "not met"; the verdicts in order."""
    targets = re.findall(r"target [<>]=[^:;)]*: (met|not met)[;)]", text)
    assert len(targets) == text.count("target ") == count, text
    assert re.search(rf"^targets: {targets.count('met')} of {count} met — measured: .+, against: .+$", text.splitlines()[-1]), text
    return targets


def row(vehicles, median_ms, reasoner_ms, host_ms):
    return {"vehicles": vehicles, "median_ms": median_ms, "reasoner_ms": reasoner_ms, "host_ms": host_ms,
            "fps": 1000 / median_ms}


def test_summary_says_met_beside_each_met_target():
    text = summary([row(20, 2.0, 1.5, 0.4), row(200, 20.0, 15.0, 3.0)])   # 500 and 50 frames/s, 20%, 10x
    assert assert_every_target_is_judged(text, 4) == ["met"] * 4
    assert "10.0x (target <= 12x: met)" in text
    assert "500 frames/s (target >= 300: met)" in text
    assert "host share 20% of a frame (target <= 30%: met;" in text
    assert "200 vehicles: 50 frames/s (target >= 30: met)" in text


def test_summary_says_not_met_beside_each_missed_target():
    text = summary([row(20, 20.0, 10.0, 8.0), row(200, 400.0, 300.0, 50.0)])   # 50 and 2.5 frames/s, 40%, 20x
    assert assert_every_target_is_judged(text, 4) == ["not met"] * 4
    assert "20.0x (target <= 12x: not met)" in text
    assert "50 frames/s (target >= 300: not met)" in text
    assert "host share 40% of a frame (target <= 30%: not met;" in text
    assert "targets: 0 of 4 met" in text


def test_a_figure_just_short_of_its_target_is_not_rounded_onto_it():
    text = summary([row(20, 1000 / 299.6, 1.0, 0.3)])          # 299.6 frames/s would print as "300"
    assert "299.6 frames/s (target >= 300: not met)" in text
    assert set(TARGETS) >= {"ratio_200_vs_20", "fps_20", "host_share_20", "fps_200", "soak_growth"}


def test_summary_without_the_target_sizes_says_so():
    assert "the targets are for 20 and 200 vehicles" in summary([row(50, 5.0, 4.0, 1.0)])


def test_bench_command_writes_json(tmp_path):
    out = tmp_path / "bench.json"
    run = subprocess.run([sys.executable, "-m", "situ.cli", "bench", "--vehicles", "20", "--frames", "10",
                          "--no-cli", "--json", str(out)], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert "20 vehicles: median" in run.stderr
    data = json.loads(out.read_text())
    assert data["results"][0]["vehicles"] == 20 and "summary" in data


def test_the_attentive_scene_fills_the_driver_view():
    """--attentive: every vehicle is fixated every 4 frames, so after 4 frames the driver view
    holds every vehicle (the sparse scene's driver looks at one of the 8 nearest every 0.3 s)."""
    from situ.bench import scene_records
    from situ.pipeline import assess_records

    out = list(assess_records(scene_records(30, 8, attentive=True)))
    assert len(out[-1].driver.entities) == len(out[-1].world.entities) == 30
    sparse = list(assess_records(scene_records(30, 8)))
    assert len(sparse[-1].driver.entities) < 30



def test_an_interrupt_ends_the_vehicle_counts_process(tmp_path):
    """Ctrl-C given to `situ bench` alone (kill -INT): the process assessing a vehicle count ends at
    once, it is not waited for."""
    import os
    import signal
    import time

    with open(tmp_path / "err.txt", "wb") as err:
        proc = subprocess.Popen([sys.executable, "-m", "situ.cli", "bench", "--vehicles", "20", "--frames", "20000",
                                 "--no-baseline", "--no-cli"],
                                stdout=subprocess.DEVNULL, stderr=err, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while not any("spawn_main" in c for c in alive_in_session(proc.pid)):
            assert proc.poll() is None and time.monotonic() < deadline, (tmp_path / "err.txt").read_text()
            time.sleep(0.1)
        time.sleep(2.0)
        os.kill(proc.pid, signal.SIGINT)
        proc.wait(30)
        left = wait_gone(proc.pid, 10)
    finally:
        kill_session(proc)
    err = (tmp_path / "err.txt").read_text()
    assert proc.returncode == 130, err
    assert "Traceback" not in err, err
    assert left == [], left
