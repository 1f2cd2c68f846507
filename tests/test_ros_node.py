"""The live ROS 1 node (`situ ros`).

The first tests need no ROS: parameters, the newest-only mailbox and the drive state. The others
need Debian's ROS 1 (`bash .ci/ros.sh`): a fixture starts `roscore -p <free port>` on 127.0.0.1,
the test process is a rospy node that publishes the bundled scenario, and `situ ros` runs as a
subprocess; its published assessments must equal the pipeline's for the same frames.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from processes import running

from situ import rosmsg
from situ.config import Config
from situ.frame import FrameError
from situ.kb import UnknownConstant
from situ.pipeline import Assessor, assess_records
from situ.ros_node import DriveCounter, DriveState, LatestSlot, settings_from_params
from situ.sources import read_records

# Debian's rospy still calls Condition.notifyAll()
pytestmark = pytest.mark.filterwarnings("ignore:notifyAll:DeprecationWarning")

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "fixtures" / "default.jsonl"


def scenario_records() -> list[dict]:
    if SCENARIO.exists():
        return list(read_records(SCENARIO))
    from situ.synthetic import takeover_drive  # pragma: no cover

    return takeover_drive(seed=1)


RECORDS = scenario_records()
ROAD = next(r for r in RECORDS if "road" in r)
FRAMES = [r for r in RECORDS if "road" not in r]


def malformed_frames() -> list[dict]:
    """Frames that convert to a Scene message but that the frame parser rejects."""
    out = []

    def variant(mutate):
        r = json.loads(json.dumps(FRAMES[1]))
        mutate(r)
        out.append(r)

    variant(lambda r: r["vehicles"][0].__setitem__("lane", 0))                    # the reference line
    variant(lambda r: r["vehicles"][0].__setitem__("fixation_probability", 1.5))  # not a probability
    variant(lambda r: r["ego"]["position"].__setitem__(0, math.nan))              # not finite
    variant(lambda r: r["vehicles"][0].__setitem__("ID", ""))                     # empty id
    variant(lambda r: r["vehicles"][1].__setitem__("ID", r["vehicles"][0]["ID"]))  # duplicate id
    return out


# --------------------------------------------------------------------------------------------
# without ROS


KNOWN = {"fixation_threshold": 50, "retention_ms": 8000}


def test_settings_from_params():
    config, node, warnings = settings_from_params(
        {"fixation_threshold": 70, "consts": {"retention_ms": 4000.0}, "scene_topic": "/sim/scene",
         "process_noise": 1, "wait_for_road": True},
        base=Config(consts={"fixation_threshold": 60}), known_consts=KNOWN,
    )
    assert config.consts == {"fixation_threshold": 70, "retention_ms": 4000}
    assert config.process_noise == 1.0
    assert node["scene_topic"] == "/sim/scene" and node["wait_for_road"] is True
    assert node["assessment_topic"] == "/situ/assessment"
    assert warnings == []
    for bad in ({"consts": {"no_such_const": 1}}, {"fixation_threshold": 0.5}, {"fixation_threshold": True},
                {"consts": [1]}, {"wait_for_road": "yes"}, {"scene_topic": 3}, {"process_noise": "x"}):
        with pytest.raises(ValueError):
            settings_from_params(bad, known_consts=KNOWN)


def test_the_vehicle_limit_is_a_parameter():
    """~max_vehicles (a ROS parameter comes as a float) sets the limit of the frames the node takes."""
    config, _, _ = settings_from_params({"max_vehicles": 3.0}, known_consts=KNOWN)
    assert config.max_vehicles == 3 and isinstance(config.max_vehicles, int)
    state = DriveState(config, lambda level, text: None)
    assert state.counter.max_vehicles == 3
    state.counter.road(ROAD)
    crowded = next(f for f in FRAMES if len(f["vehicles"]) > 3)
    assert not state.counter.valid(crowded)
    assert DriveCounter().valid(crowded)


def test_settings_use_the_kb_constants():
    config, _, _ = settings_from_params({"fixation_threshold": 80})
    assert config.consts == {"fixation_threshold": 80}


def test_unknown_parameters_name_the_close_ones():
    """A misspelt constant would leave the KB's default in force: an error naming the close names."""
    with pytest.raises(UnknownConstant, match=r"~consts/fixation_treshold: .*no #const fixation_treshold; "
                                              r"did you mean fixation_threshold"):
        settings_from_params({"consts": {"fixation_treshold": 95}})
    with pytest.raises(UnknownConstant, match=r"~fixation_treshold: .*did you mean fixation_threshold"):
        settings_from_params({"fixation_treshold": 95})
    with pytest.raises(UnknownConstant, match=r"~scene_topik: .*did you mean scene_topic"):
        settings_from_params({"scene_topik": "/sim/scene"})
    with pytest.raises(UnknownConstant, match=r"~unknown_thing: .*the KB constants: .*retention_ms"):
        settings_from_params({"unknown_thing": 3})
    assert issubclass(UnknownConstant, ValueError)


