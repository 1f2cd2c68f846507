"""Faults in the stream and deadlines: the pipeline keeps going and stays consistent."""

import copy
import json
import os
import shutil
import subprocess
import sys

import pytest

from situ import Assessor, Config, assess_records
from conftest import FIXTURES, ROOT


def run(records, **kw):
    return [a.to_dict() for a in assess_records(records, **kw)]


def test_vehicle_vanishing_and_reappearing(handmade_records):
    records = copy.deepcopy(handmade_records[:40])
    for r in records[22:32]:                       # v3 (fixated at 1.5-1.9 s) vanishes for 1 s from 2.1 s
        r["vehicles"] = [v for v in r["vehicles"] if v["ID"] != "v3"]
    out = run(records)
    assert "leave(v3)" in out[21]["world"]["events"]
    assert "v3" not in out[25]["world"]["entities"]
    assert "v3" in out[25]["driver"]["entities"]          # still in memory, predicted
    assert "appear(v3)" in out[31]["world"]["events"]
    assert "appear(v3)" not in out[31]["driver"]["events"]  # the driver never lost it
    believed = {p["id"]: p["x"] for p in out[25]["driver"]["positions"]}
    assert abs(believed["v3"] - (540.0 + 25.0 * 2.5)) < 1.0  # extrapolated at 25 m/s


def test_eye_tracker_dropout_forgets_after_the_retention_time(handmade_records):
    records = copy.deepcopy(handmade_records)
    for r in records[25:]:                         # no fixation data from 2.4 s on
        for v in r["vehicles"]:
            v.pop("fixation_probability")
            v.pop("fixation_time")
    out = run(records, config=Config(consts={"retention_ms": 3000}))
    assert "v2" in out[30]["driver"]["entities"]
    forgotten = [a["frame"] for a in out if "forget(v2)" in a["driver"]["events"]]
    assert forgotten == [54]                       # last seen at 2.3 s, forgotten more than 3 s later
    assert ("forgotten_vehicle", "v2") in {(d["kind"], d["element"]) for d in out[60]["awareness"]["divergences"]}


def test_frames_without_traffic_and_a_burst_of_500_vehicles(handmade_records):
    records = copy.deepcopy(handmade_records[:12])
    for r in records[3:6]:
        r["vehicles"] = []
    burst = records[8]
    template = burst["vehicles"][0]
    burst["vehicles"] = []
    for k in range(500):
        v = copy.deepcopy(template)
        v.update(ID=f"b{k}", lane=[-1, -2, -3][k % 3], position=[300.0 + 3.0 * k, [-1.6, -4.8, -8.0][k % 3], 0.0])
        burst["vehicles"].append(v)
    out = run(records)
    assert len(out) == 11
    assert out[3]["world"]["entities"] == [] and out[3]["world"]["gaps"] == []
    assert len(out[7]["world"]["entities"]) == 500
    assert "v1" in out[3]["driver"]["entities"]             # memory goes on without traffic


def test_a_jump_of_the_ego_position(handmade_records):
    records = copy.deepcopy(handmade_records[:20])
    for r in records[10:]:
        r["ego"]["position"][0] += 400.0
    out = run(records)
    assert len(out) == 19
    # 400 m further on, everybody is behind the ego car, in the world and in the driver's memory
    assert {rel["long"] for rel in out[12]["world"]["relations"]} == {"behind"}
    assert {rel["long"] for rel in out[12]["driver"]["relations"]} == {"behind"}
    assert {rel["id"] for rel in out[12]["world"]["relations"]} == set(out[12]["world"]["entities"])


def test_tiny_budget_marks_frames_late_and_loses_none(tmp_path):
    out = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(FIXTURES / "handmade_takeover.jsonl"),
                          "--budget-ms", "0.001"], capture_output=True, text=True)
    assert out.returncode == 0
    rows = [json.loads(line) for line in out.stdout.splitlines()]
    assert [r["frame"] for r in rows] == list(range(80))
    assert all(r["stale"] and r["late"] for r in rows)
    assert "80 late" in out.stderr


def test_budget_carries_the_previous_assessment(handmade_records):
    assessor = Assessor()
    first = assessor.feed(handmade_records[0]) or assessor.feed(handmade_records[1])
    assessor.config = Config(budget_ms=0.001)
    late = assessor.feed(handmade_records[2])
    assert late.stale and late.late and late.frame == 1
    assert late.world.entities == first.world.entities
    assessor.config = Config()
    fresh = assessor.feed(handmade_records[3])
    assert not fresh.stale and fresh.frame == 2


# --- a knowledge base that does not load: clingo's message, first and alone (issue 19) -----------

