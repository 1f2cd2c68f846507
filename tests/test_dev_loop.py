"""The developer's loop: `make check` (the fast tier) and `make test` (the complete suite) build the
venv and run pytest on two cores; long commands show their progress on a terminal."""

from __future__ import annotations

import io
import os
import shutil
import subprocess

import pytest

from conftest import ROOT


def dry_run(tmp_path, target: str) -> list[str]:
    """The recipe lines `make -n TARGET` would run on a fresh checkout (no venv yet)."""
    if shutil.which("make") is None:
        pytest.skip("no make")
    (tmp_path / "pyproject.toml").write_text("# the venv target's prerequisite\n")
    env = {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")}
    done = subprocess.run(["make", "-n", "-f", str(ROOT / "Makefile"), target, f"VENV={tmp_path / 'venv'}"],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


@pytest.mark.parametrize("target,selection", [("check", ' -m "not slow"'), ("test", "")])
def test_make_check_and_make_test_build_the_venv_and_run_pytest_on_two_cores(tmp_path, target, selection):
    lines = dry_run(tmp_path, target)
    venv = tmp_path / "venv"
    assert any(f"pip install" in line and "-e '.[test,ros,sim,studies,gaze]'" in line for line in lines), lines
    assert lines[-1] == f"{venv}/bin/python -m pytest -q -n 2 --dist loadgroup{selection}"


def test_pytest_xdist_is_pinned_in_the_test_extra():
    text = (ROOT / "pyproject.toml").read_text()
    test_extra = text.split("test = [", 1)[1].split("]", 1)[0]
    assert '"pytest-xdist==3.9.0"' in test_extra


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_on_a_terminal_is_one_line_rewritten_at_most_once_a_second_and_erased():
    from situ.progress import Progress

    now = [0.0]
    out = Terminal()
    with Progress("situ run", 300, stream=out, every=1.0, clock=lambda: now[0]) as progress:
        progress.update(10)            # less than a second since the start: nothing
        now[0] = 1.5
        progress.update(120)
        now[0] = 2.0
        progress.update(130)           # half a second later: nothing
        now[0] = 2.6
        progress.update(150)
    assert out.getvalue() == ("\rsitu run: 120 of 300 frames (40%)\033[K"
                              "\rsitu run: 150 of 300 frames (50%)\033[K" "\r\033[K")


def test_no_progress_when_standard_error_is_no_terminal():
    from situ.progress import Progress

    out = io.StringIO()
    now = [0.0]
    progress = Progress("situ run", 10, stream=out, clock=lambda: now[0])
    for k in range(10):
        now[0] += 5
        progress.update(k)
    progress.close()
    assert out.getvalue() == ""
