"""ROS bags and situ's ROS messages, without ROS: rosbags reads and writes them.

A scenario written as a ROS 1 bag, a ROS 2 bag (sqlite3 and MCAP storage) and bare .mcap/.db3
files gives the same records and the same assessments, byte for byte, as its JSON-lines file;
assessments written into a bag read back unchanged.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

pytest.importorskip("rosbags")

from hypothesis import given, settings
from hypothesis import strategies as st

from situ import rosmsg
from situ.frame import FrameError
from situ.pipeline import assess_records
from situ.sources import read_records
from situ.sources import bags

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "fixtures" / "default.jsonl"

# (file name, fmt argument): the output kinds of convert_records_to_bag / write_assessment_bag
KINDS = [
    ("drive.bag", None),          # ROS 1
    ("drive_sqlite3", "sqlite3"),  # ROS 2 directory, sqlite3 storage
    ("drive_mcap", "mcap"),        # ROS 2 directory, MCAP storage
    ("drive.mcap", None),          # bare MCAP file
    ("drive.db3", None),           # bare sqlite3 file
]
KIND_IDS = ["ros1", "ros2-sqlite3", "ros2-mcap", "bare-mcap", "bare-db3"]


def scenario_records() -> list[dict]:
    if SCENARIO.exists():
        return list(read_records(SCENARIO))
    from situ.synthetic import takeover_drive  # pragma: no cover - before the fixture existed

    return takeover_drive(seed=1)


@pytest.fixture(scope="module")
def records() -> list[dict]:
    return scenario_records()


@pytest.fixture(scope="module")
def assessed(records) -> list:
    return list(assess_records(records, source="jsonl"))


@pytest.fixture(scope="module")
def expected(assessed) -> list[str]:
    return [a.to_json() for a in assessed]


@pytest.mark.parametrize("name,fmt", KINDS, ids=KIND_IDS)
def test_scenario_round_trip(tmp_path, records, expected, name, fmt):
    path = tmp_path / name
    frames = bags.convert_records_to_bag(path, records, fmt)
    assert frames == sum(1 for r in records if "road" not in r)
    assert bags.is_bag(path)

    back = list(bags.read_bag_records(path))
    assert back == records
    # the generic source dispatches on the kind, and the pipeline sees the same frames
    got = [a.to_json() for a in assess_records(read_records(path), source=str(path))]
    assert got == expected


def test_bag_stamps_and_kinds(tmp_path, records):
    path = tmp_path / "drive.bag"
    bags.convert_records_to_bag(path, records, start=100.0)
    from rosbags.rosbag1 import Reader

    with Reader(path) as reader:
        topics = {c.topic: c.msgtype for c in reader.connections}
        latched = {c.topic: c.ext.latching for c in reader.connections}
        stamps = [(c.topic, ts) for c, ts, _ in reader.messages()]
    assert topics == {"/situ/road": rosmsg.ROAD, "/situ/scene": rosmsg.SCENE}
    assert latched["/situ/road"] == 1 and not latched["/situ/scene"]  # rosbag play latches the road
    first_t = next(r["t"] for r in records if "road" not in r)
    assert stamps[0] == ("/situ/road", rosmsg.seconds_to_ns(100.0 + first_t))
    scene_ts = [ts for topic, ts in stamps if topic == "/situ/scene"]
    assert scene_ts == [rosmsg.seconds_to_ns(100.0 + r["t"]) for r in records if "road" not in r]
    assert bags.bag_kind(path) == "ros1"
    assert bags.bag_kind(tmp_path) is None
    assert bags.bag_kind(tmp_path / "x.jsonl") is None


@pytest.mark.parametrize("name,fmt", KINDS, ids=KIND_IDS)
def test_assessment_bag_round_trip(tmp_path, assessed, name, fmt):
    assessments = [a.to_dict() for a in assessed]
    path = tmp_path / name
    n = bags.write_assessment_bag(path, iter(assessments), fmt=fmt)
    assert n == len(assessments)
    assert list(bags.read_bag_assessments(path)) == assessments

    # the attention target travels beside it as std_msgs/String, "" for none
    kind = bags.bag_kind(path)
    if kind == "ros1":
        from rosbags.rosbag1 import Reader
    else:
        from rosbags.rosbag2 import Reader
    store = rosmsg.typestore(1 if kind == "ros1" else 2)
    de = store.deserialize_ros1 if kind == "ros1" else store.deserialize_cdr
    with Reader(path) as reader:
        conns = [c for c in reader.connections if c.topic == bags.ATTENTION_TOPIC]
        targets = [de(raw, rosmsg.STRING).data for _, _, raw in reader.messages(connections=conns)]
    assert targets == [a["awareness"]["attention_target"] or "" for a in assessments]


def test_assessment_bag_stamps_and_objects(tmp_path, assessed):
    assessments = assessed[:5]  # Assessment objects, not dicts
    stamps = [1000.0 + i for i in range(5)]
    path = tmp_path / "out.bag"
    bags.write_assessment_bag(path, assessments, stamps, attention_topic=None)
    from rosbags.rosbag1 import Reader

    with Reader(path) as reader:
        assert {c.topic for c in reader.connections} == {bags.ASSESSMENT_TOPIC}
        got = [ts for _, ts, _ in reader.messages()]
    assert got == [rosmsg.seconds_to_ns(s) for s in stamps]
    with pytest.raises(ValueError, match="fewer stamps"):
        bags.write_assessment_bag(tmp_path / "short.bag", assessments, stamps[:2])
    assert not (tmp_path / "short.bag").exists()  # no half-written bag left behind


def test_streaming_writer(tmp_path, records):
    path = tmp_path / "stream_dir"
    with bags.AssessmentBagWriter(path, fmt="mcap") as writer:
        for a in assess_records(records[:6]):
            writer.write(a)
    assert writer.count == 5
    assert (path / "metadata.yaml").exists() and list(path.glob("*.mcap"))
    assert [a["frame"] for a in bags.read_bag_assessments(path)] == [0, 1, 2, 3, 4]


def test_output_formats(tmp_path):
    assert bags.output_format("x.bag") == ("ros1", False)
    assert bags.output_format("x.mcap") == ("mcap", True)
    assert bags.output_format("x.db3") == ("sqlite3", True)
    assert bags.output_format("x") == ("sqlite3", False)
    assert bags.output_format("x", "mcap") == ("mcap", False)
    with pytest.raises(ValueError):
        bags.output_format("x.bag", "mcap")
    with pytest.raises(ValueError):
        bags.output_format("x", "ros1")
    with pytest.raises(ValueError):
        bags.output_format("x", "hdf5")
    (tmp_path / "exists.bag").write_bytes(b"")
    with pytest.raises(FileExistsError):
        bags.write_assessment_bag(tmp_path / "exists.bag", [])


def test_errors(tmp_path, records, assessed):
    # a bag without the scene topic
    path = tmp_path / "only_assessments.bag"
    bags.write_assessment_bag(path, assessed[:3])
    with pytest.raises(bags.BagError, match="no topic /situ/scene.*situ/assessment"):
        list(bags.read_bag_records(path))
    # another topic name works when asked for
    other = tmp_path / "other.bag"
    bags.convert_records_to_bag(other, records[:4], scene_topic="/sim/scene")
    assert list(bags.read_bag_records(other, scene_topic="/sim/scene")) == records[:4]
    # a topic with another type
    with pytest.raises(bags.BagError, match="carries"):
        list(bags.read_bag_records(path, scene_topic=bags.ASSESSMENT_TOPIC))
    # not a bag
    with pytest.raises(bags.BagError, match="not a bag"):
        list(bags.read_bag_records(tmp_path))
    with pytest.raises(FileNotFoundError):
        list(bags.read_bag_records(tmp_path / "missing.bag"))
    (tmp_path / "garbage.bag").write_bytes(b"#ROSBAG V1.2\nnot really")
    with pytest.raises(bags.BagError, match="cannot read it as a ROS 1 bag"):
        list(bags.read_bag_records(tmp_path / "garbage.bag"))
    (tmp_path / "garbage.mcap").write_bytes(b"\x89MCAP0\r\n" + b"\0" * 64)
    with pytest.raises(bags.BagError, match="cannot read it as a ROS 2 bag"):
        list(bags.read_bag_records(tmp_path / "garbage.mcap"))
    # a record that does not fit the messages: named by source, frame (the road line is none) and
    # field, as situ run names a bad frame; and no partial bag left
    bad = json.loads(json.dumps(records[:4]))
    assert "road" in bad[0]
    bad[2]["vehicles"][0]["lane"] = "left"
    with pytest.raises(FrameError) as info:
        bags.convert_records_to_bag(tmp_path / "bad.bag", bad, source="x.jsonl")
    assert str(info.value) == "x.jsonl: frame 1: field 'vehicles[0].lane': expected an integer, got 'left'"
    assert (info.value.source, info.value.frame, info.value.field) == ("x.jsonl", 1, "vehicles[0].lane")
    assert not (tmp_path / "bad.bag").exists()
    with pytest.raises(FrameError):
        bags.convert_records_to_bag(tmp_path / "bad_dir", bad, "mcap")
    assert not (tmp_path / "bad_dir").exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".situ-bag-")]


def test_a_changed_definition_is_refused(tmp_path, records, monkeypatch):
    path = tmp_path / "drive.bag"
    bags.convert_records_to_bag(path, records[:3])
    real = bags._expected_digest
    monkeypatch.setattr(bags, "_expected_digest", lambda t, v: "0" * 32 if t == rosmsg.SCENE else real(t, v))
    with pytest.raises(bags.BagError, match="another version of situ_msgs"):
        list(bags.read_bag_records(path))


# --------------------------------------------------------------------------------------------
# conversions


def test_optional_fields(records):
    frame = json.loads(json.dumps(next(r for r in records if "road" not in r)))
    frame.pop("audio_signal", None)
    frame.pop("gaze", None)
    frame["ego"].pop("dimension", None)
    frame["vehicles"][0].pop("fixation_probability", None)
    frame["vehicles"][0].pop("fixation_time", None)
    frame["automation"]["takeover_reason"] = None
    frame["audio_signal"] = True
    frame["gaze"] = {"origin": [1.0, 2.0, 1.2], "direction": [1.0, 0.0, 0.0]}
    for v in (1, 2):
        store = rosmsg.typestore(v)
        ser = store.serialize_ros1 if v == 1 else store.serialize_cdr
        de = store.deserialize_ros1 if v == 1 else store.deserialize_cdr
        msg = rosmsg.record_to_scene(frame, rosmsg.RosbagsFlavour(store))
        assert msg.ego.has_dimension is False and msg.has_gaze and msg.has_audio_signal
        assert math.isnan(msg.vehicles[0].fixation_probability)
        back = rosmsg.scene_to_record(de(ser(msg, rosmsg.SCENE), rosmsg.SCENE))
        expect = json.loads(json.dumps(frame))
        expect["automation"]["takeover_reason"] = ""  # null and "" mean the same (frame.py)
        assert back == expect
    road = {"road": {"lane_ends": []}}  # lanes not given: the lanes the vehicles use
    store = rosmsg.typestore(1)
    msg = rosmsg.record_to_road(road, rosmsg.RosbagsFlavour(store))
    assert rosmsg.road_to_record(store.deserialize_ros1(store.serialize_ros1(msg, rosmsg.ROAD), rosmsg.ROAD)) == road


def _null_assessment() -> dict:
    """An assessment dict of Assessment.to_dict()'s shape with every null a field can hold."""
    return {
        "frame": 3, "t": 0.3,
        "world": {"entities": ["v1"], "gaps": [],
                  "relations": [{"id": "v1", "long": "overlapping", "lane": None, "order": None}],
                  "fluents": [{"fluent": "curr_task(change_lane)", "value": True},
                              {"fluent": "n", "value": 3}, {"fluent": "s", "value": "x"}],
                  "events": ["change_lane(ego,-2,-1,empty(-1))"],
                  "lane_changes": [{"from": -2, "to": -1, "location": {"kind": "empty", "lane": -1},
                                    "target_position": None}],
                  "positions": [],
                  "ego_lane_change": {"from": -2, "to": -1, "location": {"kind": "empty", "lane": -1}}},
        "driver": {"entities": [], "gaps": [], "relations": [], "fluents": [], "events": [],
                   "lane_changes": [], "positions": [],
                   "ego_lane_change": {"from": -3, "to": -2, "location": {"kind": "gap", "rear": "c8", "front": "v2"}}},
        # a level a KB rule adds (l4), a null score; the levels sorted at the front, as to_dict writes them
        "awareness": {"l1": None, "l2": 0.5, "l3": 1.0, "l4": 0.25, "levels": ["l1", "l2", "l3", "l4"],
                      "divergences": [{"kind": "missed_lane_change", "element": "change_lane(-2,-1,gap(v1,v3))",
                                       "priority": 70,
                                       "because": [{"kind": "gap_closing", "since": 0.1, "size": 12,
                                                    "vehicles": ["v1", "v3"], "known": False},
                                                   {"kind": "not_fixated"}],
                                       "message": "Lücke v1–v3 \u2014 nicht gesehen"},
                                      {"kind": "wrong_lane", "element": "v3", "priority": 10, "because": [],
                                       "message": None}],
                      "attention_target": None, "fixated": [], "relevant": ["v1", "v3"],
                      "vehicle_status": {"v1": "known", "v3": "wrong", "v9": "not_relevant"},
                      "gaze_targets": ["mirror(left)", "v1"]},
        "sagat": [{"query": "where(v1)", "level": 1, "truth": "at(-1,ahead)", "predicted": None},
                  {"query": "where(v3)", "level": 1, "truth": None, "predicted": "at(-2,behind)|at(-1,behind)"}],
        "stale": True, "late": True,
    }


