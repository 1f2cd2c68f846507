"""The command line as a new user meets it following the README: bad options and missing files get
one clear line and exit status 2 before any work starts (nothing written, no cluster started), and
`situ facts -c` writes the facts that `situ run -c` solves."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time

import pytest

from conftest import FIXTURES, ROOT

RECORDING = FIXTURES / "handmade_takeover.jsonl"


def situ(*args, env=None, cwd=None):
    return subprocess.run([sys.executable, "-m", "situ.cli", *map(str, args)], capture_output=True, text=True,
                          env={**os.environ, **(env or {})}, cwd=cwd)


@pytest.fixture(scope="module")
def assessed(tmp_path_factory):
    """A file of assessments (what `situ run --out` writes), for commands that want a recording."""
    root = tmp_path_factory.mktemp("assessed")
    short = root / "short.jsonl"
    short.write_text("".join(RECORDING.read_text().splitlines(keepends=True)[:4]))
    path = root / "assessed.jsonl"
    out = situ("run", short, "--out", path)
    assert out.returncode == 0, out.stderr
    return path


# --- options ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("argv, usage", [
    (["run", RECORDING, "--frobnicate"], "usage: situ run "),
    (["sagat", "plan", RECORDING, "--out", "x.csv", "--frobnicate"], "usage: situ sagat plan "),
    (["report", "results/", "--frobnicate"], "usage: situ report "),
])
def test_an_unknown_option_gets_the_subcommand_s_usage(argv, usage):
    out = situ(*argv)
    assert out.returncode == 2
    assert out.stderr.startswith(usage), out.stderr
    command = usage.removeprefix("usage: ").strip()
    assert out.stderr.strip().endswith(f"{command}: error: unrecognized arguments: --frobnicate")


@pytest.mark.parametrize("value", ["0", "-5", "nan"])
def test_a_budget_of_no_time_is_refused(value):
    out = situ("run", RECORDING, "--budget-ms", value)
    assert out.returncode == 2 and out.stdout == ""
    assert f"situ run: error: argument --budget-ms: {value}: must be more than 0 ms" in out.stderr


def test_a_positive_budget_is_accepted(tmp_path):
    short = tmp_path / "short.jsonl"
    short.write_text("".join(RECORDING.read_text().splitlines(keepends=True)[:3]))
    out = situ("run", short, "--budget-ms", "5000")
    assert out.returncode == 0, out.stderr
    assert len(out.stdout.splitlines()) == 2


def test_a_malformed_const_is_a_bad_option():
    out = situ("run", RECORDING, "-c", "fixation_threshold")
    assert out.returncode == 2
    assert out.stderr.strip() == "situ: -c fixation_threshold: expected NAME=INTEGER"


def test_sweep_errors_name_sweep(tmp_path):
    out = situ("batch", RECORDING, "--out", tmp_path / "rr", "--sweep", "fixation_treshold=50,60")
    assert out.returncode == 2
    assert out.stderr.startswith("situ batch: --sweep fixation_treshold: the knowledge base has no #const "
                                 "fixation_treshold; did you mean fixation_threshold")
    assert "-c fixation_treshold" not in out.stderr
    assert not (tmp_path / "rr").exists()


# --- missing files and the wrong kind of file: before any work ----------------------------------------

def test_explain_names_a_missing_file_as_the_other_commands_do(tmp_path):
    missing = tmp_path / "nope.jsonl"
    out = situ("explain", missing, "--frame", "3")
    assert out.returncode == 2
    assert out.stderr.strip() == f"situ explain: {missing}: no such file or directory"


def test_explain_on_assessments(assessed):
    out = situ("explain", assessed, "--frame", "0")
    assert out.returncode == 2
    assert out.stderr.startswith(f"situ explain: {assessed} holds assessments")


def test_batch_checks_its_inputs_before_starting_a_cluster(tmp_path, assessed):
    missing = tmp_path / "nope"
    started = time.monotonic()
    out = situ("batch", missing, "--out", tmp_path / "rr")
    assert out.returncode == 2
    assert out.stderr.strip() == f"situ batch: {missing}: no such file or directory"
    assert time.monotonic() - started < 20           # no Dask cluster was started
    assert not (tmp_path / "rr").exists()             # and no summary written
    out = situ("batch", assessed, "--out", tmp_path / "rr")
    assert out.returncode == 2
    assert out.stderr.startswith(f"situ batch: {assessed} holds assessments") and "Traceback" not in out.stderr
    assert not (tmp_path / "rr").exists()


def test_batch_says_in_one_line_that_the_scheduler_cannot_be_reached(tmp_path):
    out = situ("batch", RECORDING, "--out", tmp_path / "rr", "--scheduler", "tcp://127.0.0.1:1",
               env={"DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT": "2s"})
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1, out.stderr
    assert lines[0].startswith("situ batch: cannot reach the scheduler at tcp://127.0.0.1:1")
    assert not (tmp_path / "rr").exists()


@pytest.mark.parametrize("kind", ["missing", "assessments"])
def test_sagat_plan_refuses_before_writing_a_sheet(tmp_path, assessed, kind):
    given = tmp_path / "nope.jsonl" if kind == "missing" else assessed
    sheet = tmp_path / "sheet.csv"
    out = situ("sagat", "plan", given, "--out", sheet, "--workers", "1", "--no-progress")
    assert out.returncode == 2
    expected = "no such file or directory" if kind == "missing" else "holds assessments"
    assert out.stderr.startswith(f"situ sagat plan: {given}") and expected in out.stderr, out.stderr
    assert not sheet.exists()


# --- situ facts -c: the carried state of the same constants as situ run -c ------------------------------

FRAME = 10
CONST = "fixation_threshold=70"


@pytest.fixture(scope="module")
def short_default(tmp_path_factory):
    """The first frames of the bundled SUMO take-over (where fixation_threshold=70 changes what the
    driver has seen, so the state carried into frame 10)."""
    path = tmp_path_factory.mktemp("default") / "default_head.jsonl"
    path.write_text("".join((FIXTURES / "default.jsonl").read_text().splitlines(keepends=True)[:FRAME + 2]))
    return path


def facts_of(recording, tmp_path, *options):
    out_file = tmp_path / f"facts{'_'.join(o.replace('=', '') for o in options)}.lp"
    out = situ("facts", recording, "--frame", FRAME, "--out", out_file, *options)
    assert out.returncode == 0, out.stderr
    return out_file.read_text()


def carried(text: str) -> list[str]:
    return sorted(line for line in text.splitlines() if line.startswith("was("))


def clingo_l2(facts_file, *options) -> int:
    done = subprocess.run([sys.executable, "-m", "clingodl", "kb/main.lp", str(facts_file), *options],
                          capture_output=True, text=True, cwd=ROOT, timeout=300)
    found = re.findall(rf"score\(l2,(-?\d+),{FRAME}\)", done.stdout)
    assert found, done.stdout[-2000:] + done.stderr
    return int(found[-1])     # the last model: the host's


def test_facts_takes_the_constants_of_run_and_clingo_then_agrees_with_run(short_default, tmp_path):
    import json

    plain = facts_of(short_default, tmp_path)
    tuned = facts_of(short_default, tmp_path, "-c", CONST)
    assert carried(plain) != carried(tuned)       # the state carried into the frame depends on the constant
    assert f"% computed with -c {CONST}" in tuned.splitlines()[1]
    tuned_file = tmp_path / "tuned.lp"
    tuned_file.write_text(tuned)
    run = situ("run", short_default, "-c", CONST)
    assert run.returncode == 0, run.stderr
    l2 = json.loads(run.stdout.splitlines()[FRAME])["awareness"]["l2"]
    assert clingo_l2(tuned_file, "-c", CONST) == round(l2 * 1000)


def test_facts_rejects_an_unknown_const(short_default, tmp_path):
    out = situ("facts", short_default, "--frame", FRAME, "-c", "no_such_const=1")
    assert out.returncode == 2
    assert out.stderr.startswith("situ facts: -c no_such_const: the knowledge base has no #const no_such_const")
