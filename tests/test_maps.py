"""Input in map coordinates (docs/FORMATS.md): scenes placed on the lanes of the two esmini OpenDRIVE maps
(fixtures/maps/) by sampling the lane shapes with sumolib give the stations, lanes, relations and
gaps of the same scenes written in road coordinates; stations continue through a merge junction;
a lane that stops while the route goes on is a lane end; what is left out is reported; a drive
against the reference line keeps the road's positive lane ids, with left, right and y mirrored."""

from __future__ import annotations

import json
import re
import os
import math
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

pytest.importorskip("sumolib")
from situ import assess_records  # noqa: E402
from situ.maps import MapProjection, bench_projection, lane_point, load_network  # noqa: E402
from situ.sources import read_records  # noqa: E402
from situ.sources.maps import MapRecords  # noqa: E402

MAPS = ROOT / "fixtures" / "maps"
MERGE = MAPS / "highway_merge.xodr"
SPLIT = MAPS / "highway_merge_split.xodr"


@pytest.fixture(scope="module")
def merge():
    return load_network(MERGE)


@pytest.fixture(scope="module")
def split():
    return load_network(SPLIT)


def length(network, sumo_id: str) -> float:
    """SUMO length of an edge or a lane (sumolib, independent of situ.maps)."""
    if sumo_id.startswith(":"):
        return network.net.getLane(sumo_id).getLength()
    return network.net.getEdge(sumo_id).getLength()


def thing(vid, x, y, heading, speed=25.0, lane=None, **extra):
    v = {"ID": vid, "type": "car", "position": [x, y, 0.0], "orientation": [0.0, 0.0, heading],
         "velocities": [speed * math.cos(heading), speed * math.sin(heading), 0.0],
         "acceleration": [0.0, 0.0, 0.0], "dimension": [4.8, 1.9, 1.5], **extra}
    if lane is not None:
        v["lane"] = lane
    return v


def map_frame(t, ego_pose, vehicles, **ego_extra):
    x, y, h = ego_pose
    ego = {"ID": "ego", "type": "car", "position": [x, y, 0.0], "orientation": [0.0, 0.0, h],
           "velocities": [30 * math.cos(h), 30 * math.sin(h), 0.0], "indicator_left": False,
           "indicator_right": False, "acceleration": 0.0, "current_speed_limit": 120,
           "dimension": [4.8, 1.9, 1.5], **ego_extra}
    return {"t": t, "ego": ego, "automation": {"takeover_request": True, "time_until_odd_boundary": 8.0,
                                               "criticality_level": 2, "takeover_reason": "construction_site",
                                               "ego_automation_state": True},
            "vehicles": vehicles}


def scene(network, ego, others, frames=3, dt=0.1):
    """The same scene in map and in road coordinates: `ego` and each of `others` are
    (id, sumo lane, position on it, expected route lane, expected station); everything moves at
    25-30 m/s along its lane. Returns (map records, road records without the road line)."""
    map_frames, road_frames = [], []
    for k in range(frames):
        def at(lane, pos, speed):
            return lane_point(network, lane, pos + speed * dt * k)
        ex, ey, eh = at(ego[1], ego[2], 30.0)
        vs, rvs = [], []
        for vid, lane, pos, route_lane, station in others:
            x, y, h = at(lane, pos, 25.0)
            vs.append(thing(vid, x, y, h))
            rvs.append(thing(vid, station + 25.0 * dt * k, 0.0, 0.0, lane=route_lane))
        record = map_frame(round(k * dt, 3), (ex, ey, eh), vs)
        map_frames.append(record)
        road = json.loads(json.dumps(record))
        road["ego"].update(position=[ego[4] + 30.0 * dt * k, 0.0, 0.0], orientation=[0.0, 0.0, 0.0],
                           velocities=[30.0, 0.0, 0.0], current_lane=ego[3])
        road["vehicles"] = rvs
        road_frames.append(road)
    return map_frames, road_frames