def _rosbags_trips():
    for v in (1, 2):
        store = rosmsg.typestore(v)
        ser = store.serialize_ros1 if v == 1 else store.serialize_cdr
        de = store.deserialize_ros1 if v == 1 else store.deserialize_cdr
        yield rosmsg.RosbagsFlavour(store), lambda msg, ser=ser, de=de: de(ser(msg, rosmsg.ASSESSMENT), rosmsg.ASSESSMENT)


def test_null_values_in_assessments():
    a = _null_assessment()
    b = json.loads(json.dumps(a))
    b["world"]["ego_lane_change"] = b["driver"]["ego_lane_change"] = None
    b["awareness"] = {"levels": [], "divergences": [], "attention_target": None, "fixated": [], "relevant": [],
                      "vehicle_status": {}, "gaze_targets": []}  # a KB that scores no level
    for flavour, trip in _rosbags_trips():
        for x in (a, b):
            msg = rosmsg.assessment_to_msg(x, flavour)
            back = rosmsg.msg_to_assessment(trip(msg))
            assert back == x
            assert json.dumps(back) == json.dumps(x)  # the key order too
        msg = trip(rosmsg.assessment_to_msg(a, flavour))
        # the paper's levels in their own fields for consumers that read only those; NaN = null
        assert math.isnan(msg.awareness.l1) and (msg.awareness.l2, msg.awareness.l3) == (0.5, 1.0)
        assert [(s.level, s.value) for s in msg.awareness.scores][1:] == [("l2", 0.5), ("l3", 1.0), ("l4", 0.25)]
        assert [(s.id, s.status) for s in msg.awareness.vehicle_status][1] == ("v3", "wrong")
        assert len(msg.world.ego_lane_change) == 1 and math.isnan(msg.world.ego_lane_change[0].target_position)
        msg = trip(rosmsg.assessment_to_msg(b, flavour))
        assert math.isnan(msg.awareness.l1) and not len(msg.awareness.scores) and not len(msg.world.ego_lane_change)


