"""The road line's `driving` (docs/FORMATS.md): a carriageway driven against the OpenDRIVE reference
line keeps its positive lane ids, and left and right across them are mirrored, in the KB
(`against_reference_line`, kb/domain/lanes.lp) and in the pictures (scene_view, the Foxglove scene).

The scene: a three-lane carriageway with the reference line at the median on the driver's left.
Driven against the reference line its lanes are 1 (next to the median, the fast lane), 2 and 3
(the slow lane on the right), 3 m wide, their centres at y = -1.5, -4.5, -7.5 (y to the driver's
left). The ego car is on lane 2; "fast" on lane 1 is to its left, "slow" on lane 3 to its right.
"""

from __future__ import annotations

import pytest

from situ import assess_records
from situ.facts import Symbols, frame_symbols, to_factbase
from situ.frame import FrameError, parse_frame, parse_road
from situ import scene_view as sv

AGAINST = {"road": {"lanes": [1, 2, 3], "lane_ends": [{"lane": 3, "x": 400.0}], "driving": "against_reference_line"}}


def car(vid, lane, x, y, speed=25.0):
    return {"ID": vid, "type": "car", "position": [x, y, 0.0], "orientation": [0.0, 0.0, 0.0],
            "velocities": [speed, 0.0, 0.0], "acceleration": [0.0, 0.0, 0.0], "dimension": [4.5, 1.8, 1.5],
            "lane": lane}


def frame(t, ego_lane=2, ego_y=-4.5, vehicles=None, **ego):
    return {"t": t, "ego": {"ID": "ego", "type": "car", "position": [100.0 + 25.0 * t, ego_y, 0.0],
                            "orientation": [0.0, 0.0, 0.0], "velocities": [25.0, 0.0, 0.0],
                            "indicator_left": False, "indicator_right": False, "acceleration": 0.0,
                            "current_speed_limit": 120, "current_lane": ego_lane, **ego},
            "automation": {"takeover_request": False, "time_until_odd_boundary": 0.0, "criticality_level": 0,
                           "takeover_reason": "", "ego_automation_state": True},
            "vehicles": vehicles if vehicles is not None else
            [car("fast", 1, 130.0 + 25.0 * t, -1.5), car("slow", 3, 80.0 + 25.0 * t, -7.5)]}


def test_the_road_line_says_how_the_ego_car_drives():
    assert parse_road(AGAINST).against_reference_line is True
    along = {"road": {"lanes": [-1, -2], "driving": "along_reference_line"}}
    assert parse_road(along).against_reference_line is False
    assert parse_road({"road": {"lanes": [-1, -2]}}).against_reference_line is False      # the default


@pytest.mark.parametrize("value", ["against", "Against_reference_line", "", True, 1, -1, None, ["against_reference_line"]])
def test_a_bad_driving_value_names_the_field(value):
    with pytest.raises(FrameError) as err:
        parse_road({"road": {"lanes": [1, 2], "driving": value}}, source="drive.jsonl")
    assert err.value.field == "road.driving" and err.value.frame is None
    assert "along_reference_line" in err.value.problem and "against_reference_line" in err.value.problem


def facts_of(road_record) -> set[str]:
    road = parse_road(road_record)
    return {str(s) for s in frame_symbols(parse_frame(frame(0.0), road=road), road, 0, None, [], {}, [], Symbols())}


def test_the_kb_gets_against_reference_line_only_when_the_road_line_says_so():
    facts = facts_of(AGAINST)
    assert "against_reference_line" in facts and {"lane(1)", "lane(2)", "lane(3)", "lane_end(3,40000)"} <= facts
    along = dict(AGAINST["road"])
    del along["driving"]
    assert not any(f.startswith("against_reference_line") for f in facts_of({"road": along}))
    # the typed schema knows it
    road = parse_road(AGAINST)
    symbols = frame_symbols(parse_frame(frame(0.0), road=road), road, 0, None, [], {}, [], Symbols())
    assert "against_reference_line" in {type(f).meta.name for f in to_factbase(symbols)}


