"""`make run > out.jsonl` is JSON lines, even on a fresh checkout where make first builds the venv.

Running the real first build (a venv, pip installing SUMO and the rest) takes minutes, so the test
runs the Makefile's own recipes with a stand-in for the Python that builds the venv: it makes a venv
directory whose `python -m pip install` chatters on standard output, as pip does, and installs a
`situ` that is this checkout's. Every recipe line of the build (make echoes them on standard output
unless they are silent) and everything the build prints must stay off standard output; the test
fails on either (it did before the fix: the recipe lines came first)."""

from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys

import pytest

from conftest import FIXTURES, ROOT

FAKE_PYTHON = """#!/bin/sh
# stands in for /usr/bin/python3: `python3 -m venv [--system-site-packages] DIR`
for last; do :; done
mkdir -p "$last/bin"
cat > "$last/bin/python" <<'EOF'
#!/bin/sh
# stands in for the venv's python: `python -m pip install ...` installs situ, chattily
if [ "$1 $2" = "-m pip" ]; then
    echo "Obtaining file://$PWD"
    echo "Successfully installed situ"
    printf '#!/bin/sh\\nexec %s -m situ.cli "$@"\\n' "$SITU_TEST_PYTHON" > "$(dirname "$0")/situ"
    chmod +x "$(dirname "$0")/situ"
    exit 0
fi
exec "$SITU_TEST_PYTHON" "$@"
EOF
chmod +x "$last/bin/python"
echo "created virtual environment in $last"
"""


def make(tmp_path, *targets):
    env = {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")}
    env["SITU_TEST_PYTHON"] = sys.executable
    scenario = tmp_path / "scenario.jsonl"
    return subprocess.run(
        ["make", "-f", str(ROOT / "Makefile"), *targets, f"VENV={tmp_path / 'venv'}",
         f"PYTHON_FOR_VENV={tmp_path / 'python3'}", f"SCENARIO={scenario}"],
        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)


@pytest.fixture
def checkout(tmp_path):
    if shutil.which("make") is None:
        pytest.skip("no make")
    (tmp_path / "pyproject.toml").write_text("# the venv target's prerequisite\n")
    lines = (FIXTURES / "handmade_takeover.jsonl").read_text().splitlines(keepends=True)[:6]
    (tmp_path / "scenario.jsonl").write_text("".join(lines))
    python = tmp_path / "python3"
    python.write_text(FAKE_PYTHON)
    python.chmod(python.stat().st_mode | stat.S_IXUSR)
    return tmp_path


def json_lines(stdout: str) -> list[dict]:
    rows = []
    for line in stdout.splitlines():
        try:
            rows.append(json.loads(line))
        except json.JSONDecodeError:
            pytest.fail(f"standard output of `make run` has a line that is not JSON: {line!r}\n{stdout}")
    return rows


def test_make_run_on_a_fresh_checkout_writes_only_json_lines(checkout):
    first = make(checkout, "run")                 # builds the (stand-in) venv, then runs
    assert first.returncode == 0, first.stderr
    assert (checkout / "venv" / "bin" / "situ").exists()
    assert [r["frame"] for r in json_lines(first.stdout)] == [0, 1, 2, 3, 4]
    assert "Successfully installed situ" in first.stderr      # the build's output went to stderr
    again = make(checkout, "run")                  # the venv is up to date: only the run
    assert again.returncode == 0, again.stderr
    assert [r["frame"] for r in json_lines(again.stdout)] == [0, 1, 2, 3, 4]
