"""The per-frame CPU cost of this tree's KB against another tree's, interleaved in one process.

    .venv/bin/python benchmarks/cost_against.py BASE_TREE [--vehicles 20] [--frames 60]

BASE_TREE is a checkout of the commit to compare with (`git worktree add --detach /tmp/base REV`).
This tree's host feeds the attentive scene (situ.bench.attentive_records) frame by frame; each
frame's facts are then solved (Reasoner.solve, the offline path: one Control per frame) in
alternating order, timed with time.process_time:

- `base`: the base tree's KB as its host grounds it: every statement (facts as a plain list) if its
  host has no stages.Inputs, else without what the frame's inputs cannot make fire; facts the base
  KB does not know are inputs it ignores;
- `this-all`: this tree's KB, every statement ground;
- `this`: this tree's KB as the host grounds it: without the statements that need an input
  predicate the frame has no fact of (stages.Inputs).

Prints the medians (the first 5 frames left out) and their ratios to `base`.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "host"))

from situ.bench import attentive_records  # noqa: E402
from situ.kb import host_statements  # noqa: E402
from situ.pipeline import Assessor  # noqa: E402
from situ.reasoner import Reasoner  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("base", help="the tree to compare with (its kb/main.lp is loaded)")
    parser.add_argument("--vehicles", type=int, default=20)
    parser.add_argument("--frames", type=int, default=60)
    args = parser.parse_args()
    clingo_args = Assessor().config.clingo_args()
    trees = {"base": Path(args.base), "this-all": ROOT, "this": ROOT}
    reasoners = {k: Reasoner(clingo_args, statements=host_statements(False, path=str(p / "kb" / "main.lp")))
                 for k, p in trees.items()}
    base_prunes = "class Inputs" in (Path(args.base) / "host" / "situ" / "stages.py").read_text() \
        if (Path(args.base) / "host" / "situ" / "stages.py").exists() else False
    whole = {"base": not base_prunes, "this-all": True, "this": False}
    assessor = Assessor(source="cost")
    times: dict[str, list[float]] = {k: [] for k in trees}
    k = 0
    for record in attentive_records(args.vehicles, args.frames):
        if assessor.feed(record) is None:
            continue
        k += 1
        if k <= 5:
            continue
        facts = assessor.facts
        names = list(trees)
        for name in names[k % len(names):] + names[:k % len(names)]:     # each order in turn
            given = list(facts) if whole[name] else facts
            t0 = time.process_time()
            reasoners[name].solve(given)
            times[name].append((time.process_time() - t0) * 1000)
    base = statistics.median(times["base"])
    for name, ts in times.items():
        m = statistics.median(ts)
        print(f"{args.vehicles:4d} vehicles  {name:8s} {str(trees[name]):24s} median {m:7.2f} ms  ratio {m / base:5.2f}  "
              f"({len(ts)} frames)")
    print(f"measured: {time.strftime('%Y-%m-%d')}, against: {args.base} "
          f"({'as its host grounds it' if base_prunes else 'every statement'})")


if __name__ == "__main__":
    main()
