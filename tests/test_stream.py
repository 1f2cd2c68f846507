"""The pipelined stream (Assessor.stream, IsolatedAssessor.stream): the bytes of feeding record by
record, each assessment with its own record, errors after everything computed before them."""

import copy
import threading

import pytest

from situ import Assessor, FrameError
from situ.config import Config
from situ.isolated import AssessorDied, IsolatedAssessor
from situ.pipeline import assessed_records


def fed(records):
    assessor = Assessor(source="x.jsonl")
    return [a.to_json() for a in map(assessor.feed, records) if a is not None]


@pytest.fixture(scope="module")
def plain(handmade_records):
    return fed(handmade_records)


def test_stream_gives_the_bytes_of_feed_and_pairs_each_record(handmade_records, plain):
    out = list(Assessor().stream(handmade_records))
    assert out[0] == (handmade_records[0], None, None)            # the road line
    frames = out[1:]
    assert [text for _, _, text in frames] == plain
    assert [a.to_json() for _, a, _ in frames] == plain
    assert [record["t"] for record, _, _ in frames] == [a.t for _, a, _ in frames]


@pytest.mark.parametrize("recycle_every, max_rss_mb", [(7, None), (10_000, 1.0)])
def test_isolated_stream_recycles_and_changes_nothing(handmade_records, plain, recycle_every, max_rss_mb):
    serial = Config(workers=1)          # the child assesses each frame itself, two records in flight
    with IsolatedAssessor(config=serial, recycle_every=recycle_every, max_rss_mb=max_rss_mb) as assessor:
        out = [(record, text) for record, a, text in assessor.stream(handmade_records) if a is not None]
        frames = len(handmade_records) - 1
        # every 7 frames; or, with every child over 1 MB, after the two records in flight when a
        # child's memory is first known (none at the end of the input)
        assert assessor.recycles == ((frames - 1) // 7 if recycle_every == 7 else frames // 2 - 1)
    assert [text for _, text in out] == plain
    assert [record for record, _ in out] == handmade_records[1:]


def test_drains_run_on_the_worker_while_the_next_frame_grounds(handmade_records, monkeypatch):
    """The design in effect: every frame but the last drains on the worker thread, each frame is
    grounded and solved on the reasoning thread, and frame t comes out once it is drained."""
    import situ.pipeline as pipeline

    events = []
    drain, solve = pipeline.drain, pipeline.Reasoner.solve

    def tracing_drain(model, frame, *args, **kwargs):
        events.append(("drain", frame, threading.current_thread().name))
        return drain(model, frame, *args, **kwargs)

    def tracing_solve(self, facts, *args, **kwargs):
        model = solve(self, facts, *args, **kwargs)
        frame = next(s.arguments[0].number for s in facts if s.name == "now")
        events.append(("solved", frame, threading.current_thread().name))
        return model

    monkeypatch.setattr(pipeline, "drain", tracing_drain)
    monkeypatch.setattr(pipeline.Reasoner, "solve", tracing_solve)
    for _, assessment, _ in Assessor(config=Config(workers=1)).stream(handmade_records[:12]):
        if assessment is not None:
            events.append(("out", assessment.frame, threading.current_thread().name))
    drains = [(f, thread) for kind, f, thread in events if kind == "drain"]
    assert [f for f, _ in drains] == list(range(11))
    assert all(thread.startswith("situ-drain") for _, thread in drains[:-1])
    assert all(thread.startswith("situ-reason") for kind, _, thread in events if kind == "solved")
    for f, thread in drains:
        assert events.index(("drain", f, thread)) < events.index(("out", f, "MainThread"))


def test_a_slow_frame_does_not_hold_back_the_frames_before_it(handmade_records, monkeypatch):
    """Issue 25: while frame 5 grounds and solves (here: held until the test lets it go), frames 0
    to 4 have come out of the stream (situ run has written and flushed their lines)."""
    import situ.pipeline as pipeline

    solve, release = pipeline.Reasoner.solve, threading.Event()

    def slow_solve(self, facts, *args, **kwargs):
        if next(s.arguments[0].number for s in facts if s.name == "now") == 5:
            release.wait(120)
        return solve(self, facts, *args, **kwargs)

    monkeypatch.setattr(pipeline.Reasoner, "solve", slow_solve)
    out, came = [], threading.Condition()

    def consume():
        for _, assessment, _ in Assessor().stream(handmade_records[:10]):
            if assessment is not None:
                with came:
                    out.append(assessment.frame)
                    came.notify_all()

    consumer = threading.Thread(target=consume, daemon=True)
    consumer.start()
    try:
        with came:
            before = came.wait_for(lambda: len(out) >= 5, 60)
            held = list(out)
    finally:
        release.set()
        consumer.join(120)
    assert before and held == [0, 1, 2, 3, 4], held
    assert out == list(range(9))


@pytest.mark.parametrize("isolated", [False, True])
def test_a_bad_frame_comes_after_every_frame_before_it(handmade_records, plain, isolated):
    records = copy.deepcopy(handmade_records[:9])
    records[6]["ego"]["current_lane"] = 0            # frame 5
    out = []
    with pytest.raises(FrameError) as info:
        for _, a, text in assessed_records(records, source="x.jsonl", recycle_every=3 if isolated else None):
            out.append(text)
    assert out == plain[:5]
    assert (info.value.source, info.value.frame, info.value.field) == ("x.jsonl", 5, "ego.current_lane")


@pytest.mark.parametrize("isolated", [False, True])
def test_skipping_bad_frames_goes_on_as_feed_does(handmade_records, isolated):
    records = copy.deepcopy(handmade_records[:14])
    records[3]["ego"]["current_lane"] = 0            # frame 2
    records[4]["t"] = records[3]["t"]                 # frame 3 at frame 2's time: valid, frame 2 was skipped
    records[9]["vehicles"][0]["dimension"] = [0.0, 1.8, 1.5]   # frame 8
    skipped = []
    out = [text for _, _, text in assessed_records(records, source="x.jsonl", skip_bad=True, on_skip=skipped.append,
                                                   recycle_every=4 if isolated else None)]
    assessor, expected, expected_skips = Assessor(source="x.jsonl"), [], []
    for record in records:
        try:
            a = assessor.feed(record)
        except FrameError as err:
            expected_skips.append((err.frame, err.field))
            continue
        if a is not None:
            expected.append(a.to_json())
    assert out == expected
    assert [(e.frame, e.field) for e in skipped] == expected_skips
    assert [frame for frame, _ in expected_skips][0] == 2 and 8 in [frame for frame, _ in expected_skips]


def test_a_dead_child_in_a_stream_is_reported(handmade_records):
    with IsolatedAssessor(recycle_every=100) as assessor:
        stream = assessor.stream(handmade_records)
        next(stream)
        next(stream)
        assessor._process.kill()
        assessor._process.join()
        with pytest.raises(AssessorDied, match="ended unexpectedly"):
            for _ in stream:
                pass
