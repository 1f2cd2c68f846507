"""What clingo alone costs per frame: the floor under `situ bench`.

    .venv/bin/python benchmarks/grounding_floor.py [--vehicles 20 200] [--repeat 15]

Prints, as medians of --repeat runs in this process:

1. gringo's fixed cost per rule and ground call, on trivial rules with no facts
   (a fresh Control per call, and a multi-shot `#program frame(t)` part);
2. the KB's fixed cost: adding its statements to a Control, grounding it with no
   facts, per rule file;
3. per vehicle count, one frame's facts (recorded from the pipeline): ground and
   solve time, and the part of the grounding that is the data's;
4. the same frames grounded K at a time (a window: the carried state of frame
   k+1 derived from frame k's fluents inside the program), per frame: what
   amortising the fixed cost over several frames would give;
5. the ceiling these imply: frames per second with no host work at all.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import clingo
from clingo import ast
from clingodl import ClingoDLTheory

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "host"))

from situ.bench import _frames, scene_records  # noqa: E402
from situ.config import Config  # noqa: E402
from situ.kb import kb_dir, rewritten_statements  # noqa: E402
from situ.pipeline import Assessor  # noqa: E402
from situ.reasoner import BASE_ARGS  # noqa: E402

RULE_FILES = ["inputs", "domain/lanes", "domain/scene", "domain/order", "domain/spatial", "domain/gaps",
              "domain/free_space", "ec/core", "ec/epistemic", "tasks/takeover", "tasks/lane_change",
              "tasks/awareness"]
# Inside a window the carried state of a frame is the previous frame's fluents.
WINDOW_RULE = "was(W,F,V,T) :- holds_at(W,F,V,P), step(P,T), windowed(T)."


def median_ms(values) -> float:
    return statistics.median(values) * 1000


def trivial_rules(n: int, repeat: int) -> tuple[float, float]:
    """µs per rule: a fresh Control grounding n rules with no facts, and a multi-shot part per call."""
    rules = "\n".join(f"p{i}(X,T) :- q{i}(X,T), r(X,T), not s{i}(X,T). #defined q{i}/2. #defined s{i}/2."
                      for i in range(n)) + "\n#defined r/2.\n"
    fresh = []
    for _ in range(repeat):
        ctl = clingo.Control(["--warn=none"])
        ctl.add("base", [], rules)
        t0 = time.perf_counter()
        ctl.ground([("base", [])])
        fresh.append(time.perf_counter() - t0)
    ctl = clingo.Control(["--warn=none"])
    ctl.add("frame", ["t"], rules.replace("(X,T)", "(X,t)"))
    shots = []
    for t in range(repeat):
        t0 = time.perf_counter()
        ctl.ground([("frame", [clingo.Number(t)])])
        shots.append(time.perf_counter() - t0)
    return median_ms(fresh) * 1000 / n, median_ms(shots) * 1000 / n


def control(statements, extra: str = "", facts=()) -> tuple[clingo.Control, ClingoDLTheory, float]:
    theory = ClingoDLTheory()
    t0 = time.perf_counter()
    ctl = clingo.Control(BASE_ARGS)
    theory.register(ctl)
    with ast.ProgramBuilder(ctl) as builder:
        for s in statements:
            builder.add(s)
    if extra:
        ctl.add("base", [], extra)
    with ctl.backend() as backend:
        for symbol in facts:
            backend.add_rule([backend.add_atom(symbol)])
    return ctl, theory, time.perf_counter() - t0


def ground_solve(statements, facts=(), extra: str = "", repeat: int = 15) -> tuple[float, float, float]:
    """Median ms of: making the Control (KB + facts), grounding, solving."""
    made, grounded, solved = [], [], []
    for _ in range(repeat):
        ctl, theory, t_make = control(statements, extra, facts)
        t0 = time.perf_counter()
        ctl.ground([("base", [])])
        theory.prepare(ctl)
        t1 = time.perf_counter()
        ctl.solve()
        t2 = time.perf_counter()
        made.append(t_make)
        grounded.append(t1 - t0)
        solved.append(t2 - t1)
    return median_ms(made), median_ms(grounded), median_ms(solved)


def recorded_facts(vehicles: int, frames: int, attentive: bool = False) -> list[list[clingo.Symbol]]:
    """The facts of every frame, as the pipeline hands them to the reasoner."""
    road, fs = _frames(scene_records(vehicles, frames, attentive=attentive))
    log: list[list[clingo.Symbol]] = []
    assessor = Assessor(config=Config(), road=road)
    for frame in fs:
        assessor.step(frame)
        log.append(list(assessor.facts))
    return log


def window_facts(log: list[list[clingo.Symbol]], start: int, k: int) -> list[clingo.Symbol]:
    """Frames start..start+k-1 as one program: the host's carried state only for the first."""
    out: list[clingo.Symbol] = []
    for i, facts in enumerate(log[start:start + k]):
        for s in facts:
            if i and s.name == "was":
                continue
            if i and s.name == "now":
                out.append(clingo.Function("windowed", s.arguments))
            out.append(s)
    return list(dict.fromkeys(out))