def project_all(network, records):
    projection = MapProjection.for_drive(network, [(r["ego"]["position"][0], r["ego"]["position"][1],
                                                    r["ego"]["orientation"][2]) for r in records])
    out = []
    for k, r in enumerate(records):
        projected, warnings = projection.project(r, k)
        assert warnings == []
        out.append(projected)
    return projection, out


def assert_same_assessment(projection, projected, road_frames):
    """The projected scene is assessed as the scene in road coordinates: same entities, relations,
    gap members and (to 2 cm) gap sizes, in every frame; the y of the road scene is taken from the
    projection (the road scene has y = 0: y does not enter relations or gaps)."""
    road_line = projection.road_record()
    for p, r in zip(projected, road_frames):
        r["ego"]["position"][1] = p["ego"]["position"][1]
        for pv, rv in zip(p["vehicles"], r["vehicles"]):
            rv["position"][1] = pv["position"][1]
    a = [x.to_dict() for x in assess_records([road_line, *projected], source="map")]
    b = [x.to_dict() for x in assess_records([road_line, *road_frames], source="road")]
    assert len(a) == len(b) == len(road_frames)
    for fa, fb in zip(a, b):
        for key in ("entities", "relations"):
            assert fa["world"][key] == fb["world"][key], key
        ga = [(g["lane"], g["rear"], g["front"]) for g in fa["world"]["gaps"]]
        gb = [(g["lane"], g["rear"], g["front"]) for g in fb["world"]["gaps"]]
        assert ga == gb
        for x, y in zip(fa["world"]["gaps"], fb["world"]["gaps"]):
            assert x["size"] == pytest.approx(y["size"], abs=0.02)
        assert fa["awareness"]["vehicle_status"] == fb["awareness"]["vehicle_status"]
    return a


def check_projection(projected, road_frames):
    for p, r in zip(projected, road_frames):
        assert p["ego"]["current_lane"] == r["ego"]["current_lane"]
        assert p["ego"]["position"][0] == pytest.approx(r["ego"]["position"][0], abs=0.01)
        assert p["ego"]["orientation"][2] == pytest.approx(0.0, abs=1e-3)      # heading along its lane
        assert p["ego"]["velocities"][0] == pytest.approx(30.0, abs=0.01)
        assert p["ego"]["velocities"][1] == pytest.approx(0.0, abs=0.01)
        assert [v["ID"] for v in p["vehicles"]] == [v["ID"] for v in r["vehicles"]]
        for pv, rv in zip(p["vehicles"], r["vehicles"]):
            assert pv["lane"] == rv["lane"], pv["ID"]
            assert pv["position"][0] == pytest.approx(rv["position"][0], abs=0.01), pv["ID"]
            assert pv["velocities"][0] == pytest.approx(25.0, abs=0.05), pv["ID"]


# ---------------------------------------------------------------------------

def test_stations_continue_through_the_merge_junction(merge):
    # road 0 (2 lanes) and the on-ramp road 1 (1 lane) join into road 2 (3 lanes) through junction 1
    junction = (length(merge, ":1_2_0") + length(merge, ":1_2_1")) / 2
    start2 = length(merge, "-0") + junction
    ego = ("ego", "-0_1", 60.0, -1, 60.0)                                  # OpenDRIVE lane -1 of road 0
    others = [
        ("ahead", "-2_2", 15.0, -1, start2 + 15.0),                        # past the junction, same lane
        ("in_junction", ":1_2_1", 10.0, -1,
         length(merge, "-0") + 10.0 * junction / length(merge, ":1_2_1")),
        ("right", "-0_0", 40.0, -2, 40.0),                                 # lane -2 of road 0, behind
        ("right_ahead", "-2_1", 30.0, -2, start2 + 30.0),
        ("ramp", "-1_0", 90.0, -3, start2 - length(merge, ":1_1_0") - length(merge, "-1") + 90.0),
        ("joined", "-2_0", 40.0, -3, start2 + 40.0),                      # the ramp's lane, now lane -3
    ]
    map_frames, road_frames = scene(merge, ego, others)
    projection, projected = project_all(merge, map_frames)
    assert projection.road_record() == {"road": {"lanes": [-1, -2, -3], "lane_ends": []}}
    check_projection(projected, road_frames)
    out = assert_same_assessment(projection, projected, road_frames)
    relations = {r["id"]: r for r in out[0]["world"]["relations"]}
    assert relations["ahead"]["long"] == "ahead" and relations["ahead"]["lane"] == "same"
    assert relations["ahead"]["order"] == 2 and relations["in_junction"]["order"] == 1
    # y: lane -1's centre, half its width right of the reference line, in the junction too
    centre = -merge.net.getLane("-2_2").getWidth() / 2
    for record in projected:
        ys = {v["ID"]: v["position"][1] for v in record["vehicles"]}
        assert ys["ahead"] == pytest.approx(centre, abs=0.05)
        assert ys["in_junction"] == pytest.approx(centre, abs=0.05)
    assert relations["right"]["long"] == "behind" and relations["right"]["lane"] == "right"