def test_latest_slot_keeps_only_the_newest():
    slot = LatestSlot()
    assert slot.take(timeout=0.01) == (False, None)
    for i in range(5):
        slot.put(i)
    assert slot.take(timeout=0.01) == (True, 4)
    assert (slot.received, slot.dropped) == (5, 4)
    assert slot.take(timeout=0.01) == (False, None)

    got = []
    consumer = threading.Thread(target=lambda: got.append(slot.take(timeout=5)))
    consumer.start()
    time.sleep(0.05)
    slot.put("late")
    consumer.join(5)
    assert got == [(True, "late")]


def test_drive_state_skips_bad_frames_and_restarts():
    logs = []
    state = DriveState(Config(), lambda level, text: logs.append((level, text)))
    state.set_road(ROAD)
    expected = Assessor(source="x")
    expected.feed(ROAD)

    a0 = state.assess(FRAMES[0])
    assert a0.to_json() == expected.feed(FRAMES[0]).to_json()
    # a repeated frame (same t) is skipped without touching the pipeline; it has its number (situ run
    # --skip-bad skips it as a bad frame: its time does not increase)
    assert state.assess(FRAMES[0]) is None
    with pytest.raises(FrameError, match="timestamps must increase"):
        expected.feed(FRAMES[0])
    # malformed frames are logged and skipped; the drive goes on
    for bad in malformed_frames():
        assert state.assess(bad) is None
        with pytest.raises(FrameError):
            expected.feed(bad)
    assert sum(1 for level, _ in logs if level == "warn") == len(malformed_frames())
    for f in FRAMES[1:4]:
        assert state.assess(f).to_json() == expected.feed(f).to_json()
    # time going back (a restarted simulator) starts a new drive with the same road
    again = state.assess(FRAMES[0])
    assert again.to_json() == a0.to_json()
    assert state.drives == 2 and any("time went back" in text for _, text in logs)
    # the same road again changes nothing; another road starts a new drive
    state.set_road(ROAD)
    assert state.drives == 2
    state.set_road({"road": {"lanes": [-1, -2, -3]}})
    assert state.drives == 3
    with pytest.raises(FrameError):
        state.set_road({"road": {"lanes": [0]}})
    assert state.road == {"road": {"lanes": [-1, -2, -3]}}


def _gaze_expected(tmp_path):
    """The gaze recording (tests/gaze_recordings.py) and what `situ run --skip-bad` makes of it."""
    from gaze_recordings import gaze_recording, write

    records = gaze_recording()
    path = write(tmp_path / "gaze.jsonl", records)
    skipped = []
    expected = list(assess_records(read_records(path), source=str(path), skip_bad=True, on_skip=skipped.append))
    return records, expected, skipped


