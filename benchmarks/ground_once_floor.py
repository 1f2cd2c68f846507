"""Issue 24: the floor of "ground once, solve many" (DESIGN §8), on the attentive scene's frames.

    .venv/bin/python benchmarks/ground_once_floor.py [--vehicles 20 200] [--at 4 60] [--repeat 5]

The design: the finite, qualitative layers are ground once per drive over `#external` inputs and
each frame is solved under assumptions; what computes with numbers (positions, speeds, clocks)
is ground per frame, since numbers cannot be externals. This measures the most such a design
can buy on today's KB, with the split made from the rules themselves:

  numeric      a statement with arithmetic (X+Y, -X, intervals), a comparison (X < Y), a
               #sum/#min/#max aggregate or a theory atom (&diff) is ground per frame (with the
               #heuristic and #maximize statements that steer the projection's choices), and so is
               every statement that derives a predicate such a statement reads (gringo needs its
               atoms to ground it): the per-frame part P
  qualitative  the rest, G: ground once, reading P's atoms and the frame's facts as externals

Per frame (CPU ms, time.process_time, medians of `repeat` round-robin runs):

  whole        today: one fresh Control, the host's program (no SAGAT) + facts, ground + solve
  per-frame    a fresh Control of P + the facts, ground + solve (its atoms are G's externals)
  solve G      G ground once beforehand over this frame's externals (the best case: every frame
               would have the same domain), then each frame: assign the externals (true), solve,
               copy the shown atoms out
  floor        per-frame + solve G: a frame of the design, less the host's work of assigning

  numeric only the statements that compute with numbers themselves, ground over every atom the
               whole program derives on the frame, given as facts: a lower bound on any design
               that grounds them per frame (the "sandwich": numbers in, the qualitative layers
               ground once, numbers out, each numeric statement ground per frame reading the
               qualitative atoms); sandwich = numeric only + solve G

The shown atoms of per-frame and solve G together are checked against whole's (SystemExit if
they differ), so the split is a faithful one. The speed-up bound is whole / floor.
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
sys.path.insert(0, str(Path(__file__).resolve().parent))

from staged_floor import frames_facts  # noqa: E402
from situ.reasoner import BASE_ARGS, Reasoner  # noqa: E402
from situ.stages import _DIRECTIVES, head_and_body, needed  # noqa: E402

NOWHERE = ast.Location(ast.Position("<bench>", 1, 1), ast.Position("<bench>", 1, 1))
ALL = object()       # ground_solve(keep_atoms=ALL): every atom of the model
NUMERIC_AGGREGATES = {ast.AggregateFunction.Sum, ast.AggregateFunction.SumPlus,
                      ast.AggregateFunction.Min, ast.AggregateFunction.Max}


NUMERIC_NODES = {ast.ASTType.BinaryOperation, ast.ASTType.UnaryOperation, ast.ASTType.Interval,
                 ast.ASTType.Comparison, ast.ASTType.TheoryAtom}
AGGREGATES = {ast.ASTType.BodyAggregate, ast.ASTType.HeadAggregate}


def nodes(node):
    """Every AST node under `node`, itself included."""
    yield node
    for key in node.child_keys:
        child = getattr(node, key)
        for c in (child if isinstance(child, ast.ASTSequence) else [child]):
            if isinstance(c, ast.AST):
                yield from nodes(c)


def computes_with_numbers(statement) -> bool:
    """Arithmetic, a comparison, a #sum/#min/#max aggregate or a theory atom anywhere in it."""
    return any(n.ast_type in NUMERIC_NODES or (n.ast_type in AGGREGATES and n.function in NUMERIC_AGGREGATES)
               for n in nodes(statement))


def split(statements):
    """(directives, per-frame statements P, ground-once statements G, the predicates P derives, the
    statements that compute with numbers themselves)."""
    directives = [s for s in statements if s.ast_type in _DIRECTIVES]
    rules = [s for s in statements if s.ast_type not in _DIRECTIVES]
    parts = [head_and_body(s) for s in rules]
    # the domain heuristic and optimisation steer the choices of the lane-change projection (numeric)
    steer = (ast.ASTType.Heuristic, ast.ASTType.Minimize)
    per_frame = needed(parts, (), (i for i, s in enumerate(rules) if computes_with_numbers(s) or s.ast_type in steer))
    direct = [s for s in rules if computes_with_numbers(s)]
    p = [rules[i] for i in sorted(per_frame)]
    g = [rules[i] for i in range(len(rules)) if i not in per_frame]
    derived = set().union(*(parts[i][0] for i in per_frame))
    return directives, p, g, derived, direct


def control(statements, extra=()) -> tuple[clingo.Control, ClingoDLTheory]:
    theory = ClingoDLTheory()
    ctl = clingo.Control(BASE_ARGS)
    theory.register(ctl)
    with ast.ProgramBuilder(ctl) as builder:
        for s in statements:
            builder.add(s)
        for s in extra:
            builder.add(s)
    return ctl, theory