def test_genpy_assessments_round_trip():
    pytest.importorskip("genpy")
    from io import BytesIO

    classes = rosmsg.genpy_classes()
    a = _null_assessment()
    msg = rosmsg.assessment_to_msg(a, rosmsg.GenpyFlavour(classes))
    buf = BytesIO()
    msg.serialize(buf)
    back = classes["situ_msgs/Assessment"]()
    back.deserialize(buf.getvalue())
    assert json.dumps(rosmsg.msg_to_assessment(back)) == json.dumps(a)


def test_assessments_from_other_producers():
    a = _null_assessment()
    for flavour, trip in _rosbags_trips():
        # a producer that fills only the fields l1/l2/l3 (scores empty): those are the scores
        msg = rosmsg.assessment_to_msg(a, flavour)
        msg.awareness.scores = []
        msg.awareness.l1 = 0.75
        back = rosmsg.msg_to_assessment(trip(msg))
        assert list(back["awareness"])[:5] == ["l1", "l2", "l3", "levels", "divergences"]
        assert (back["awareness"]["l1"], back["awareness"]["l3"]) == (0.75, 1.0)
        # scores in any order come back sorted, at the front
        msg = rosmsg.assessment_to_msg(a, flavour)
        msg.awareness.scores = list(reversed(msg.awareness.scores))
        assert json.dumps(rosmsg.msg_to_assessment(trip(msg))) == json.dumps(a)
        # more than one ego lane change, a score level named like another part: refused
        msg = rosmsg.assessment_to_msg(a, flavour)
        msg.driver.ego_lane_change = [msg.world.ego_lane_change[0]] * 2
        with pytest.raises(rosmsg.MessageError, match="driver.ego_lane_change"):
            rosmsg.msg_to_assessment(trip(msg))
        msg = rosmsg.assessment_to_msg(a, flavour)
        msg.awareness.scores[0].level = "relevant"
        with pytest.raises(rosmsg.MessageError, match="awareness.scores"):
            rosmsg.msg_to_assessment(trip(msg))
        # the causes' details in the message's own types
        msg = trip(rosmsg.assessment_to_msg(a, flavour))
        cause = msg.awareness.divergences[0].because[0]
        assert cause.kind == "gap_closing"
        assert [(x.key, x.value) for x in cause.details] == [
            ("since", "0.1"), ("size", "12"), ("vehicles", '["v1","v3"]'), ("known", "false")]
        assert msg.awareness.divergences[1].message == ""
    # a score that is not a number, a key the message cannot carry, a level without its score: named
    flavour = rosmsg.RosbagsFlavour(rosmsg.typestore(1))
    for mutate, field in [
        (lambda aw: aw.__setitem__("l4", "high"), "awareness.l4"),
        (lambda aw: aw.__setitem__("mood", 0.5), "awareness.mood"),
        (lambda aw: aw.pop("l4"), "awareness.l4"),
        (lambda aw: aw.__setitem__("levels", "l1"), "awareness.levels"),
        (lambda aw: aw["divergences"][0]["because"][0].__setitem__("since", math.nan),
         r"awareness.divergences\[0\].because\[0\].since"),
        (lambda aw: aw["divergences"][0]["because"][1].pop("kind"), r"awareness.divergences\[0\].because\[1\].kind"),
    ]:
        bad = _null_assessment()
        mutate(bad["awareness"])
        with pytest.raises(rosmsg.MessageError, match=field):
            rosmsg.assessment_to_msg(bad, flavour)
    # without `levels` (an older producer), every other key is a level
    old = _null_assessment()
    del old["awareness"]["levels"]
    assert rosmsg.msg_to_assessment(rosmsg.assessment_to_msg(old, flavour)) == _null_assessment()


