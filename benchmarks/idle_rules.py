"""Design 4 for issue 17, measured before it is built: ground only the rules whose inputs occur.

    .venv/bin/python benchmarks/idle_rules.py [--vehicles 20 200] [--frames 25]

gringo pays a fixed cost for every rule of every ground call, even for a rule that derives nothing
(grounding_floor.py). A host could leave out of a frame's program the rules that cannot fire: those
with a positive body atom whose predicate has no atom at all in the frame. This measures the most
such a design can save, with an oracle: the frame is solved with the whole KB, and its answer set
says which predicates are empty. Left out are the rules (not the constraints, not the #theory
atoms) with such a predicate in their positive body, except those that read, directly or not, a
predicate of a choice rule: whether those fire is only known after the solve, and leaving them out
lets the solver choose what the whole KB forbids. The shown atoms of what is left are checked equal
to the whole KB's on every frame. Per vehicle count, on the attentive scene: the rules left out per
frame and ground + solve of the whole KB against the KB without them (a fresh Control each,
interleaved frame by frame, medians).
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

from clingo import ast

sys.path.insert(0, str(Path(__file__).resolve().parent))

from split_floor import attentive_facts, head_and_body, signatures, solve, stages  # noqa: E402


def positive_predicates(statement) -> set[tuple[str, int]]:
    """The predicates of the plain positive atoms of a rule's body (not those inside aggregates)."""
    found: set[tuple[str, int]] = set()
    for literal in statement.body:
        if (literal.ast_type == ast.ASTType.Literal and literal.sign == ast.Sign.NoSign
                and literal.atom.ast_type == ast.ASTType.SymbolicAtom):
            found |= signatures(literal)
    return found


def choice_dependent(statements, parts) -> set[tuple[str, int]]:
    """The predicates of choice heads and everything derived from them, directly or not."""
    found: set[tuple[str, int]] = set()
    for s, (derives, _) in zip(statements, parts):
        if s.ast_type == ast.ASTType.Rule and s.head.ast_type != ast.ASTType.Literal:
            found |= derives
    grown = True
    while grown:
        grown = False
        for derives, reads in parts:
            if reads & found and not derives <= found:
                found |= derives
                grown = True
    return found


def triggers(statements) -> list[set[tuple[str, int]]]:
    """Per statement: the predicates any of which, empty, means it cannot fire (empty: always kept)."""
    parts = [head_and_body(s) for s in statements]
    later = choice_dependent(statements, parts)
    out = []
    for s, (_, reads) in zip(statements, parts):
        head = getattr(s, "head", None)
        keep = (s.ast_type != ast.ASTType.Rule or reads & later
                or head.ast_type == ast.ASTType.TheoryAtom
                or (head.ast_type == ast.ASTType.Literal and head.atom.ast_type == ast.ASTType.BooleanConstant))
        out.append(set() if keep else positive_predicates(s))
    return out


def measure(vehicles: int, frames: int):
    """(statements, rules left out per frame, ms whole per frame, ms without them per frame)."""
    statements = stages()[0]
    needs = triggers(statements)
    left_out, whole_ms, less_ms = [], [], []
    for facts in attentive_facts(vehicles, frames):
        _, (atoms, shown) = solve(statements, facts)
        present = {(a.name, len(a.arguments)) for a in (*atoms, *facts)}
        kept = [s for s, need in zip(statements, needs) if need <= present]
        t_less, (_, shown_less) = solve(kept, facts)
        t_whole, _ = solve(statements, facts)          # again, right beside it: the machine is noisy
        if set(shown_less) != set(shown):
            raise SystemExit(f"{vehicles} vehicles: without the rules that cannot fire, the shown atoms differ")
        left_out.append(len(statements) - len(kept))
        whole_ms.append(t_whole * 1000)
        less_ms.append(t_less * 1000)
    return len(statements), left_out, whole_ms, less_ms


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--vehicles", type=int, nargs="+", default=[20, 200])
    parser.add_argument("--frames", type=int, default=25)
    args = parser.parse_args()
    for n in args.vehicles:
        total, left_out, whole, less = measure(n, args.frames)
        w, l = statistics.median(whole), statistics.median(less)
        print(f"{n:4d} vehicles: {min(left_out)}-{max(left_out)} of {total} statements cannot fire on these "
              f"{len(left_out)} frames; whole KB {w:6.1f} ms, without them {l:6.1f} ms ({w / l:.2f}x), "
              "same shown atoms")
    print("measured: grounding the whole KB per frame, against the KB without the statements that cannot fire "
          "on these frames")


if __name__ == "__main__":
    main()
