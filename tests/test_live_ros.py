"""`situ ros --live`: the node's assessments also go out over the Foxglove WebSocket protocol
(needs Debian's ROS 1: roscore on a free port, `situ ros-play` as the simulator)."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import socket
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("foxglove")
ws_client = pytest.importorskip("websockets.sync.client")
pytest.importorskip("rospy")
if not shutil.which("roscore"):
    pytest.skip("no roscore (bash .ci/ros.sh)", allow_module_level=True)

ROOT = Path(__file__).resolve().parents[1]
SITU = Path(sys.executable).with_name("situ")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(15)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(10)


def test_ros_live(tmp_path):
    ros_port, ws_port = _free_port(), _free_port()
    env = {**os.environ, "ROS_MASTER_URI": f"http://127.0.0.1:{ros_port}", "ROS_IP": "127.0.0.1",
           "ROS_HOME": str(tmp_path)}
    procs = []

    def start(name, cmd):
        log = open(tmp_path / f"{name}.log", "wb")
        procs.append(subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT,
                                      start_new_session=True))
        log.close()
        return procs[-1]

    frames, topics = [], set()
    try:
        start("roscore", ["roscore", "-p", str(ros_port)])
        # --wait-for-road: the road and the scenes come over separate connections, so without it the
        # first scene can be assessed before the road arrives, and the road then starts a new drive
        # whose frames count from 0 again
        node = start("node", [str(SITU), "ros", "--wait-for-road", "--live", "--port", str(ws_port)])
        deadline = time.monotonic() + 60
        while True:
            try:
                connect = ws_client.connect(f"ws://127.0.0.1:{ws_port}", subprotocols=["foxglove.sdk.v1"],
                                            max_size=None, open_timeout=5)
                ws = connect.__enter__()
                break
            except OSError:
                assert node.poll() is None and time.monotonic() < deadline, "the node's live view never came up"
                time.sleep(0.2)
        try:
            channels = {}
            while len(channels) < 3:
                msg = json.loads(ws.recv(timeout=10))
                if msg["op"] == "advertise":
                    channels.update({c["id"]: c for c in msg["channels"]})
            ws.send(json.dumps({"op": "subscribe", "subscriptions": [{"id": c, "channelId": c} for c in channels]}))
            time.sleep(2.0)   # the node's subscribers connect to the player
            play = subprocess.run([str(SITU), "ros-play", "fixtures/handmade_takeover.jsonl", "--rate", "2"],
                                  env=env, capture_output=True, text=True, timeout=120, cwd=ROOT)
            assert play.returncode == 0, play.stderr
            while True:
                try:
                    msg = ws.recv(timeout=3)
                except TimeoutError:
                    break
                if isinstance(msg, bytes):
                    _, sub, _ = struct.unpack_from("<BIQ", msg)
                    topics.add(channels[sub]["topic"])
                    if channels[sub]["topic"] == "/assessment":
                        frames.append(json.loads(msg[13:])["frame"])
        finally:
            connect.__exit__(None, None, None)
    finally:
        for proc in reversed(procs):
            _stop(proc)
    assert topics == {"/scene", "/assessment", "/tf"}
    assert len(frames) >= 10 and frames == sorted(set(frames))   # the node may drop frames it cannot keep up with
    log = (tmp_path / "node.log").read_text()
    assert "live view on ws://127.0.0.1:" in log and f"live view: {len(frames)} frames shown" in log