def shown(statements, facts, extra: str = "") -> set[clingo.Symbol]:
    ctl, theory, _ = control(statements, extra, facts)
    ctl.ground([("base", [])])
    theory.prepare(ctl)
    found: list[set[clingo.Symbol]] = []
    ctl.solve(on_model=lambda m: found.append(set(m.symbols(shown=True))))
    return found[-1]


def same_as_frame_by_frame(log, start: int, k: int) -> bool:
    """The window derives what the frames derive one at a time (main.lp's #show, with the frame)."""
    plain = rewritten_statements(None)
    one_by_one: set[clingo.Symbol] = set()
    for facts in log[start:start + k]:
        one_by_one |= shown(plain, facts)
    return shown(plain, window_facts(log, start, k), WINDOW_RULE) == one_by_one


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--vehicles", type=int, nargs="+", default=[20, 200])
    parser.add_argument("--repeat", type=int, default=15)
    parser.add_argument("--windows", type=int, nargs="+", default=[1, 5, 10])
    args = parser.parse_args()
    r = args.repeat

    print(f"clingo {clingo.__version__}; medians of {r} runs; one process, one core")
    print("1. gringo, trivial rules, no facts (us per rule and ground call):")
    for n in (50, 200, 800):
        fresh, shot = trivial_rules(n, r)
        print(f"   {n:4d} rules: fresh Control {fresh:5.1f} us/rule, multi-shot part {shot:5.1f} us/rule")

    kb = rewritten_statements(None, host_show=True)
    n_rules = sum(1 for s in kb if s.ast_type == ast.ASTType.Rule)
    made, fixed, solved_empty = ground_solve(kb, repeat=r)
    print(f"2. the KB ({n_rules} rules, {len(kb)} statements), no facts: make the Control and add the KB "
          f"{made:5.2f} ms, ground {fixed:5.2f} ms, solve {solved_empty:5.2f} ms")
    for name in RULE_FILES:
        statements = rewritten_statements(str(kb_dir() / f"{name}.lp"))
        _, g, _ = ground_solve(statements, repeat=r)
        rules = sum(1 for s in statements if s.ast_type == ast.ASTType.Rule)
        print(f"   {name:18s} {rules:3d} rules  ground {g:5.2f} ms")

    print("3./4. one frame, and frames grounded K at a time (ms per frame):")
    ceilings = {}
    for vehicles in args.vehicles:
        frames = max(args.windows) + 20
        log = recorded_facts(vehicles, frames)
        start = 10
        _, g1, s1 = ground_solve(kb, log[start], repeat=r)
        print(f"   {vehicles:3d} vehicles: one frame ground {g1:6.2f} ms (data {g1 - fixed:6.2f}), solve {s1:5.2f} ms")
        for k in args.windows:
            facts = window_facts(log, start, k)
            _, gk, sk = ground_solve(kb, facts, extra=WINDOW_RULE, repeat=max(3, r // 3))
            same = "same atoms as frame by frame" if same_as_frame_by_frame(log, start, k) else "DIFFERENT atoms"
            print(f"        window of {k:2d} frames: ground {gk / k:6.2f} solve {sk / k:5.2f} ms per frame ({same})")
        ceilings[vehicles] = 1000.0 / (made + g1 + s1)
    print("5. the ceiling with no host work at all (make + ground + solve of one frame):")
    for vehicles, fps in ceilings.items():
        print(f"   {vehicles:3d} vehicles: {fps:6.1f} frames/s")
    print("measured: grounding and solving the KB on one frame's facts, against the KB with no facts (the fixed "
          "cost), trivial rules and frames grounded K at a time")


if __name__ == "__main__":
    main()
