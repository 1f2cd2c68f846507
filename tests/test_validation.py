"""Bad input gets a clear error naming the source, the frame and the field; nothing computed is lost."""

import copy
import json
import math
import subprocess
import sys

import pytest

from situ import Assessor, Config, FrameError, assess_records
from situ.frame import LIMITS, parse_frame, parse_road
from situ.sources import read_records, unreadable_as_records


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


@pytest.mark.slow   # a subprocess or many assessments: make test, not make check
def test_keys_the_format_does_not_name_are_ignored_and_reported(frame, handmade_records):
    """docs/FORMATS.md: more keys may be added. An unknown key changes nothing and is reported, with the
    field it may be a misspelling of; an Assessor reports each field once, not every frame."""
    plain = parse_frame(copy.deepcopy(frame), source="test.jsonl", index=7, on_unknown=None)
    frame["extra"] = 1
    frame["vehicles"][0]["speed"] = 3
    frame["vehicles"][1]["fixation_probabilty"] = 0.9     # misspelt
    frame["ego"]["dimensions"] = [4.8, 1.9, 1.5]
    seen = []
    assert parse_frame(frame, source="test.jsonl", index=7, on_unknown=seen.append) == plain
    assert sorted((u.frame, u.field, u.close) for u in seen) == [
        (7, "ego.dimensions", "dimension"), (7, "extra", None), (7, "vehicles[0].speed", None),
        (7, "vehicles[1].fixation_probabilty", "fixation_probability")]
    assert str(next(u for u in seen if u.field == "vehicles[1].fixation_probabilty")) == (
        "test.jsonl: frame 7: field 'vehicles[1].fixation_probabilty' is not part of the input format: "
        "ignored (did you mean 'fixation_probability'?)")

    records = copy.deepcopy(handmade_records)
    records[0]["road"]["surface"] = "wet"
    for r in records[1:4]:
        r["vehicles"][0]["colour"] = "red"
        r["vehicles"][1]["colour"] = "blue"
    reported = []
    extended = Assessor(source="test.jsonl", on_unknown=reported.append)
    got = [a for a in map(extended.feed, records) if a is not None]
    want = [a for a in map(Assessor(source="test.jsonl").feed, handmade_records) if a is not None]
    assert [a.to_json() for a in got] == [a.to_json() for a in want]
    assert [(u.frame, u.field) for u in reported] == [(None, "road.surface"), (0, "vehicles[0].colour")]


@pytest.mark.slow   # a subprocess or many assessments: make test, not make check
def test_run_reports_an_unknown_key_once_and_assesses_every_frame(tmp_path, handmade_records):
    records = copy.deepcopy(handmade_records[:6])
    for r in records[1:]:
        r["vehicles"][0]["colour"] = "red"
    path = tmp_path / "extended.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    run = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path), "--recycle-every", "2"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert len(run.stdout.splitlines()) == 5
    assert run.stderr.count("is not part of the input format") == 1   # across the recycled children too
    assert "frame 0: field 'vehicles[0].colour'" in run.stderr


def test_unknown_lane_and_time_order(frame, handmade_records):
    road = parse_road(handmade_records[0])
    frame["vehicles"][0]["lane"] = -7
    assert "unknown lane -7" in str(error(frame, road=road))
    frame["vehicles"][0]["lane"] = -1
    assert error(frame, road=road, previous_t=frame["t"]).field == "t"


@pytest.mark.slow   # a subprocess or many assessments: make test, not make check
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
    assert "6 frames assessed, 1 bad frame skipped" in skipped.stderr   # grammatical: 1 frame, 2 frames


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


# --- skipping goes on after a line that is not JSON (issue 19) -----------------------------------