def test_message_files_parse_in_both_ros_versions():
    for v in (1, 2):
        store = rosmsg.typestore(v)
        for name in rosmsg.TYPE_NAMES:
            assert f"situ_msgs/msg/{name}" in store.types
    text, md5 = rosmsg.ros1_definition("situ_msgs/Scene")
    assert text.startswith("std_msgs/Header header\n") and len(md5) == 32
    # the catkin package lists every message file
    cmake = (ROOT / "ros" / "situ_msgs" / "CMakeLists.txt").read_text()
    files = sorted(p.name for p in (ROOT / "ros" / "situ_msgs" / "msg").glob("*.msg"))
    assert files == sorted(f"{n}.msg" for n in rosmsg.TYPE_NAMES)
    assert all(f in cmake for f in files)


def test_bad_records_are_named():
    flavour = rosmsg.RosbagsFlavour(rosmsg.typestore(1))
    frame = scenario_records()[1]
    for mutate, field in [
        (lambda r: r.pop("ego"), "ego"),
        (lambda r: r["ego"].__setitem__("position", [1.0, 2.0]), "ego.position"),
        (lambda r: r["vehicles"][0].__setitem__("ID", 7), r"vehicles\[0\]\.ID"),
        (lambda r: r["ego"].__setitem__("current_lane", 1.5), "ego.current_lane"),
        (lambda r: r.__setitem__("audio_signal", "yes"), "audio_signal"),
        (lambda r: r["automation"].__setitem__("criticality_level", 2**40), "automation.criticality_level"),
    ]:
        r = json.loads(json.dumps(frame))
        mutate(r)
        with pytest.raises(rosmsg.MessageError, match=field):
            rosmsg.record_to_scene(r, flavour)


