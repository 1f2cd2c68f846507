"""The isolated assessor gives the same bytes as the in-process one, across recycled processes."""

import copy

import pytest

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