def relations(records) -> list[dict[str, str]]:
    return [{r["id"]: r["lane"] for r in a.to_dict()["world"]["relations"]} for a in assess_records(records)]


def test_against_the_reference_line_the_lane_with_the_smaller_id_is_on_the_left():
    stream = [AGAINST, frame(0.0), frame(0.1)]
    assert relations(stream) == [{"fast": "left", "slow": "right"}] * 2
    # the same lanes without `driving` are ordered along the reference line: 2 is left of 1
    along = {"road": {k: v for k, v in AGAINST["road"].items() if k != "driving"}}
    assert relations([along, frame(0.0), frame(0.1)]) == [{"fast": "right", "slow": "left"}] * 2


def test_against_the_reference_line_lane_minus_1_is_left_of_lane_1():
    # across the reference line: the ego car on lane 1 (y -1.5), a vehicle on lane -1 (y +1.5) is on
    # its left, one on lane 2 (y -4.5) on its right
    road = {"road": {"lanes": [-1, 1, 2], "driving": "against_reference_line"}}
    vehicles = [car("across", -1, 120.0, 1.5), car("right", 2, 90.0, -4.5)]
    out = relations([road, frame(0.0, ego_lane=1, ego_y=-1.5, vehicles=vehicles)])
    assert out == [{"across": "left", "right": "right"}]


def test_lane_centres_are_filled_in_on_the_driver_s_side():
    def seen(*lanes_ys):
        return [{"world": {"positions": [{"id": f"v{lane}", "lane": lane, "y": y} for lane, y in lanes_ys]}}]
    # lanes 1 and 3 seen, lane 2 between them; against the reference line lane 2 is right of lane 1
    assert sv.lane_centres(seen((1, -1.75), (3, -8.75)), against=True) == {1: -1.75, 2: -5.25, 3: -8.75}
    assert sv.lane_centres(seen((1, -1.75), (4, -12.25)), against=True)[2] == pytest.approx(-5.25)
    # along it (the default) -2 is right of -1 as before
    assert sv.lane_centres(seen((-1, -1.75), (-3, -8.75))) == {-3: -8.75, -2: -5.25, -1: -1.75}
    assert sv.against_reference_line([AGAINST, frame(0.0)]) is True
    assert sv.against_reference_line([{"road": {"lanes": [-1]}}]) is False
    assert sv.against_reference_line(None) is False


def test_the_foxglove_scene_places_lanes_without_vehicles_on_the_driver_s_side():
    pytest.importorskip("foxglove")
    from foxglove import Context

    from situ.sinks.foxglove_scene import FoxgloveScene

    scene = FoxgloveScene(Context())
    scene.set_road(AGAINST)
    w = sv.LANE_WIDTH
    assert scene._lane_centres() == {1: pytest.approx(-0.5 * w), 2: pytest.approx(-1.5 * w), 3: pytest.approx(-2.5 * w)}
    scene.set_road({"road": {"lanes": [-1, -2, 1]}})
    assert scene._lane_centres() == {-2: pytest.approx(-1.5 * w), -1: pytest.approx(-0.5 * w), 1: pytest.approx(0.5 * w)}


def test_a_road_driven_against_the_reference_line_is_not_sent_as_a_ros_message_without_it():
    pytest.importorskip("rosbags")
    from situ import rosmsg

    flavour = rosmsg.RosbagsFlavour(rosmsg.typestore(1))
    with pytest.raises(rosmsg.MessageError) as err:
        rosmsg.record_to_road(AGAINST, flavour)
    assert err.value.field == "road.driving"
    along = {"road": {"lanes": [-1, -2], "lane_ends": [], "driving": "along_reference_line"}}
    assert list(rosmsg.record_to_road(along, flavour).lanes) == [-1, -2]
