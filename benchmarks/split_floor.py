"""Design 3 for issue 17, measured before it is built: the KB split along the carried state.

    .venv/bin/python benchmarks/split_floor.py [--vehicles 20 200] [--frames 40] [--repeat 3]
                                               [--leave-out tasks/explain.lp tasks/sagat.lp]

What a frame hands the next (situ.pipeline.Assessor._carry reads holds_at/4, sense/2 and memory/3)
depends on part of the KB only: the rules that derive those predicates and, transitively, every
predicate their bodies mention (the carry stage). The other rules (the output stage) read the frame's
facts and the carry stage's atoms, and no later frame reads what they derive. So the output stages of
different frames are independent of each other: the carry stage of frame t+1 can run beside the
output stage of frame t in another process, which has its own symbol table (parallel_grounding.py:
two threads share one). On 2 cores this is the most a host can overlap, whatever it does.

For each vehicle count, on the frames of the attentive scene (every vehicle fixated every 4 frames):
  1. the split: rules per stage; that the two stages' shown atoms together are the whole KB's;
  2. per frame, one process: the whole KB, the carry stage, the output stage (a fresh Control each:
     add the KB's statements, the facts, ground, solve);
  3. two processes at once, ms per frame: (a) one runs every carry stage, the other every output
     stage; (b) balanced: one runs every carry stage and the odd frames' output stages, the other the
     even frames' output stages. This is the design's floor on this machine, with no host work.
With --leave-out, the same for a KB without those rule files (what a smaller default output, e.g.
explanations and SAGAT only on request, would give on top of the split).
"""

from __future__ import annotations

import argparse
import multiprocessing
import statistics
import sys
import time
from pathlib import Path

import clingo
from clingo import ast

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "host"))

from grounding_floor import control, recorded_facts  # noqa: E402  (benchmarks/, next to this script)
from situ.kb import rewritten_statements  # noqa: E402

CARRIED = {("holds_at", 4), ("sense", 2), ("memory", 3)}   # what Assessor._carry reads from a model


def signatures(node) -> set[tuple[str, int]]:
    """The predicates of every atom under an AST node."""
    found: set[tuple[str, int]] = set()

    class Visit(ast.Transformer):
        def visit_SymbolicAtom(self, atom):
            term = atom.symbol
            if term.ast_type == ast.ASTType.Function and not term.external:
                found.add((term.name, len(term.arguments)))
            elif term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function:
                found.add((term.symbol.name, len(term.symbol.arguments)))
            return atom

    Visit()(node)
    return found


def head_and_body(statement) -> tuple[set, set]:
    """The predicates a statement derives, and those it reads (the conditions of a head included)."""
    if statement.ast_type == ast.ASTType.Rule:
        head = statement.head
        if head.ast_type == ast.ASTType.Literal:
            derives = signatures(head)
            reads = set()
        else:                           # a choice, disjunction or theory atom: conditions are read
            derives, reads = set(), set()
            for element in getattr(head, "elements", []):
                literal = getattr(element, "literal", None)
                if literal is not None:
                    derives |= signatures(literal)
                for condition in getattr(element, "condition", []):
                    reads |= signatures(condition)
            if head.ast_type == ast.ASTType.TheoryAtom:
                reads |= signatures(head)
        for literal in statement.body:
            reads |= signatures(literal)
        return derives, reads
    if statement.ast_type == ast.ASTType.Heuristic:
        return set(), signatures(statement.atom) | set().union(*(signatures(b) for b in statement.body))
    if statement.ast_type in (ast.ASTType.ShowTerm, ast.ASTType.Minimize):
        return set(), set().union(*(signatures(b) for b in statement.body))
    return set(), set()                 # #const, #defined, #theory, #program, #show p/n: in both stages


def split(statements):
    """(carry stage, output stage, the predicates the carry stage derives)."""
    parts = [head_and_body(s) for s in statements]
    need, carry = set(CARRIED), set()
    grown = True
    while grown:
        grown = False
        for i, (derives, reads) in enumerate(parts):
            if i not in carry and derives & need:
                carry.add(i)
                need |= reads
                grown = True
    derived = set().union(*(parts[i][0] for i in carry))
    carry_stage, output_stage = [], []
    for i, s in enumerate(statements):
        derives, reads = parts[i]
        if i in carry:
            carry_stage.append(s)
        elif derives:
            output_stage.append(s)
        elif not reads:                 # a directive: both
            carry_stage.append(s)
            output_stage.append(s)
        elif reads <= derived and s.ast_type == ast.ASTType.ShowTerm:
            carry_stage.append(s)
        else:
            output_stage.append(s)
    return carry_stage, output_stage, derived


def stages(leave_out=()):
    """The whole KB (less the rule files in leave_out, e.g. tasks/explain.lp) and its two stages."""
    statements = rewritten_statements(None, host_show=True)
    if leave_out:
        statements = tuple(s for s in statements
                           if not any(s.location.begin.filename.endswith("/" + f) for f in leave_out))
    carry, output, derived = split(statements)
    return statements, carry, output, derived


