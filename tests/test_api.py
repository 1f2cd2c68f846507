"""The host API: frames in one at a time, typed assessments out."""

import copy

from situ import Assessment, Assessor, Config


def test_assessor_feeds_records_and_returns_typed_assessments(handmade_records):
    assessor = Assessor(source="handmade")
    results = [assessor.feed(r) for r in handmade_records[:12]]
    assert results[0] is None                       # the road line
    a = results[11]
    assert isinstance(a, Assessment)
    assert a.frame == 10 and a.t == 1.0
    assert "takeover_request_start" in a.world.events
    assert a.world.lane_changes and a.world.lane_changes[0].to_lane == -2
    assert a.awareness.divergences[0].priority >= a.awareness.divergences[-1].priority
    assert a.to_dict()["awareness"]["attention_target"] == a.awareness.attention_target


def test_kb_constants_are_overridable(handmade_records):
    strict = Assessor(config=Config(consts={"fixation_threshold": 95}))
    default = Assessor()
    for r in handmade_records[:3]:
        s, d = strict.feed(r), default.feed(r)
    assert d.awareness.fixated == ["v1"] and s.awareness.fixated == []


def test_gaze_ray_instead_of_probabilities(handmade_records):
    """Without per-object probabilities, a gaze ray at v1 (the truck ahead) makes the driver perceive it."""
    records = copy.deepcopy(handmade_records[:4])
    for r in records[1:]:
        for v in r["vehicles"]:
            v.pop("fixation_probability")
            v.pop("fixation_time")
        ego = r["ego"]["position"]
        v1 = next(v for v in r["vehicles"] if v["ID"] == "v1")["position"]
        r["gaze"] = {"origin": [ego[0], ego[1], 1.2], "direction": [v1[0] - ego[0], v1[1] - ego[1], 1.5 - 1.2]}
    assessor = Assessor()
    out = [assessor.feed(r) for r in records][1:]
    assert out[0].awareness.fixated == ["v1"]
    assert "known(v1)" in [f["fluent"] for f in out[-1].driver.fluents]
    assert out[-1].driver.entities == ["v1"]


def test_hostile_identifiers_stay_symbols(handmade_records):
    """Ids that look like ASP text reach the KB only as strings and come back exactly."""
    hostile = ["a). b(1", "X", '"quoted"', "%", "#show", "ünïcødé ✓", "x" * 10_000]
    records = copy.deepcopy(handmade_records[:3])
    for r in records[1:]:
        for v, name in zip(r["vehicles"], hostile):
            v["ID"] = name
        r["vehicles"][0]["fixation_probability"] = 0.9
    assessor = Assessor()
    out = [assessor.feed(r) for r in records][1:]
    last = out[-1]
    assert last.world.entities == sorted(hostile + ["v8"])
    assert last.awareness.fixated == ["a). b(1"]
    assert {r.id for r in last.world.relations} == set(hostile + ["v8"])
    assert all(f["fluent"] != "b(1)" for f in last.world.fluents)