def test_the_on_ramp_lanes_are_numbered_from_the_ramp(merge):
    # the ego car on the ramp: its lane is -1; the lanes of road 0 that join left of it are 1 and 2
    ego = ("ego", "-1_0", 50.0, -1, 50.0)
    start2 = length(merge, "-1") + length(merge, ":1_1_0")
    others = [("main", "-2_2", 10.0, 2, start2 + 10.0), ("next", "-2_1", 20.0, 1, start2 + 20.0)]
    map_frames, road_frames = scene(merge, ego, others)
    projection, projected = project_all(merge, map_frames)
    assert projection.road_record()["road"]["lanes"] == [2, 1, -1]
    check_projection(projected, road_frames)
    assert_same_assessment(projection, projected, road_frames)


def route_stations(network, edges):
    """Station of each edge's start along a chain of edges (sumolib only: edge lengths plus the mean
    length of the connecting junction lanes)."""
    starts = {edges[0]: 0.0}
    for a, b in zip(edges, edges[1:]):
        ea, eb = network.net.getEdge(a), network.net.getEdge(b)
        vias = [c.getViaLaneID() for lane in ea.getLanes() for c in lane.getOutgoing()
                if c.getTo() is eb and c.getViaLaneID()]
        gap = sum(network.net.getLane(v).getLength() for v in vias) / len(vias) if vias else 0.0
        starts[b] = starts[a] + ea.getLength() + gap
    return starts


def test_curved_motorway_in_map_and_road_coordinates_agree(split):
    edges = ["-0#0", "-0#1", "-0#2", "-0#3", "-1#0", "-1#1", "-1#2", "-1#3", "-5"]
    st = route_stations(split, edges)
    ego = ("ego", "-0#2_2", 20.0, -2, st["-0#2"] + 20.0)          # OpenDRIVE lane -2 of road 0
    others = [
        ("a", "-0#2_2", 45.0, -2, st["-0#2"] + 45.0),
        ("b", "-1#1_1", 10.0, -2, st["-1#1"] + 10.0),              # road 1: around the arc
        ("c", "-0#2_3", 5.0, -1, st["-0#2"] + 5.0),
        ("d", "-0#3_3", 10.0, -1, st["-0#3"] + 10.0),
        ("e", "-0#1_1", 30.0, -3, st["-0#1"] + 30.0),
        ("f", "-1#2_0", 20.0, -3, st["-1#2"] + 20.0),
        ("g", "-0#2_0", 40.0, -4, st["-0#2"] + 40.0),              # the lane that leaves at the split
    ]
    map_frames, road_frames = scene(split, ego, others)
    projection, projected = project_all(split, map_frames)
    road = projection.road_record()["road"]
    assert road["lanes"] == [-1, -2, -3, -4]
    # the exit lane (-4) stops at the split, where road 0 ends: a lane end
    assert road["lane_ends"] == [{"lane": -4, "x": pytest.approx(st["-0#3"] + length(split, "-0#3"), abs=0.01)}]
    check_projection(projected, road_frames)
    assert_same_assessment(projection, projected, road_frames)


