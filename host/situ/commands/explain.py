"""`situ explain RECORDING --frame N`: a readable account of one frame for a domain expert.

Each divergence in priority order with its message, its causes (the KB's because/4 and
detail/6, tasks/explain.lp) and the atoms of the frame's answer set it rests on, grouped by
predicate: the body literals of the KB rule instances that derived the divergence and each of its
causes (see `support`), read from the KB's own rules, not chosen by the host.
"""

from __future__ import annotations

import sys


def register(sub) -> None:
    p = sub.add_parser("explain", help="explain one frame: each divergence, its causes and the atoms they rest on")
    p.add_argument("recording", help="an input recording (JSON lines or a bag)")
    p.add_argument("--frame", type=int, required=True, help="frame number (0-based, as in the output)")
    p.add_argument("--lang", default="en", help="language of the messages (kb/messages/LANG.ini; default en)")
    p.add_argument("-c", "--const", action="append", default=[], metavar="NAME=VALUE",
                   help="override a KB #const (repeatable)")
    p.add_argument("--atoms", type=int, default=12, metavar="N",
                   help="at most N atoms per predicate under 'rests on' (default 12; 0: all)")
    p.set_defaults(func=run)


SUPPORT = "__situ_support"
#: What `situ explain` explains: the divergences and their causes (the KB's output interface,
#: docs/KB.md; the kinds and causes inside them are the KB's).
EXPLAINED = ("divergence", "because")


def documented_predicates() -> frozenset[str]:
    """The predicates of the KB's vocabulary: those with a `%*! name(...)` doc block (docs/KB.md)."""
    import re

    from ..kb import kb_dir

    names = set()
    for file in kb_dir().rglob("*.lp"):
        if "tests" not in file.relative_to(kb_dir()).parts:
            names.update(re.findall(r"^%\*!\s*([a-z_][A-Za-z0-9_']*)\(", file.read_text(encoding="utf-8"), re.M))
    return frozenset(names)


def _support_rule(statement, index: int, heads):
    """For a KB rule `H :- B.` whose head predicate is in `heads`: the rule
    `__situ_support(I, H, (L1,...,Lk)) :- B.`, its positive body atoms and its negative literals (as
    __situ_not(A)) in the tuple; None for any other statement (or a body with theory atoms, which need
    the difference-logic theory to be evaluated)."""
    from clingo import ast

    if statement.ast_type != ast.ASTType.Rule or statement.head.ast_type != ast.ASTType.Literal:
        return None
    atom = statement.head.atom
    if atom.ast_type != ast.ASTType.SymbolicAtom or atom.symbol.ast_type != ast.ASTType.Function:
        return None
    if atom.symbol.name not in heads or statement.head.sign != ast.Sign.NoSign:
        return None
    parts = []
    for literal in statement.body:
        if literal.ast_type != ast.ASTType.Literal:
            continue                  # an aggregate or a conditional literal: a condition, not an atom
        if literal.atom.ast_type == ast.ASTType.TheoryAtom:
            return None
        if literal.atom.ast_type != ast.ASTType.SymbolicAtom:
            continue                  # a comparison
        term = literal.atom.symbol
        if literal.sign == ast.Sign.NoSign:
            parts.append(term)
        elif literal.sign == ast.Sign.Negation and "_" not in {str(v) for v in _variables(term)}:
            parts.append(ast.Function(term.location, "__situ_not", [term], 0))
    loc = statement.location
    head = ast.Function(loc, SUPPORT, [ast.SymbolicTerm(loc, _number(index)), atom.symbol,
                                       ast.Function(loc, "", parts, 0)], 0)
    return ast.Rule(loc, ast.Literal(loc, ast.Sign.NoSign, ast.SymbolicAtom(head)), statement.body)


def _number(n: int):
    import clingo

    return clingo.Number(n)


def _variables(term):
    from clingo import ast

    found = []

    class Collect(ast.Transformer):
        def visit_Variable(self, v):
            found.append(v.name)
            return v

    Collect()(term)
    return found


def support(atoms, consts) -> dict:
    """For each divergence and cause of the answer set `atoms`, and each atom of a helper predicate
    (one with no doc block: not in docs/KB.md's vocabulary): the literals of the bodies of the KB
    rule instances that derive it, evaluated on the answer set. {atom: set of (negated, atom)}."""
    import clingo
    from clingo import ast

    from ..kb import rewritten_statements

    heads = set(EXPLAINED) | ({a.name for a in atoms} - documented_predicates())
    ctl = clingo.Control(["--warn=none", *[a for k, v in sorted(consts.items()) for a in ("-c", f"{k}={v}")]])
    with ast.ProgramBuilder(ctl) as builder:
        for index, statement in enumerate(rewritten_statements()):
            if statement.ast_type == ast.ASTType.Definition:     # the #const the rules use
                builder.add(statement)
                continue
            rule = _support_rule(statement, index, heads)
            if rule is not None:
                builder.add(rule)
    with ctl.backend() as backend:
        for symbol in atoms:
            backend.add_rule([backend.add_atom(symbol)])
    ctl.ground([("base", [])])
    found: dict = {}
    for sa in ctl.symbolic_atoms.by_signature(SUPPORT, 3):
        _, head, body = sa.symbol.arguments
        found.setdefault(head, set()).update(
            (True, b.arguments[0]) if b.name == "__situ_not" else (False, b)
            for b in body.arguments)
    return found


