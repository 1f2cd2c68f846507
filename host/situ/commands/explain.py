"""`situ explain RECORDING --frame N`: a readable account of one frame for a domain expert.

Each divergence in priority order with its message, its causes (the KB's because/4 and
detail/6, tasks/explain.lp) and the atoms of the frame's answer set it rests on: every atom that
mentions its element (the vehicle, gap or lane change), grouped by predicate.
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


def mentions(symbol, target) -> bool:
    """Does the term `symbol` contain `target` (the symbol itself or any argument, recursively)?"""
    import clingo

    if symbol == target:
        return True
    return symbol.type == clingo.SymbolType.Function and any(mentions(a, target) for a in symbol.arguments)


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


def account(assessment, atoms, limit: int = 12) -> str:
    """The text of `situ explain` for one assessed frame and its answer set."""
    from ..assessment import text

    lines = [f"frame {assessment.frame}, t = {assessment.t:.2f} s"]
    aw = assessment.awareness
    lines.append("  " + "  ".join(f"{k.upper()} {'no task' if v is None else f'{v:.3f}'}"
                                  for k, v in aw.scores.items())
                 + f"   attention target: {aw.attention_target or 'none'}")
    divergences = {(text(a.arguments[0]), text(a.arguments[1])): a.arguments[1]
                   for a in atoms if a.name == "divergence" and len(a.arguments) == 4}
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
        element = divergences.get((d.kind, d.element))
        if element is None:
            continue
        grouped: dict[str, list[str]] = {}
        for a in atoms:
            if a.name != "divergence" and mentions(a, element):
                grouped.setdefault(f"{a.name}/{len(a.arguments)}", []).append(str(a))
        lines.append("   rests on:")
        for signature in sorted(grouped):
            found = sorted(grouped[signature])
            shown = found if limit <= 0 else found[:limit]
            more = f" … and {len(found) - len(shown)} more" if len(found) > len(shown) else ""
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
        for record in read_records(args.recording):
            result = assessor.feed(record)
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
    sys.stdout.write(account(found, full_model(assessor.facts, config.consts), args.atoms))
    return 0