@pytest.fixture
def broken_kb(tmp_path):
    """A copy of kb/ whose lane_change.lp has a syntax error in its first `projected` rule."""
    kb = tmp_path / "kb"
    shutil.copytree(ROOT / "kb", kb, ignore=shutil.ignore_patterns("tests", "__pycache__"))
    rules = kb / "tasks" / "lane_change.lp"
    lines = rules.read_text().splitlines(keepends=True)
    number = next(i for i, line in enumerate(lines) if line.startswith("projected(")) + 1
    lines[number - 1] = lines[number - 1].replace(":-", ":- foo(", 1)
    rules.write_text("".join(lines))
    return kb, f"{rules}:{number}:"


def situ(*args, kb=None, cwd=None):
    env = dict(os.environ)
    if kb is not None:
        env["SITU_KB"] = str(kb)
    return subprocess.run([sys.executable, "-m", "situ.cli", *map(str, args)], capture_output=True, text=True,
                          env=env, cwd=cwd)


@pytest.mark.parametrize("recycle", ["1000", "0"])   # the child process (default) and in-process
def test_a_kb_syntax_error_is_clingo_s_message_alone(broken_kb, recycle):
    kb, where = broken_kb
    out = situ("run", FIXTURES / "handmade_takeover.jsonl", "--recycle-every", recycle, kb=kb)
    assert out.returncode == 2
    assert out.stdout == ""
    lines = out.stderr.splitlines()
    assert lines == [lines[0]], out.stderr                        # one line: nothing before, nothing after
    assert lines[0].startswith(where) and ": error: syntax error" in lines[0]


def test_a_kb_error_in_facts_and_bench_is_clingo_s_message(broken_kb):
    kb, where = broken_kb
    for args in (("facts", FIXTURES / "handmade_takeover.jsonl", "--frame", "1"),
                 ("bench", "--vehicles", "20", "--frames", "6", "--no-cli", "--no-baseline")):
        out = situ(*args, kb=kb)
        assert out.returncode == 2, out.stderr
        assert out.stderr.startswith(where) and "Traceback" not in out.stderr, out.stderr


def test_unsafe_variables_and_a_missing_kb(tmp_path, broken_kb):
    kb, _ = broken_kb
    shutil.copy(ROOT / "kb" / "tasks" / "lane_change.lp", kb / "tasks" / "lane_change.lp")
    with open(kb / "tasks" / "awareness.lp", "a") as f:
        f.write("\nbroken(X) :- now(Y).\n")
    out = situ("run", FIXTURES / "handmade_takeover.jsonl", kb=kb)
    assert out.returncode == 2
    assert out.stderr.startswith(f"{kb / 'tasks' / 'awareness.lp'}:") and "unsafe variables" in out.stderr
    assert "Traceback" not in out.stderr
    missing = situ("run", FIXTURES / "handmade_takeover.jsonl", kb=tmp_path / "nowhere")
    assert missing.returncode == 2 and "main.lp" in missing.stderr and "Traceback" not in missing.stderr


def test_the_isolated_assessor_reports_a_kb_error_as_kb_error(broken_kb, monkeypatch, handmade_records):
    from situ.isolated import IsolatedAssessor, KBError

    kb, where = broken_kb
    monkeypatch.setenv("SITU_KB", str(kb))
    with IsolatedAssessor(recycle_every=10) as assessor:
        with pytest.raises(KBError) as info:
            assessor.feed(handmade_records[0])
    assert info.value.messages[0].startswith(where)


def test_a_dead_assessor_process_is_reported_not_a_broken_pipe(handmade_records):
    from situ.isolated import AssessorDied, IsolatedAssessor

    with IsolatedAssessor(recycle_every=10) as assessor:
        assessor.feed(handmade_records[0])
        assessor.feed(handmade_records[1])
        assessor._process.kill()
        assessor._process.join()
        with pytest.raises(AssessorDied, match="ended unexpectedly"):
            assessor.feed(handmade_records[2])


# --- missing files: a message and a nonzero exit, never a traceback (issue 19) -------------------

@pytest.mark.parametrize("args", [
    ("run", "{missing}"),
    ("facts", "{missing}", "--frame", "3"),
    ("report", "{missing}", "--out", "{tmp}/r.html"),
    ("report", "{assessed}", "--input", "{missing}", "--out", "{tmp}/r.html"),
    ("run", "{tmp}"),
])
def test_missing_files_are_named(tmp_path, args):
    assessed = tmp_path / "assessed.jsonl"
    assessed.write_text('{"frame": 0, "t": 0.0, "world": {}, "driver": {}, "awareness": {}}\n')
    filled = [a.format(missing=tmp_path / "nope.jsonl", tmp=tmp_path, assessed=assessed) for a in args]
    out = situ(*filled)
    assert out.returncode == 2, out.stderr
    assert out.stderr.startswith(f"situ {args[0]}")
    assert "Traceback" not in out.stderr
    assert ("nope.jsonl" in out.stderr) or ("is a directory" in out.stderr)