def test_drive_state_merges_gaze_samples_as_situ_run_does(tmp_path):
    """Gaze samples given to the drive state as they come (add_gaze) and the scenes after them give
    the assessments `situ run --skip-bad` gives the recording holding both; each bad sample (a NaN,
    a time going back) is logged with the problem situ run names it by, and nothing else is lost."""
    from gaze_recordings import BAD_SAMPLES

    records, expected, skipped = _gaze_expected(tmp_path)
    assert len(skipped) == len(BAD_SAMPLES) and any(a.awareness.fixated for a in expected)
    logs = []
    state = DriveState(Config(), lambda level, text: logs.append((level, text)), gaze_wait=0)
    try:
        state.set_road(records[0])
        got = []
        for r in records[1:]:
            if "gaze_sample" in r:
                state.add_gaze(r)
            else:
                got.append(state.assess(r))
    finally:
        state.close()
    assert [a.to_json() for a in got] == [a.to_json() for a in expected]
    warned = [text for level, text in logs if level == "warn"]
    assert len(warned) == len(BAD_SAMPLES) == state.gaze_problems
    for text, err in zip(warned, skipped):   # in the order they came
        assert f"field '{err.field}'" in text and text.endswith(err.problem)
    assert sorted(err.field for err in skipped) == sorted(field for _, field in BAD_SAMPLES)


def test_samples_past_an_ended_drive_are_dropped():
    """Time going back starts a new drive and a new gaze stream: the samples buffered past the old
    drive's last scene are its own and are dropped (counted), not merged into the new drive."""
    from gaze_recordings import frames, sample_line

    scene = frames(duration=0.3)
    state = DriveState(Config(), lambda level, text: None, gaze_wait=0)
    try:
        state.set_road(ROAD)
        for f in scene:
            state.assess(f)
        state.add_gaze(sample_line(0.35))      # ahead of the last scene (t=0.3): the old drive's
        state.add_gaze(sample_line(0.01))      # the new drive's
        state.assess(scene[1])                 # t=0.1 < 0.3: a new drive
        assert state.drives == 2 and state.gaze_dropped == 1 and state.gaze_problems == 0
        assert state.gaze_stream.last_sample == 0.01
    finally:
        state.close()


def test_drive_counter_numbers_every_scene_of_a_drive():
    counter = DriveCounter()
    assert [counter.scene(t) for t in (0.0, 0.1, 0.1, None, 0.3)] == [(0, 0), (0, 1), (0, 2), (0, 3), (0, 4)]
    assert counter.road(ROAD) == 1                       # a road starts a drive, from frame 0
    assert counter.road(ROAD) is None                    # the same road again (latched): nothing new
    assert [counter.scene(t) for t in (5.0, 5.1)] == [(1, 0), (1, 1)]
    assert [counter.scene(t) for t in (0.2, 0.3)] == [(2, 0), (2, 1)]   # time went back: a new drive
    assert counter.road({"road": {"lanes": [-1, -2]}}) == 3
    assert counter.scene(9.0) == (3, 0)


def _with(record: dict, **changes) -> dict:
    out = json.loads(json.dumps(record))
    out.update(changes)
    return out


def _rejected_scenes_drive() -> list[dict]:
    """A drive with rejected scenes among its good ones (issue 25): t = 1e300 (past the supported
    range of t, docs/FORMATS.md), t = -1, and a good t far ahead in a scene with a vehicle on the
    reference line (lane 0)."""
    on_reference_line = _with(FRAMES[3], t=50.0)
    on_reference_line["vehicles"][0]["lane"] = 0
    return [FRAMES[0], FRAMES[1], _with(FRAMES[2], t=1e300), FRAMES[2], _with(FRAMES[3], t=-1.0),
            on_reference_line, FRAMES[3], FRAMES[4]]


def test_a_rejected_scene_changes_nothing_in_the_drive_counter():
    """A scene the pipeline rejects is numbered (situ run --skip-bad counts it as a frame) and is
    no time going back or forward: the drive goes on, numbered 0, 1, 2, ... as the scenes came."""
    counter = DriveCounter()
    assert counter.road(ROAD) == 1
    drive = _rejected_scenes_drive()
    assert [counter.frame(r) for r in drive] == [(1, k) for k in range(len(drive))]
    # the counter's own time is the last good scene's: one before it starts a new drive
    assert counter.frame(FRAMES[0]) == (2, 0)


