"""Faults in the stream and deadlines: the pipeline keeps going and stays consistent."""

import copy
import json
import subprocess
import sys

from situ import Assessor, Config, assess_records
from conftest import FIXTURES


def run(records, **kw):
    return [a.to_dict() for a in assess_records(records, **kw)]


def test_vehicle_vanishing_and_reappearing(handmade_records):
    records = copy.deepcopy(handmade_records[:40])
    for r in records[22:32]:                       # v3 (fixated at 1.5-1.9 s) vanishes for 1 s from 2.1 s
        r["vehicles"] = [v for v in r["vehicles"] if v["ID"] != "v3"]
    out = run(records)
    assert "leave(v3)" in out[21]["world"]["events"]
    assert "v3" not in out[25]["world"]["entities"]
    assert "v3" in out[25]["driver"]["entities"]          # still in memory, predicted
    assert "appear(v3)" in out[31]["world"]["events"]
    assert "appear(v3)" not in out[31]["driver"]["events"]  # the driver never lost it
    believed = {p["id"]: p["x"] for p in out[25]["driver"]["positions"]}
    assert abs(believed["v3"] - (540.0 + 25.0 * 2.5)) < 1.0  # extrapolated at 25 m/s


def test_eye_tracker_dropout_forgets_after_the_retention_time(handmade_records):
    records = copy.deepcopy(handmade_records)
    for r in records[25:]:                         # no fixation data from 2.4 s on
        for v in r["vehicles"]:
            v.pop("fixation_probability")
            v.pop("fixation_time")
    out = run(records, config=Config(consts={"retention_ms": 3000}))
    assert "v2" in out[30]["driver"]["entities"]
    forgotten = [a["frame"] for a in out if "forget(v2)" in a["driver"]["events"]]
    assert forgotten == [54]                       # last seen at 2.3 s, forgotten more than 3 s later
    assert ("forgotten_vehicle", "v2") in {(d["kind"], d["element"]) for d in out[60]["awareness"]["divergences"]}


def test_frames_without_traffic_and_a_burst_of_500_vehicles(handmade_records):
    records = copy.deepcopy(handmade_records[:12])
    for r in records[3:6]:
        r["vehicles"] = []
    burst = records[8]
    template = burst["vehicles"][0]
    burst["vehicles"] = []
    for k in range(500):
        v = copy.deepcopy(template)
        v.update(ID=f"b{k}", lane=[-1, -2, -3][k % 3], position=[300.0 + 3.0 * k, [-1.6, -4.8, -8.0][k % 3], 0.0])
        burst["vehicles"].append(v)
    out = run(records)
    assert len(out) == 11
    assert out[3]["world"]["entities"] == [] and out[3]["world"]["gaps"] == []
    assert len(out[7]["world"]["entities"]) == 500
    assert "v1" in out[3]["driver"]["entities"]             # memory goes on without traffic


def test_a_jump_of_the_ego_position(handmade_records):
    records = copy.deepcopy(handmade_records[:20])
    for r in records[10:]:
        r["ego"]["position"][0] += 400.0
    out = run(records)
    assert len(out) == 19
    # 400 m further on, everybody is behind the ego car, in the world and in the driver's memory
    assert {rel["long"] for rel in out[12]["world"]["relations"]} == {"behind"}
    assert {rel["long"] for rel in out[12]["driver"]["relations"]} == {"behind"}
    assert {rel["id"] for rel in out[12]["world"]["relations"]} == set(out[12]["world"]["entities"])


def test_tiny_budget_marks_frames_late_and_loses_none(tmp_path):
    out = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(FIXTURES / "handmade_takeover.jsonl"),
                          "--budget-ms", "0.001"], capture_output=True, text=True)
    assert out.returncode == 0
    rows = [json.loads(line) for line in out.stdout.splitlines()]
    assert [r["frame"] for r in rows] == list(range(80))
    assert all(r["stale"] and r["late"] for r in rows)
    assert "80 late" in out.stderr


def test_budget_carries_the_previous_assessment(handmade_records):
    assessor = Assessor()
    first = assessor.feed(handmade_records[0]) or assessor.feed(handmade_records[1])
    assessor.config = Config(budget_ms=0.001)
    late = assessor.feed(handmade_records[2])
    assert late.stale and late.late and late.frame == 1
    assert late.world.entities == first.world.entities
    assessor.config = Config()
    fresh = assessor.feed(handmade_records[3])
    assert not fresh.stale and fresh.frame == 2