def ground_solve(statements, facts, keep_atoms=None):
    """Fresh Control: statements + facts, ground and solve; (shown atoms, atoms of keep_atoms' predicates)."""
    ctl, theory = control(statements)
    with ctl.backend() as backend:
        for symbol in facts:
            backend.add_rule([backend.add_atom(symbol)])
    ctl.ground([("base", [])])
    theory.prepare(ctl)
    shown, kept = [], []

    def on_model(m):
        theory.on_model(m)
        shown.extend(m.symbols(shown=True))
        if keep_atoms is not None:
            kept.extend(s for s in m.symbols(atoms=True) if keep_atoms is ALL or (s.name, len(s.arguments)) in keep_atoms)

    ctl.solve(on_model=on_model)
    return shown, kept


def externals(symbols) -> list[ast.AST]:
    return [ast.External(NOWHERE, ast.SymbolicAtom(ast.SymbolicTerm(NOWHERE, s)), [],
                         ast.SymbolicTerm(NOWHERE, clingo.Function("false"))) for s in symbols]


def program() -> list[ast.AST]:
    """The host's program (no SAGAT), each directive once (the stages repeat them)."""
    reasoner = Reasoner()
    seen, unique = set(), []
    for s in list(reasoner.staged.carry) + list(reasoner.staged.output):
        key = str(s)
        if s.ast_type in _DIRECTIVES and key in seen:
            continue
        seen.add(key)
        unique.append(s)
    return unique


def measure(vehicles: int, frames: list[int], repeat: int, parts=None):
    """Per frame: (frame, medians by design, externals); SystemExit if the split's shown atoms are not
    the whole program's."""
    directives, p, g, p_derived, direct = parts if parts is not None else split(program())
    facts = frames_facts(vehicles, frames)
    for frame in frames:
        fs = facts[frame]
        boundary = p_derived | {(s.name, len(s.arguments)) for s in fs}
        whole_shown, every = ground_solve(directives + p + g, fs, keep_atoms=ALL)
        p_shown, p_atoms = ground_solve(directives + p, fs, keep_atoms=boundary)
        # G once, over this frame's externals: P's atoms and the facts
        ext = sorted(set(p_atoms) | set(fs))
        ctl, theory = control(directives + g, externals(ext))
        ctl.ground([("base", [])])
        theory.prepare(ctl)

        def solve_g() -> list[clingo.Symbol]:
            out: list = []
            for s in ext:                  # what the host would do each frame: set the inputs
                ctl.assign_external(s, True)
            ctl.solve(on_model=lambda m: out.extend(m.symbols(shown=True)))
            return out

        split_shown = set(p_shown) | set(solve_g())
        if set(whole_shown) != split_shown:
            missing = set(whole_shown) - split_shown
            raise SystemExit(f"{vehicles} vehicles, frame {frame}: the split differs from the whole program "
                             f"({len(missing)} shown atoms missing, e.g. {sorted(missing)[:3]}; "
                             f"{len(split_shown - set(whole_shown))} extra)")
        times: dict[str, list[float]] = {"whole": [], "per-frame": [], "solve G": [], "numeric only": []}
        for _ in range(repeat):
            t0 = time.process_time()
            ground_solve(directives + p + g, fs)
            t1 = time.process_time()
            ground_solve(directives + p, fs, keep_atoms=boundary)
            t2 = time.process_time()
            solve_g()
            t3 = time.process_time()
            ground_solve(directives + direct, every)
            t4 = time.process_time()
            for k, dt in (("whole", t1 - t0), ("per-frame", t2 - t1), ("solve G", t3 - t2), ("numeric only", t4 - t3)):
                times[k].append(dt * 1000)
        yield frame, {k: statistics.median(v) for k, v in times.items()}, len(ext)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--vehicles", type=int, nargs="+", default=[20, 200])
    parser.add_argument("--at", type=int, nargs="+", default=[4, 60], help="frames (before and after the TOR)")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    parts = split(program())
    directives, p, g, _, direct = parts
    print(f"clingo {clingo.__version__}; the host's program without SAGAT: {len(p) + len(g)} statements, "
          f"{len(p)} per frame (compute with numbers, or feed one that does; {len(direct)} compute with numbers), "
          f"{len(g)} ground once; CPU ms per frame, medians of {args.repeat}")
    for n in args.vehicles:
        for frame, med, externals_n in measure(n, args.at, args.repeat, parts):
            floor = med["per-frame"] + med["solve G"]
            sandwich = med["numeric only"] + med["solve G"]
            print(f"{n:4d} vehicles, frame {frame:3d}: whole {med['whole']:7.1f}  per-frame {med['per-frame']:7.1f}  "
                  f"solve G {med['solve G']:6.1f} ({externals_n} externals)  floor {floor:7.1f} "
                  f"(bound {med['whole'] / floor:4.2f}x)  numeric only {med['numeric only']:6.1f}  "
                  f"sandwich {sandwich:6.1f} (bound {med['whole'] / sandwich:4.2f}x)", flush=True)
    print(f"measured: ground_once_floor.py at {time.strftime('%Y-%m-%d %H:%M')}, "
          f"against: the whole program of the same commit in the same run")


if __name__ == "__main__":
    main()
