"""`situ bench --e2e` times `situ run` as a user runs it and judges every issue-17 target (a short run:
the figures themselves are noisy, so only their relations are checked)."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest
from processes import alive_in_session, kill_session, wait_gone

from situ.bench import WARM_UP
from situ.bench_e2e import E2EError, bench_e2e, most_vehicles, sumo_records, summary, time_run


@pytest.fixture(scope="module")
def results():
    return bench_e2e((20,), frames=30)


def verdicts(text: str, count: int) -> list[str]:
    """Beside each target of the summary: "met" or "not met"; the verdicts in order."""
    found = re.findall(r"target [<>]=[^:;)]*: (met|not met)\)", text)
    assert len(found) == text.count("target ") == count, text
    assert re.search(rf"^targets: {found.count('met')} of {count} met — measured: .+, against: .+$", text.splitlines()[-1]), text
    return found


def test_every_scene_is_timed_end_to_end(results):
    assert [(r["kind"], r["vehicles"]) for r in results] == [("attentive", 20), ("sumo", most_vehicles(sumo_records(30)))]
    for r in results:
        assert r["frames"] == 30 == len(sumo_records(30)) - 1
        assert 0 < r["p50_ms"] <= r["p95_ms"] <= r["p99_ms"]
        assert r["fps_e2e"] == pytest.approx(r["frames"] / r["wall_s"])
        assert 0 < r["first_line_s"] < r["wall_s"]
        # the steady frames come between the first line and the exit; the process start only end to end
        assert (r["frames"] - WARM_UP - 1) / r["fps_steady"] <= r["wall_s"] - r["first_line_s"]
        assert r["fps_e2e"] < r["fps_steady"]
        assert r["floor_ms"] > 0 and r["floor_fps"] == pytest.approx(1000 / r["floor_ms"])
        # grounding the KB with no facts is part of grounding it with a frame's facts
        assert 0 < r["fixed_ms"] < r["floor_ms"]


def test_the_summary_judges_the_targets_of_the_scenes_run(results):
    text = summary(results)
    assert len(verdicts(text, 2)) == 2              # 20 vehicles: frames/s and p99; no 200-vehicle scene
    assert text.splitlines()[0].startswith("attentive driver, 20 vehicles, end to end: ")
    assert text.splitlines()[1].startswith("SUMO construction_site.jsonl, up to ")
    fixed = results[0]["fixed_ms"]
    assert (f"with no facts at all: {fixed:.1f} ms, so at most {1000 / fixed:.0f} frames/s for any design that "
            "grounds the whole KB once per frame") in text


def row(kind, vehicles, fps_e2e, p99_ms):
    return {"scene": f"{kind} {vehicles}", "kind": kind, "vehicles": vehicles, "fps_e2e": fps_e2e,
            "fps_steady": fps_e2e * 1.2, "p99_ms": p99_ms, "floor_ms": 5.0, "floor_fps": 200.0}


def test_summary_says_met_beside_each_met_target():
    text = summary([row("attentive", 20, 120.0, 20.0), row("attentive", 200, 31.0, 40.0), row("sumo", 13, 9.0, 90.0)])
    assert verdicts(text, 3) == ["met"] * 3
    assert "120.0 frames/s (target >= 100: met)" in text
    assert "p99 20.0 ms (target <= 33 ms: met)" in text
    assert "31.0 frames/s (target >= 30: met)" in text
    assert "sumo 13, end to end: 9.0 frames/s, steady 10.8; per frame p99 90.0 ms; floor 5.0 ms" in text


def test_summary_says_not_met_beside_each_missed_target():
    text = summary([row("attentive", 20, 7.0, 119.0), row("attentive", 200, 1.5, 900.0)])
    assert verdicts(text, 3) == ["not met"] * 3
    assert "targets: 0 of 3 met" in text
    assert "p99 33.04 ms (target <= 33 ms: not met)" in summary([row("attentive", 20, 7.0, 33.04)])


def test_without_the_target_sizes_the_summary_says_so():
    assert "the targets are for the attentive driver at 20 and 200 vehicles" in summary([row("attentive", 50, 9.0, 99.0)])


def test_the_sumo_scenario_is_used_whole_unless_cut():
    whole = sumo_records(10**6)
    assert "road" in whole[0] and len(whole) == 301
    assert sumo_records(30) == whole[:31]


def test_a_failing_run_is_an_error_with_its_stderr(tmp_path):
    bad = tmp_path / "bad.jsonl"
    records = sumo_records(3)
    del records[2]["ego"]
    bad.write_text("".join(json.dumps(r) + "\n" for r in records), encoding="utf-8")
    with pytest.raises(E2EError, match=r"exited with 1:\n(.|\n)*bad input"):
        time_run(bad)


def test_a_run_that_hangs_is_stopped_and_named(tmp_path, monkeypatch):
    """`situ run` on a FIFO nobody writes to blocks before its first line: killed, an error."""
    import os

    import situ.bench_e2e as bench_e2e

    fifo = tmp_path / "never.jsonl"
    os.mkfifo(fifo)
    monkeypatch.setattr(bench_e2e, "STALL_S", 3.0)
    with pytest.raises(E2EError, match="printed no line for 3 s after 0 lines and was stopped"):
        time_run(fifo)


def test_bench_e2e_command(tmp_path):
    out = tmp_path / "e2e.json"
    run = subprocess.run([sys.executable, "-m", "situ.cli", "bench", "--e2e", "--absolute", "--vehicles", "20", "--frames", "30",
                          "--json", str(out)], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert re.search(r"^targets: [0-2] of 2 met — measured: .+, against: .+$", run.stdout, flags=re.M), run.stdout
    assert "attentive driver, 20 vehicles: 30 frames in " in run.stderr
    data = json.loads(out.read_text())
    assert [r["frames"] for r in data["results"]] == [30, 30] and data["summary"] == run.stdout.strip()



def _interrupt_bench(tmp_path, vehicles: str, frames: str, ready) -> tuple[int, str, list[str]]:
    """`situ bench --e2e` in a session of its own; once ready(the session's command lines, whether
    `situ run` has been seen) holds, Ctrl-C given to it alone (kill -INT PID): (exit status, stderr,
    what of the session still runs 10 s later)."""
    import os
    import signal
    import time

    situ = [sys.executable, "-m", "situ.cli"]
    with open(tmp_path / "err.txt", "wb") as err:
        proc = subprocess.Popen([*situ, "bench", "--e2e", "--absolute", "--vehicles", vehicles, "--frames", frames],
                                stdout=subprocess.DEVNULL, stderr=err, start_new_session=True)
    try:
        deadline = time.monotonic() + 300
        seen_run = False
        while not ready(alive := alive_in_session(proc.pid), seen_run):
            seen_run = seen_run or any("situ.cli run" in c for c in alive)
            assert proc.poll() is None and time.monotonic() < deadline, (tmp_path / "err.txt").read_text()
            time.sleep(0.05)
        time.sleep(1.0)
        os.kill(proc.pid, signal.SIGINT)
        left = wait_gone(proc.pid, 10)       # it takes well under a second; the floor alone took 20 s
    finally:
        kill_session(proc)
    return proc.returncode, (tmp_path / "err.txt").read_text(), left


def test_an_interrupt_stops_the_floors_process(tmp_path):
    """Ctrl-C given to `situ bench --e2e` alone (kill -INT) while the floor is measured in its own
    process: that process ends at once (a process pool waited ~20 s for it at 200 vehicles)."""
    status, err, left = _interrupt_bench(
        tmp_path, "200", "100",
        lambda alive, seen_run: seen_run and not any("situ.cli run" in c for c in alive)
        and any("spawn_main" in c for c in alive))
    assert left == [], left
    assert status == 130, err
    assert "Traceback" not in err, err


def test_an_interrupt_stops_situ_run_too(tmp_path):
    """Ctrl-C given to `situ bench --e2e` alone while `situ run` runs: it ends, with its assessor."""
    status, err, left = _interrupt_bench(tmp_path, "20", "5000",
                                         lambda alive, seen_run: any("situ.cli run" in c for c in alive))
    assert left == [], left
    assert status == 130, err
    assert "Traceback" not in err, err


def test_the_targets_are_ratios_to_a_baseline_with_met_or_not_met():
    """Issue 24's table (situ bench --e2e): this checkout against a baseline checkout, here itself,
    so the outputs are identical and every ratio is about 1."""
    from situ.bench_e2e import REPO, bench_targets, targets_summary

    result = bench_targets(REPO, counts=(20,), frames=6, repeat=1, fixtures=False)
    text = targets_summary(result, "itself")
    lines = text.splitlines()
    assert lines[0].startswith("offline situ run, 20 vehicles: ") and "x itself (target >= 3x: " in lines[0]
    assert lines[1].startswith("live --budget-ms 33, 20 vehicles: per-frame p99 ") and "(target <= 0.5x: " in lines[1]
    assert lines[2].endswith("(target: none differ: met)")          # the same code: the same carried state
    assert lines[3] == ("output byte-identical to itself apart from sagat: attentive 20 vehicles yes "
                        "(target: all: met)")
    verdicts = re.findall(r"\(target[^()]*?: (met|not met)\)", text)
    assert len(verdicts) == 4
    assert lines[4].startswith(f"targets: {verdicts.count('met')} of 4 met")


def test_without_sagat_leaves_the_rest_byte_for_byte():
    from situ.bench_e2e import without_sagat, differing_on_time
    line = '{"frame":0,"t":0.0,"awareness":{"l1":0.5},"sagat":[{"query":"q","level":1}],"stale":true,"late":true}\n'
    assert without_sagat(line) == '{"frame":0,"t":0.0,"awareness":{"l1":0.5},"stale":true,"late":true}'
    assert without_sagat('{"frame":1}\n') == '{"frame":1}'
    on_time = '{"frame":1,"t":0.1}'
    assert differing_on_time([line, on_time], [line, '{"frame":1,"t":0.2}']) == (1, 1)
    assert differing_on_time([line, on_time], ['{}', on_time]) == (1, 0)
