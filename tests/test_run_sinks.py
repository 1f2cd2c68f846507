"""`situ run --out-bag --mcap`: the same assessments in a ROS bag and a Foxglove MCAP file."""

import json
import subprocess
import sys

from mcap.reader import make_reader

from conftest import FIXTURES
from situ.sources.bags import read_bag_assessments


def test_run_writes_bag_and_mcap(tmp_path):
    out, bag, mcap = tmp_path / "a.jsonl", tmp_path / "a.bag", tmp_path / "a.mcap"
    subprocess.run([sys.executable, "-m", "situ.cli", "run", str(FIXTURES / "handmade_takeover.jsonl"),
                    "--out", str(out), "--out-bag", str(bag), "--mcap", str(mcap)], check=True, capture_output=True)
    lines = [json.loads(line) for line in out.read_text().splitlines()]
    from_bag = list(read_bag_assessments(bag))
    assert [a["frame"] for a in from_bag] == [a["frame"] for a in lines]
    assert from_bag[35]["world"]["events"] == lines[35]["world"]["events"]
    assert from_bag[10]["awareness"]["divergences"] == lines[10]["awareness"]["divergences"]
    with open(mcap, "rb") as f:
        reader = make_reader(f)
        counts = {}
        for _, channel, message in reader.iter_messages():
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic == "/assessment" and counts[channel.topic] == 11:
                assert json.loads(message.data) == lines[10]
    assert counts["/assessment"] == len(lines) == 80
    assert counts["/scene"] >= 80
