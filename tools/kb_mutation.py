#!/usr/bin/env python3
"""Mutation testing of the KB: how much of kb/ do the fixtures of kb/tests/ pin down?

Each mutant changes one rule of the KB (kb/**/*.lp, not kb/tests):

    drop-rule        the rule is removed
    drop-literal     one body literal is removed
    drop-condition   one condition literal of a body aggregate or conditional literal is removed
    flip-comparison  one comparison boundary: < <-> <=, > <-> >=, = <-> !=
    negate-literal   one body atom negated (p -> not p, not p -> p)

and every fixture is solved against it with the harness of kb/tests/test_kb_fixtures.py
(situ.kbtest), the fixtures of the mutated file's own test folder first. A mutant is killed
when a fixture fails (or takes longer than --timeout seconds), invalid when it does not ground
because a rule became unsafe, and survives otherwise: either a fixture is missing or the mutant
is equivalent (it cannot change any answer). Known equivalent mutants are listed in
kb/tests/equivalent_mutants.txt, one a line:

    kb/domain/gaps.lp:12 drop-literal 3 not ego(B) [1a2b3c4d]  # why it changes nothing

i.e. the mutant id as this tool prints it, `#`, the reason. The id is
FILE:LINE OPERATOR WHERE DETAIL [HASH]: WHERE is the body literal's position (1-based;
3.1.2 = literal 3, aggregate element 1, condition 2; g2 = the comparison's second guard),
DETAIL the literal (for drop-rule the rule head; for flip-comparison old -> new) and HASH the
first 8 hex digits of the SHA-1 of the rule as clingo prints it. A listing matches a mutant on
everything but the LINE (which is for humans), so it survives edits elsewhere in the file; it
goes stale when the rule itself changes, and a stale listing is an error, as is a listed
mutant that a fixture kills.

    .venv/bin/python tools/kb_mutation.py                        # the whole KB (make mutation)
    .venv/bin/python tools/kb_mutation.py --file kb/domain/gaps.lp
    .venv/bin/python tools/kb_mutation.py --list                 # the mutants, without running them

Prints the counts, the listed equivalents, the survivors (id and mutated rule) per file and the
score killed / (valid - equivalent); exits 1 when it is below --goal (default 0.95), when a
listing is stale or a listed mutant is killed, 2 when the unmutated KB fails a fixture.
"""

from __future__ import annotations

import argparse
import hashlib
import multiprocessing
import re
import resource
import sys
import time
from collections import Counter, deque
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Iterator

from clingo import ast

from situ import kbtest
from situ.kb import kb_dir, name_anonymous_variables

OPERATORS = ("drop-rule", "drop-literal", "drop-condition", "flip-comparison", "negate-literal")
_C = ast.ComparisonOperator
FLIP = {_C.LessThan: _C.LessEqual, _C.LessEqual: _C.LessThan, _C.GreaterThan: _C.GreaterEqual,
        _C.GreaterEqual: _C.GreaterThan, _C.Equal: _C.NotEqual, _C.NotEqual: _C.Equal}
NEGATE = {ast.Sign.NoSign: ast.Sign.Negation, ast.Sign.Negation: ast.Sign.NoSign,
          ast.Sign.DoubleNegation: ast.Sign.NoSign}
GRACE_S = 1.0   # a worker silent this long after a fixture's timeout is stuck in grounding: killed


# ---------------------------------------------------------------------------
# Mutants


@dataclass
class Mutant:
    number: int
    file: str                   # as shown: relative to the KB directory's parent (kb/domain/gaps.lp)
    path: Path                  # the file, resolved
    line: int
    op: str
    where: str
    detail: str
    rule_hash: str
    original: str               # the rule as clingo prints it
    statement: int              # its index in the KB's statements
    replacement: ast.AST | None  # the mutated rule (None: dropped)

    @property
    def id(self) -> str:
        return f"{self.file}:{self.line} {self.op} {self.where} {self.detail} [{self.rule_hash}]"

    @property
    def key(self) -> tuple[str, str, str, str, str]:
        return self.file, self.op, self.where, _normal(self.detail), self.rule_hash

    @property
    def mutated(self) -> str:
        return str(self.replacement) if self.replacement is not None else "(rule dropped)"