def rests_on(target, supports) -> set:
    """The literals `target` rests on: those of the rules that derived it, with the atoms of
    helper predicates replaced by what they rest on in turn (so the list speaks the KB's
    documented vocabulary and the input), the divergences and causes themselves left out."""
    out, seen, todo = set(), {target}, [target]
    while todo:
        for negated, atom in supports.get(todo.pop(), ()):
            if not negated and atom in supports and atom.name not in EXPLAINED:
                if atom not in seen:      # a helper: what it rests on instead
                    seen.add(atom)
                    todo.append(atom)
            elif atom.name not in EXPLAINED:
                out.add((negated, atom))
    return out


def full_model(facts, consts):
    """Every atom of the frame's answer set (the KB solved as the host solves it, nothing hidden)."""
    import clingo
    from clingo import ast
    from clingodl import ClingoDLTheory

    from ..kb import rewritten_statements
    from ..reasoner import BASE_ARGS

    theory = ClingoDLTheory()
    ctl = clingo.Control(BASE_ARGS + [a for k, v in sorted(consts.items()) for a in ("-c", f"{k}={v}")])
    theory.register(ctl)
    with ast.ProgramBuilder(ctl) as builder:
        for statement in rewritten_statements():
            builder.add(statement)
    with ctl.backend() as backend:
        for symbol in facts:
            backend.add_rule([backend.add_atom(symbol)])
    ctl.ground([("base", [])])
    theory.prepare(ctl)
    atoms: list = []

    def on_model(m):
        atoms[:] = m.symbols(atoms=True)

    ctl.solve(on_model=on_model)
    return atoms


def account(assessment, atoms, limit: int = 12, consts=None) -> str:
    """The text of `situ explain` for one assessed frame and its answer set."""
    from ..assessment import text

    lines = [f"frame {assessment.frame}, t = {assessment.t:.2f} s"]
    aw = assessment.awareness
    lines.append("  " + "  ".join(f"{k.upper()} {'no task' if v is None else f'{v:.3f}'}"
                                  for k, v in aw.scores.items())
                 + f"   attention target: {aw.attention_target or 'none'}")
    divergences = {(text(a.arguments[0]), text(a.arguments[1])): a
                   for a in atoms if a.name == "divergence" and len(a.arguments) == 4}
    supports = support(atoms, consts or {})
    if not aw.divergences:
        lines.append("  no divergences: the driver's picture matches the sensed scene")
    for i, d in enumerate(aw.divergences, 1):
        lines.append("")
        lines.append(f"{i}. {d.kind} {d.element} (priority {d.priority})")
        if d.message:
            lines.append(f"   message: {d.message}")
        for cause in d.because:
            details = ", ".join(f"{k} = {v}" for k, v in cause.items() if k != "kind")
            lines.append(f"   because: {cause['kind']}" + (f" ({details})" if details else ""))
        found = divergences.get((d.kind, d.element))
        if found is None:
            continue
        kind, element = found.arguments[0], found.arguments[1]
        literals = rests_on(found, supports)
        for a in atoms:               # and what its causes rest on
            if a.name == "because" and len(a.arguments) == 4 and a.arguments[0] == kind and a.arguments[1] == element:
                literals |= rests_on(a, supports)
        grouped: dict[str, list[str]] = {}
        for negated, a in literals:
            grouped.setdefault(f"{'not ' if negated else ''}{a.name}/{len(a.arguments)}", []).append(
                f"{'not ' if negated else ''}{a}")
        lines.append("   rests on:")
        for signature in sorted(grouped):
            listed = sorted(grouped[signature])
            shown = listed if limit <= 0 else listed[:limit]
            more = f" … and {len(listed) - len(shown)} more" if len(listed) > len(shown) else ""
            lines.append(f"     {signature}: {' '.join(shown)}{more}")
    return "\n".join(lines) + "\n"


def run(args) -> int:
    from ..config import Config
    from ..frame import FrameError
    from ..messages import MessageError
    from ..pipeline import Assessor
    from ..sources import read_records
    from .run import frame_problem, parse_consts, recording_problem

    problem = (recording_problem("situ explain", args.recording)
               or frame_problem("situ explain", args.recording, args.frame))
    if problem:                   # missing, a directory, a file of assessments, no such frame: as situ run says it
        print(problem, file=sys.stderr)
        return 2
    try:
        config = Config(consts=parse_consts(args.const), language=args.lang)
        assessor = Assessor(config=config, source=args.recording)
    except (ValueError, MessageError) as err:
        print(f"situ explain: {err}", file=sys.stderr)
        return 2
    found = None
    try:
        from ..progress import Progress

        with Progress(f"situ explain: up to frame {args.frame}", args.frame + 1) as progress:
            for record in read_records(args.recording):
                result = assessor.feed(record)
                progress.update(assessor.frames_seen)
                if result is not None and result.frame == args.frame:
                    found = result
                    break
    except FrameError as err:
        print(f"situ explain: bad input: {err}", file=sys.stderr)
        return 1
    except OSError as err:
        print(f"situ explain: {err}", file=sys.stderr)
        return 2
    if found is None:
        print(f"situ explain: {args.recording} has no frame {args.frame} "
              f"(it has {assessor.frames_seen}, numbered from 0)", file=sys.stderr)
        return 1
    sys.stdout.write(account(found, full_model(assessor.facts, config.consts), args.atoms, config.consts))
    return 0
