"""A recording with a gaze stream interleaved (situ's gaze sample lines) and three bad samples,
shared by the ROS tests (the node's gaze topic, the bag tools): what `situ run --skip-bad` makes of
it is what the ROS paths must make of it too."""

from __future__ import annotations

import json
from pathlib import Path

from test_gaze import ROAD, Fixate, Scene, frames, interleave, sample_line, synthesize

NAN = float("nan")

#: (sample, what makes it bad); the times fall between two good samples, after frame 2 and 5
BAD_SAMPLES = [
    (sample_line(0.2541, confidence=NAN), "gaze_sample.confidence"),           # a NaN confidence
    (sample_line(0.2542, direction=(NAN, 0.0, 0.0)), "gaze_sample.direction[0]"),   # a NaN direction
    (sample_line(0.05), "gaze_sample.t"),                                       # time goes back
]


def gaze_recording(duration: float = 2.0) -> list[dict]:
    """The road, 10 Hz frames (test_gaze.frames) and a 120 Hz stream fixating the truck v1, the
    road and the car v3 (the generator's Fixate), a blink-free stream with a confidence-0 sample
    (no gaze: a good sample) and the BAD_SAMPLES, in time order but for the one going back."""
    scene = frames(duration=duration)
    samples, _ = synthesize([Fixate(0.8, target="v1"), Fixate(0.6, 20.0), Fixate(0.6, target="v3")],
                            scene=Scene(scene), seed=4)
    samples.append(sample_line(1.2043, confidence=0.0, direction=(0.0, 0.0, 0.0)))   # no gaze
    samples.sort(key=lambda s: s["gaze_sample"]["t"])
    records = interleave(scene, samples, ROAD)
    for bad, _ in BAD_SAMPLES:
        t = bad["gaze_sample"]["t"]
        if t < 0.1:   # goes back: after frame 2 (t=0.2), older than it
            at = next(i for i, r in enumerate(records) if r.get("t") == 0.2) + 1
        else:
            at = next(i for i, r in enumerate(records)
                      if r.get("t", r.get("gaze_sample", {}).get("t", -1)) > t)
        records.insert(at, bad)
    return records


def write(path: Path, records: list[dict]) -> Path:
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    return path