def test_a_rejected_scene_changes_nothing_in_the_drive():
    """The node's drive state assesses the drive with rejected scenes as `situ run --skip-bad`
    does: same frame numbers, same assessments (the state carried on), one drive."""
    logs = []
    state = DriveState(Config(), lambda level, text: logs.append((level, text)))
    drive = _rejected_scenes_drive()
    skipped = []
    expected = [a.to_json() for a in assess_records([ROAD, *drive], skip_bad=True, on_skip=skipped.append)]
    assert len(skipped) == 3
    try:
        state.set_road(ROAD)
        got = [a.to_json() for a in (state.assess(r) for r in drive) if a is not None]
    finally:
        state.close()
    assert [json.loads(a)["frame"] for a in got] == [0, 1, 3, 6, 7]
    assert got == expected
    assert state.drives == 1 and not any("new drive" in text for _, text in logs), logs
    assert sum(1 for level, text in logs if level == "warn" and "malformed" in text) == 3


def test_drive_state_numbers_frames_as_they_came():
    """Frame k of a drive is the k-th scene the publisher sent in it, whether the ones before it
    were assessed or dropped: as `situ run` numbers the frames of the same recording."""
    logs = []
    state = DriveState(Config(), lambda level, text: logs.append((level, text)))
    counter = DriveCounter()
    try:
        state.set_road(ROAD, counter.road(ROAD))
        numbers = [counter.scene(f["t"]) for f in FRAMES[:10]]   # all of them arrive ...
        got = [state.assess(FRAMES[i], numbers[i]) for i in (0, 3, 4, 9)]   # ... these are assessed
        assert [(a.frame, a.t) for a in got] == [(i, FRAMES[i]["t"]) for i in (0, 3, 4, 9)]
        assert state.drives == 1
        # time goes back in a scene that is dropped: the next assessed one is frame 1 of a new drive
        numbers = [counter.scene(f["t"]) for f in FRAMES[:3]]
        again = state.assess(FRAMES[1], numbers[1])
        assert (again.frame, again.t) == (1, FRAMES[1]["t"]) and state.drives == 2
        assert any("new drive (time went back" in text for _, text in logs)
        # a scene numbered before a new road, handed over after it: not assessed in the new drive
        old = counter.scene(FRAMES[5]["t"])
        road = {"road": {"lanes": [-1, -2, -3]}}
        state.set_road(road, counter.road(road))
        assert state.assess(FRAMES[5], old) is None and state.drives == 3
        first = state.assess(FRAMES[0], counter.scene(FRAMES[0]["t"]))
        assert first.frame == 0
    finally:
        state.close()


def test_the_next_drive_is_started_ahead():
    """warm_up() starts the next drive's assessor (its child process loads the KB) before any scene
    or road: the drive then starts with it, without waiting."""
    state = DriveState(Config(), lambda level, text: None)
    try:
        state.warm_up()
        spare = state._spare
        assert spare is not None and spare.alive
        state.warm_up()                       # one is enough
        assert state._spare is spare
        state.set_road(ROAD)
        assert state.assessor is spare and state._spare is None
        assert state.assess(FRAMES[0]).frame == 0
        state.warm_up()                       # the next one, for the next drive
        nxt = state._spare
        state.set_road({"road": {"lanes": [-1, -2, -3]}})
        assert state.assessor is nxt
    finally:
        state.close()
    assert not nxt.alive and not spare.alive    # the children have ended (the old drive's in the background)


# --------------------------------------------------------------------------------------------
# with ROS 1


def _have_ros() -> str | None:
    if shutil.which("roscore") is None:
        return "roscore not installed (bash .ci/ros.sh)"
    try:
        import genpy  # noqa: F401
        import rospy  # noqa: F401
        import std_msgs.msg  # noqa: F401
    except ImportError as err:
        return f"rospy not importable: {err}"
    return None


