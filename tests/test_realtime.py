"""Issue 24: two stages per frame. The carry stage (what the next frame needs) runs for every frame
in order, live or offline; the output stage depends on the frame and the carried state only, so
offline runs assess it ahead in worker processes, and live runs mark a frame stale when it is late
without losing its sensing. The expected bytes are those of the assessor fed frame by frame without
a budget (the whole KB ground in one Control per frame)."""

from __future__ import annotations

import threading

import pytest

from situ import Assessor
from situ.config import Config
from situ.isolated import IsolatedAssessor
from situ.reasoner import Reasoner


def fed(records, config=None, snapshots=None):
    assessor = Assessor(source="x.jsonl", config=config or Config(workers=1))
    out = []
    for record in records:
        a = assessor.feed(record)
        if a is not None:
            out.append(a.to_json())
            if snapshots is not None:
                snapshots.append(carried_state(assessor))
    return out


def carried_state(assessor) -> tuple:
    """What a frame hands the next: the fluents, the memory's vehicles, lanes and filters."""
    state = assessor.snapshot()
    ids, meta, mean, cov, _ = state["memory"]
    return (state["carried"], ids, [(m["lane"], m["type"]) for m in meta], mean.tolist(), cov.tolist(),
            state["previous_frame"], state["previous_t"])


@pytest.fixture(scope="module")
def plain(handmade_records):
    snapshots: list = []
    return fed(handmade_records, snapshots=snapshots), snapshots


def test_offline_stream_assesses_ahead_in_workers_with_the_bytes_of_feed(handmade_records, plain):
    assessor = Assessor(source="x.jsonl", config=Config(workers=2))
    try:
        out = [(record, text) for record, a, text in assessor.stream(handmade_records) if a is not None]
        assert assessor._ahead is not None and assessor._ahead.n == 2      # the design in effect
    finally:
        assessor.close()
    assert [text for _, text in out] == plain[0]
    assert [record for record, _ in out] == handmade_records[1:]


def test_offline_stream_in_a_recycled_child_with_workers(handmade_records, plain):
    with IsolatedAssessor(config=Config(workers=2), recycle_every=30) as assessor:
        out = [text for _, a, text in assessor.stream(handmade_records) if a is not None]
        assert assessor.recycles == 2
    assert out == plain[0]


def test_a_worker_replaced_midway_changes_nothing(handmade_records, plain, monkeypatch):
    import situ.ahead as ahead
    monkeypatch.setattr(ahead, "JOBS_PER_WORKER", 9)
    assessor = Assessor(source="x.jsonl", config=Config(workers=2))
    try:
        out = [text for _, a, text in assessor.stream(handmade_records) if a is not None]
    finally:
        assessor.close()
    assert out == plain[0]


@pytest.mark.parametrize("budget_ms", [0.001, 1e7])
def test_live_carried_state_is_the_unbudgeted_one(handmade_records, plain, budget_ms):
    """Every frame's sensing reaches the driver model: with every frame late (0.001 ms) or none
    (1e7 ms), the state carried after each frame is the unbudgeted run's; on-time frames are its
    bytes, late ones are marked stale."""
    snapshots: list = []
    out = fed(handmade_records, Config(budget_ms=budget_ms), snapshots)
    assert snapshots == plain[1]
    stale = ['"stale":true' in text for text in out]
    if budget_ms < 1:
        assert all(stale)
    else:
        assert not any(stale) and out == plain[0]


def test_a_late_carry_stage_goes_on_and_the_next_frame_waits_for_it(handmade_records, plain, monkeypatch):
    """A frame whose carry stage is still running at the deadline comes out stale at once (it does
    not hold back what was computed); its carry stage finishes before the next frame starts, so the
    carried state is still the unbudgeted one."""
    release = threading.Event()
    real = Reasoner.carry_stage
    slow = {5}

    def carry_stage(self, facts, loaded):
        frame = next(s.arguments[0].number for s in facts if s.name == "now")
        if frame in slow:
            assert release.wait(60)
        return real(self, facts, loaded)

    monkeypatch.setattr(Reasoner, "carry_stage", carry_stage)
    assessor = Assessor(source="x.jsonl", config=Config(budget_ms=10_000))
    assessor.config = Config(budget_ms=50)          # the slow frame's deadline
    outs, states = [], []
    for record in handmade_records[:9]:
        if record is handmade_records[7]:
            assessor.config = Config(budget_ms=10_000)
        a = assessor.feed(record)
        if a is None:
            continue
        if a.frame == 5:
            assert a.stale and assessor._carrying is not None and assessor._carrying[0].is_alive()
            release.set()
        outs.append(a)
        states.append(carried_state(assessor))
    assert [a.frame for a in outs] == list(range(8))
    assert states == plain[1][:8]
    assert [a.to_json() for a in outs if not a.stale] == [plain[0][i] for i in range(8) if not outs[i].stale]


def _firing_by_frame(records, frames):
    """The output statements that can fire on given frames (a carry-only solve of their facts)."""
    assessor = Assessor(source="x.jsonl", config=Config(workers=1))
    reasoner = assessor.reasoner
    found = {}
    for record in records:
        a = assessor.feed(record)
        if a is not None and a.frame in frames:
            found[a.frame] = reasoner.solve(assessor.facts, carry_only=True, want_firing=True).firing
    return reasoner.staged, found


def test_no_lane_change_projection_before_a_lane_change_task(handmade_records):
    """Frames 0-9 of the hand-made drive come before the take-over request: no task, so the rules
    of tasks/lane_change.lp that project lane changes (candidate/3, possible/3) are not ground;
    at frame 40 (the lane-change task) they are."""
    staged, firing = _firing_by_frame(handmade_records[:42], {0, 40})
    projection = {i for i, derives in enumerate(staged.derives) if derives & {("candidate", 3), ("possible", 3)}}
    assert projection
    assert not projection & set(firing[0])
    assert projection <= set(firing[40])
    assert len(firing[0]) < len(firing[40]) <= len(staged.output)


def test_leaving_out_a_statement_that_fires_is_caught(handmade_records, plain, monkeypatch):
    """The bytes check above fails when the output stage leaves out a statement that can fire."""
    from situ.stages import Staged
    real = Staged.firing

    def dropping(self, fires):
        chosen = real(self, fires)
        return [i for i in chosen if ("possible", 3) not in self.derives[i]]

    monkeypatch.setattr(Staged, "firing", dropping)
    assessor = Assessor(source="x.jsonl", config=Config(workers=2))
    try:
        out = [text for _, a, text in assessor.stream(handmade_records[:42]) if a is not None]
    finally:
        assessor.close()
    assert out != plain[0][:41]


def _children(pid: int) -> list[int]:
    from pathlib import Path
    found = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        found += [int(x) for x in (task / "children").read_text().split()]
    return found


def test_situ_run_s_child_assesses_ahead_in_workers(handmade_records, plain):
    """situ run's assessor is a daemonic child process (isolated.py); it forks its output workers
    all the same (multiprocessing would refuse a daemon children)."""
    with IsolatedAssessor(config=Config(workers=2), recycle_every=1000) as assessor:
        stream = assessor.stream(handmade_records)
        out = [text for _, a, text in (next(stream) for _ in range(12)) if a is not None]
        assert len(_children(assessor._process.pid)) == 2
        out += [text for _, a, text in stream if a is not None]
    assert out == plain[0]
