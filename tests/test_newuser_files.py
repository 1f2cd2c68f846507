"""Inputs and outputs are easy to mix up: each command recognises the other kind of file and says
which command wants it (issue 19, "the first hour of a new user")."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from conftest import FIXTURES

RECORDING = FIXTURES / "handmade_takeover.jsonl"


def situ(*args):
    return subprocess.run([sys.executable, "-m", "situ.cli", *map(str, args)], capture_output=True, text=True)


@pytest.fixture(scope="module")
def assessed(tmp_path_factory):
    """What `situ run --out` (or `situ simulate --out`) writes: assessments."""
    path = tmp_path_factory.mktemp("drive") / "drive.jsonl"
    head = RECORDING.read_text().splitlines(keepends=True)[:6]
    recording = path.with_name("short.jsonl")
    recording.write_text("".join(head))
    out = situ("run", recording, "--out", path)
    assert out.returncode == 0, out.stderr
    return path


def test_run_on_assessments_says_what_they_are_and_who_reads_them(assessed):
    out = situ("run", assessed)
    assert out.returncode == 2
    assert out.stdout == ""
    assert out.stderr.strip() == (
        f"situ run: {assessed} holds assessments (the output of situ run / situ simulate --out), not input "
        f"frames; `situ report {assessed}` reads it; record inputs with `situ simulate --record`")


def test_facts_on_assessments(assessed):
    out = situ("facts", assessed, "--frame", "1")
    assert out.returncode == 2
    assert out.stderr.startswith(f"situ facts: {assessed} holds assessments") and "Traceback" not in out.stderr


def test_report_on_an_input_recording_says_run_it_first(tmp_path):
    html = tmp_path / "report.html"
    out = situ("report", RECORDING, "--out", html)
    assert out.returncode == 2
    assert out.stderr.startswith(f"situ report: {RECORDING} is an input recording")
    assert f"`situ run {RECORDING} --out assessed.jsonl`" in out.stderr
    assert not html.exists()


def test_report_on_a_directory_of_recordings_says_batch_it_first(tmp_path):
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "drive.jsonl").write_text(RECORDING.read_text())
    out = situ("report", tmp_path / "in", "--out", tmp_path / "r.html")
    assert out.returncode == 2
    assert "holds input recordings" in out.stderr and "situ batch" in out.stderr


def test_report_input_given_assessments(assessed, tmp_path):
    out = situ("report", assessed, "--input", assessed, "--out", tmp_path / "r.html")
    assert out.returncode == 2
    assert "holds assessments" in out.stderr


def test_run_does_not_overwrite_its_own_input(tmp_path):
    recording = tmp_path / "drive.jsonl"
    recording.write_text(RECORDING.read_text())
    out = situ("run", recording, "--out", recording)
    assert out.returncode == 2
    assert "is the recording itself" in out.stderr
    assert recording.read_text() == RECORDING.read_text()


def test_simulate_record_and_out_must_differ(tmp_path):
    out = situ("simulate", "--record", tmp_path / "x.jsonl", "--out", tmp_path / "x.jsonl")
    assert out.returncode == 2
    assert "name the same file" in out.stderr
    assert not (tmp_path / "x.jsonl").exists()


def test_run_on_a_bag_of_assessments(tmp_path):
    """A bag like `situ run --out-bag` writes (assessments on /situ/assessment) is not a recording."""
    pytest.importorskip("rosbags")
    from situ.sources.bags import write_assessment_bag

    view = {"entities": [], "gaps": [], "relations": [], "fluents": [], "events": [], "lane_changes": []}
    assessment = {"frame": 0, "t": 0.0, "world": view, "driver": view,
                  "awareness": {"l1": 1.0, "l2": 1.0, "l3": 1.0, "divergences": [], "attention_target": None}}
    bag = tmp_path / "assessed.bag"
    write_assessment_bag(bag, [assessment])
    out = situ("run", bag)
    assert out.returncode == 2
    assert "holds assessments" in out.stderr and "Traceback" not in out.stderr


def test_a_recording_and_assessments_are_told_apart(assessed):
    from situ.sources import ASSESSMENTS, RECORDING as KIND_RECORDING, file_kind, record_kind

    assert file_kind(RECORDING) == KIND_RECORDING
    assert file_kind(assessed) == ASSESSMENTS
    first = json.loads(RECORDING.read_text().splitlines()[1])
    assert record_kind(first) == "frame"
    assert record_kind(json.loads(assessed.read_text().splitlines()[0])) == "assessment"