ros = pytest.mark.skipif(_have_ros() is not None, reason=str(_have_ros()))


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stop(proc: subprocess.Popen, timeout: float = 20.0) -> None:
    if proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, signal.SIGINT)
        proc.wait(timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(5)
    except ProcessLookupError:
        pass


@pytest.fixture(scope="module")
def roscore(tmp_path_factory):
    """A ROS master on a free port of 127.0.0.1, for this module; the environment points at it."""
    home = tmp_path_factory.mktemp("ros_home")
    port = _free_port()
    env = {
        "ROS_MASTER_URI": f"http://127.0.0.1:{port}",
        "ROS_IP": "127.0.0.1",
        "ROS_HOME": str(home),
        "ROS_LOG_DIR": str(home / "log"),
    }
    saved = {k: os.environ.get(k) for k in [*env, "ROS_HOSTNAME"]}
    os.environ.pop("ROS_HOSTNAME", None)
    os.environ.update(env)
    log = open(home / "roscore.log", "wb")
    proc = subprocess.Popen(["roscore", "-p", str(port)], stdout=log, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, start_new_session=True)
    try:
        import rosgraph

        deadline = time.monotonic() + 60
        while not rosgraph.is_master_online(f"http://127.0.0.1:{port}"):
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("roscore did not start:\n" + (home / "roscore.log").read_text(errors="replace"))
            time.sleep(0.2)
        yield env
    finally:
        _stop(proc)
        log.close()
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


class Client:
    """The test's side: publishes scenes and the road, collects what the node publishes."""

    def __init__(self):
        import rospy
        from std_msgs.msg import String

        rospy.init_node("situ_test", anonymous=True, disable_signals=True)
        self.rospy = rospy
        classes = rosmsg.genpy_classes()
        self.flavour = rosmsg.GenpyFlavour(classes)
        self.cond = threading.Condition()
        self.json: list[str] = []
        self.typed: list = []
        self.attention: list[str] = []
        self.pub_scene = rospy.Publisher("/situ/scene", classes["situ_msgs/Scene"], queue_size=200)
        self.pub_road = rospy.Publisher("/situ/road", classes["situ_msgs/Road"], queue_size=1, latch=True)
        self.pub_gaze = rospy.Publisher("/situ/gaze", classes["situ_msgs/GazeSample"], queue_size=2000)
        self.subs = [
            rospy.Subscriber("/situ/assessment_json", String, self._add(self.json, lambda m: m.data)),
            rospy.Subscriber("/situ/assessment", classes["situ_msgs/Assessment"], self._add(self.typed, lambda m: m)),
            rospy.Subscriber("/situ/attention_target", String, self._add(self.attention, lambda m: m.data)),
        ]

    def _add(self, into: list, get):
        def callback(msg):
            with self.cond:
                into.append(get(msg))
                self.cond.notify_all()

        return callback

    def clear(self) -> None:
        with self.cond:
            self.json.clear()
            self.typed.clear()
            self.attention.clear()

    def wait_for(self, n: int, timeout: float = 60.0) -> bool:
        """Wait until n of each output have arrived."""
        with self.cond:
            return self.cond.wait_for(
                lambda: min(len(self.json), len(self.typed), len(self.attention)) >= n, timeout
            )

    def wait_until(self, pred, timeout: float = 60.0) -> bool:
        with self.cond:
            return self.cond.wait_for(pred, timeout)

    def connected(self) -> bool:
        return (self.pub_scene.get_num_connections() > 0 and self.pub_road.get_num_connections() > 0
                and self.pub_gaze.get_num_connections() > 0
                and all(s.get_num_connections() > 0 for s in self.subs))

    def publish_road(self, record: dict) -> None:
        self.pub_road.publish(rosmsg.record_to_road(record, self.flavour, 0))

    def publish(self, record: dict, stamp_ns: int | None = None) -> int:
        stamp = rosmsg.seconds_to_ns(1000.0 + record["t"]) if stamp_ns is None else stamp_ns
        self.pub_scene.publish(rosmsg.record_to_scene(record, self.flavour, stamp))
        return stamp


@pytest.fixture(scope="module")
def client(roscore):
    c = Client()
    yield c
    c.rospy.signal_shutdown("tests done")


class Node:
    def __init__(self, proc: subprocess.Popen, log: Path):
        self.proc, self.log = proc, log

    def output(self) -> str:
        return self.log.read_text(errors="replace")


@pytest.fixture
def start_node(roscore, client, tmp_path):
    """start_node(*ros_args): run `situ ros --wait-for-road` and wait until it is connected."""
    nodes: list[Node] = []

    def start(*args: str) -> Node:
        if client.rospy.has_param("/situ"):  # private parameters outlive a node: start clean
            client.rospy.delete_param("/situ")
        client.publish_road(ROAD)
        log = tmp_path / f"node{len(nodes)}.log"
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        proc = subprocess.Popen(
            [sys.executable, "-m", "situ.cli", "ros", "--wait-for-road", *args],
            stdout=open(log, "wb"), stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            env=env, cwd=ROOT, start_new_session=True,
        )
        node = Node(proc, log)
        nodes.append(node)
        deadline = time.monotonic() + 90
        while not client.connected():
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"situ ros did not come up:\n{node.output()}")
            time.sleep(0.1)
        deadline = time.monotonic() + 30  # the latched road has been delivered and handled
        while "road: " not in node.output():
            if time.monotonic() > deadline:
                raise RuntimeError(f"situ ros did not start:\n{node.output()}")
            time.sleep(0.05)
        time.sleep(0.5)
        client.clear()
        return node

    yield start
    for node in nodes:
        _stop(node.proc)
        print(node.output())  # shown when a test fails