def test_on_a_curve_against_x_vehicles_are_ordered_by_station(split):
    # the left-hand carriageway runs towards -x and curves: what is ahead has the smaller x. It is
    # driven against road 5's reference line: its lanes keep their ids, 1 next to the median (SUMO
    # index 1, the driver's left) and 2 (index 0, the driver's right)
    edges = ["5", "1#3", "1#2", "1#1", "1#0", "0#3"]
    st = route_stations(split, edges)
    ego = ("ego", "5_1", 30.0, 1, 30.0)
    others = [("near", "5_1", 60.0, 1, 60.0), ("far", "1#2_1", 10.0, 1, st["1#2"] + 10.0),
              ("behind", "5_0", 5.0, 2, 5.0)]
    map_frames, road_frames = scene(split, ego, others)
    projection, projected = project_all(split, map_frames)
    xs = {v["ID"]: v["position"][0] for v in map_frames[0]["vehicles"]}
    assert xs["far"] < xs["near"] < map_frames[0]["ego"]["position"][0]     # ahead = smaller x
    check_projection(projected, road_frames)
    out = assert_same_assessment(projection, projected, road_frames)
    relations = {r["id"]: r for r in out[0]["world"]["relations"]}
    assert (relations["near"]["long"], relations["near"]["order"]) == ("ahead", 1)
    assert (relations["far"]["long"], relations["far"]["order"]) == ("ahead", 2)
    assert relations["behind"]["long"] == "behind" and relations["behind"]["lane"] == "right"


def test_a_lane_drop_becomes_a_lane_end(split):
    # on the left-hand carriageway, the lane that the on-ramp (road 8) adds narrows and stops at the
    # end of lane section 1#1; the ego car drives against the reference line: the lanes keep the ids
    # of road 5 (1 the ego car's, next to the median on its left; 2 right of it), and the added lane,
    # left of lane 1 in SUMO's network (the highest index), takes the next id outward on the left: -1
    edges = ["5", "1#3", "1#2", "1#1", "1#0"]
    st = route_stations(split, edges)
    network = split
    ex, ey, eh = lane_point(network, "5_1", 20.0)
    projection = MapProjection.for_drive(network, [(ex, ey, eh)])
    assert projection.route.edges[:5] == edges and projection.route.against_reference_line
    road = projection.road_record()["road"]
    assert road["driving"] == "against_reference_line" and road["lanes"] == [-1, 1, 2]
    dropped = network.lanes[network.lane_index["1#1_2"]]
    assert dropped.index == len(network.edge("1#1").getLanes()) - 1          # the leftmost lane of 1#1
    lane = int(projection.route.chain[network.lane_index["1#1_2"]])
    assert lane == -1
    assert road["lane_ends"] == [{"lane": -1, "x": pytest.approx(st["1#1"] + length(split, "1#1"), abs=0.01)}]
    assert dropped.width < 3.0
    # a vehicle on it is on that lane, before its end
    x, y, h = lane_point(network, "1#1_2", 10.0)
    out, warnings = projection.project(map_frame(0.0, (ex, ey, eh), [thing("v", x, y, h)]), 0)
    assert warnings == [] and out["vehicles"][0]["lane"] == lane
    assert out["vehicles"][0]["position"][0] == pytest.approx(st["1#1"] + 10.0, abs=0.01)


def left_of_ego(record: dict, vehicle: dict) -> float:
    """How far (m) a vehicle of a map record is to the ego car's left, across its heading (map geometry)."""
    (ex, ey, _), (vx, vy, _) = record["ego"]["position"], vehicle["position"]
    h = record["ego"]["orientation"][2]
    return -math.sin(h) * (vx - ex) + math.cos(h) * (vy - ey)


