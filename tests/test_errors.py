"""One behaviour per mistake (docs/INTERFACES.md): a bad path, an empty recording, a file that is
not a recording or a frame the recording does not have is one line on standard error and exit
status 2, said before any work starts (nothing assessed, no folder created)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from situ import paths
from situ.cli import build_parser, main

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = str(ROOT / "fixtures" / "default.jsonl")

# Every output path option of every command: (the command's prog, the option's dest, argv with
# OUT standing for the output path). A new output option is declared (situ.paths.declare) and
# listed here (test_every_output_option_is_declared_and_listed).
OUTPUT_CASES = [
    ("situ run", "out", ["run", DEFAULT, "--out", "OUT"]),
    ("situ run", "out_bag", ["run", DEFAULT, "--out-bag", "OUT"]),
    ("situ run", "mcap", ["run", DEFAULT, "--mcap", "OUT"]),
    ("situ simulate", "record", ["simulate", "--record", "OUT"]),
    ("situ simulate", "out", ["simulate", "--out", "OUT"]),
    ("situ facts", "out", ["facts", DEFAULT, "--frame", "3", "--out", "OUT"]),
    ("situ batch", "out", ["batch", DEFAULT, "--out", "OUT"]),
    ("situ report", "out", ["report", DEFAULT, "--out", "OUT"]),
    ("situ bench", "json", ["bench", "--json", "OUT"]),
    ("situ ros-bag", "output", ["ros-bag", DEFAULT, "OUT"]),
    ("situ sagat plan", "out", ["sagat", "plan", DEFAULT, "--out", "OUT"]),
    ("situ sagat score", "out", ["sagat", "score", DEFAULT, "--answers", DEFAULT, "--out", "OUT"]),
    ("situ sagat score", "freezes", ["sagat", "score", DEFAULT, "--answers", DEFAULT, "--out", "s.csv",
                                     "--freezes", "OUT"]),
    ("situ sagat score", "report", ["sagat", "score", DEFAULT, "--answers", DEFAULT, "--out", "s.csv",
                                    "--report", "OUT"]),
    ("situ sagat fit", "out", ["sagat", "fit", DEFAULT, "--answers", DEFAULT, "--grid", "retention_ms=1,2",
                               "--out", "OUT"]),
]
# dests that name a file or folder a command writes (an option so named must be declared)
OUTPUT_NAMES = {"out", "output", "record", "mcap", "out_bag", "json", "freezes", "report"}


def _parsers(parser: argparse.ArgumentParser):
    """Every (sub)parser of the command line."""
    yield parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                yield from _parsers(sub)


def _no_work(monkeypatch):
    """Make any start of the work (loading the KB, an assessor, a simulation, a cluster) fail the test."""
    import situ.batch
    import situ.isolated
    import situ.pipeline

    def work(*args, **kwargs):
        raise AssertionError("work started before the check")

    monkeypatch.setattr(situ.isolated, "check_kb", work)
    monkeypatch.setattr(situ.pipeline.Assessor, "__init__", work)
    monkeypatch.setattr(situ.batch, "run_batch", work)


def test_every_output_option_is_declared_and_listed():
    declared, unnamed = set(), set()
    for parser in _parsers(build_parser()):
        kinds = parser._defaults.get("paths", {})
        declared |= {(parser.prog, dest) for dest, kind in kinds.items() if kind != paths.INPUT}
        unnamed |= {(parser.prog, a.dest) for a in parser._actions if a.dest in OUTPUT_NAMES and a.dest not in kinds}
    assert not unnamed, f"output options not declared with situ.paths.declare: {sorted(unnamed)}"
    assert declared == {(prog, dest) for prog, dest, _ in OUTPUT_CASES}


@pytest.mark.parametrize("prog,dest,argv", OUTPUT_CASES, ids=[f"{p[5:]} {d}" for p, d, _ in OUTPUT_CASES])
def test_an_output_in_a_missing_folder_is_one_line_exit_2_before_any_work(prog, dest, argv, tmp_path,
                                                                         monkeypatch, capsys):
    _no_work(monkeypatch)
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "nodir" / "x.out"
    assert main([str(out) if a == "OUT" else a for a in argv]) == 2
    captured = capsys.readouterr()
    assert captured.err == f"{prog}: cannot write {out}: no such directory {out.parent}\n"
    assert captured.out == ""
    assert not out.parent.exists()            # no folder created
    assert list(tmp_path.iterdir()) == []     # nor anything else


def test_a_file_output_that_is_a_folder_and_a_folder_output_that_is_a_file(tmp_path, monkeypatch, capsys):
    _no_work(monkeypatch)
    assert main(["run", DEFAULT, "--out", str(tmp_path)]) == 2
    assert capsys.readouterr().err == f"situ run: cannot write {tmp_path}: it is a directory\n"
    afile = tmp_path / "results"
    afile.write_text("x")
    assert main(["batch", DEFAULT, "--out", str(afile)]) == 2
    assert capsys.readouterr().err == f"situ batch: cannot write {afile}: it is a file, not a directory\n"


@pytest.mark.parametrize("command", [["score", DEFAULT, "--out", "s.csv"],
                                     ["fit", DEFAULT, "--grid", "retention_ms=1,2"]])
def test_sagat_answers_that_do_not_exist(command, tmp_path, monkeypatch, capsys):
    _no_work(monkeypatch)
    monkeypatch.chdir(tmp_path)
    assert main(["sagat", *command, "--answers", "nope.csv"]) == 2
    assert capsys.readouterr().err == f"situ sagat {command[0]}: --answers nope.csv: no such file\n"


@pytest.fixture
def bad_recordings(tmp_path):
    empty = tmp_path / "empty.jsonl"
    empty.write_text("")
    blank = tmp_path / "blank.jsonl"
    blank.write_text("\n  \n")
    road = tmp_path / "road.jsonl"
    road.write_text(json.dumps({"road": {"lanes": [-1, -2]}}) + "\n")
    notjson = tmp_path / "notjson.md"
    notjson.write_text("# Notes\n\nnot a recording\n")
    return {"empty": empty, "blank": blank, "road": road, "notjson": notjson}


@pytest.mark.parametrize("command", [["run"], ["facts", "--frame", "0"], ["explain", "--frame", "0"]])
def test_an_empty_recording_or_no_recording_is_one_line_exit_2_before_any_work(command, bad_recordings,
                                                                              monkeypatch, capsys):
    _no_work(monkeypatch)
    name = command[0]
    expected = {
        "empty": f"situ {name}: {bad_recordings['empty']}: an empty recording: no frames",
        "blank": f"situ {name}: {bad_recordings['blank']}: an empty recording: no frames",
        "road": f"situ {name}: {bad_recordings['road']}: an empty recording: a road line and no frames",
        "notjson": (f"situ {name}: {bad_recordings['notjson']} is not a JSON-lines recording (docs/FORMATS.md): "
                    f"no line holds a JSON object ({bad_recordings['notjson']}:1: not valid JSON (Expecting value))"),
    }
    for key, path in bad_recordings.items():
        assert main([name, str(path), *command[1:]]) == 2, key
        captured = capsys.readouterr()
        assert captured.err == expected[key] + "\n"
        assert captured.out == ""


def test_a_recording_whose_first_line_is_bad_is_still_assessed_frame_by_frame(tmp_path):
    """Only a file with no JSON object at all is no recording: a bad line among frames is a bad frame."""
    from situ.sources import content_problem

    lines = (ROOT / "fixtures" / "default.jsonl").read_text().splitlines()
    path = tmp_path / "first_bad.jsonl"
    path.write_text("not json\n" + "\n".join(lines[:3]) + "\n")
    assert content_problem(path) is None


def test_an_empty_recording_is_a_failed_row_of_a_batch(bad_recordings, tmp_path):
    from situ.batch import assess_drive

    result = assess_drive(str(bad_recordings["road"]), "road", str(tmp_path / "out"))
    [row] = result["rows"]
    assert row["status"] == "error"
    assert row["error"] == (f"EmptyRecording: {bad_recordings['road']}: an empty recording: "
                            f"a road line and no frames")
    assert not (tmp_path / "out" / "drives" / "road.jsonl").exists()


@pytest.mark.parametrize("command", ["facts", "explain"])
def test_a_frame_past_the_end_is_said_before_any_assessment(command, monkeypatch, capsys):
    """default.jsonl holds 300 frame lines (numbered 0-299): counted, not assessed."""
    frames = sum(1 for line in Path(DEFAULT).read_text().splitlines() if line.strip() and '"road"' not in line)
    _no_work(monkeypatch)
    assert main([command, DEFAULT, "--frame", "500"]) == 2
    assert capsys.readouterr().err == (f"situ {command}: {DEFAULT} has no frame 500 "
                                       f"(it has {frames}, numbered from 0)\n")
    assert main([command, DEFAULT, "--frame", str(frames)]) == 2
    assert f"has no frame {frames} " in capsys.readouterr().err
