"""Bad input gets a clear error naming the source, the frame and the field; nothing computed is lost."""

import copy
import json
import math
import subprocess
import sys

import pytest

from situ import Assessor, FrameError, assess_records
from situ.frame import parse_frame, parse_road


@pytest.fixture
def frame(handmade_records):
    return copy.deepcopy(handmade_records[1])


def error(record, **kw):
    with pytest.raises(FrameError) as info:
        parse_frame(record, source="test.jsonl", index=7, **kw)
    return info.value


def test_missing_field(frame):
    del frame["ego"]["current_lane"]
    err = error(frame)
    assert (err.source, err.frame, err.field) == ("test.jsonl", 7, "ego.current_lane")
    assert "test.jsonl: frame 7: field 'ego.current_lane': missing" == str(err)


@pytest.mark.parametrize("mutate, field", [
    (lambda f: f.update(extra=1), "extra"),
    (lambda f: f["vehicles"][0].update(speed=3), "vehicles[0].speed"),
    (lambda f: f["vehicles"][2]["position"].__setitem__(0, "12"), "vehicles[2].position[0]"),
    (lambda f: f["vehicles"][0]["position"].__setitem__(1, math.nan), "vehicles[0].position[1]"),
    (lambda f: f["ego"]["velocities"].__setitem__(0, math.inf), "ego.velocities[0]"),
    (lambda f: f["vehicles"][1]["dimension"].__setitem__(0, -4.5), "vehicles[1].dimension[0]"),
    (lambda f: f["vehicles"][1].update(lane=0), "vehicles[1].lane"),
    (lambda f: f["vehicles"][1].update(fixation_probability=1.2), "vehicles[1].fixation_probability"),
    (lambda f: f["vehicles"][1].update(ID=f["vehicles"][0]["ID"]), "vehicles[1].ID"),
    (lambda f: f["vehicles"][1].update(ID="ego"), "vehicles[1].ID"),
    (lambda f: f["automation"].update(ego_automation_state="yes"), "automation.ego_automation_state"),
    (lambda f: f.update(vehicles={}), "vehicles"),
    (lambda f: f["vehicles"][0].update(ID="v\x00"), "vehicles[0].ID"),
    (lambda f: f["automation"].update(takeover_reason="x\x00y"), "automation.takeover_reason"),
])
def test_bad_fields(frame, mutate, field):
    mutate(frame)
    assert error(frame).field == field


def test_unknown_lane_and_time_order(frame, handmade_records):
    road = parse_road(handmade_records[0])
    frame["vehicles"][0]["lane"] = -7
    assert "unknown lane -7" in str(error(frame, road=road))
    frame["vehicles"][0]["lane"] = -1
    assert error(frame, road=road, previous_t=frame["t"]).field == "t"


def test_run_stops_at_the_first_bad_frame_with_earlier_results_written(tmp_path, handmade_records):
    records = copy.deepcopy(handmade_records[:8])
    records[5]["vehicles"][3]["fixation_probability"] = -0.1     # frame 4
    path = tmp_path / "bad.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    out = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path)], capture_output=True, text=True)
    assert out.returncode == 1
    assert [json.loads(line)["frame"] for line in out.stdout.splitlines()] == [0, 1, 2, 3]
    assert "frame 4: field 'vehicles[3].fixation_probability'" in out.stderr
    skipped = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path), "--skip-bad"],
                             capture_output=True, text=True)
    assert skipped.returncode == 0
    assert [json.loads(line)["frame"] for line in skipped.stdout.splitlines()] == [0, 1, 2, 3, 5, 6]
    assert "1 bad frames skipped" in skipped.stderr


def test_invalid_json_line_names_the_line(tmp_path, handmade_records):
    path = tmp_path / "broken.jsonl"
    path.write_text(json.dumps(handmade_records[0]) + "\n" + json.dumps(handmade_records[1]) + "\n{not json\n")
    with pytest.raises(FrameError) as info:
        list(assess_records(__import__("situ.sources", fromlist=["x"]).read_records(path), source=str(path)))
    assert ":3" in info.value.source


def test_road_line_after_frames_is_an_error(handmade_records):
    assessor = Assessor()
    assessor.feed(handmade_records[1])
    with pytest.raises(FrameError):
        assessor.feed(handmade_records[0])