# property: any frame record of the contract's shape survives the trip through both serialisations

_finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False)
_vec3 = st.lists(_finite, min_size=3, max_size=3)
_ids = st.text(alphabet="abcxyz0123_-äé", min_size=1, max_size=8)
_lane = st.integers(min_value=-6, max_value=6).filter(bool)

_vehicle = st.fixed_dictionaries(
    {"ID": _ids, "type": st.sampled_from(["car", "truck", "van"]), "position": _vec3, "orientation": _vec3,
     "velocities": _vec3, "acceleration": _vec3, "dimension": _vec3, "lane": _lane},
    optional={"fixation_probability": st.floats(0, 1), "fixation_time": st.integers(0, 10**6) | _finite},
)
_frame = st.fixed_dictionaries(
    {
        "t": st.floats(min_value=0, max_value=1e6),
        "ego": st.fixed_dictionaries(
            {"ID": _ids, "type": st.just("car"), "position": _vec3, "orientation": _vec3, "velocities": _vec3,
             "indicator_left": st.booleans(), "indicator_right": st.booleans(), "acceleration": _finite,
             "current_speed_limit": st.integers(0, 200) | st.floats(0, 200), "current_lane": _lane},
            optional={"dimension": _vec3},
        ),
        "automation": st.fixed_dictionaries(
            {"takeover_request": st.booleans(), "time_until_odd_boundary": _finite,
             "criticality_level": st.integers(-5, 5), "takeover_reason": st.text(max_size=20),
             "ego_automation_state": st.booleans()}
        ),
        "vehicles": st.lists(_vehicle, max_size=4),
    },
    optional={"audio_signal": st.booleans(),
              "gaze": st.fixed_dictionaries({"origin": _vec3, "direction": _vec3})},
)


