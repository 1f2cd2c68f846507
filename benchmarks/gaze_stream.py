"""What a 250 Hz gaze stream costs `situ run`, against the same drive with per-frame fixation
probabilities (`python benchmarks/gaze_stream.py [RECORDING] [--rate 250]`).

The drive (default: fixtures/default.jsonl) is written twice into a temporary directory: as it is,
and with its per-vehicle fixation_probability/fixation_time removed and a gaze stream at --rate Hz
interleaved instead (situ.sim.gaze_stream: fixations of 0.2-0.6 s on the drive's vehicles and on the
road, saccades, blinks). Both go through `situ run` (the same command line, --recycle-every as by
default); the wall-clock times and their ratio are printed. Measured, never asserted.
"""

from __future__ import annotations

import argparse
import json
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def gaze_recording(records: list[dict], rate: float, seed: int = 1) -> list[dict]:
    from situ.sim.gaze_stream import Blink, Fixate, Scene, interleave, synthesize
    road = records[0] if "road" in records[0] else None
    frames = [r for r in records if "ego" in r]
    for f in frames:
        for v in f["vehicles"]:
            v.pop("fixation_probability", None)
            v.pop("fixation_time", None)
        f.pop("gaze", None)
    rng = random.Random(seed)
    t, end, plan = frames[0]["t"], frames[-1]["t"], []
    present = [{v["ID"] for v in f["vehicles"]} for f in frames]
    while t < end:
        k = min(range(len(frames)), key=lambda i: abs(frames[i]["t"] - t))
        ids = sorted(present[k])
        d = rng.uniform(0.2, 0.6)
        stay = [i for i in ids if all(i in present[j] for j in range(k, min(len(frames), k + 8)))]
        if stay and rng.random() < 0.6:
            plan.append(Fixate(d, target=rng.choice(stay)))
        else:
            plan.append(Fixate(d, rng.uniform(-20, 20), rng.uniform(-5, 2)))
        if rng.random() < 0.05:
            plan.append(Blink(0.12))
        t += d + 0.05
    scene = Scene(frames)
    samples, _ = synthesize(plan, rate=rate, start=frames[0]["t"], scene=scene, seed=seed)
    samples = [s for s in samples if s["gaze_sample"]["t"] <= end]
    return interleave(frames, samples, road)


def timed(recording: Path, out: Path) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "situ.cli", "run", str(recording), "--out", str(out)], check=True,
                   stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("recording", nargs="?", default=str(ROOT / "fixtures" / "default.jsonl"))
    parser.add_argument("--rate", type=float, default=250.0)
    args = parser.parse_args()
    records = [json.loads(line) for line in open(args.recording, encoding="utf-8") if line.strip()]
    with tempfile.TemporaryDirectory() as tmp:
        plain = Path(tmp) / "probabilities.jsonl"
        plain.write_text("".join(json.dumps(r) + "\n" for r in records))
        stream = Path(tmp) / "stream.jsonl"
        mixed = gaze_recording(json.loads(json.dumps(records)), args.rate)
        stream.write_text("".join(json.dumps(r) + "\n" for r in mixed))
        samples = sum(1 for r in mixed if "gaze_sample" in r)
        frames = sum(1 for r in mixed if "ego" in r)
        a = timed(plain, Path(tmp) / "a.jsonl")
        b = timed(stream, Path(tmp) / "b.jsonl")
        perceived = sum(1 for line in open(Path(tmp) / "b.jsonl") if json.loads(line)["awareness"]["fixated"])
    print(f"{frames} frames; per-frame probabilities: {a:.2f} s; a {args.rate:g} Hz gaze stream "
          f"({samples} samples): {b:.2f} s; ratio {b / a:.3f} ({perceived} frames with a vehicle perceived)")


if __name__ == "__main__":
    main()