def _normal(text: str) -> str:
    return " ".join(text.split())


def _literal_slots(rule: ast.AST) -> Iterator[tuple[str, tuple[int, ...], ast.AST]]:
    """(where, path, literal) for each body literal and each condition literal inside one."""
    for i, literal in enumerate(rule.body):
        yield str(i + 1), (i,), literal
        if literal.ast_type == ast.ASTType.Literal and literal.atom.ast_type == ast.ASTType.BodyAggregate:
            for e, element in enumerate(literal.atom.elements):
                for k, condition in enumerate(element.condition):
                    yield f"{i + 1}.{e + 1}.{k + 1}", (i, e, k), condition
        elif literal.ast_type == ast.ASTType.ConditionalLiteral:
            for k, condition in enumerate(literal.condition):
                yield f"{i + 1}.{k + 1}", (i, k), condition


def _replace(rule: ast.AST, path: tuple[int, ...], new: ast.AST | None) -> ast.AST:
    """The rule with the literal at path replaced by new (removed when None)."""
    def put(items: list, index: int) -> list:
        items = list(items)
        if new is None:
            del items[index]
        else:
            items[index] = new
        return items

    body = list(rule.body)
    if len(path) == 1:
        return rule.update(body=put(body, path[0]))
    literal = body[path[0]]
    if len(path) == 3:
        aggregate = literal.atom
        elements = list(aggregate.elements)
        element = elements[path[1]]
        elements[path[1]] = element.update(condition=put(element.condition, path[2]))
        body[path[0]] = literal.update(atom=aggregate.update(elements=elements))
    else:
        body[path[0]] = literal.update(condition=put(literal.condition, path[1]))
    return rule.update(body=body)


def rule_mutants(rule: ast.AST) -> Iterator[tuple[str, str, str, ast.AST | None]]:
    """(operator, where, detail, mutated rule or None) of one rule."""
    yield "drop-rule", "-", str(rule.head), None
    for where, path, literal in _literal_slots(rule):
        top = len(path) == 1
        yield ("drop-literal" if top else "drop-condition"), where, str(literal), _replace(rule, path, None)
        if literal.ast_type != ast.ASTType.Literal:
            continue
        atom = literal.atom
        if atom.ast_type == ast.ASTType.Comparison:
            for g, guard in enumerate(atom.guards):
                flipped_guards = list(atom.guards)
                flipped_guards[g] = guard.update(comparison=FLIP[guard.comparison])
                flipped = literal.update(atom=atom.update(guards=flipped_guards))
                at = where + (f"g{g + 1}" if len(atom.guards) > 1 else "")
                yield "flip-comparison", at, f"{literal} -> {flipped}", _replace(rule, path, flipped)
        elif atom.ast_type == ast.ASTType.SymbolicAtom:
            negated = literal.update(sign=NEGATE[literal.sign])
            yield "negate-literal", where, str(literal), _replace(rule, path, negated)


def _below(path: Path, folder: Path) -> bool:
    try:
        path.relative_to(folder)
        return True
    except ValueError:
        return False


def generate(statements: tuple[ast.AST, ...], kb: Path, fixtures: Path,
             files: set[Path] | None = None) -> list[Mutant]:
    """The mutants of every rule of the KB directory (not of the fixtures), in KB order."""
    mutants: list[Mutant] = []
    for index, statement in enumerate(statements):
        if statement.ast_type != ast.ASTType.Rule:
            continue
        path = Path(statement.location.begin.filename).resolve()
        if not _below(path, kb) or _below(path, fixtures) or (files is not None and path not in files):
            continue
        text = str(statement)
        digest = hashlib.sha1(text.encode()).hexdigest()[:8]
        shown = str(path.relative_to(kb.parent))
        for op, where, detail, replacement in rule_mutants(statement):
            mutants.append(Mutant(len(mutants), shown, path, statement.location.begin.line, op, where,
                                  _normal(detail), digest, text, index, replacement))
    return mutants