def test_a_drive_against_the_reference_line_keeps_the_positive_lane_ids(tmp_path, split):
    # The ego car starts on lane section 1#2 of the left-hand carriageway of road 1, which it drives
    # against the road's reference line: road 1's lanes there are 1 (next to the median, the
    # driver's left; SUMO index 2), 2 (the middle, index 1) and 3 (the outer, the driver's right;
    # index 0), each 3 m wide. They keep these ids: lane 1 is to the left of lane 2 and lane 3 to its
    # right, and y (to the driver's left, from the reference line at the median) is -1.5, -4.5 and
    # -7.5 at their centres. Lane 1 narrows in section 1#1 and stops at its end: a lane end.
    network = split
    edges = ["5", "1#3", "1#2", "1#1", "1#0"]
    st = route_stations(split, edges)
    ego = ("ego", "1#2_1", 10.0, 2, st["1#2"] + 10.0)
    others = [("left", "1#2_2", 10.0, 1, st["1#2"] + 10.0), ("right", "1#2_0", 10.0, 3, st["1#2"] + 10.0),
              ("ahead", "1#2_1", 25.0, 2, st["1#2"] + 25.0), ("far_left", "1#1_2", 20.0, 1, st["1#1"] + 20.0)]
    map_frames, road_frames = scene(network, ego, others)
    projection, projected = project_all(network, map_frames)
    assert projection.route.edges[:5] == edges
    road = projection.road_record()["road"]
    assert road["driving"] == "against_reference_line"
    assert road["lanes"] == [1, 2, 3]                                            # from the driver's left
    assert road["lane_ends"] == [{"lane": 1, "x": pytest.approx(st["1#1"] + length(split, "1#1"), abs=0.01)}]
    assert network.lanes[network.lane_index["1#1_2"]].width < 3.0                # lane 1 narrows there
    check_projection(projected, road_frames)
    out = assert_same_assessment(projection, projected, road_frames)

    # y: to the driver's left, from the reference line; the map's lateral offsets agree
    p = projected[0]
    ys = {v["ID"]: v["position"][1] for v in p["vehicles"]}
    assert p["ego"]["position"][1] == pytest.approx(-4.5, abs=0.05)
    assert ys["left"] == pytest.approx(-1.5, abs=0.05) and ys["right"] == pytest.approx(-7.5, abs=0.05)
    raw = {v["ID"]: v for v in map_frames[0]["vehicles"]}
    for vid in ("left", "right"):
        assert ys[vid] - p["ego"]["position"][1] == pytest.approx(left_of_ego(map_frames[0], raw[vid]), abs=0.05)
    assert left_of_ego(map_frames[0], raw["left"]) > 2.5 and left_of_ego(map_frames[0], raw["right"]) < -2.5

    # the KB orders the lanes as the driver sees them
    for frame in out:
        relations = {r["id"]: r["lane"] for r in frame["world"]["relations"]}
        assert relations == {"left": "left", "right": "right", "ahead": "same", "far_left": "left"}

    # the same through a recording (situ.sources.read_records, as `situ run` reads it)
    path = write_recording(tmp_path, map_frames)
    records = list(read_records(path))
    assert records[0]["road"]["driving"] == "against_reference_line"
    assert records[1]["ego"]["current_lane"] == 2
    assert {v["ID"]: v["lane"] for v in records[1]["vehicles"]} == {"left": 1, "right": 3, "ahead": 2, "far_left": 1}
    assessed = [a.to_dict() for a in assess_records(records, source="drive")]
    assert [{r["id"]: r["lane"] for r in a["world"]["relations"]} for a in assessed] == \
        [{r["id"]: r["lane"] for r in a["world"]["relations"]} for a in out]


