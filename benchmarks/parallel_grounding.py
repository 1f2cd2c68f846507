"""What two threads buy: clingo lets go of Python's lock while it grounds, but its symbol table is
one per process.

    .venv/bin/python benchmarks/parallel_grounding.py [--vehicles 20 200] [--repeat 5]

For each vehicle count, on one frame of the bench's attentive scene (situ.bench.scene_stream):
  1. two Controls grounded one after the other, then side by side in two threads;
  2. one Control grounding alone, then grounding while a second thread drains the frame's model
     (situ.assessment.drain, what Assessor.stream overlaps with the next frame's grounding);
medians of --repeat runs. Issue 17 weighs these against the pipelined assessor (benchmarks/RESULTS.md).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "host"))

from grounding_floor import control  # noqa: E402  (benchmarks/, next to this script)
from situ.assessment import drain  # noqa: E402
from situ.bench import _frames, scene_records  # noqa: E402
from situ.config import Config  # noqa: E402
from situ.kb import rewritten_statements  # noqa: E402
from situ.pipeline import Assessor  # noqa: E402


def frame_facts(vehicles: int, frames: int = 12):
    """The facts and the model of the last of `frames` frames of the attentive scene."""
    road, fs = _frames(scene_records(vehicles, frames, attentive=True))
    assessor = Assessor(config=Config(), road=road)
    pending = None
    for frame in fs:
        pending = assessor._reason(frame)
    return list(assessor.facts), pending


def ground(ctl) -> None:
    ctl.ground([("base", [])])


def timed(work) -> float:
    t0 = time.perf_counter()
    work()
    return time.perf_counter() - t0


def side_by_side(*works) -> float:
    threads = [threading.Thread(target=w) for w in works]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--vehicles", type=int, nargs="+", default=[20, 200])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    statements = rewritten_statements(None, host_show=True)
    for n in args.vehicles:
        facts, pending = frame_facts(n)
        frame = pending.frame
        dims = {v.id: tuple(v.dimension[:2]) for v in frame.vehicles} | {frame.ego.id: tuple(frame.ego.dimension[:2])}

        def drain_it():
            drain(pending.model, frame.index, frame.t, frame.ego.id, dims)

        runs = {"two, one after the other": [], "two side by side": [], "grounding alone": [],
                "drain alone": [], "grounding beside a drain": []}
        for _ in range(args.repeat):
            a, b = control(statements, facts=facts)[0], control(statements, facts=facts)[0]
            runs["two, one after the other"].append(timed(lambda: (ground(a), ground(b))))
            a, b = control(statements, facts=facts)[0], control(statements, facts=facts)[0]
            runs["two side by side"].append(side_by_side(lambda: ground(a), lambda: ground(b)))
            a = control(statements, facts=facts)[0]
            runs["grounding alone"].append(timed(lambda: ground(a)))
            runs["drain alone"].append(timed(drain_it))
            a = control(statements, facts=facts)[0]
            runs["grounding beside a drain"].append(side_by_side(lambda: ground(a), drain_it))
        med = {k: statistics.median(v) * 1000 for k, v in runs.items()}
        serial = med["two, one after the other"]
        overlap = med["grounding alone"] + med["drain alone"]
        print(f"{n:4d} vehicles: two grounds one after the other {serial:.1f} ms, side by side "
              f"{med['two side by side']:.1f} ms ({serial / med['two side by side']:.2f}x); grounding "
              f"{med['grounding alone']:.1f} + drain {med['drain alone']:.1f} ms = {overlap:.1f} ms one after "
              f"the other, {med['grounding beside a drain']:.1f} ms side by side "
              f"({overlap / med['grounding beside a drain']:.2f}x)")
    print("measured: two groundings, and a grounding beside a model's drain, side by side in threads, against "
          "one after the other")


if __name__ == "__main__":
    main()
