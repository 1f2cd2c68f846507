"""The live view (`situ run --live`): a WebSocket client of the Foxglove protocol subscribes and gets
the frames in order; a client that does not read does not slow the assessment and later gets the
newest frame."""

from __future__ import annotations

import base64
import contextlib
import json
import os
import signal
import socket
import struct
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from processes import kill_session, wait_gone

pytest.importorskip("foxglove")
ws_client = pytest.importorskip("websockets.sync.client")

ROOT = Path(__file__).resolve().parents[1]
SITU = Path(sys.executable).with_name("situ")
RECORDING = ROOT / "fixtures" / "default.jsonl"    # 300 frames, 20 vehicles
FRAMES = sum(1 for line in RECORDING.read_text().splitlines() if '"road"' not in line[:12])
# foxglove-sdk speaks the Foxglove WebSocket protocol v1 under the subprotocol name foxglove.sdk.v1
# (the same protocol as foxglove.websocket.v1, which it does not accept).
SUBPROTOCOLS = ["foxglove.sdk.v1", "foxglove.websocket.v1"]
MCAP_CHANNELS = {"/scene": ("protobuf", "foxglove.SceneUpdate"), "/assessment": ("json", "situ.Assessment"),
                 "/tf": ("protobuf", "foxglove.FrameTransforms")}
TIMEOUT = 120.0


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _start(tmp_path: Path, port: int, name: str, *extra: str) -> tuple[subprocess.Popen, Path]:
    out = tmp_path / f"{name}.jsonl"
    err = open(tmp_path / f"{name}.err", "wb")
    proc = subprocess.Popen([str(SITU), "run", str(RECORDING), "--live", "--port", str(port), "--out", str(out),
                             *extra], stdout=subprocess.DEVNULL, stderr=err, cwd=ROOT, start_new_session=True)
    err.close()
    return proc, out


def _stop(proc: subprocess.Popen) -> None:
    """Stop what the test started, bounded in time: Ctrl-C (ends a linger), then SIGKILL."""
    if proc.poll() is None:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(15)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(10)