def test_what_is_left_out_is_reported(merge):
    ego = lane_point(merge, "-0_1", 30.0)
    x, y, h = lane_point(merge, "0_0", 50.0)                          # the opposite carriageway
    ox, oy, oh = lane_point(merge, "-0_0", 20.0)
    record = map_frame(0.0, ego, [thing("far", 5000.0, 5000.0, 0.0), thing("opp", x, y, h),
                                  thing("wrong_lane", ox, oy, oh, lane=-1), thing("ok", ox + 20, oy, oh, lane=-2)])
    projection = MapProjection.for_drive(merge, [(ego[0], ego[1], ego[2])])
    out, warnings = projection.project(record, 7)
    assert [v["ID"] for v in out["vehicles"]] == ["wrong_lane", "ok"]
    kinds = {(w.id, w.kind) for w in warnings}
    assert kinds == {("far", "off_map"), ("opp", "opposite_carriageway"), ("wrong_lane", "lane_disagrees")}
    assert all(str(w).startswith("frame 7: ") for w in warnings)
    assert out["vehicles"][0]["lane"] == -2                            # the map's lane is used


def write_recording(tmp_path, records, map_file=SPLIT):
    (tmp_path / "maps").mkdir()
    shutil.copy(map_file, tmp_path / "maps" / map_file.name)
    path = tmp_path / "drive.jsonl"
    with open(path, "w") as out:
        out.write(json.dumps({"road": {"map": f"maps/{map_file.name}"}}) + "\n")
        for r in records:
            out.write(json.dumps(r) + "\n")
    return path


def test_situ_run_assesses_a_recording_in_map_coordinates(tmp_path, split):
    ego = ("ego", "-0#2_2", 10.0, -2, 0.0)
    others = [("a", "-0#2_2", 40.0, -2, 0.0), ("b", "-0#2_1", 30.0, -3, 0.0)]
    map_frames, _ = scene(split, ego, others, frames=4)
    map_frames[2]["vehicles"].append(thing("lost", 9000.0, 9000.0, 0.0))
    path = write_recording(tmp_path, map_frames)
    records = MapRecords(path, on_warning=lambda w: None)
    listed = list(records)
    assert listed[0]["road"]["lanes"] == [-1, -2, -3, -4]
    assert [w.id for w in records.warnings] == ["lost"] and records.warnings[0].frame == 2
    assert list(read_records(path))[1]["vehicles"][0]["lane"] == -2
    run = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path)], capture_output=True, text=True,
                         cwd=ROOT, timeout=300)
    assert run.returncode == 0, run.stderr
    lines = [json.loads(x) for x in run.stdout.splitlines()]
    assert [x["frame"] for x in lines] == [0, 1, 2, 3]
    assert sorted(lines[0]["world"]["entities"]) == ["a", "b"]
    assert "frame 2: vehicle lost" in run.stderr and "off the map" in run.stderr


def test_an_ego_car_off_its_route_is_a_bad_frame(tmp_path, merge):
    good = map_frame(0.0, lane_point(merge, "-0_1", 30.0), [])
    bad = map_frame(0.1, (4000.0, 4000.0, 0.0), [])
    path = write_recording(tmp_path, [good, bad, map_frame(0.2, lane_point(merge, "-0_1", 33.0), [])], MERGE)
    run = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path), "--skip-bad"], capture_output=True,
                         text=True, cwd=ROOT, timeout=300)
    assert run.returncode == 0, run.stderr
    assert [json.loads(x)["frame"] for x in run.stdout.splitlines()] == [0, 2]
    assert "frame 1" in run.stderr


def test_the_projection_benchmark_runs():
    result = bench_projection(vehicles=20, frames=5, repeats=1)
    assert result["median_s"] > 0 and result["vehicles"] == 20