@settings(max_examples=60, deadline=None)
@given(_frame)
def test_frame_records_survive_serialisation(frame):
    for v in (1, 2):
        store = rosmsg.typestore(v)
        ser = store.serialize_ros1 if v == 1 else store.serialize_cdr
        de = store.deserialize_ros1 if v == 1 else store.deserialize_cdr
        msg = rosmsg.record_to_scene(frame, rosmsg.RosbagsFlavour(store))
        assert rosmsg.scene_to_record(de(ser(msg, rosmsg.SCENE), rosmsg.SCENE)) == frame


def test_debian_rosbag_reads_our_bags(tmp_path, records):
    """Where ROS 1 is installed, its own rosbag library reads the bags situ writes."""
    rosbag = pytest.importorskip("rosbag")
    path = tmp_path / "drive.bag"
    bags.convert_records_to_bag(path, records)
    bag = rosbag.Bag(str(path))
    try:
        info = bag.get_type_and_topic_info()
        assert info.topics["/situ/scene"].msg_type == "situ_msgs/Scene"
        assert info.msg_types["situ_msgs/Scene"] == rosmsg.ros1_definition("situ_msgs/Scene")[1]
        msgs = [m for _, m, _ in bag.read_messages(topics=["/situ/scene"])]
    finally:
        bag.close()
    frames = [r for r in records if "road" not in r]
    assert len(msgs) == len(frames)
    assert rosmsg.scene_to_record(msgs[-1]) == frames[-1]


