"""Issue 24: the floor of designs that do not ground every rule every frame (staged grounding).

    .venv/bin/python benchmarks/staged_floor.py [--vehicles 20 200] [--frames 8] [--at 4 60] [--repeat 7]

On frames of the attentive scene (3 lanes, 25-35 m/s, every vehicle fixated every 7th frame; a
take-over request from frame 10), CPU ms per frame (time.process_time, so other tenants of the
machine matter less; medians of `repeat` round-robin runs) of one Control each, make + add the KB +
facts + ground + solve, for:

  whole        the host's program (no SAGAT) in one ground call (the design of c0e0cc0, less sagat.lp)
  carry        the carry stage alone (what the next frame needs; situ/stages.py)
  fired        the carry stage and the output statements that can fire on it, one ground call
               (what an offline worker grounds; the firing set comes from the carry stage's probes,
               solved in the carry process, not timed here)
  two calls    the carry stage ground and solved, then the fired output statements in a second
               ground call of the same Control (what a live frame does)
  layered      the output stage ground layer by layer (one ground call per level of its predicate
               graph), each call only the statements whose positive body atoms have atoms by then
               (the most pruning, the most ground calls)

Each design's shown atoms are checked against the whole program's on every frame (SystemExit if
they differ). The statements ground are printed beside.
"""

from __future__ import annotations

import argparse
import itertools
import statistics
import sys
import time
from pathlib import Path

import clingo
from clingo import ast
from clingodl import ClingoDLTheory

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "host"))

from situ.bench import attentive_records  # noqa: E402
from situ.pipeline import Assessor  # noqa: E402
from situ.reasoner import BASE_ARGS, PROBE, Reasoner  # noqa: E402
from situ.stages import head_and_body  # noqa: E402

NOWHERE = ast.Location(ast.Position("<bench>", 1, 1), ast.Position("<bench>", 1, 1))


def frames_facts(vehicles: int, frames: list[int]) -> dict[int, list[clingo.Symbol]]:
    assessor = Assessor(source="attentive")
    wanted, found = set(frames), {}
    for record in itertools.islice(attentive_records(vehicles, max(frames) + 1), max(frames) + 2):
        a = assessor.feed(record)
        if a is not None and a.frame in wanted:
            found[a.frame] = list(assessor.facts)
    return found


class _Atoms:
    """Whether a Control's ground atoms hold an atom of a predicate with given arguments."""

    def __init__(self, control: clingo.Control):
        self.symbolic = control.symbolic_atoms
        self.known: dict = {}

    def grounded(self, signatures) -> None:
        if signatures:
            self.known = {k: v for k, v in self.known.items() if k[0] not in signatures}

    def matches(self, sig, ground) -> bool:
        key = (sig, ground)
        if key not in self.known:
            self.known[key] = any(all(a.symbol.arguments[k] == v for k, v in ground)
                                  for a in self.symbolic.by_signature(sig[0], sig[1]))
        return self.known[key]


def layers(staged) -> list[list[int]]:
    """The output statements by level of the output predicates' dependency graph."""
    made = set().union(*staged.derives)
    reads = [head_and_body(s)[1] & made for s in staged.output]
    level: dict = {}
    changed = True
    while changed:            # longest path; cycles keep a level (a fixpoint over the SCCs' bound)
        changed = False
        for derives, needs in zip(staged.derives, reads):
            depth = 1 + max((level.get(q, 0) for q in needs - derives), default=-1)
            for p in derives:
                if level.get(p, 0) < depth and depth < 64:
                    level[p] = depth
                    changed = True
    of = [max((level.get(p, 0) for p in d | r), default=0) for d, r in zip(staged.derives, reads)]
    return [[i for i, k in enumerate(of) if k == j] for j in range(max(of) + 1)]


def fired_on(reasoner: Reasoner, facts) -> list[int]:
    """The output statements that can fire on a frame (its carry stage's probes)."""
    return reasoner.solve(facts, carry_only=True, want_firing=True).firing