def test_situ_simulate_on_a_map_in_sumo_records_map_coordinates_that_situ_run_assesses(tmp_path):
    pytest.importorskip("libsumo")
    record, live = tmp_path / "sim.jsonl", tmp_path / "live.jsonl"
    sim = subprocess.run([sys.executable, "-m", "situ.cli", "simulate", "--map", str(MERGE), "--duration", "6",
                          "--rate", "5", "--record", str(record), "--out", str(live), "--quiet"],
                         capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert sim.returncode == 0, sim.stderr
    lines = [json.loads(x) for x in record.read_text().splitlines()]
    assert lines[0] == {"road": {"map": str(Path(os.path.relpath(MERGE, tmp_path)))}}
    assert len(lines) == 31 and lines[1]["ego"]["position"][1] != 0.0       # map coordinates
    replay = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(record)], capture_output=True,
                            text=True, cwd=ROOT, timeout=600)
    assert replay.returncode == 0, replay.stderr
    ran = [json.loads(x) for x in replay.stdout.splitlines()]
    assessed = [json.loads(x) for x in live.read_text().splitlines()]
    assert len(ran) == len(assessed) == 30
    assert [x["world"]["relations"] for x in ran] == [x["world"]["relations"] for x in assessed]
    assert any(x["world"]["entities"] for x in ran)


def test_the_report_draws_the_real_road_shape(tmp_path, split):
    """situ report --input on a map recording adds, beside each bird's-eye view (road coordinates),
    the map's lanes with the sensed positions in map coordinates."""
    from situ import report

    ego = ("ego", "-0#2_2", 10.0, -2, 0.0)
    others = [("a", "-0#2_2", 40.0, -2, 0.0), ("b", "-0#2_1", 30.0, -3, 0.0)]
    map_frames, _ = scene(split, ego, others, frames=4)
    path = write_recording(tmp_path, map_frames)
    on_map = report.map_of_recording(path)
    assert on_map is not None and len(on_map["frames"]) == 4 and len(on_map["outline"]) > 10
    assessed = tmp_path / "assessed.jsonl"
    run = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path), "--out", str(assessed)],
                         capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert run.returncode == 0, run.stderr
    html = tmp_path / "report.html"
    done = subprocess.run([sys.executable, "-m", "situ.cli", "report", str(assessed), "--input", str(path),
                           "--out", str(html)], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert done.returncode == 0, done.stderr
    assert html.read_text(encoding="utf-8").count("The real road shape") >= 1
    fig = report.map_figure(on_map["outline"], map_frames[0], json.loads(assessed.read_text().splitlines()[0]), "t")
    ax = fig.axes[0]
    assert len(ax.lines) == len(on_map["outline"]) and len(ax.patches) == 3   # the lanes; a, b and the ego
    # a recording in road coordinates has no map view
    assert report.map_of_recording(ROOT / "fixtures" / "handmade_takeover.jsonl") is None


def test_situ_simulate_on_a_map_says_why_it_stops_and_does_not_warn_about_its_own_traffic(tmp_path):
    """highway_merge's main route is shorter than 30 s of driving: the run ends when the ego car
    reaches its end, and says so. Its own vehicles' lanes are the map's (SUMO's lane is the lane of a
    vehicle's front, the record's position its centre): no `lane ... given` warning."""
    pytest.importorskip("libsumo")
    record = tmp_path / "sim.jsonl"
    sim = subprocess.run([sys.executable, "-m", "situ.cli", "simulate", "--map", str(MERGE), "--duration", "30",
                          "--rate", "5", "--record", str(record), "--no-assess"],
                         capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert sim.returncode == 0, sim.stderr
    frames = [json.loads(x) for x in record.read_text().splitlines()][1:]
    last = frames[-1]["t"]
    assert last < 30 - 1
    [stop] = [line for line in sim.stderr.splitlines() if line.startswith("situ simulate: stopped at ")]
    m = re.fullmatch(r"situ simulate: stopped at ([\d.]+) s of 30 s: the ego car reached the end of the map's main route",
                     stop)
    assert m and last - 0.05 <= float(m.group(1)) < last + 1 / 5      # after the last recorded frame (5 Hz)
    assert [line for line in sim.stderr.splitlines() if "given" in line] == []
    assert all("lane" not in v for f in frames for v in f["vehicles"]) and "current_lane" not in frames[0]["ego"]
