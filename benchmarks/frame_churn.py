"""What an incremental evaluation of the KB would still have to redo per frame: the churn.

    .venv/bin/python benchmarks/frame_churn.py [--vehicles 20 200] [--frames 25]

Every design measured for issue 17 grounds the KB's rules afresh for every frame (split_floor.py,
idle_rules.py, benchmarks/RESULTS.md). The design left is one that does not: it keeps the last
frame's atoms and recomputes only what the new facts change. Its work per frame is at least the
atoms that change. This counts them on the attentive scene, with the whole KB's answer set per
frame. Two atoms are the same if they are equal once the frame argument is set aside: the last
argument, when it is the frame's number (the KB's convention, `..., T)`). Per vehicle count:
atoms per frame, the share that is new since the previous frame, and that share per predicate for
the predicates with the most atoms.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from collections import Counter
from pathlib import Path

import clingo

sys.path.insert(0, str(Path(__file__).resolve().parent))

from split_floor import attentive_facts, solve, stages  # noqa: E402


def without_frame(atom: clingo.Symbol, frame: clingo.Symbol) -> clingo.Symbol:
    args = atom.arguments
    if args and args[-1] == frame:
        return clingo.Function(atom.name, args[:-1])
    return atom


def churn(vehicles: int, frames: int):
    """Per frame after the first: (atoms, new atoms, new atoms per predicate, atoms per predicate)."""
    statements = stages()[0]
    previous = None
    out = []
    for facts in attentive_facts(vehicles, frames):
        now = next(s.arguments[0] for s in facts if s.name == "now")
        _, (atoms, _) = solve(statements, facts)
        atoms = {without_frame(a, now) for a in atoms}
        if previous is not None:
            new = atoms - previous
            out.append((len(atoms), len(new), Counter(a.name for a in new), Counter(a.name for a in atoms)))
        previous = atoms
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--vehicles", type=int, nargs="+", default=[20, 200])
    parser.add_argument("--frames", type=int, default=25)
    parser.add_argument("--top", type=int, default=8)
    args = parser.parse_args()
    for n in args.vehicles:
        rows = churn(n, args.frames)
        atoms = statistics.median(r[0] for r in rows)
        share = statistics.median(r[1] / r[0] for r in rows)
        print(f"{n:4d} vehicles: {atoms:.0f} atoms per frame, {100 * share:.0f}% new since the previous frame "
              f"(median of {len(rows)} frames)")
        new, total = sum((r[2] for r in rows), Counter()), sum((r[3] for r in rows), Counter())
        for name, count in total.most_common(args.top):
            print(f"      {name:20s} {count / len(rows):7.0f} atoms per frame, {100 * new[name] / count:3.0f}% new")
    print("measured: the atoms of each frame's answer set, against the previous frame's (the share that is new)")


if __name__ == "__main__":
    main()