def broken_at_line_51(tmp_path, handmade_records):
    """The road line and 60 frames; line 51 (frame 49) is not JSON."""
    lines = [json.dumps(r) for r in handmade_records[:61]]
    lines[50] = '{"t": 4.9, "ego": {not json'
    path = tmp_path / "broken.jsonl"
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.mark.slow   # a subprocess or many assessments: make test, not make check
@pytest.mark.parametrize("recycle", ["1000", "0"])   # in a child process (the default) and in-process
def test_skip_bad_goes_on_after_an_unreadable_line(tmp_path, handmade_records, recycle):
    path = broken_at_line_51(tmp_path, handmade_records)
    out = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path), "--skip-bad",
                          "--recycle-every", recycle], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    frames = [json.loads(line)["frame"] for line in out.stdout.splitlines()]
    assert frames == list(range(49)) + list(range(50, 60))   # nothing after the bad line is lost
    assert f"{path}:51: frame 49: not valid JSON" in out.stderr
    assert "situ: 59 frames assessed, 1 bad frame skipped" in out.stderr
    stopped = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path), "--recycle-every", recycle],
                             capture_output=True, text=True)
    assert stopped.returncode == 1
    assert len(stopped.stdout.splitlines()) == 49
    assert "stopped after 49 assessed frames" in stopped.stderr


# JSON that Python's reader does not take (or that breaks what follows it) is a bad line like any
# other (issue 25): a value nested 10,000 deep (RecursionError in json.loads), 500 deep in a key the
# format does not name (read, but pickling it to the assessor's child process overflows), an
# integer of 100,000 digits (more than sys.get_int_max_str_digits(), 4300: ValueError).
UNREADABLE_LINES = {
    "nested_10000_deep": ('{"t": ' + "[" * 10_000 + "]" * 10_000 + "}", "nested more than 64 levels deep"),
    "nested_500_deep_in_an_unknown_key": (None, "nested more than 64 levels deep"),
    "a_100000_digit_number": ('{"t": ' + "1" * 100_000 + "}", "a number of more than 4300 digits"),
}


@pytest.mark.parametrize("kind", sorted(UNREADABLE_LINES))
def test_json_python_cannot_read_is_a_bad_line(tmp_path, handmade_records, kind):
    line, problem = UNREADABLE_LINES[kind]
    lines = [json.dumps(r) for r in handmade_records[:61]]
    if line is None:
        line = lines[50][:-1] + ', "extra": ' + "[" * 500 + "]" * 500 + "}"
    lines[50] = line
    path = tmp_path / "deep.jsonl"
    path.write_text("\n".join(lines) + "\n")
    out = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path), "--skip-bad"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0 and "Traceback" not in out.stderr, out.stderr
    assert [json.loads(x)["frame"] for x in out.stdout.splitlines()] == list(range(49)) + list(range(50, 60))
    assert f"situ: skipped bad frame: {path}:51: frame 49: not readable JSON ({problem}" in out.stderr, out.stderr
    stopped = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path)],
                             capture_output=True, text=True, timeout=300)
    assert stopped.returncode == 1 and "Traceback" not in stopped.stderr, stopped.stderr
    assert len(stopped.stdout.splitlines()) == 49                 # the frames before it are written
    assert f"situ: bad input: {path}:51: frame 49: not readable JSON ({problem}" in stopped.stderr