def _expected(records, config=None) -> list:
    return list(assess_records([ROAD, *records], config=config))


@ros
def test_published_assessments_equal_the_pipeline(client, start_node):
    node = start_node()
    expected = _expected(FRAMES)
    stamps = []
    for i, frame in enumerate(FRAMES):
        stamps.append(client.publish(frame))
        assert client.wait_for(i + 1, 60), f"no assessment for frame {i}:\n{node.output()}"
    assert client.json == [a.to_json() for a in expected]
    assert [rosmsg.msg_to_assessment(m) for m in client.typed] == [a.to_dict() for a in expected]
    assert [rosmsg.stamp_ns(m.header) for m in client.typed] == stamps
    assert client.attention == [a.awareness.attention_target or "" for a in expected]
    assert node.proc.poll() is None


@ros
def test_gaze_samples_on_their_topic_are_merged_as_situ_run_merges_them(client, start_node, tmp_path):
    """A tracker's samples on /situ/gaze and the scenes on /situ/scene, published in time order: the
    node publishes the assessments `situ run --skip-bad` gives the recording holding both, and its
    log names each bad sample (NaN, time going back) as situ run does; nothing else is lost."""
    from gaze_recordings import BAD_SAMPLES

    records, expected, skipped = _gaze_expected(tmp_path)
    node = start_node()
    frame = 0
    for r in records[1:]:
        if "gaze_sample" in r:
            client.pub_gaze.publish(rosmsg.record_to_gaze_sample(r, client.flavour, 0))
            continue
        time.sleep(0.02)   # the samples before the scene go over a connection of their own
        client.publish(r)
        frame += 1
        assert client.wait_for(frame, 60), f"no assessment for frame {frame - 1}:\n{node.output()}"
    assert client.json == [a.to_json() for a in expected]
    assert any(json.loads(j)["awareness"]["fixated"] for j in client.json)
    _stop(node.proc)
    log = node.output()
    for err in skipped:
        assert f"field '{err.field}': {err.problem}" in log, log
    assert f"{len(BAD_SAMPLES)} gaze data problems skipped" in log, log


@ros
def test_parameters_reach_the_kb(client, start_node):
    frames = FRAMES[:30]
    consts = {"fixation_threshold": 95, "retention_ms": 4000}
    node = start_node("_fixation_threshold:=95", "_consts:={retention_ms: 4000}")
    for i, frame in enumerate(frames):
        client.publish(frame)
        assert client.wait_for(i + 1, 60), node.output()
    expected = _expected(frames, Config(consts=consts))
    assert client.json == [a.to_json() for a in expected]
    assert client.json != [a.to_json() for a in _expected(frames)]  # the parameters mattered
    assert "fixation_threshold=95" in node.output() and "retention_ms=4000" in node.output()


@ros
@pytest.mark.parametrize("arg", ["_consts:={fixation_treshold: 95}", "_fixation_treshold:=95"])
def test_unknown_constants_stop_the_node_at_start(client, tmp_path, arg):
    if client.rospy.has_param("/situ"):
        client.rospy.delete_param("/situ")
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "situ.cli", "ros", arg], capture_output=True, text=True, timeout=90,
            stdin=subprocess.DEVNULL, env=dict(os.environ, PYTHONUNBUFFERED="1"), cwd=ROOT,
        )
    finally:
        if client.rospy.has_param("/situ"):  # rospy set the command-line parameters
            client.rospy.delete_param("/situ")
    out = proc.stdout + proc.stderr
    assert proc.returncode == 2, out
    assert "not started" in out and "did you mean fixation_threshold" in out, out
    assert "Traceback" not in out, out