def mutated_statements(named: tuple[ast.AST, ...], mutant: Mutant) -> list[ast.AST]:
    """The KB as the harness solves it (anonymous variables named) with the mutant in."""
    statements = list(named)
    if mutant.replacement is None:
        del statements[mutant.statement]
    else:
        statements[mutant.statement] = name_anonymous_variables(mutant.replacement)
    return statements


# ---------------------------------------------------------------------------
# The list of known equivalent mutants

_ENTRY = re.compile(r"^(?P<id>.*?)\s+#(?:\s+(?P<reason>.*))?$")
_ID = re.compile(r"^(?P<file>\S+?):(?P<line>\d+)\s+(?P<op>[a-z-]+)\s+(?P<where>\S+)\s+(?P<detail>.+?)"
                 r"\s+\[(?P<hash>[0-9a-f]{8})\]$")


@dataclass
class Listing:
    line: int
    id: str
    reason: str
    key: tuple[str, str, str, str, str]


def read_equivalents(path: Path) -> tuple[list[Listing], list[str]]:
    """The listings of the file and the errors of malformed lines (file:line: ...)."""
    listings: list[Listing] = []
    errors: list[str] = []
    if not path.exists():
        return listings, errors
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        where = f"{kbtest.display(path)}:{number}"
        entry = _ENTRY.match(line)
        if not entry or not (entry.group("reason") or "").strip():
            errors.append(f"{where}: expected `<mutant id> # <reason>`: {line}")
            continue
        m = _ID.match(entry.group("id").strip())
        if not m:
            errors.append(f"{where}: not a mutant id (FILE:LINE OPERATOR WHERE DETAIL [HASH]): {entry.group('id')}")
            continue
        if m.group("op") not in OPERATORS:
            errors.append(f"{where}: unknown operator {m.group('op')!r} (one of {', '.join(OPERATORS)})")
            continue
        key = (m.group("file"), m.group("op"), m.group("where"), _normal(m.group("detail")), m.group("hash"))
        listings.append(Listing(number, entry.group("id").strip(), entry.group("reason").strip(), key))
    return listings, errors


# ---------------------------------------------------------------------------
# Running: worker processes (forked, so they share the parsed KB, fixtures and mutants)

_STATE: dict = {}


def _limit_memory(mb: int) -> None:
    if mb > 0:
        limit = mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def _worker(conn: Connection) -> None:
    """Runs mutants sent by the parent; reports the start of each fixture (the parent kills a
    worker stuck in grounding) and each mutant's result."""
    state = _STATE
    _limit_memory(state["memory_mb"])
    fixtures: list[kbtest.Fixture] = state["fixtures"]
    kills: Counter[int] = Counter()
    while True:
        number = conn.recv()
        if number is None:
            return
        mutant: Mutant = state["mutants"][number]
        statements = mutated_statements(state["named"], mutant)
        own = state["own"].get(mutant.path, [])
        first = set(own)
        rest = sorted((i for i in range(len(fixtures)) if i not in first), key=lambda i: -kills[i])
        result: tuple = ("survived",)
        for i in own + rest:
            conn.send(("start", number, i))
            try:
                outcome = kbtest.solve(fixtures[i], statements, state["timeout"])
            except MemoryError:
                outcome = kbtest.Outcome(error="out of memory")
            if outcome.unsafe:
                message = next(m for m in outcome.messages if "unsafe" in m)
                result = ("invalid", "; ".join(part.strip() for part in message.splitlines()
                                               if "error:" in part or "note:" in part))
                break
            failures = kbtest.outcome_failures(fixtures[i], outcome, state["timeout"])
            if failures:
                kills[i] += 1
                result = ("killed", i, failures[0])
                break
        conn.send(("done", number, result))