@pytest.mark.parametrize("kind", sorted(UNREADABLE_LINES))
def test_every_reader_of_json_lines_names_the_unreadable_line(tmp_path, handmade_records, kind):
    """The readers of assessments (situ report) and of a recording's map name the line too."""
    from situ.report import read_assessments
    from situ.sources.maps import map_of

    line, problem = UNREADABLE_LINES[kind]
    if line is None:
        line = '{"frame": 0, "extra": ' + "[" * 500 + "]" * 500 + "}"
    path = tmp_path / "assessed.jsonl"
    path.write_text('{"frame": 0, "t": 0.0}\n' + line + "\n")
    with pytest.raises(ValueError, match=rf"assessed.jsonl:2: not an assessment: not readable JSON \({problem}"):
        read_assessments(path)
    first = tmp_path / "first.jsonl"
    first.write_text(line + "\n")
    assert map_of(first) is None
    r = subprocess.run([sys.executable, "-m", "situ.cli", "report", str(path), "--out", str(tmp_path / "r.html")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert "assessed.jsonl:2: not an assessment: not readable JSON" in r.stderr, r.stderr


# --- a limit on the vehicles of a frame (issue 25) -----------------------------------------------

def test_a_frame_with_more_vehicles_than_the_limit_is_a_bad_frame(tmp_path, handmade_records):
    """docs/FORMATS.md: at most 1000 vehicles per frame by default (situ.config.MAX_VEHICLES);
    beyond it the frame is bad, named by frame and field, before any vehicle is looked at."""
    from situ.config import MAX_VEHICLES

    assert MAX_VEHICLES == 1000
    records = copy.deepcopy(handmade_records[:9])
    crowd = records[6]                                     # frame 5
    template = crowd["vehicles"][0]
    crowd["vehicles"] = [dict(template, ID=f"x{k}") for k in range(MAX_VEHICLES + 1)]
    path = tmp_path / "crowd.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    out = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path), "--skip-bad"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert [json.loads(x)["frame"] for x in out.stdout.splitlines()] == [0, 1, 2, 3, 4, 6, 7]
    assert (f"{path}: frame 5: field 'vehicles': 1001 vehicles, more than the limit of 1000 per frame"
            in out.stderr), out.stderr
    # the limit is configurable: --max-vehicles, Config(max_vehicles=...)
    raised = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path), "--max-vehicles", "1001"],
                            capture_output=True, text=True, timeout=600)
    assert raised.returncode == 0 and len(raised.stdout.splitlines()) == 8, raised.stderr
    frame = handmade_records[1]
    n = len(frame["vehicles"])
    with pytest.raises(FrameError, match=f"{n} vehicles, more than the limit of {n - 1}") as info:
        Assessor(config=Config(max_vehicles=n - 1)).feed(frame)
    assert (info.value.frame, info.value.field) == (0, "vehicles")
    assert Assessor(config=Config(max_vehicles=n)).feed(frame).frame == 0
    with pytest.raises(ValueError, match="max_vehicles"):
        Config(max_vehicles=-1)




@pytest.mark.slow   # a subprocess or many assessments: make test, not make check
def test_the_reader_goes_on_after_an_unreadable_line(tmp_path, handmade_records):
    path = broken_at_line_51(tmp_path, handmade_records)
    skipped = []
    out = list(assess_records(read_records(path), source=str(path), skip_bad=True, on_skip=skipped.append))
    assert len(out) == 59
    assert [(e.source, e.frame) for e in skipped] == [(f"{path}:51", 49)]
    # with the unreadable line standing in for its frame, the frames after it keep their numbers
    numbered = list(assess_records(unreadable_as_records(read_records(path)), skip_bad=True, on_skip=skipped.append))
    assert [a.frame for a in numbered] == list(range(49)) + list(range(50, 60))


def test_a_line_that_is_not_utf8_is_one_bad_line(tmp_path, handmade_records):
    path = tmp_path / "latin1.jsonl"
    lines = [json.dumps(r).encode() for r in handmade_records[:6]]
    lines[3] = lines[3].replace(b'"v1"', b'"v\xe91"')
    path.write_bytes(b"\n".join(lines) + b"\n")
    skipped = []
    out = list(assess_records(unreadable_as_records(read_records(path)), skip_bad=True, on_skip=skipped.append))
    assert [a.frame for a in out] == [0, 1, 3, 4]
    assert "not UTF-8" in str(skipped[0]) and skipped[0].source.endswith(":4")


# --- numbers the KB's 32-bit arithmetic cannot hold are bad frames (issue 19) --------------------

