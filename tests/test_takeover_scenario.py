"""The hand-made take-over (fixtures/handmade_takeover.jsonl, see tools/make_handmade_takeover.py), frame by frame."""

import json
import subprocess
import sys

from conftest import FIXTURES


def frames_with(assessments, view, event):
    return [a["frame"] for a in assessments if event in a[view]["events"]]


def fluent(a, view, name):
    for f in a[view]["fluents"]:
        if f["fluent"] == name:
            return f["value"]
    return None


def test_every_frame_is_assessed(handmade_records, handmade_assessments):
    assert len(handmade_assessments) == len(handmade_records) - 1
    assert [a["frame"] for a in handmade_assessments] == list(range(80))


def test_takeover_events_at_the_right_frames(handmade_assessments):
    A = handmade_assessments
    assert frames_with(A, "world", "takeover_request_start") == [10]
    assert frames_with(A, "world", "audio_signal_start") == [10]
    assert frames_with(A, "world", "audio_signal_end") == [30]
    assert frames_with(A, "world", "takeover_manual") == [35]
    assert frames_with(A, "world", "change_lane(ego,-3,-2,gap(v2,v3))") == [55]
    # the driver hears the chime, so the driver view has the same take-over events
    assert frames_with(A, "driver", "takeover_request_start") == [10]
    assert frames_with(A, "driver", "takeover_manual") == [35]


def test_fluents_between_the_events(handmade_assessments):
    A = handmade_assessments
    for a in A:
        k = a["frame"]
        assert fluent(a, "world", "automation") is (k < 35)
        assert fluent(a, "world", "audio_signal") is (10 <= k < 30)
        assert fluent(a, "world", "curr_task(build_sit_aware)") is (True if 10 <= k < 35 else None)
        assert fluent(a, "world", "curr_task(change_lane)") is (True if 35 <= k < 55 else None)
        assert fluent(a, "world", "on_lane(ego,-3)" if k < 55 else "on_lane(ego,-2)") is True


def test_projection_lists_the_gap_before_the_lane_change(handmade_assessments):
    before = handmade_assessments[54]["world"]["lane_changes"]
    assert {"from": -3, "to": -2, "location": {"kind": "gap", "rear": "v2", "front": "v3"},
            "target_position": before[0]["target_position"]} in before
    # where the ego car would go: the difference-logic assignment of target(W,C,T)
    assert all(isinstance(c["target_position"], float) for c in before)
    # no projection without the task (before the TOR) and after the task is done
    assert handmade_assessments[5]["world"]["lane_changes"] == []
    assert handmade_assessments[60]["world"]["lane_changes"] == []


def test_stale_belief_of_an_unobserved_lane_change(handmade_assessments):
    """v6 (seen at 2.7-3.0 s on -1) changes to -2 at 4.0 s unobserved; seen again at 6.5 s."""
    A = handmade_assessments
    assert frames_with(A, "world", "change_lane(v6,-1,-2,gap(v3,v7))") == [40]
    for k in range(40, 65):
        assert fluent(A[k], "world", "on_lane(v6,-2)") is True
        assert fluent(A[k], "driver", "on_lane(v6,-1)") is True, k
        kinds = {(d["kind"], d["element"]) for d in A[k]["awareness"]["divergences"]}
        assert ("wrong_lane", "v6") in kinds, k
    assert [e for e in A[65]["driver"]["events"] if e.startswith("change_lane(v6")] == ["change_lane(v6,-1,-2,ahead(v3))"]
    assert fluent(A[65], "driver", "on_lane(v6,-2)") is True


def test_driver_who_never_looked_left_gets_the_left_lane_vehicles(handmade_assessments):
    a = handmade_assessments[10]   # the TOR: the driver has looked only at v1 ahead
    divergences = a["awareness"]["divergences"]
    left = {r["id"] for r in a["world"]["relations"] if r["lane"] == "left"}
    unperceived = {d["element"] for d in divergences if d["kind"] == "unperceived_vehicle"}
    assert left == {"v2", "v3", "v4", "v7"} and left <= unperceived
    assert divergences[0]["kind"] == "unperceived_vehicle"
    assert a["awareness"]["attention_target"] in left
    # believing the unchecked left lane empty is a divergence too, ranked below the vehicles missed there
    assert {(d["kind"], d["element"], d["priority"]) for d in divergences} >= {
        ("impossible_lane_change", "change_lane(-3,-2,empty(-2))", 58)}


def test_driver_who_looked_at_everything_has_no_unperceived_vehicle(handmade_records):
    import copy

    from situ import assess_records

    records = copy.deepcopy(handmade_records)
    for r in records[1:]:
        for v in r["vehicles"]:
            v["fixation_probability"], v["fixation_time"] = 0.95, 200
    out = [a.to_dict() for a in assess_records(records)]
    for a in out:
        kinds = {d["kind"] for d in a["awareness"]["divergences"]}
        assert not kinds & {"unperceived_vehicle", "forgotten_vehicle", "wrong_lane", "phantom_gap",
                            "impossible_lane_change", "missed_lane_change"}, a["frame"]
        # full perception and projection; L3 is null ("no task") outside the lane-change task
        assert a["awareness"]["l1"] == 1.0 and a["awareness"]["l3"] in (1.0, None)
    assert any(a["awareness"]["l3"] == 1.0 for a in out) and any(a["awareness"]["l3"] is None for a in out)


def test_replay_is_byte_identical(tmp_path):
    out1, out2 = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    for out in (out1, out2):
        subprocess.run([sys.executable, "-m", "situ.cli", "run", str(FIXTURES / "handmade_takeover.jsonl"),
                        "--out", str(out)], check=True, capture_output=True)
    assert out1.read_bytes() == out2.read_bytes()
    first = json.loads(out1.read_text().splitlines()[0])
    assert set(first) >= {"frame", "t", "world", "driver", "awareness"}
    assert set(first["world"]) >= {"entities", "gaps", "relations", "fluents", "events", "lane_changes"}
    assert set(first["awareness"]) >= {"l1", "l2", "l3", "divergences", "attention_target"}