class _Slot:
    def __init__(self, context) -> None:
        self.conn, child = context.Pipe()
        self.process = context.Process(target=_worker, args=(child,), daemon=True)
        self.process.start()
        child.close()
        self.mutant: int | None = None
        self.fixture: int | None = None
        self.deadline = float("inf")

    def give(self, number: int | None) -> None:
        self.mutant, self.fixture, self.deadline = number, None, float("inf")
        self.conn.send(number)

    def stop(self) -> None:
        self.process.kill()
        self.process.join()
        self.conn.close()


def run(mutants: list[Mutant], jobs: int, timeout: float, progress: bool) -> dict[int, tuple]:
    """Every mutant's result: ("survived",), ("invalid", message), ("killed", fixture, failure)."""
    context = multiprocessing.get_context("fork")
    todo = deque(m.number for m in mutants)
    results: dict[int, tuple] = {}
    slots = [_Slot(context) for _ in range(max(1, min(jobs, len(todo))))]
    for slot in slots:
        slot.give(todo.popleft() if todo else None)
    start, shown = time.perf_counter(), 0
    fixtures = _STATE["fixtures"]

    def finished(slot: _Slot, result: tuple) -> None:
        results[slot.mutant] = result
        slot.give(todo.popleft() if todo else None)

    while len(results) < len(mutants):
        now = time.monotonic()
        busy = [s for s in slots if s.mutant is not None]
        wake = min((s.deadline for s in busy), default=now + 1.0)
        for conn in wait([s.conn for s in busy], timeout=max(0.0, min(wake - now, 1.0))):
            slot = next(s for s in slots if s.conn is conn)
            try:
                while slot.mutant is not None and conn.poll():      # every message that is there
                    kind, _number, payload = conn.recv()
                    if kind == "start":
                        slot.fixture, slot.deadline = payload, time.monotonic() + timeout + GRACE_S
                    else:
                        finished(slot, payload)
            except (EOFError, OSError):      # the worker died (out of memory?)
                fixture = fixtures[slot.fixture].name if slot.fixture is not None else "?"
                number = slot.mutant
                slots[slots.index(slot)] = replacement = _Slot(context)
                slot.stop()
                replacement.mutant = number
                finished(replacement, ("killed", slot.fixture, f"{fixture}: the worker process died"))
        now = time.monotonic()
        for index, slot in enumerate(slots):
            if slot.mutant is not None and now > slot.deadline:      # stuck in grounding
                number, fixture = slot.mutant, slot.fixture
                slot.stop()
                slots[index] = replacement = _Slot(context)
                replacement.mutant = number
                finished(replacement, ("killed", fixture,
                                       f"{fixtures[fixture].name}: timed out after {timeout} s (grounding)"))
        if progress and len(results) - shown >= max(25, len(mutants) // 20):
            shown = len(results)
            print(f"  {shown}/{len(mutants)} mutants, {time.perf_counter() - start:.0f} s", file=sys.stderr,
                  flush=True)
    for slot in slots:
        if slot.mutant is None:
            slot.process.join(timeout=5)
        slot.stop()
    return results


# ---------------------------------------------------------------------------
# The command


def _arguments(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--kb", type=Path, default=None, help="the KB directory (default: kb/; its main.lp is loaded)")
    parser.add_argument("--fixtures", type=Path, default=None, help="the fixture directory (default: KB/tests)")
    parser.add_argument("--equivalent", type=Path, default=None,
                        help="the list of known equivalent mutants (default: FIXTURES/equivalent_mutants.txt)")
    parser.add_argument("--file", action="append", type=Path, default=None,
                        help="mutate only this KB file (repeatable)")
    parser.add_argument("--jobs", "-j", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--goal", type=float, default=0.95, help="the lowest acceptable score (default 0.95)")
    parser.add_argument("--timeout", type=float, default=5.0,
                        help="seconds a fixture may take on a mutant before the mutant counts as killed (default 5)")
    parser.add_argument("--memory-mb", type=int, default=4096, help="address-space limit of a worker (0: none)")
    parser.add_argument("--list", action="store_true", help="print the mutants without running them")
    parser.add_argument("--verbose", "-v", action="store_true", help="print every mutant's result")
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress lines on standard error")
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    began = time.perf_counter()
    args = _arguments(argv)
    kb = (args.kb or kb_dir()).resolve()
    fixtures_dir = (args.fixtures or kb / "tests").resolve()
    equivalent_file = args.equivalent or fixtures_dir / "equivalent_mutants.txt"
    try:
        plain = kbtest.load_kb(str(kb / "main.lp"), name_anonymous=False)
        named = kbtest.load_kb(str(kb / "main.lp"))
    except kbtest.KBError as error:
        print(f"the KB does not parse:\n{error}", file=sys.stderr)
        return 2
    assert len(plain.statements) == len(named.statements)
    files = None
    if args.file:
        files = {f.resolve() for f in args.file}
        missing = [str(f) for f in sorted(files) if not f.is_file() or not _below(f, kb)]
        if missing:
            print(f"not a KB file: {', '.join(missing)}", file=sys.stderr)
            return 2
    mutants = generate(plain.statements, kb, fixtures_dir, files)
    by_op = Counter(m.op for m in mutants)
    summary = ", ".join(f"{op} {by_op[op]}" for op in OPERATORS if by_op[op])
    rules = len({m.statement for m in mutants})
    if args.list:
        for m in mutants:
            print(m.id)
            print(f"    {m.mutated}")
        print(f"{len(mutants)} mutants of {rules} rules ({summary})")
        return 0

    listings, errors = read_equivalents(equivalent_file)
    if errors:
        print("\n".join(errors), file=sys.stderr)
        return 2

    fixtures = [kbtest.parse_fixture(p) for p in kbtest.fixture_files(fixtures_dir)]
    if not fixtures:
        print(f"no fixtures under {fixtures_dir}", file=sys.stderr)
        return 2
    print(f"KB {kbtest.display(kb / 'main.lp')}: {rules} rules, {len(mutants)} mutants ({summary})")
    t0 = time.perf_counter()
    baseline = []
    for fixture in fixtures:
        baseline += kbtest.check(fixture, named, timeout=args.timeout)
    print(f"fixtures: {len(fixtures)} under {kbtest.display(fixtures_dir)}, all pass on the unmutated KB "
          f"in {time.perf_counter() - t0:.2f} s" if not baseline else "fixtures: the unmutated KB fails:")
    if baseline:
        print("\n".join(baseline))
        return 2

    own: dict[Path, list[int]] = {}
    for m in mutants:
        folder = fixtures_dir / m.path.relative_to(kb).with_suffix("")
        own.setdefault(m.path, [i for i, f in enumerate(fixtures) if _below(f.path.resolve(), folder)])
    _STATE.update(mutants=mutants, named=named.statements, fixtures=fixtures, own=own,
                  timeout=args.timeout, memory_mb=args.memory_mb)
    t1 = time.perf_counter()
    results = run(mutants, args.jobs, args.timeout, progress=not args.quiet)
    run_s = time.perf_counter() - t1

    # the listings: which mutants they name, and the stale ones
    selected = {str(f.relative_to(kb.parent)) for f in files} if files is not None else set()
    by_key: dict[tuple, list[Mutant]] = {}
    for m in mutants:
        by_key.setdefault(m.key, []).append(m)
    equivalent: dict[int, Listing] = {}
    problems: list[str] = []
    where = kbtest.display(equivalent_file)
    for listing in listings:
        if files is not None and listing.key[0] not in selected:
            continue                           # about a file not mutated this time
        named_mutants = by_key.get(listing.key, [])
        if not named_mutants:
            problems.append(f"{where}:{listing.line}: stale: no such mutant any more: {listing.id}")
        for m in named_mutants:
            outcome = results[m.number]
            if outcome[0] == "killed":
                problems.append(f"{where}:{listing.line}: listed as equivalent but killed by "
                                f"{outcome[2]}: {m.id}")
            elif outcome[0] == "invalid":
                problems.append(f"{where}:{listing.line}: listed as equivalent but invalid ({outcome[1]}): {m.id}")
            else:
                equivalent[m.number] = listing

    # the report
    status = {m.number: ("equivalent" if m.number in equivalent else results[m.number][0]) for m in mutants}
    if args.verbose:
        print("\nevery mutant:")
        for m in mutants:
            result = results[m.number]
            extra = f"  ({result[2]})" if result[0] == "killed" else f"  ({result[1]})" if result[0] == "invalid" else ""
            print(f"  {status[m.number]:10} {m.id}{extra}")
    files_shown = list(dict.fromkeys(m.file for m in mutants))
    print(f"\n{'file':34} {'mutants':>7} {'invalid':>7} {'killed':>7} {'equiv':>5} {'survived':>8} {'score':>6}")
    for file in files_shown:
        count = Counter(status[m.number] for m in mutants if m.file == file)
        total = sum(count.values())
        valid = total - count["invalid"] - count["equivalent"]
        score = count["killed"] / valid if valid else 1.0
        print(f"{file:34} {total:7} {count['invalid']:7} {count['killed']:7} {count['equivalent']:5} "
              f"{count['survived']:8} {score:6.2f}")

    if equivalent:
        print(f"\nequivalent (listed in {where}): {len(equivalent)}")
        for m in mutants:
            if m.number in equivalent:
                print(f"  {m.id}  # {equivalent[m.number].reason}")
    survivors = [m for m in mutants if status[m.number] == "survived"]
    print(f"\nsurvivors: {len(survivors)}")
    for file in files_shown:
        here = [m for m in survivors if m.file == file]
        if here:
            print(f"  {file}: {len(here)}")
            for m in here:
                print(f"    {m.id}")
                print(f"        {m.mutated}")
    timeouts = [m for m in mutants if results[m.number][0] == "killed" and "timed out" in results[m.number][2]]
    if timeouts:
        print(f"\nkilled by the timeout (a fixture took over {args.timeout} s): {len(timeouts)}")
        for m in timeouts:
            print(f"  {m.id}  ({results[m.number][2]})")
    if problems:
        print(f"\nproblems with {where}:")
        for problem in problems:
            print(f"  {problem}")

    total = Counter(status.values())
    valid = len(mutants) - total["invalid"]
    denominator = valid - total["equivalent"]
    score = total["killed"] / denominator if denominator else 1.0
    by_timeout = len(timeouts)
    print(f"\nmutants: {len(mutants)}  invalid: {total['invalid']}  valid: {valid}  killed: {total['killed']}  "
          f"equivalent: {total['equivalent']}  survived: {total['survived']}")
    if by_timeout:
        print(f"({by_timeout} of the killed ones by the {args.timeout} s timeout of a fixture, listed above)")
    print(f"score: {total['killed']}/{denominator} = {score:.3f} (goal {args.goal:.2f})"
          + ("" if score >= args.goal else ": below the goal"))
    print(f"elapsed: {time.perf_counter() - began:.1f} s ({run_s:.1f} s running the mutants, {args.jobs} jobs)")
    return 1 if score < args.goal or problems else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BrokenPipeError:            # e.g. `--list | head`
        sys.stderr.close()
        sys.exit(0)