@ros
def test_malformed_messages_are_skipped(client, start_node):
    node = start_node()
    bad = malformed_frames()
    client.publish(FRAMES[0])
    assert client.wait_for(1, 60), node.output()
    for record in bad:
        client.publish(record)
        time.sleep(0.3)  # one at a time, so none is dropped as stale instead
    for i, frame in enumerate(FRAMES[1:4]):
        client.publish(frame)
        assert client.wait_for(2 + i, 60), node.output()

    deadline = time.monotonic() + 10
    while node.output().count("skipping a malformed scene") < len(bad) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert node.output().count("skipping a malformed scene") == len(bad), node.output()

    assessor = Assessor()
    assessor.feed(ROAD)
    expected = [assessor.feed(FRAMES[0]).to_json()]
    for record in bad:
        with pytest.raises(FrameError):
            assessor.feed(record)
    expected += [assessor.feed(f).to_json() for f in FRAMES[1:4]]
    assert client.json == expected
    assert node.proc.poll() is None


@ros
def test_a_rejected_scene_does_not_reset_the_drive(client, start_node):
    """Issue 25: t = 0, 0.1, 1e300, 0.1 + ..., -1, a bad vehicle at t = 50, ...: the node skips the
    rejected scenes and goes on with the drive, numbering and assessing the good ones as `situ run
    --skip-bad` does (no "new drive")."""
    node = start_node()
    drive = _rejected_scenes_drive()
    good = 0
    for k, record in enumerate(drive):
        client.publish(record, stamp_ns=rosmsg.seconds_to_ns(1000.0 + k))
        if record in FRAMES:   # one at a time, so that no good scene is dropped as stale
            good += 1
            assert client.wait_for(good, 90), node.output()
        else:
            time.sleep(0.3)
    expected = [a.to_json() for a in assess_records([ROAD, *drive], skip_bad=True, on_skip=lambda err: None)]
    assert [json.loads(j)["frame"] for j in client.json] == [0, 1, 3, 6, 7], node.output()
    assert client.json == expected
    assert "new drive" not in node.output(), node.output()
    assert node.proc.poll() is None


@ros
def test_a_burst_drops_old_frames_and_ends_on_the_newest(client, start_node):
    node = start_node()
    for frame in FRAMES:  # as fast as rospy sends: far faster than the node assesses
        client.publish(frame)
    last = FRAMES[-1]["t"]
    assert client.wait_until(lambda: any(json.loads(j)["t"] == last for j in client.json), 120), node.output()
    time.sleep(0.5)
    ts = [json.loads(j)["t"] for j in client.json]
    assert ts == sorted(set(ts)) and ts[-1] == last
    assert 0 < len(ts) < len(FRAMES)  # frames were dropped, not queued
    # numbered as they were sent, the dropped ones counted: frame k is the k-th scene
    assert [(FRAMES[a["frame"]]["t"], a["frame"]) for a in map(json.loads, client.json)] == \
        [(a["t"], a["frame"]) for a in map(json.loads, client.json)]
    assert node.proc.poll() is None


HANDMADE = ROOT / "fixtures" / "handmade_takeover.jsonl"


