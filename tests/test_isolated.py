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
