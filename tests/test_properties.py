"""Property-based tests (hypothesis): the parser, the fact conversion and the whole pipeline."""


import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from situ import Assessor, FrameError
from situ.facts import Symbols, frame_symbols, to_factbase
from situ.frame import parse_frame, parse_road

LANES = [-1, -2, -3]
LANE_Y = {-1: -1.6, -2: -4.8, -3: -8.0}

vehicle = st.fixed_dictionaries({
    "lane": st.sampled_from(LANES),
    "x": st.floats(300.0, 700.0, allow_nan=False).map(lambda v: round(v, 2)),
    "speed": st.floats(15.0, 40.0).map(lambda v: round(v, 2)),
    "length": st.sampled_from([4.5, 12.0]),
    "p": st.floats(0.0, 1.0),
})
scene = st.lists(vehicle, min_size=0, max_size=14)


def record(vehicles, t=0.0, ego_lane=-2, tor=True, automation=False):
    return {
        "t": t,
        "ego": {"ID": "ego", "type": "car", "position": [500.0, LANE_Y[ego_lane], 0.0], "orientation": [0, 0, 0],
                "velocities": [25.0, 0, 0], "indicator_left": False, "indicator_right": False, "acceleration": 0.0,
                "current_speed_limit": 120, "current_lane": ego_lane},
        "automation": {"takeover_request": tor, "time_until_odd_boundary": 5.0, "criticality_level": 1,
                       "takeover_reason": "construction_site", "ego_automation_state": automation},
        "vehicles": [{"ID": f"v{k}", "type": "car", "position": [v["x"], LANE_Y[v["lane"]], 0.0],
                      "orientation": [0, 0, 0], "velocities": [v["speed"], 0, 0], "acceleration": [0, 0, 0],
                      "dimension": [v["length"], 1.8, 1.5], "lane": v["lane"],
                      "fixation_probability": v["p"], "fixation_time": 100} for k, v in enumerate(vehicles)],
    }


ROAD = {"road": {"lanes": LANES, "lane_ends": [{"lane": -3, "x": 900.0}]}}


def assess(frames):
    assessor = Assessor()
    assessor.feed(ROAD)
    return [assessor.feed(f).to_json() for f in frames]


@pytest.mark.slow   # a subprocess or many assessments: make test, not make check
@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scene, st.sampled_from(LANES))
def test_random_scenes_are_consistent_and_deterministic(vehicles, ego_lane):
    frames = [record(vehicles, 0.0, ego_lane), record(vehicles, 0.1, ego_lane)]
    first = assess(frames)
    assert first == assess(frames)                                   # byte for byte
    assessor = Assessor()
    assessor.feed(ROAD)
    a = [assessor.feed(f) for f in frames][-1]
    lane = {f"v{k}": v["lane"] for k, v in enumerate(vehicles)}
    x = {f"v{k}": v["x"] for k, v in enumerate(vehicles)}   # the frames repeat the positions
    length = {f"v{k}": v["length"] for k, v in enumerate(vehicles)}
    for gap in a.world.gaps:
        assert lane[gap.rear] == lane[gap.front] == gap.lane
        assert x[gap.rear] <= x[gap.front]
        assert abs(gap.size - ((x[gap.front] - length[gap.front] / 2) - (x[gap.rear] + length[gap.rear] / 2))) < 0.02
    ego_front, ego_rear = 500.0 + 2.4, 500.0 - 2.4
    for rel in a.world.relations:
        ahead = [v for v in x if lane[v] == lane[rel.id] and x[v] - length[v] / 2 >= ego_front]
        behind = [v for v in x if lane[v] == lane[rel.id] and x[v] + length[v] / 2 <= ego_rear]
        if rel.long == "ahead":
            assert rel.order == 1 + sum(1 for v in ahead if x[v] < x[rel.id] or (x[v] == x[rel.id] and v < rel.id))
        elif rel.long == "behind":
            assert rel.order == 1 + sum(1 for v in behind if x[v] > x[rel.id] or (x[v] == x[rel.id] and v > rel.id))
        else:
            assert rel.order is None
        expected = {0: "same", 1: "left", -1: "right"}.get(rel.id and (lane[rel.id] - ego_lane))
        assert rel.lane == expected


json_values = st.recursive(
    st.none() | st.booleans() | st.integers(-10**6, 10**6) | st.floats(allow_nan=True) | st.text(max_size=8),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=8), children, max_size=4),
    max_leaves=12)


@settings(max_examples=150, deadline=None)
@given(st.data())
def test_parser_accepts_or_names_the_field(data):
    """Mutating any part of a valid frame gives either a valid Frame or a FrameError, never another exception."""
    frame = record([{"lane": -1, "x": 520.0, "speed": 30.0, "length": 4.5, "p": 0.5}])
    path = data.draw(st.sampled_from([
        ("t",), ("ego", "position"), ("ego", "current_lane"), ("ego", "ID"), ("automation",),
        ("automation", "takeover_request"), ("vehicles",), ("vehicles", 0, "lane"), ("vehicles", 0, "dimension"),
        ("vehicles", 0, "fixation_probability"), ("vehicles", 0, "ID"), ("vehicles", 0)]))
    target = frame
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = data.draw(json_values)
    try:
        parse_frame(frame, source="fuzz", index=3, road=parse_road(ROAD))
    except FrameError as err:
        assert err.frame == 3 and err.source == "fuzz"
        assert str(err).startswith("fuzz: frame 3: field '")


@settings(max_examples=15, deadline=None)
@given(scene, st.lists(st.text(min_size=1, max_size=20), min_size=14, max_size=14, unique=True))
def test_facts_are_typed_by_the_clorm_schema(vehicles, names):
    rec = record(vehicles)
    for v, name in zip(rec["vehicles"], names):
        if name != "ego":
            v["ID"] = name
    try:
        frame = parse_frame(rec, road=parse_road(ROAD))
    except FrameError:
        return   # e.g. a name repeated "ego"
    symbols = frame_symbols(frame, parse_road(ROAD), 0, None, [], {}, [], Symbols())
    facts = to_factbase(symbols)
    assert len(facts) == len(set(symbols))
    ids = {f.id for f in facts.query(__import__("situ.facts", fromlist=["Sensed"]).Sensed).all()}
    assert ids == {v["ID"] for v in rec["vehicles"]} | {"ego"}