def test_cli_ros_bag(tmp_path, records, capsys):
    from rosbags.rosbag1 import Reader

    from situ.cli import main

    out = tmp_path / "drive.bag"
    assert main(["ros-bag", str(SCENARIO), str(out)]) == 0
    assert list(bags.read_bag_records(out)) == records
    first = next(r for r in records if "road" not in r)["t"]
    with Reader(out) as reader:
        assert reader.start_time == rosmsg.seconds_to_ns(bags.DEFAULT_START + first)
    assert main(["ros-bag", str(out), str(tmp_path / "again_dir"), "--format", "mcap"]) == 0
    assert list(bags.read_bag_records(tmp_path / "again_dir")) == records
    assert main(["ros-bag", str(SCENARIO), str(out)]) == 1  # never overwrites
    assert "exists already" in capsys.readouterr().err


def test_cli_ros_bag_names_the_bad_frame(tmp_path, records, capsys):
    """A bad frame: one line naming the source, the frame as `situ run` numbers it and the field."""
    from situ.cli import main

    bad = json.loads(json.dumps(records[:40]))
    assert "road" in bad[0]
    del bad[31]["vehicles"][1]["velocities"]     # frame 30: the road line is no frame
    path = tmp_path / "bad.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in bad))
    capsys.readouterr()
    assert main(["ros-bag", str(path), str(tmp_path / "bad.bag")]) == 1
    err = capsys.readouterr().err
    assert err == f"situ ros-bag: bad input: {path}: frame 30: field 'vehicles[1].velocities': missing\n"
    assert not (tmp_path / "bad.bag").exists()
    # a line that is no JSON: its line and its frame
    lines = path.read_text().splitlines()
    lines[31] = "{not json"
    path.write_text("\n".join(lines) + "\n")
    assert main(["ros-bag", str(path), str(tmp_path / "bad.bag")]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"situ ros-bag: bad input: {path}:32: frame 30: not valid JSON"), err
    assert err.count("\n") == 1 and not (tmp_path / "bad.bag").exists()


@pytest.mark.parametrize("name, fmt", [KINDS[0], KINDS[2]], ids=[KIND_IDS[0], KIND_IDS[2]])
def test_gaze_samples_go_into_the_bag_and_back(tmp_path, name, fmt):
    """`situ ros-bag` puts a recording's gaze sample lines on /situ/gaze (situ_msgs/GazeSample, bad
    ones as they are): `situ run` of the bag gives the JSON-lines file's assessments and skips the
    same bad samples (a bag holds its messages in time order, so the sample that goes back in the
    file is a repeated time in the bag: a problem of gaze_sample.t all the same)."""
    pytest.importorskip("pymovements")
    from gaze_recordings import BAD_SAMPLES, gaze_recording, write

    path = write(tmp_path / "gaze.jsonl", gaze_recording())
    out = tmp_path / name
    from situ.sources import read_raw_records

    frames = bags.convert_records_to_bag(out, read_raw_records(path), fmt, source=str(path))
    assert frames == 21

    def run(p):
        skipped = []
        got = list(assess_records(read_records(p), source=str(p), skip_bad=True, on_skip=skipped.append))
        return [a.to_json() for a in got], sorted(err.field for err in skipped)

    jsonl, bag = run(path), run(out)
    assert bag == jsonl and bag[1] == sorted(field for _, field in BAD_SAMPLES)
    assert any(json.loads(j)["awareness"]["fixated"] for j in bag[0])