def run(design: str, reasoner: Reasoner, facts, by_layer, fired_set) -> tuple[float, frozenset, int]:
    staged = reasoner.staged
    t0 = time.process_time()
    if design == "fired":          # what a worker grounds: the fired set is the carry stage's (another process)
        theory = ClingoDLTheory()
        ctl = clingo.Control(BASE_ARGS)
        theory.register(ctl)
        with ast.ProgramBuilder(ctl) as builder:
            for s in staged.carry:
                builder.add(s)
            staged.add_output(builder.add, fired_set)
        with ctl.backend() as backend:
            for symbol in facts:
                backend.add_rule([backend.add_atom(symbol)])
        ctl.ground([("base", [])])
        theory.prepare(ctl)
        shown: list = []
        ctl.solve(on_model=lambda m: shown.extend(m.symbols(shown=True)))
        return time.process_time() - t0, frozenset(shown), len(fired_set)
    theory = ClingoDLTheory()
    ctl = clingo.Control(BASE_ARGS)
    theory.register(ctl)
    with ast.ProgramBuilder(ctl) as builder:
        for s in staged.carry:
            builder.add(s)
        if design == "whole":
            staged.add_output(builder.add)
        elif design == "two calls":
            for s in staged.probes:
                builder.add(s)
    with ctl.backend() as backend:
        for symbol in facts:
            backend.add_rule([backend.add_atom(symbol)])
    ctl.ground([("base", [])])
    count = len(staged.output) if design == "whole" else 0
    if design == "two calls":
        fired = []
        ctl.solve(on_model=lambda m: fired.extend(s.arguments[1].number for s in m.symbols(shown=True)
                                                  if s.arguments[0].name == PROBE))
        chosen = staged.firing(set(fired))
        count = len(chosen)
        with ast.ProgramBuilder(ctl) as builder:
            builder.add(ast.Program(NOWHERE, "out", []))
            staged.add_output(builder.add, chosen)
        ctl.ground([("out", [])])
    elif design == "layered":
        complete = _Atoms(ctl)
        for k, layer in enumerate(by_layer):
            possible: set = set()
            chosen, pending, grown = [], list(layer), True
            while grown:
                grown, rest = False, []
                for i in pending:
                    if all(sig in possible or complete.matches(sig, g) for sig, g in staged.patterns[i]):
                        chosen.append(i)
                        new = staged.derives[i] - possible
                        if new:
                            possible |= new
                            grown = True
                    else:
                        rest.append(i)
                pending = rest
            if chosen:
                with ast.ProgramBuilder(ctl) as builder:
                    builder.add(ast.Program(NOWHERE, f"layer{k}", []))
                    staged.add_output(builder.add, sorted(chosen))
                ctl.ground([(f"layer{k}", [])])
                count += len(chosen)
            complete.grounded(possible)
    theory.prepare(ctl)
    shown: list = []
    ctl.solve(on_model=lambda m: shown.extend(s for s in m.symbols(shown=True) if s.arguments[0].name != PROBE))
    return time.process_time() - t0, frozenset(shown), count


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--vehicles", type=int, nargs="+", default=[20, 200])
    parser.add_argument("--at", type=int, nargs="+", default=[4, 60], help="frames (before and after the TOR)")
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    reasoner = Reasoner()
    by_layer = layers(reasoner.staged)
    designs = ["whole", "carry", "fired", "two calls", "layered"]
    print(f"clingo {clingo.__version__}; the host's program without SAGAT: {len(reasoner.staged.carry)} carry-stage "
          f"and {len(reasoner.staged.output)} output-stage statements, {len(by_layer)} output layers; CPU ms per "
          f"frame, medians of {args.repeat}")
    for n in args.vehicles:
        facts = frames_facts(n, args.at)
        for frame in args.at:
            times = {d: [] for d in designs}
            counts = {}
            whole = None
            fired_set = fired_on(reasoner, facts[frame])
            for _ in range(args.repeat):
                for d in designs:
                    seconds, shown, count = run(d, reasoner, facts[frame], by_layer, fired_set)
                    times[d].append(seconds * 1000)
                    counts[d] = count
                    if d == "whole":
                        whole = shown
                    elif d != "carry" and shown != whole:
                        raise SystemExit(f"{n} vehicles, frame {frame}: {d} shows other atoms than the whole program")
            base = statistics.median(times["whole"])
            cells = "  ".join(f"{d} {statistics.median(times[d]):6.1f} ({counts[d]}, {base / statistics.median(times[d]):.2f}x)"
                              for d in designs)
            print(f"{n:4d} vehicles, frame {frame:3d}: {cells}")


if __name__ == "__main__":
    main()