def solve(statements, facts) -> tuple[float, tuple]:
    """Seconds to make a Control, add statements and facts, ground and solve; and the model."""
    t0 = time.perf_counter()
    ctl, theory, _ = control(statements, facts=facts)
    ctl.ground([("base", [])])
    theory.prepare(ctl)
    found = []
    ctl.solve(on_model=lambda m: found.append((m.symbols(atoms=True), m.symbols(shown=True))))
    return time.perf_counter() - t0, found[-1]


def attentive_facts(vehicles: int, frames: int) -> list[list[clingo.Symbol]]:
    """Each frame's facts on the attentive scene (every vehicle fixated every 4 frames)."""
    return recorded_facts(vehicles, frames, attentive=True)


def jobs(vehicles: int, frames: int, leave_out=()):
    """Per frame: its facts, and the output stage's facts (the frame's and the carry stage's atoms);
    checks on each that the two stages show together what the whole KB shows."""
    statements, carry, output, derived = stages(leave_out)
    per_frame = []
    for facts in attentive_facts(vehicles, frames):
        _, (_, whole) = solve(statements, facts)
        _, (carry_atoms, carry_shown) = solve(carry, facts)
        inputs = list(dict.fromkeys(facts + [a for a in carry_atoms if (a.name, len(a.arguments)) in derived]))
        _, (_, output_shown) = solve(output, inputs)
        if set(whole) != set(carry_shown) | set(output_shown):
            raise SystemExit(f"{vehicles} vehicles: the stages do not show what the whole KB shows")
        per_frame.append(([str(s) for s in facts], [str(s) for s in inputs]))
    return tuple(sum(s.ast_type == ast.ASTType.Rule for s in x) for x in (statements, carry, output)), per_frame


def run_jobs(work, leave_out, start, results) -> None:
    """In a child: solve each (stage, facts) of `work` after the start barrier; the wall seconds."""
    statements, carry, output, _ = stages(leave_out)
    by_name = {"whole": statements, "carry": carry, "output": output}
    parsed = [(by_name[name], [clingo.parse_term(s) for s in facts]) for name, facts in work]
    start.wait()
    t0 = time.perf_counter()
    for program, facts in parsed:
        solve(program, facts)
    results.put(time.perf_counter() - t0)


def at_once(works, leave_out=()) -> float:
    """Wall seconds of the works, each in its own process, started together."""
    ctx = multiprocessing.get_context("spawn")
    start, results = ctx.Barrier(len(works)), ctx.Queue()
    procs = [ctx.Process(target=run_jobs, args=(w, leave_out, start, results)) for w in works]
    for p in procs:
        p.start()
    walls = [results.get() for _ in procs]
    for p in procs:
        p.join()
    return max(walls)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--vehicles", type=int, nargs="+", default=[20, 200])
    parser.add_argument("--frames", type=int, default=40)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--leave-out", nargs="+", default=[], metavar="FILE",
                        help="rule files to leave out of the KB, e.g. tasks/explain.lp tasks/sagat.lp: "
                             "the floor of a smaller default output")
    args = parser.parse_args()
    if args.leave_out:
        print("the KB without " + ", ".join(args.leave_out))
    print(f"clingo {clingo.__version__}; attentive scene, {args.frames} frames; ms per frame, medians of "
          f"{args.repeat} round-robin runs; a fresh Control per stage and frame (make, add the KB and the "
          "facts, ground, solve)")
    for n in args.vehicles:
        (whole_rules, carry_rules, output_rules), per_frame = jobs(n, args.frames, args.leave_out)
        k = len(per_frame)
        whole = [("whole", f) for f, _ in per_frame]
        carry = [("carry", f) for f, _ in per_frame]
        output = [("output", o) for _, o in per_frame]
        configs = {"whole": (whole,), "carry": (carry,), "output": (output,), "pipelined": (carry, output),
                   "balanced": (carry + output[1::2], output[0::2])}
        runs = {name: [] for name in configs}
        for _ in range(args.repeat):        # round robin: a slow minute of the machine hits them all
            for name, works in configs.items():
                runs[name].append(at_once(works, args.leave_out) * 1000 / k)
        ms = {name: statistics.median(v) for name, v in runs.items()}
        print(f"{n:4d} vehicles: rules whole {whole_rules}, carry stage {carry_rules}, output stage "
              f"{output_rules}; the stages show together what the whole KB shows on all {k} frames")
        print(f"     one process:   whole KB {ms['whole']:6.1f}   carry stage {ms['carry']:6.1f}   "
              f"output stage {ms['output']:6.1f}   both stages {ms['carry'] + ms['output']:6.1f}")
        print(f"     two processes: carry beside output {ms['pipelined']:6.1f} ({ms['whole'] / ms['pipelined']:.2f}x "
              f"the whole KB), balanced {ms['balanced']:6.1f} ({ms['whole'] / ms['balanced']:.2f}x)  "
              f"= at most {1000 / min(ms['pipelined'], ms['balanced']):.0f} frames/s with no host work")
    print("measured: ms per frame of the KB split into a carry and an output stage, in one process and in two, "
          "against the whole KB in one process")


if __name__ == "__main__":
    main()