class Client:
    """A Foxglove WebSocket protocol client: connect, read the advertisements, subscribe to every channel."""

    def __init__(self, port: int, proc: subprocess.Popen, max_queue: int | None = 16):
        deadline = time.monotonic() + 60
        while True:
            try:
                self._connect = ws_client.connect(f"ws://127.0.0.1:{port}", subprotocols=SUBPROTOCOLS,
                                                  max_size=None, max_queue=max_queue, open_timeout=5)
                self.ws = self._connect.__enter__()
                break
            except OSError:
                if proc.poll() is not None or time.monotonic() > deadline:
                    raise
                time.sleep(0.02)
        assert self.ws.subprotocol == "foxglove.sdk.v1"
        info = json.loads(self.ws.recv(timeout=10))
        assert info["op"] == "serverInfo"
        self.channels: dict[int, dict] = {}
        while set(c["topic"] for c in self.channels.values()) < set(MCAP_CHANNELS):
            msg = json.loads(self.ws.recv(timeout=10))
            if msg["op"] == "advertise":
                self.channels.update({c["id"]: c for c in msg["channels"]})
        # subscription id = channel id, to read the messages back
        self.ws.send(json.dumps({"op": "subscribe", "subscriptions": [
            {"id": cid, "channelId": cid} for cid in self.channels]}))

    def topics(self) -> dict[str, tuple[str, str]]:
        return {c["topic"]: (c["encoding"], c["schemaName"]) for c in self.channels.values()}

    def messages(self, until=None, timeout: float = TIMEOUT, idle: float | None = None):
        """Yield (topic, log time, payload) of the message data; stop at `until(topic, payload)`,
        at the timeout, or after `idle` seconds without a message."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                msg = self.ws.recv(timeout=idle if idle is not None else max(deadline - time.monotonic(), 0.01))
            except TimeoutError:
                return
            if isinstance(msg, str):
                continue
            op, sub, log_time = struct.unpack_from("<BIQ", msg)
            if op != 1:
                continue
            topic = self.channels[sub]["topic"]
            yield topic, log_time, msg[13:]
            if until is not None and until(topic, msg[13:]):
                return

    def close(self) -> None:
        with contextlib.suppress(Exception):
            self._connect.__exit__(None, None, None)


def _last_frame(topic, payload) -> bool:
    return topic == "/assessment" and json.loads(payload)["frame"] == FRAMES - 1


def _decoder(channel: dict):
    from mcap.records import Schema
    from mcap_protobuf.decoder import DecoderFactory

    schema = Schema(id=1, name=channel["schemaName"], encoding="protobuf", data=base64.b64decode(channel["schema"]))
    return DecoderFactory().decoder_for("protobuf", schema)


def _wait_lines(path: Path, n: int, proc: subprocess.Popen, timeout: float = TIMEOUT) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if path.exists() and path.read_bytes().count(b"\n") >= n:
            return
        assert proc.poll() is None, "situ run ended before its last frame"
        time.sleep(0.02)
    raise AssertionError(f"{path}: not {n} lines after {timeout} s")


def test_a_subscriber_gets_the_frames_in_order(tmp_path):
    port = _free_port()
    proc, out = _start(tmp_path, port, "reader", "--linger", "30")
    client = None
    try:
        client = Client(port, proc)
        assert client.topics() == MCAP_CHANNELS   # the MCAP replay's topics and schemas
        got = list(client.messages(until=_last_frame))
        _wait_lines(out, FRAMES, proc)
    finally:
        if client is not None:
            client.close()
        _stop(proc)
    frames = [json.loads(p)["frame"] for t, _, p in got if t == "/assessment"]
    assert frames and frames[-1] == FRAMES - 1
    assert frames == sorted(set(frames))              # in order, none twice
    assert len(frames) >= FRAMES - 20                 # all but those before the subscription
    lines = {json.loads(line)["frame"]: json.loads(line) for line in out.read_text().splitlines()}
    assert all(json.loads(p) == lines[json.loads(p)["frame"]] for t, _, p in got if t == "/assessment")
    times = [lt for t, lt, _ in got if t == "/scene"]
    assert times == sorted(times) and len(times) == len(frames)
    scene_channel = next(c for c in client.channels.values() if c["topic"] == "/scene")
    last = _decoder(scene_channel)([p for t, _, p in got if t == "/scene"][-1])
    ids = {e.id for e in last.entities}
    assert {"road", "ego"} <= ids
    assert {f"vehicle/{v}" for v in lines[FRAMES - 1]["world"]["entities"]} <= ids
    assert [d.type for d in last.deletions] == [1]


def test_a_client_that_does_not_read_does_not_slow_the_assessment(tmp_path):
    # without a client
    port = _free_port()
    started = time.monotonic()
    proc, out = _start(tmp_path, port, "alone")
    try:
        proc.wait(TIMEOUT)
    finally:
        _stop(proc)
    alone = time.monotonic() - started
    assert proc.returncode == 0 and out.read_bytes().count(b"\n") == FRAMES

    # with a subscribed client that reads nothing until the drive is over
    port = _free_port()
    started = time.monotonic()
    proc, out = _start(tmp_path, port, "stalled", "--linger", "60")
    client = None
    try:
        client = Client(port, proc, max_queue=1)   # the client library stops reading when its queue is full
        _wait_lines(out, FRAMES, proc)
        stalled = time.monotonic() - started
        got = list(client.messages(timeout=60, idle=3.0))   # now it reads: the backlog, then the newest
    finally:
        if client is not None:
            client.close()
        _stop(proc)
    print(f"situ run --live: {alone:.2f} s alone, {stalled:.2f} s with a client that did not read; "
          f"it later got {sum(t == '/assessment' for t, _, _ in got)} of {FRAMES} frames")
    assert stalled < alone * 1.5 + 3.0
    frames = [json.loads(p)["frame"] for t, _, p in got if t == "/assessment"]
    assert frames and frames[-1] == FRAMES - 1            # the newest frame reached it
    assert frames == sorted(set(frames))
    assert "live view" in (tmp_path / "stalled.err").read_text()


def test_the_port_in_use_is_an_error(tmp_path):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        r = subprocess.run([str(SITU), "run", str(ROOT / "fixtures" / "handmade_takeover.jsonl"), "--live",
                            "--port", str(port), "--out", str(tmp_path / "x.jsonl")],
                           capture_output=True, text=True, timeout=TIMEOUT, cwd=ROOT)
    assert r.returncode == 2
    assert "cannot serve the live view" in r.stderr and "Traceback" not in r.stderr


def test_the_sink_in_process_skips_to_the_newest_frame():
    """The mailbox: when frames come faster than the view logs them, the view shows the newest."""
    from situ.sinks.foxglove_live import FoxgloveLiveSink

    sink = FoxgloveLiveSink(port=0)
    try:
        assert sink.url == f"ws://127.0.0.1:{sink.port}" and sink.port > 0
        gate = threading.Event()
        logged = []
        original = sink._view.log

        def slow_log(record, assessment):
            gate.wait(10)
            logged.append(assessment["frame"])
            return original(record, assessment)

        sink._view.log = slow_log
        sink.write({"road": {"lanes": [-1, -2], "lane_ends": []}})
        for k in range(50):
            sink.write({"t": k / 10, "vehicles": []}, {"frame": k, "t": k / 10, "world": {}, "driver": {},
                                                      "awareness": {}})
        gate.set()
    finally:
        sink.close()
    assert logged[-1] == 49 and logged == sorted(logged) and len(logged) < 50
    assert sink.skipped == 50 - len(logged)


def test_ctrl_c_does_not_wait_for_the_linger():
    """Closed because of Ctrl-C (a KeyboardInterrupt on its way through a finally), the sink stops
    at once instead of serving `linger` more seconds."""
    from situ.sinks.foxglove_live import FoxgloveLiveSink

    logs = []
    sink = FoxgloveLiveSink(port=0, linger=60.0, log=logs.append)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        try:
            raise KeyboardInterrupt
        finally:
            sink.close()
    assert time.monotonic() - started < 30.0
    assert not any("lingering" in line for line in logs), logs
    # closed normally, it says it lingers and for how long
    sink = FoxgloveLiveSink(port=0, linger=0.2, log=logs.append)
    sink.close()
    assert any("lingering 0.2 s" in line and "Ctrl-C to stop" in line for line in logs), logs



def _signalled(tmp_path: Path, name: str, proc: subprocess.Popen, ready, timeout: float = 30.0):
    """Wait until ready() (the run's progress), Ctrl-C the run's process group as a terminal does,
    wait for it to end: (seconds it took to end, stderr, its processes still running)."""
    deadline = time.monotonic() + TIMEOUT
    err = tmp_path / f"{name}.err"
    try:
        while not ready(err.read_text()):
            assert proc.poll() is None and time.monotonic() < deadline, err.read_text()
            time.sleep(0.05)
        started = time.monotonic()
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            pass
        took = time.monotonic() - started
        left = wait_gone(proc.pid, 10)
    finally:
        kill_session(proc)
    return took, err.read_text(), left


def test_ctrl_c_mid_run_stops_at_once(tmp_path):
    """`situ run --live --realtime --linger 60`, Ctrl-C'd mid-run: it stops at once (no linger),
    with no traceback from the assessor's child process."""
    port = _free_port()
    proc, out = _start(tmp_path, port, "midrun", "--realtime", "--linger", "60")
    took, err, left = _signalled(tmp_path, "midrun", proc,
                                 lambda err: out.exists() and out.read_bytes().count(b"\n") >= 5)
    assert proc.returncode == 130, err
    assert took < 20.0, f"took {took:.1f} s to stop:\n{err}"      # 60 s of linger (and 25 s of drive) before
    assert "lingering" not in err and "Traceback" not in err, err
    assert err.rstrip().endswith("situ: interrupted"), err
    assert left == [], left


def test_ctrl_c_ends_the_linger(tmp_path):
    """After the last frame it says it lingers; Ctrl-C then ends it (the run itself was complete)."""
    port = _free_port()
    out = tmp_path / "linger.jsonl"
    with open(tmp_path / "linger.err", "wb") as err:
        proc = subprocess.Popen([str(SITU), "run", str(ROOT / "fixtures" / "handmade_takeover.jsonl"), "--live",
                                 "--port", str(port), "--out", str(out), "--linger", "60"],
                                stdout=subprocess.DEVNULL, stderr=err, cwd=ROOT, start_new_session=True)
    took, err, left = _signalled(tmp_path, "linger", proc, lambda err: "lingering 60 s" in err)
    assert proc.returncode == 0, err
    assert took < 20.0, f"took {took:.1f} s to stop:\n{err}"
    assert "Ctrl-C to stop" in err and "Traceback" not in err, err
    assert "situ: 80 frames assessed" in err and out.read_bytes().count(b"\n") == 80
    assert left == [], left


# A viewer that subscribes to every channel and then never reads: a tiny receive buffer, no
# keepalive pings (a ping timeout would close the connection for it), a queue of one message (the
# client library stops reading when it is full). The server's socket fills and the close frame
# foxglove-sdk's stop() waits to hand over never goes out.
_STALLED_VIEWER = r"""
import json, socket, sys, time
from websockets.sync.client import connect
port = int(sys.argv[1])
sock = socket.socket()
sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1024)
sock.connect(("127.0.0.1", port))
ws = connect(f"ws://127.0.0.1:{port}", sock=sock, subprotocols=["foxglove.sdk.v1"], max_size=None,
             max_queue=1, ping_interval=None)
json.loads(ws.recv(timeout=10))                       # serverInfo
channels = {}
while len(channels) < 3:
    msg = json.loads(ws.recv(timeout=10))
    if msg["op"] == "advertise":
        channels.update({c["id"]: c for c in msg["channels"]})
ws.send(json.dumps({"op": "subscribe", "subscriptions": [{"id": c, "channelId": c} for c in channels]}))
time.sleep(600)
"""

# A drive served live to that viewer, then close(): 300 frames of ~50 kB each, far more than the
# viewer's buffers and the server's per-client backlog take.
_SERVE_AND_CLOSE = r"""
import sys, time
from situ.sinks.foxglove_live import FoxgloveLiveSink
sink = FoxgloveLiveSink(port=0, stop_timeout=float(sys.argv[1]))
print(sink.port, flush=True)
assert sink.wait_for_subscriber(60), "no subscriber"
for k in range(300):
    sink.write({"t": k / 10, "vehicles": []},
               {"frame": k, "t": k / 10, "world": {}, "driver": {}, "awareness": {}, "pad": "x" * 50000})
    time.sleep(0.01)
print("closing", flush=True)
sink.close()
print("closed", flush=True)
"""


def _serve_to_a_stalled_viewer(tmp_path: Path, stop_timeout: float):
    """Start the serving script and the viewer; return (server process, viewer process) once the
    server is closing."""
    err = open(tmp_path / "serve.err", "wb")
    server = subprocess.Popen([sys.executable, "-c", _SERVE_AND_CLOSE, str(stop_timeout)], stdout=subprocess.PIPE,
                              stderr=err, cwd=ROOT, start_new_session=True, text=True)
    err.close()
    viewer = None
    try:
        port = int(server.stdout.readline())
        viewer = subprocess.Popen([sys.executable, "-c", _STALLED_VIEWER, str(port)], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL, start_new_session=True)
        assert server.stdout.readline().strip() == "closing", (tmp_path / "serve.err").read_text()
    except BaseException:
        kill_session(server)
        if viewer is not None:
            kill_session(viewer)
        raise
    return server, viewer


def test_a_viewer_that_never_reads_does_not_hold_the_exit(tmp_path):
    """close() (situ run --live at its end) returns within its stop_timeout although a subscribed
    viewer never reads; foxglove-sdk's stop() alone waits for that viewer forever."""
    server, viewer = _serve_to_a_stalled_viewer(tmp_path, stop_timeout=2.0)
    try:
        started = time.monotonic()
        try:
            server.wait(30)
        except subprocess.TimeoutExpired:
            pass
        took = time.monotonic() - started
        left = wait_gone(server.pid, 10)
    finally:
        kill_session(server)
        kill_session(viewer)
    err = (tmp_path / "serve.err").read_text()
    assert took < 30, f"close() did not return within 30 s (stop_timeout 2 s):\n{err}"
    assert server.returncode == 0 and server.stdout.read().strip() == "closed", err
    assert "did not stop within 2 s" in err, err
    assert left == [], left


def test_ctrl_c_ends_the_wait_for_a_viewer_that_never_reads(tmp_path):
    """With a stop_timeout far away, Ctrl-C ends close()'s wait for the server at once."""
    server, viewer = _serve_to_a_stalled_viewer(tmp_path, stop_timeout=600.0)
    try:
        time.sleep(1.0)                         # in the server's stop
        started = time.monotonic()
        os.killpg(server.pid, signal.SIGINT)
        try:
            server.wait(20)
        except subprocess.TimeoutExpired:
            pass
        took = time.monotonic() - started
        left = wait_gone(server.pid, 10)
    finally:
        kill_session(server)
        kill_session(viewer)
    err = (tmp_path / "serve.err").read_text()
    assert took < 20, f"Ctrl-C did not end close() within 20 s:\n{err}"
    assert server.stdout.read().strip() == "closed" and "Traceback" not in err, err
    assert left == [], left