@pytest.mark.parametrize("mutate, field, problem", [
    (lambda f: f["vehicles"][3]["velocities"].__setitem__(0, 1e30), "vehicles[3].velocities[0]",
     "1e+30 is outside the supported range [-150, 150] m/s"),
    (lambda f: f["ego"]["position"].__setitem__(0, 1e12), "ego.position[0]",
     "1000000000000 is outside the supported range [-1000000, 1000000] m"),
    (lambda f: f["vehicles"][0]["position"].__setitem__(1, -1_000_000.5), "vehicles[0].position[1]",
     "-1000000.5 is outside the supported range [-1000000, 1000000] m"),
    (lambda f: f["vehicles"][2]["position"].__setitem__(2, 10 ** 400), "vehicles[2].position[2]",
     "is outside the supported range [-1000000, 1000000] m"),
    (lambda f: f["ego"]["velocities"].__setitem__(1, -150.01), "ego.velocities[1]",
     "-150.01 is outside the supported range [-150, 150] m/s"),
    (lambda f: f["ego"].__setitem__("acceleration", 1e5), "ego.acceleration",
     "100000 is outside the supported range [-100, 100] m/s^2"),
    (lambda f: f["vehicles"][1]["acceleration"].__setitem__(0, -101), "vehicles[1].acceleration[0]",
     "-101 is outside the supported range [-100, 100] m/s^2"),
    (lambda f: f["vehicles"][1]["dimension"].__setitem__(2, 0), "vehicles[1].dimension[2]",
     "0 is outside the supported range [0.1, 100] m"),
    (lambda f: f["ego"]["dimension"].__setitem__(0, 250.0), "ego.dimension[0]",
     "250 is outside the supported range [0.1, 100] m"),
    (lambda f: f.__setitem__("t", -0.5), "t", "-0.5 is outside the supported range [0, 1000000] s"),
    (lambda f: f.__setitem__("t", 3e6), "t", "3000000 is outside the supported range [0, 1000000] s"),
    (lambda f: f["automation"].__setitem__("time_until_odd_boundary", -2e6), "automation.time_until_odd_boundary",
     "-2000000 is outside the supported range [-1000000, 1000000] s"),
    (lambda f: f["vehicles"][0].__setitem__("fixation_time", 5e6), "vehicles[0].fixation_time",
     "5000000 is outside the supported range [0, 1000000] ms"),
    (lambda f: f["ego"].__setitem__("current_speed_limit", 1e4), "ego.current_speed_limit",
     "10000 is outside the supported range [0, 1000] km/h"),
    (lambda f: f["automation"].__setitem__("criticality_level", 2 ** 40), "automation.criticality_level",
     "1099511627776 is outside the supported range [0, 100]"),
    (lambda f: f["vehicles"][0].__setitem__("lane", 1000), "vehicles[0].lane",
     "1000 is outside the supported range [-100, 100]"),
    (lambda f: f["ego"].__setitem__("current_lane", -101), "ego.current_lane",
     "-101 is outside the supported range [-100, 100]"),
    (lambda f: f.__setitem__("gaze", {"origin": [0.0, 0.0, 2e9], "direction": [1.0, 0.0, 0.0]}), "gaze.origin[2]",
     "2000000000 is outside the supported range [-1000000, 1000000] m"),
])
def test_numbers_outside_the_supported_range(frame, mutate, field, problem):
    mutate(frame)
    err = error(frame)
    assert err.field == field
    assert problem in str(err)
    assert str(err).startswith(f"test.jsonl: frame 7: field '{field}': ")


@pytest.mark.parametrize("road, field", [
    ({"road": {"lanes": [-1, -2, -3], "lane_ends": [{"lane": -3, "x": 1e7}]}}, "road.lane_ends[0].x"),
    ({"road": {"lanes": [-1, 500]}}, "road.lanes[1]"),
])
def test_road_numbers_outside_the_supported_range(road, field):
    with pytest.raises(FrameError) as info:
        parse_road(road, source="test.jsonl")
    assert info.value.field == field and "outside the supported range" in str(info.value)


