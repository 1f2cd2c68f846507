"""The KB's output vocabulary is open: what a rule adds reaches every output with no host change,
and nothing in the study results depends on the ego car's id."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from situ.kb import kb_dir
from situ.synthetic import takeover_drive, write_drive

SITU = [sys.executable, "-m", "situ.cli"]
DURATION = 8.0

# What a domain expert adds: a divergence kind and a score level, in a file of their own.
EXPERT_RULES = """
% A vehicle closing in fast from behind on a lane next to the ego car.
#const prio_fast_approach = 95.
divergence(fast_approach, E, prio_fast_approach, T) :-
    relevant(E, T), rel_long(world, E, behind, T), at(world, E, _, _, _, V, T),
    ego(Ego), at(world, Ego, _, _, _, VE, T), V > VE.
% One number for perception and interpretation.
score(overall, (A + B) / 2, T) :- score(l1, A, T), score(l2, B, T).
% A fluent that carries a quantity: the ego car's speed (cm/s) when the take-over request came.
fluent_unit(speed_at_request, cms).
initiates(world, takeover_request_start, speed_at_request, V, T) :-
    occurs_at(world, takeover_request_start, T), ego(E), at(world, E, _, _, _, V, T).
"""


def _run(args, env=None, **kw):
    return subprocess.run(SITU + args, capture_output=True, text=True, env=env, timeout=600, **kw)


@pytest.fixture(scope="module")
def expert_kb(tmp_path_factory) -> Path:
    kb = tmp_path_factory.mktemp("kb") / "kb"
    shutil.copytree(kb_dir(), kb, ignore=shutil.ignore_patterns("tests"))
    (kb / "tasks" / "fast_approach.lp").write_text(EXPERT_RULES, encoding="utf-8")
    main = (kb / "main.lp").read_text(encoding="utf-8")
    (kb / "main.lp").write_text(main.replace('#include "tasks/awareness.lp".',
                                             '#include "tasks/awareness.lp".\n#include "tasks/fast_approach.lp".'),
                                encoding="utf-8")
    return kb


@pytest.fixture(scope="module")
def drives(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("drives")
    write_drive(d / "drive.jsonl", takeover_drive(seed=4, duration=DURATION))
    return d


def test_a_new_divergence_kind_and_score_level_reach_run_batch_and_report(expert_kb, drives, tmp_path):
    env = {**os.environ, "SITU_KB": str(expert_kb)}
    run = _run(["run", str(drives / "drive.jsonl"), "--recycle-every", "0"], env=env)
    assert run.returncode == 0, run.stderr
    lines = [json.loads(x) for x in run.stdout.splitlines()]
    assert all("overall" in a["awareness"] for a in lines)
    a = lines[-1]["awareness"]
    assert a["overall"] == pytest.approx(int((a["l1"] * 1000 + a["l2"] * 1000) / 2) / 1000)
    assert "overall" in a["levels"]
    kinds = {d["kind"] for a in lines for d in a["awareness"]["divergences"]}
    assert "fast_approach" in kinds
    first = next(a for a in lines if any(d["kind"] == "fast_approach" for d in a["awareness"]["divergences"]))
    top = first["awareness"]["divergences"][0]
    assert top["kind"] == "fast_approach" and top["priority"] >= 95
    assert first["awareness"]["attention_target"] == top["element"]

    out = tmp_path / "study"
    batch = _run(["batch", str(drives), "--out", str(out), "--workers", "1", "--no-progress"], env=env)
    assert batch.returncode == 0, batch.stderr
    df = pd.read_parquet(out / "summary.parquet")
    assert {"overall_min", "overall_mean", "div_fast_approach"} <= set(df.columns)
    assert df["div_fast_approach"].iloc[0] >= 1

    html = tmp_path / "report.html"
    report = _run(["report", str(out), "--out", str(html)], env=env)
    assert report.returncode == 0, report.stderr
    text = html.read_text(encoding="utf-8")
    assert "OVERALL mean" in text and "fast_approach" in text


def test_a_new_fluent_with_a_unit_reaches_the_output_in_si(expert_kb, drives):
    env = {**os.environ, "SITU_KB": str(expert_kb)}
    run = _run(["run", str(drives / "drive.jsonl"), "--recycle-every", "0"], env=env)
    assert run.returncode == 0, run.stderr
    records = [json.loads(x) for x in (drives / "drive.jsonl").read_text().splitlines()]
    frames = [r for r in records if "ego" in r]
    tor = next(i for i, f in enumerate(frames) if f["automation"]["takeover_request"])
    speed = frames[tor]["ego"]["velocities"][0]          # m/s, as the input gives it
    values = [next((f["value"] for f in json.loads(x)["world"]["fluents"] if f["fluent"] == "speed_at_request"),
                   None) for x in run.stdout.splitlines()]
    assert values[tor - 1] is None
    assert values[tor] == pytest.approx(speed, abs=0.01) and values[-1] == values[tor]   # carried, in m/s


def test_the_kb_without_the_rule_has_neither(drives):
    run = _run(["run", str(drives / "drive.jsonl"), "--recycle-every", "0"])
    lines = [json.loads(x) for x in run.stdout.splitlines()]
    assert not any("overall" in a["awareness"] for a in lines)
    assert not any(d["kind"] == "fast_approach" for a in lines for d in a["awareness"]["divergences"])


def test_study_results_do_not_depend_on_the_ego_id(tmp_path):
    records = takeover_drive(seed=2, duration=DURATION)
    renamed = [dict(r, ego=dict(r["ego"], ID="car0")) if "ego" in r else r for r in records]
    for name, recs in (("ego", records), ("car0", renamed)):
        write_drive(tmp_path / name / "drive.jsonl", recs)
        done = _run(["batch", str(tmp_path / name), "--out", str(tmp_path / f"out-{name}"), "--workers", "1",
                     "--no-progress"])
        assert done.returncode == 0, done.stderr
    a, b = (pd.read_csv(tmp_path / f"out-{n}" / "summary.csv").drop(columns=["path"]) for n in ("ego", "car0"))
    assert a["lane_change_t"].notna().all() and a["relevant_vehicles"].iloc[0] >= 1
    pd.testing.assert_frame_equal(a, b)


def test_an_unknown_constant_is_an_error_with_the_close_names(drives):
    run = _run(["run", str(drives / "drive.jsonl"), "-c", "retention_msec=4000"])
    assert run.returncode == 2 and run.stdout == ""
    assert "no #const retention_msec" in run.stderr and "retention_ms" in run.stderr
    batch = _run(["batch", str(drives), "--out", "/tmp/never", "-c", "fixation_treshold=60"])
    assert batch.returncode == 2 and "fixation_threshold" in batch.stderr