def _play(*args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    """`situ ros-play ARGS` against the module's roscore (its environment is set)."""
    return subprocess.run([sys.executable, "-m", "situ.cli", "ros-play", *args], capture_output=True, text=True,
                          timeout=timeout, stdin=subprocess.DEVNULL, cwd=ROOT)


def _assessor_children(pid: int) -> list[int]:
    """The running child processes of `pid` that multiprocessing spawned (the assessors)."""
    return [child for child, cmd in running(lambda fields, cmd: int(fields[1]) == pid and "spawn_main" in cmd)]


@ros
def test_node_frames_are_numbered_as_situ_run_numbers_them(client, start_node):
    """`situ ros-play RECORDING` to the node: each assessment the node publishes has the frame
    number and t that `situ run RECORDING` gives that frame (the node may drop frames when it
    falls behind; the numbering counts them)."""
    node = start_node()
    # the next drive's assessor runs before its road comes (beside the current drive's): the first
    # scenes of the drive are not dropped while a child process loads the KB
    deadline = time.monotonic() + 60
    while len(_assessor_children(node.proc.pid)) < 2:
        assert time.monotonic() < deadline, f"no assessor started ahead:\n{node.output()}"
        time.sleep(0.1)
    expected = {a.frame: a.t for a in assess_records(list(read_records(HANDMADE)))}
    play = _play(str(HANDMADE), "--rate", "1")
    assert play.returncode == 0, play.stderr
    last = max(expected)
    assert client.wait_until(lambda: any(json.loads(j)["frame"] == last for j in client.json), 60), node.output()
    got = [(a["frame"], a["t"]) for a in map(json.loads, client.json)]
    print(f"the node assessed {len(got)} of {len(expected)} frames: {[k for k, _ in got]}")
    assert got == sorted(set(got)) and len(got) >= 10, got
    assert got == [(k, expected[k]) for k, _ in got]
    assert node.proc.poll() is None


@ros
def test_ros_play_names_the_bad_frame(client, start_node, tmp_path):
    """A bad frame stops ros-play with one line naming the file, the frame (as situ run numbers
    them) and the field, exit status 1; what it published before stays published."""
    node = start_node()
    records = list(read_records(HANDMADE))
    del records[31]["vehicles"][1]["velocities"]          # frame 30 (the road line is no frame)
    bad = tmp_path / "bad.jsonl"
    bad.write_text("".join(json.dumps(r) + "\n" for r in records))
    play = _play(str(bad), "--rate", "0", "--wait", "1")
    assert play.returncode == 1, play.stderr
    assert "Traceback" not in play.stderr, play.stderr
    assert play.stderr.splitlines() == [f"situ ros-play: bad input: {bad}: frame 30: field 'vehicles[1].velocities': "
                                        "missing (stopped after publishing 30 frames)"], play.stderr
    # the frames before it went out: the node assesses the newest of them, frame 29
    assert client.wait_until(lambda: any(json.loads(j)["frame"] == 29 for j in client.json), 60), node.output()
    assert all(json.loads(j)["frame"] <= 29 for j in client.json)

    lines = HANDMADE.read_text().splitlines()
    lines[11] = "{not json"
    bad.write_text("\n".join(lines) + "\n")
    play = _play(str(bad), "--rate", "0", "--wait", "0")
    assert play.returncode == 1 and "Traceback" not in play.stderr, play.stderr
    assert play.stderr.startswith(f"situ ros-play: bad input: {bad}:12: frame 10: not valid JSON"), play.stderr
    assert play.stderr.count("\n") == 1, play.stderr

    play = _play(str(tmp_path / "missing.jsonl"))
    assert play.returncode == 2 and "no such file" in play.stderr and "Traceback" not in play.stderr, play.stderr


@ros
def test_message_md5sums_match_catkin():
    """genpy's classes and the rosbags typestore agree with genmsg (what catkin would build)."""
    genmsg = pytest.importorskip("genmsg")
    import genmsg.gentools
    import genmsg.msg_loader

    std = Path("/usr/share/std_msgs/msg")
    if not std.is_dir():
        pytest.skip("std_msgs .msg files not installed (ros-std-msgs)")
    ctx = genmsg.MsgContext.create_default()
    search = {"situ_msgs": [str(rosmsg.msg_dir())], "std_msgs": [str(std)]}
    classes = rosmsg.genpy_classes()
    for name in ("Scene", "Road", "GazeSample", "Assessment"):
        spec = genmsg.msg_loader.load_msg_by_type(ctx, f"situ_msgs/{name}", search)
        genmsg.msg_loader.load_depends(ctx, spec, search)
        md5 = genmsg.gentools.compute_md5(ctx, spec)
        assert classes[f"situ_msgs/{name}"]._md5sum == md5
        assert rosmsg.ros1_definition(f"situ_msgs/{name}")[1] == md5