def at_the_limits(record: dict, sign: float) -> dict:
    """Every number of a frame at the edge of its supported range."""
    r = copy.deepcopy(record)
    big = LIMITS["position"].high * sign
    r["t"] = LIMITS["t"].high if sign > 0 else LIMITS["t"].low
    e = r["ego"]
    e.update(position=[big, big, big], velocities=[150.0 * sign] * 3, acceleration=100.0 * sign,
             dimension=[100.0] * 3, current_speed_limit=1000)
    r["automation"].update(time_until_odd_boundary=1e6 * sign, criticality_level=100)
    for k, v in enumerate(r["vehicles"]):
        v.update(position=[big - sign * 150.0 * (k + 1), big, big], velocities=[150.0 * sign] * 3,
                 acceleration=[100.0 * sign] * 3, dimension=[100.0] * 3, fixation_time=1e6,
                 fixation_probability=1.0)
    r["gaze"] = {"origin": [big, big, big], "direction": [1e6, -1e6, 1e6]}
    return r


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_the_kb_computes_at_the_limits(handmade_records, sign):
    """The limits are what the KB can hold: a frame with every number at its edge is assessed."""
    assessor = Assessor(source="limits")
    assessor.feed({"road": {"lanes": [-1, -2, -3, 100, -100], "lane_ends": [{"lane": -3, "x": 1e6 * sign}]}})
    assessment = assessor.feed(at_the_limits(handmade_records[12], sign))
    assert len(assessment.world.entities) == len(handmade_records[12]["vehicles"])


@pytest.mark.slow   # a subprocess or many assessments: make test, not make check
def test_run_reports_an_out_of_range_number_without_a_traceback(tmp_path, handmade_records):
    records = copy.deepcopy(handmade_records[:6])
    records[4]["vehicles"][3]["velocities"][0] = 1e30      # frame 3
    path = tmp_path / "fast.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    out = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(path)], capture_output=True, text=True)
    assert out.returncode == 1
    assert (f"{path}: frame 3: field 'vehicles[3].velocities[0]': 1e+30 is outside the supported range "
            f"[-150, 150] m/s") in out.stderr
    assert "Traceback" not in out.stderr and "OverflowError" not in out.stderr
    assert len(out.stdout.splitlines()) == 3


@pytest.mark.slow   # a subprocess or many assessments: make test, not make check
@pytest.mark.parametrize("name", ["fast.bag", "fast.mcap"])
def test_bags_reach_the_same_validation(tmp_path, handmade_records, name):
    """A bag's messages become records that go through parse_frame like JSON lines."""
    pytest.importorskip("rosbags")
    from situ.sources.bags import convert_records_to_bag, read_bag_records

    records = copy.deepcopy(handmade_records[:6])
    records[4]["vehicles"][3]["velocities"][0] = 1e30      # frame 3
    records[5]["ego"]["position"][0] = 1e12                # frame 4
    bag = tmp_path / name
    convert_records_to_bag(bag, records)
    skipped = []
    out = list(assess_records(read_bag_records(bag), source=str(bag), skip_bad=True, on_skip=skipped.append))
    assert [a.frame for a in out] == [0, 1, 2]
    assert [(e.frame, e.field) for e in skipped] == [(3, "vehicles[3].velocities[0]"), (4, "ego.position[0]")]
    run = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(bag)], capture_output=True, text=True)
    assert run.returncode == 1
    assert "frame 3: field 'vehicles[3].velocities[0]': 1e+30 is outside the supported range" in run.stderr


@pytest.mark.slow   # a subprocess or many assessments: make test, not make check
def test_an_assessment_line_in_the_input_is_named(frame, handmade_assessments):
    err = error(copy.deepcopy(handmade_assessments[0]))
    assert "is an assessment (the output of `situ run`" in str(err)


def test_a_map_road_line_is_not_supported_yet():
    with pytest.raises(FrameError) as info:
        parse_road({"road": {"map": "maps/highway.xodr"}}, source="test.jsonl")
    assert info.value.field == "road.map" and "not supported yet" in str(info.value)
