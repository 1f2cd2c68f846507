"""What each rule of the KB costs to ground on one frame: a profiler for KB authors.

    .venv/bin/python benchmarks/rule_costs.py FACTS.lp [--top 25] [--repeat 9] [--as-written]

FACTS.lp is one frame's facts (`situ facts --frame N RECORDING --out FACTS.lp`). The frame is
solved once with the whole KB; then every rule (and #show term, #heuristic, #minimize) is grounded
on its own, with every atom of that answer set given as a fact, so its time is the work of that
rule alone on this frame's data (its own fixed cost included). Prints the total per rule file and
the most expensive rules, medians of --repeat runs. The host's form of the KB is profiled (its
anonymous variables named, see situ.kb); --as-written profiles the files as they are.

gringo has no per-rule profile of its own; this is how the row/7 join in domain/order.lp (6.4 of
43.6 ms at 200 vehicles) and the cost of anonymous variables were found (benchmarks/RESULTS.md).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path

import clingo
from clingo import ast

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "host"))

from grounding_floor import control  # noqa: E402  (benchmarks/, next to this script)
from situ.kb import kb_dir, rewritten_statements  # noqa: E402

PROFILED = (ast.ASTType.Rule, ast.ASTType.ShowTerm, ast.ASTType.Heuristic, ast.ASTType.Minimize)


def answer_set(statements, facts: str) -> list[clingo.Symbol]:
    ctl, theory, _ = control(statements, extra=facts)
    ctl.ground([("base", [])])
    theory.prepare(ctl)
    atoms: list[clingo.Symbol] = []
    ctl.solve(on_model=lambda m: atoms.extend(m.symbols(atoms=True)))
    return atoms


def ground_ms(statements, atoms, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        ctl, _, _ = control(statements, facts=atoms)
        t0 = time.perf_counter()
        ctl.ground([("base", [])])
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1000


def where(statement) -> str:
    path = Path(statement.location.begin.filename)
    try:
        path = path.relative_to(kb_dir())
    except ValueError:
        pass
    return f"{path}:{statement.location.begin.line}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("facts", help="one frame's facts (situ facts --frame N RECORDING)")
    parser.add_argument("--top", type=int, default=25, help="list this many of the most expensive rules")
    parser.add_argument("--repeat", type=int, default=9)
    parser.add_argument("--as-written", action="store_true", help="do not name the anonymous variables")
    args = parser.parse_args()

    statements = rewritten_statements(None, name_anonymous=not args.as_written)
    atoms = answer_set(statements, Path(args.facts).read_text(encoding="utf-8"))
    theory = [s for s in statements if s.ast_type == ast.ASTType.TheoryDefinition]
    base = ground_ms(theory, atoms, args.repeat)
    costs = [(ground_ms(theory + [s], atoms, args.repeat) - base, where(s), str(s))
             for s in statements if s.ast_type in PROFILED]

    print(f"{args.facts}: {len(atoms)} atoms in the answer set; {len(costs)} rules, "
          f"{sum(c for c, _, _ in costs):.2f} ms in all (medians of {args.repeat})")
    by_file: dict[str, float] = defaultdict(float)
    for cost, place, _ in costs:
        by_file[place.rsplit(":", 1)[0]] += cost
    for name, cost in sorted(by_file.items(), key=lambda kv: -kv[1]):
        print(f"  {cost:7.2f} ms  {name}")
    print(f"the {args.top} most expensive rules:")
    for cost, place, text in sorted(costs, reverse=True)[:args.top]:
        print(f"  {cost:6.2f} ms  {place:28s} {text[:110]}")
    print("measured: grounding each rule alone on the answer set's atoms, against the theory definitions alone "
          "(its cost is the difference)")


if __name__ == "__main__":
    main()
