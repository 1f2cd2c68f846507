"""The Foxglove MCAP sink: channels, message counts, and the scene read back."""

from __future__ import annotations

import json

from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory

from situ.pipeline import Assessor
from situ.scene_view import STATUS_COLOURS
from situ.sinks.foxglove_mcap import FoxgloveMcapSink
from situ.synthetic import takeover_drive


def _read(path):
    """{topic: (encoding, schema name)} and [(topic, log time, decoded message)]."""
    protobuf = DecoderFactory()
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        channels = {c.topic: (c.message_encoding, summary.schemas[c.schema_id].name) for c in summary.channels.values()}
        messages = []
        for schema, ch, msg in reader.iter_messages(log_time_order=True):
            if ch.message_encoding == "json":
                messages.append((ch.topic, msg.log_time, json.loads(msg.data)))
            else:
                messages.append((ch.topic, msg.log_time, protobuf.decoder_for(ch.message_encoding, schema)(msg.data)))
    return channels, messages


def test_drive_to_mcap(tmp_path):
    records = takeover_drive(seed=3, duration=3.0)
    path = tmp_path / "drive.mcap"
    assessor = Assessor(source="synthetic")
    assessments = []
    with FoxgloveMcapSink(path) as sink:
        for record in records:
            a = assessor.feed(record)
            sink.write(record, a)
            if a is not None:
                assessments.append(a.to_dict())
    n = len(records) - 1  # the road line has no assessment
    assert sink.frames == n == len(assessments)
    channels, messages = _read(path)
    assert channels == {"/scene": ("protobuf", "foxglove.SceneUpdate"),
                        "/assessment": ("json", "situ.Assessment"),
                        "/tf": ("protobuf", "foxglove.FrameTransforms")}
    for topic in channels:
        assert sum(1 for t, _, _ in messages if t == topic) == n
    got = [dec for t, _, dec in messages if t == "/assessment"]
    assert got == assessments
    times = [lt for t, lt, _ in messages if t == "/scene"]
    assert times == sorted(times) and times[1] - times[0] == 100_000_000  # 10 Hz, log time = t
    last = [dec for t, _, dec in messages if t == "/scene"][-1]
    ids = {e.id for e in last.entities}
    assert {"road", "ego"} <= ids
    assert {f"vehicle/{v}" for v in assessments[-1]["world"]["entities"]} <= ids
    assert [d.type for d in last.deletions] == [1]  # ALL: each update replaces the previous frame


def _colour(entity):
    c = entity.cubes[0].color
    return (round(c.r, 2), round(c.g, 2), round(c.b, 2))


def test_vehicle_colours_and_attention(tmp_path):
    def pos(i, lane, x, y):
        return {"id": i, "lane": lane, "x": x, "y": y, "length": 4.6, "width": 1.8}

    view = {"entities": ["v1", "v2", "v3"], "gaps": [{"lane": -2, "rear": "v1", "front": "v2", "size": 40.0}],
            "relations": [], "fluents": [], "events": [], "lane_changes": [],
            "positions": [pos("ego", -3, 100.0, -8.75), pos("v1", -2, 80.0, -5.25), pos("v2", -2, 125.0, -5.25),
                          pos("v3", -3, 140.0, -8.75)]}
    driver = dict(view, entities=["v1", "v2"], gaps=[],
                  positions=[pos("v1", -2, 80.0, -5.25), pos("v2", -2, 112.0, -5.25)])
    assessment = {"frame": 0, "t": 0.0, "world": view, "driver": driver,
                  "awareness": {"l1": 0.5, "l2": 0.4, "l3": 1.0, "fixated": ["v1"], "attention_target": "v3",
                                "vehicle_status": {"v1": "known", "v2": "wrong", "v3": "missed"},
                                "divergences": [{"kind": "unperceived_vehicle", "element": "v3", "priority": 90},
                                                {"kind": "position_error", "element": "v2", "priority": 40}]}}
    path = tmp_path / "one.mcap"
    sink = FoxgloveMcapSink(path)
    sink.write({"road": {"lanes": [-1, -2, -3], "lane_ends": [{"lane": -3, "x": 200.0}]}})
    sink.write({"t": 0.0, "vehicles": []}, assessment)
    sink.close()
    _, messages = _read(path)
    (scene,) = [dec for t, _, dec in messages if t == "/scene"]
    e = {x.id: x for x in scene.entities}
    rgb = {k: tuple(round(c, 2) for c in v[:3]) for k, v in STATUS_COLOURS.items()}
    assert _colour(e["vehicle/v1"]) == rgb["known"]
    assert _colour(e["vehicle/v2"]) == rgb["wrong"]
    assert _colour(e["vehicle/v3"]) == rgb["missed"]
    assert "belief/v2" in e and "belief/v1" not in e  # a ghost only where the belief is off
    assert "gap/world/v1-v2" in e and e["gap/world/v1-v2"].cubes[0].color.a < 0.5
    assert e["attention"].cubes and "v3" in e["attention"].texts[0].text
