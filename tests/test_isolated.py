"""The isolated assessor gives the same bytes as the in-process one, across recycled processes."""

import copy

import pytest
from processes import alive_in_session, kill_session, wait_gone

from situ import FrameError, assess_records


def test_recycling_changes_nothing(handmade_records):
    plain = [a.to_json() for a in assess_records(handmade_records)]
    isolated = [a.to_json() for a in assess_records(handmade_records, recycle_every=7)]
    assert isolated == plain


def test_frame_errors_cross_the_process_boundary(handmade_records):
    records = copy.deepcopy(handmade_records[:6])
    records[4]["ego"]["current_lane"] = 0
    out = []
    with pytest.raises(FrameError) as info:
        for a in assess_records(records, source="x.jsonl", recycle_every=2):
            out.append(a.frame)
    assert out == [0, 1, 2]
    assert (info.value.source, info.value.frame, info.value.field) == ("x.jsonl", 3, "ego.current_lane")


def test_memory_limit_recycles_the_child(handmade_records):
    """A child over its memory limit is replaced before the next frame, and nothing changes."""
    from situ.isolated import IsolatedAssessor

    plain = [a.to_json() for a in assess_records(handmade_records[:25])]
    out = []
    with IsolatedAssessor(recycle_every=10_000, max_rss_mb=1.0) as assessor:   # every child is over 1 MB
        for record in handmade_records[:25]:
            result = assessor.feed(record)
            if result is not None:
                out.append(result.to_json())
        assert assessor.child_rss_mb > 1.0
        assert assessor.recycles == 23    # after every frame but the last (24 frames after the road line)
    assert out == plain
    with IsolatedAssessor(recycle_every=10_000, max_rss_mb=None) as assessor:
        for record in handmade_records[:5]:
            assessor.feed(record)
        assert assessor.recycles == 0


def test_explicit_frame_numbers_cross_recycling(handmade_records):
    """feed(record, index=k): frame k, the frames before it not fed (a live node drops some); the
    numbering is part of the state handed to a fresh child."""
    from situ.isolated import IsolatedAssessor
    from situ.pipeline import Assessor

    road, frames = handmade_records[0], handmade_records[1:]
    fed = [0, 3, 4, 5, 9, 10, 17]
    plain = Assessor()
    plain.feed(road)
    expected = [plain.feed(frames[i], index=i).to_json() for i in fed]
    with IsolatedAssessor(recycle_every=2) as assessor:
        assessor.feed(road)
        got = [assessor.feed(frames[i], index=i) for i in fed]
        assert assessor.recycles >= 3
        assert [(a.frame, a.t) for a in got] == [(i, frames[i]["t"]) for i in fed]
        assert [a.to_json() for a in got] == expected
        assert assessor.feed(frames[18]).frame == 18            # without an index: the next one
    with pytest.raises(ValueError, match="the next frame is number 18 or later"):
        plain.feed(frames[18], index=17)




def _interrupt_run(tmp_path, recording, *extra, after_lines: int = 5):
    """`situ run RECORDING ... --out FILE` in a session of its own, Ctrl-C'd (SIGINT to the whole
    group, as a terminal sends it) once it has written `after_lines` lines: (exit status, stderr)."""
    import os
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    out, err = tmp_path / "out.jsonl", tmp_path / "err.txt"
    situ = Path(sys.executable).with_name("situ")
    with open(err, "wb") as stderr:
        proc = subprocess.Popen([str(situ), "run", str(recording), "--out", str(out), *extra],
                                stdout=subprocess.DEVNULL, stderr=stderr, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while not (out.exists() and out.read_bytes().count(b"\n") >= after_lines):
            assert proc.poll() is None and time.monotonic() < deadline, err.read_text()
            time.sleep(0.05)
        os.killpg(proc.pid, signal.SIGINT)
        proc.wait(30)
        left = wait_gone(proc.pid, 10)
    finally:
        kill_session(proc)
    return proc.returncode, err.read_text(), left


def test_ctrl_c_stops_the_child_quietly(tmp_path):
    """Ctrl-C reaches the assessor's child process too: it prints no traceback, and the parent ends
    it (nothing of the session is left running)."""
    from pathlib import Path

    recording = Path(__file__).resolve().parents[1] / "fixtures" / "default.jsonl"
    status, err, left = _interrupt_run(tmp_path, recording)
    assert status == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert err.strip().endswith("situ: interrupted"), err
    assert left == [], left


def test_call_in_child():
    from situ.isolated import call_in_child

    assert call_in_child(divmod, 17, 5) == (3, 2)
    with pytest.raises(ValueError, match="invalid literal"):     # the child's exception, raised here
        call_in_child(int, "x")


def _interrupt_parent(tmp_path, argv, ready, group: bool):
    """Run `argv` in a session of its own; once ready(session's command lines) holds, Ctrl-C it:
    the whole group (as a terminal does) or only the parent (kill -INT PID). (exit status, stderr,
    what of the session still runs 10 s later)."""
    import os
    import signal
    import subprocess
    import time

    err = tmp_path / "err.txt"
    with open(err, "wb") as stderr:
        proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=stderr, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while not ready(alive_in_session(proc.pid)):
            assert proc.poll() is None and time.monotonic() < deadline, err.read_text()
            time.sleep(0.1)
        time.sleep(1.0)
        if group:
            os.killpg(proc.pid, signal.SIGINT)
        else:
            os.kill(proc.pid, signal.SIGINT)
        proc.wait(30)
        left = wait_gone(proc.pid, 10)
    finally:
        kill_session(proc)
    return proc.returncode, err.read_text(), left


CALL_SLEEP = """
import sys, time
from situ.isolated import call_in_child
try:
    call_in_child(time.sleep, 120)
except KeyboardInterrupt:
    sys.exit(130)
"""


@pytest.mark.parametrize("group", [True, False], ids=["terminal", "parent-only"])
def test_an_interrupted_call_in_child_ends_the_child(tmp_path, group):
    import sys

    status, err, left = _interrupt_parent(tmp_path, [sys.executable, "-c", CALL_SLEEP],
                                          lambda alive: any("spawn_main" in c for c in alive), group)
    assert status == 130, err
    assert "Traceback" not in err, err
    assert left == [], left
