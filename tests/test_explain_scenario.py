"""Why: on the hand-made take-over (tools/make_handmade_takeover.py, with its glance plan), every
divergence kind comes with the cause that names the right vehicle and time, and a message."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from situ import Config
from situ.pipeline import assess_records

ROOT = Path(__file__).resolve().parents[1]
HANDMADE = ROOT / "fixtures" / "handmade_takeover.jsonl"


def records():
    return [json.loads(line) for line in HANDMADE.read_text().splitlines() if line.strip()]


def assess(recs, **consts):
    return [a.to_dict() for a in assess_records(recs, config=Config(consts=consts))]


def first(assessments, kind, element=None):
    """The first frame with that divergence, and the divergence."""
    for a in assessments:
        for d in a["awareness"]["divergences"]:
            if d["kind"] == kind and (element is None or d["element"] == element):
                return a, d
    raise AssertionError(f"no {kind} {element or ''}")


def cause(d, kind):
    found = [c for c in d["because"] if c["kind"] == kind]
    assert found, f"{d['kind']} {d['element']}: no cause {kind} in {d['because']}"
    return found[0]


@pytest.fixture(scope="module")
def handmade():
    return assess(records())


def test_unperceived_vehicle_never_fixated_since_it_appeared(handmade):
    # v4 (lane -2, behind) is never glanced at; it is sensed from the first frame (t = 0)
    a, d = first([x for x in handmade if x["t"] >= 3.0], "unperceived_vehicle", "v4")
    c = cause(d, "never_fixated")
    assert c["since"] == 0.0 and c["in_range_for"] == pytest.approx(a["t"])
    assert (c["type"], c["side"]) == ("car", "left")
    assert d["message"].startswith("Car v4") and "not seen yet" in d["message"]


def test_wrong_lane_changed_lane_unseen(handmade):
    # v6 changes from -1 to -2 at t = 4.0; the driver last looked at it at 2.9 (glance 2.7-3.0 s)
    a, d = first(handmade, "wrong_lane", "v6")
    assert a["t"] == pytest.approx(4.0)
    c = cause(d, "changed_lane_unseen")
    assert (c["from"], c["to"], c["t"], c["last_fixation"]) == (-1, -2, 4.0, 2.9)
    assert "changed lanes (-1 → -2)" in d["message"]


def test_phantom_gap_the_vehicle_left(handmade):
    # the driver still believes the gap between v5 and v6 on -1, which v6 left at t = 4.0
    a, d = first(handmade, "phantom_gap", "gap(v5,v6)")
    c = cause(d, "vehicle_left")
    assert (c["vehicle"], c["to"], c["t"]) == ("v6", -2, 4.0)


def test_missed_lane_change_into_a_gap_of_vehicles_not_seen(handmade):
    # at the TOR (t = 1.0) the world projects the gap v2-v3 on -2; the driver has seen neither
    a, d = first(handmade, "missed_lane_change", "change_lane(-3,-2,gap(v2,v3))")
    assert a["t"] == pytest.approx(1.0)
    c = cause(d, "vehicle_absent")
    assert c["vehicle"] == ["v2", "v3"] and c["direction"] == "left"


def test_impossible_lane_change_location_taken(handmade):
    # once v3 is seen (1.5 s) the driver believes the space behind it free; v2 and v4 are there.
    # The one in that space is v2, directly behind v3 on -2 (503.5 m against 577.5 m, 34 m
    # behind the ego car at 537.5 m); v4 (459 m) is behind v2
    a, d = first(handmade, "impossible_lane_change", "change_lane(-3,-2,behind(v3))")
    c = cause(d, "location_taken")
    assert c["vehicle"] == "v2" and a["t"] == pytest.approx(1.5)
    assert d["message"] == "Do not change to the left: v2 is there"


def test_forgotten_vehicle_retention_passed():
    # v1 is looked at 0.0-0.6 s (last at 0.5); with a retention of 2 s it is forgotten at 2.5
    assessed = assess(records(), retention_ms=2000)
    a, d = first(assessed, "forgotten_vehicle", "v1")
    c = cause(d, "retention_passed")
    assert (c["last_fixation"], c["forgotten_at"]) == (0.5, 2.5)
    assert a["t"] > 2.5


def test_position_error_braked_unseen():
    # v2 is last looked at 5.1-5.4 s (last at 5.3); from 5.4 s it brakes at 5 m/s^2 unseen
    recs = copy.deepcopy(records())
    x = v = None
    for r in recs:
        if "t" not in r:
            continue
        for veh in r["vehicles"]:
            if veh["ID"] != "v2":
                continue
            if r["t"] >= 5.4 - 1e-9:
                if x is None:
                    x, v = veh["position"][0], veh["velocities"][0]
                else:
                    x, v = x + v * 0.1 - 0.5 * 5.0 * 0.01, v - 0.5
                veh["position"][0], veh["velocities"][0] = round(x, 3), round(v, 3)
    a, d = first(assess(recs), "position_error", "v2")
    c = cause(d, "braked_unseen")
    assert c["last_fixation"] == 5.3 and c["speed_then"] == 25.0 and c["speed_now"] < 25.0
    # believed where constant speed from the last look puts it; the error is over the 5 m tolerance
    assert c["believed_x"] - c["actual_x"] > 5.0
    assert "braked" in d["message"]


def test_messages_in_german():
    assessed = [a.to_dict() for a in assess_records(records(), config=Config(language="de"))]
    a, d = first(assessed, "wrong_lane", "v6")
    assert d["message"] == "Pkw v6 hat die Spur gewechselt (-1 → -2) — jetzt auf der linken Spur"
