"""The fact-fixture harness of the KB (kb/tests/**/*.lp).

Shared by the pytest collector (kb/tests/test_kb_fixtures.py) and the mutation
tool (tools/kb_mutation.py), which runs the same fixtures against mutated KB
statements. A fixture is a clingo program (facts) whose comment lines state
what the KB must derive from it:

    % must: gap(world,gap("a","b"),1)          this atom is in the model
    % must: gap(world,gap("a",_),1)            some atom of the model matches (`_` = anything)
    % must_not: gap(world,gap("a","c"),1)      no atom of the model matches (`_` allowed too)
    % exact: gap/3                             the gap/3 atoms of the model are exactly
                                               the `must` atoms of gap/3 of this fixture
    % dl: target(world,change_lane("ego",-3,-2,empty(-2)),1) = 60000
                                               a difference-logic value
    % const: fixation_threshold=70             a #const of the KB overridden (-c)

The fixture is solved with the KB as the host solves (clingo-dl, domain
heuristic, first model) and checked against every atom of the model (not only
the shown ones). A comment line that looks like a directive but is not one
(`% Must:`, `% mustnot:`, a term that does not parse, `% must_not gap(...)` without its colon,
...) is an error naming
the file and line, as are fixture facts of a predicate the KB does not know
(neither #defined nor in the head of a KB rule) and a `% const:` that names no
#const of the KB.

    kb = load_kb()                       # the KB's statements, signatures, constants
    fixture = parse_fixture(path)
    failures = check(fixture, kb)        # [] when the fixture passes
"""

from __future__ import annotations

import difflib
import os
import re
import time
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Iterable, Sequence

import clingo
from clingo import ast
from clingodl import ClingoDLTheory

from .kb import main_file, rewritten_statements
from .reasoner import BASE_ARGS

KEYWORDS = ("must", "must_not", "dl", "const", "exact")
_DIRECTIVE = re.compile(r"^%\s*(must|must_not|dl|const|exact):(.*)$")
# `%`, optional spaces, a word (or two, as in `must not`) immediately followed by `:`
_LOOKS_LIKE = re.compile(r"^%\s*([A-Za-z][A-Za-z_-]*(?: [A-Za-z_-]+)?):")
_NAME = r"[a-z_][A-Za-z0-9_']*"
_CONST = re.compile(rf"^({_NAME})\s*=\s*(-?\d+)$")
_SIGNATURE = re.compile(rf"^({_NAME})\s*/\s*(\d+)$")
WILDCARD = "__situ_any"


class KBError(Exception):
    """The KB does not parse (the message holds clingo's messages, with file:line)."""


# ---------------------------------------------------------------------------
# Paths and messages


def display(path: str | os.PathLike) -> str:
    """A path as the failures show it: relative to the working directory when below it."""
    p = Path(path)
    try:
        return str(p.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(p)


def relative_messages(messages: Iterable[str]) -> list[str]:
    """clingo's messages with the working directory stripped from file names
    (`kb/tasks/awareness.lp:42:1-20: error: ...`)."""
    prefix = str(Path.cwd().resolve()) + os.sep
    return [m.replace(prefix, "").rstrip() for m in messages]


def location(node: ast.AST) -> str:
    """file:line of an AST node, for humans."""
    begin = node.location.begin
    return f"{display(begin.filename)}:{begin.line}"


# ---------------------------------------------------------------------------
# The KB


@dataclass(frozen=True)
class KB:
    """The KB's statements (as kb.rewritten_statements gives them) and what a fixture may use."""
    main: Path
    statements: tuple[ast.AST, ...]
    signatures: frozenset[tuple[str, int]]     # #defined ones and every rule head's
    constants: frozenset[str]                  # the names of its #const


def _head_signatures(head: ast.AST) -> Iterable[tuple[str, int]]:
    kind = head.ast_type
    if kind == ast.ASTType.Literal:
        yield from _atom_signatures(head.atom)
    elif kind == ast.ASTType.ConditionalLiteral:
        yield from _head_signatures(head.literal)
    elif kind in (ast.ASTType.Aggregate, ast.ASTType.Disjunction):
        for element in head.elements:
            yield from _head_signatures(element)
    elif kind == ast.ASTType.HeadAggregate:
        for element in head.elements:
            yield from _head_signatures(element.condition)


def _atom_signatures(atom: ast.AST) -> Iterable[tuple[str, int]]:
    if atom.ast_type == ast.ASTType.SymbolicAtom:
        yield from _term_signatures(atom.symbol)


def _term_signatures(term: ast.AST) -> Iterable[tuple[str, int]]:
    if term.ast_type == ast.ASTType.Function:
        yield term.name, len(term.arguments)
    elif term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function:
        yield term.symbol.name, len(term.symbol.arguments)
    elif term.ast_type == ast.ASTType.Pool:
        for argument in term.arguments:
            yield from _term_signatures(argument)
    elif term.ast_type == ast.ASTType.UnaryOperation:      # classical negation -p(X)
        yield from _term_signatures(term.argument)


def signatures(statements: Iterable[ast.AST]) -> frozenset[tuple[str, int]]:
    """The predicates a program knows: those it #defines or #externals and every rule head's."""
    known: set[tuple[str, int]] = set()
    for statement in statements:
        kind = statement.ast_type
        if kind == ast.ASTType.Defined:
            known.add((statement.name, statement.arity))
        elif kind == ast.ASTType.Rule:
            known.update(_head_signatures(statement.head))
        elif kind == ast.ASTType.External:
            known.update(_atom_signatures(statement.atom))
    return frozenset(known)


def constants(statements: Iterable[ast.AST]) -> frozenset[str]:
    return frozenset(s.name for s in statements if s.ast_type == ast.ASTType.Definition)


def _parse_messages(path: str) -> list[str]:
    messages: list[str] = []
    try:
        ast.parse_files([path], lambda _stm: None, logger=lambda _code, text: messages.append(text))
    except RuntimeError:
        pass
    return relative_messages(messages) or ["parsing failed"]


@lru_cache(maxsize=8)
def load_kb(main: str | None = None, name_anonymous: bool = True) -> KB:
    """The KB of main.lp (default: kb/main.lp), parsed once (kb.rewritten_statements, with the
    statements' locations, so clingo's messages name the KB file and line)."""
    path = str(Path(main or main_file()).resolve())
    try:
        statements = rewritten_statements(path, host_show=False, name_anonymous=name_anonymous)
    except RuntimeError as error:
        raise KBError("\n".join(_parse_messages(path))) from error
    return KB(Path(path), statements, signatures(statements), constants(statements))


# ---------------------------------------------------------------------------
# Fixtures and their directives


@dataclass
class Expectation:
    """One `% must:` or `% must_not:` line: a pattern (WILDCARD functions stand for `_`)."""
    text: str
    line: int
    pattern: clingo.Symbol
    wild: bool

    @property
    def signature(self) -> tuple[str, int]:
        return self.pattern.name, len(self.pattern.arguments)


@dataclass
class Fixture:
    path: Path
    name: str                                               # as failures show it
    must: list[Expectation] = field(default_factory=list)
    must_not: list[Expectation] = field(default_factory=list)
    dl: list[tuple[clingo.Symbol, int, int]] = field(default_factory=list)     # term, value, line
    consts: list[tuple[str, int, int]] = field(default_factory=list)           # name, value, line
    exact: list[tuple[str, int, int]] = field(default_factory=list)            # name, arity, line
    facts: list[tuple[str, int, int]] = field(default_factory=list)            # name, arity, line
    statements: list[ast.AST] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)

    @property
    def args(self) -> list[str]:
        return [a for name, value, _ in self.consts for a in ("-c", f"{name}={value}")]

    def where(self, line: int) -> str:
        return f"{self.name}:{line}"


def _edit_distance(a: str, b: str) -> int:
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        previous = current
    return previous[-1]


def close_keyword(word: str) -> str | None:
    """The directive keyword a comment word is close to (case-insensitive, edit distance <= 2;
    <= 1 for the two-letter `dl`, since every short word is within 2 of it), or None."""
    low = word.lower()
    best = min(KEYWORDS, key=lambda k: _edit_distance(low, k))
    limit = 1 if len(best) <= 2 else 2
    return best if _edit_distance(low, best) <= limit else None


def _replace_wildcards(text: str) -> tuple[str, int]:
    """`_` tokens outside strings replaced by fresh placeholder constants; how many there were."""
    out: list[str] = []
    count = 0
    in_string = escaped = False
    word = re.compile(r"[A-Za-z0-9_']")
    for i, char in enumerate(text):
        if in_string:
            out.append(char)
            if escaped:
                escaped = False
            elif char == "\\":
                escaped = True
            elif char == '"':
                in_string = False
            continue
        if char == '"':
            in_string = True
        elif (char == "_" and (i == 0 or not word.match(text[i - 1]))
              and (i + 1 == len(text) or not word.match(text[i + 1]))):
            out.append(f"{WILDCARD}{count}")
            count += 1
            continue
        out.append(char)
    return "".join(out), count


def _parse_term(text: str) -> tuple[clingo.Symbol | None, str]:
    messages: list[str] = []
    try:
        return clingo.parse_term(text, logger=lambda _code, msg: messages.append(msg)), ""
    except RuntimeError as error:
        # "<string>:1:7: error: syntax error, ...": the position is the placeholder text's, drop it
        detail = " ".join(re.sub(r"^<string>:[\d:-]+:\s*(error:\s*)?", "", m.strip()).replace("\n", " ")
                          for m in [*messages, str(error)] if m.strip())
        return None, detail or "syntax error"


def _atom_pattern(body: str, wildcards: bool) -> tuple[clingo.Symbol | None, int, str]:
    text, count = _replace_wildcards(body) if wildcards else (body, 0)
    symbol, error = _parse_term(text)
    if symbol is None:
        return None, 0, f"the term does not parse ({error})"
    if symbol.type != clingo.SymbolType.Function or not symbol.name or symbol.name.startswith(WILDCARD):
        return None, 0, "not an atom (expected name or name(arguments))"
    return symbol, count, ""


def _directive(fixture: Fixture, number: int, kind: str, body: str) -> None:
    def error(message: str) -> None:
        fixture.errors.append(f"{fixture.where(number)}: {message}: % {kind}: {body}")

    if not body:
        return error("empty directive")
    if kind in ("must", "must_not"):
        pattern, count, problem = _atom_pattern(body, wildcards=True)
        if pattern is None:
            return error(problem)
        (fixture.must if kind == "must" else fixture.must_not).append(Expectation(body, number, pattern, count > 0))
    elif kind == "dl":
        if "=" not in body:
            return error("expected `% dl: TERM = INTEGER`")
        term_text, value_text = (s.strip() for s in body.rsplit("=", 1))
        if not re.fullmatch(r"-?\d+", value_text):
            return error(f"the value {value_text!r} is not an integer (expected `% dl: TERM = INTEGER`)")
        term, problem = _parse_term(term_text)
        if term is None:
            return error(f"the term does not parse ({problem})")
        fixture.dl.append((term, int(value_text), number))
    elif kind == "const":
        m = _CONST.match(body)
        if not m:
            return error("expected `% const: NAME=INTEGER`")
        fixture.consts.append((m.group(1), int(m.group(2)), number))
    else:
        m = _SIGNATURE.match(body)
        if not m:
            return error("expected `% exact: NAME/ARITY`")
        fixture.exact.append((m.group(1), int(m.group(2)), number))


def _facts(fixture: Fixture) -> None:
    """Parse the fixture program (statements and fact signatures)."""
    messages: list[str] = []

    def keep(statement: ast.AST) -> None:
        if statement.ast_type == ast.ASTType.Comment:
            return
        fixture.statements.append(statement)
        if statement.ast_type == ast.ASTType.Rule and not statement.body:
            line = statement.location.begin.line
            for name, arity in _head_signatures(statement.head):
                fixture.facts.append((name, arity, line))

    try:
        ast.parse_files([str(fixture.path)], keep, logger=lambda _code, text: messages.append(text))
    except RuntimeError:
        fixture.errors.extend(relative_messages(messages) or [f"{fixture.name}: parsing failed"])


# `%`, a word (or `must not`), a space, the rest: a directive whose colon is missing, when the word
# is close to a keyword and the rest is that directive's body (prose such as `% must speed up a
# little` is not: its rest does not parse)
_BARE = re.compile(r"^%\s*([A-Za-z][A-Za-z_-]*(?: not)?)\s+(\S.*)$")


def _without_colon(fixture: Fixture, number: int, line: str) -> str | None:
    """The directive `line` would be with its colon (`% must_not: gap(...)`), or None."""
    m = _BARE.match(line)
    if not m:
        return None
    keyword = close_keyword(m.group(1))
    if keyword is None:
        return None
    trial = Fixture(fixture.path, fixture.name)
    _directive(trial, number, keyword, m.group(2).strip())
    return None if trial.errors else f"% {keyword}: {m.group(2).strip()}"


def parse_fixture(path: str | os.PathLike) -> Fixture:
    """A fixture file: its program and its directives (malformed ones in .errors, with file:line)."""
    path = Path(path)
    fixture = Fixture(path, display(path))
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        line = raw.strip()
        if not line.startswith("%"):
            continue
        m = _DIRECTIVE.match(line)
        if m:
            _directive(fixture, number, m.group(1), m.group(2).strip())
            continue
        looks = _LOOKS_LIKE.match(line)
        if looks:
            keyword = close_keyword(looks.group(1))
            if keyword:
                fixture.errors.append(f"{fixture.where(number)}: not a directive: {line!r}; did you mean "
                                      f"`% {keyword}:`? (directives: {', '.join(KEYWORDS)}, lower case, "
                                      f"the colon right after the keyword)")
            continue
        bare = _without_colon(fixture, number, line)
        if bare:
            fixture.errors.append(f"{fixture.where(number)}: not a directive (no colon): {line!r}; did you mean "
                                  f"`{bare}`? (directives: {', '.join(KEYWORDS)}, lower case, the colon right "
                                  f"after the keyword)")
    exact = {(name, arity) for name, arity, _ in fixture.exact}
    for expectation in fixture.must:
        if expectation.wild and expectation.signature in exact:
            fixture.errors.append(f"{fixture.where(expectation.line)}: a `must` of {'/'.join(map(str, expectation.signature))} "
                                  f"has a wildcard, but `% exact: {'/'.join(map(str, expectation.signature))}` "
                                  f"needs the atoms spelled out: % must: {expectation.text}")
    _facts(fixture)
    return fixture


def static_failures(fixture: Fixture, kb: KB) -> list[str]:
    """What is wrong with the fixture itself, before solving: malformed directives, facts of
    predicates the KB does not know, constants it does not have, nothing required."""
    failures = list(fixture.errors)
    known_names = sorted({f"{n}/{a}" for n, a in kb.signatures})
    for name, arity, line in fixture.facts:
        if (name, arity) not in kb.signatures:
            close = difflib.get_close_matches(f"{name}/{arity}", known_names, n=4)
            failures.append(f"{fixture.where(line)}: fact of unknown predicate {name}/{arity} (neither #defined "
                            f"nor derived by a KB rule)" + (f"; close: {', '.join(close)}" if close else ""))
    for name, _value, line in fixture.consts:
        if name not in kb.constants:
            close = difflib.get_close_matches(name, sorted(kb.constants), n=4)
            failures.append(f"{fixture.where(line)}: the KB has no #const {name}"
                            + (f"; close: {', '.join(close)}" if close else ""))
    if not (fixture.must or fixture.dl or fixture.exact):
        failures.append(f"{fixture.name}: a fixture must state at least one atom or value that must be derived "
                        f"(% must:, % dl: or % exact:)")
    return failures


# ---------------------------------------------------------------------------
# Solving


@dataclass
class Outcome:
    atoms: frozenset[clingo.Symbol] | None = None     # None: no model
    assignment: dict[clingo.Symbol, int] = field(default_factory=dict)
    messages: list[str] = field(default_factory=list)  # clingo's log, file names relative
    error: str | None = None                           # grounding/solving failed
    timed_out: bool = False
    seconds: float = 0.0

    @property
    def unsafe(self) -> bool:
        """The program does not ground because a rule has unsafe variables."""
        return self.error is not None and any("unsafe variables" in m for m in self.messages)


def solve(fixture: Fixture, statements: Sequence[ast.AST], timeout: float | None = None) -> Outcome:
    """The first model of the KB statements plus the fixture program, as the host solves
    (BASE_ARGS, clingo-dl), with the fixture's constants. A solve longer than timeout seconds is
    cancelled (grounding cannot be interrupted: guard it from outside, as the mutation tool does)."""
    start = time.perf_counter()
    messages: list[str] = []
    outcome = Outcome(messages=messages)
    theory = ClingoDLTheory()
    ctl = clingo.Control(BASE_ARGS + fixture.args, logger=lambda _code, text: messages.append(text),
                         message_limit=50)
    theory.register(ctl)
    found: dict[str, object] = {}

    def on_model(model: clingo.Model) -> None:
        theory.on_model(model)
        found["atoms"] = frozenset(model.symbols(atoms=True))
        found["assignment"] = dict(theory.assignment(model.thread_id))

    try:
        with ast.ProgramBuilder(ctl) as builder:
            for statement in statements:
                builder.add(statement)
            for statement in fixture.statements:
                builder.add(statement)
        ctl.ground([("base", [])])
        theory.prepare(ctl)
        if timeout is None:
            ctl.solve(on_model=on_model)
        else:
            remaining = max(0.0, timeout - (time.perf_counter() - start))
            with ctl.solve(on_model=on_model, async_=True) as handle:
                if not handle.wait(remaining):
                    handle.cancel()
                    outcome.timed_out = True
                handle.get()
    except RuntimeError as error:
        outcome.error = str(error)
    outcome.messages[:] = relative_messages(messages)
    if "atoms" in found and not outcome.timed_out:
        outcome.atoms = found["atoms"]          # type: ignore[assignment]
        outcome.assignment = found["assignment"]  # type: ignore[assignment]
    outcome.seconds = time.perf_counter() - start
    return outcome


# ---------------------------------------------------------------------------
# Checking


def matches(pattern: clingo.Symbol, symbol: clingo.Symbol) -> bool:
    """The pattern (WILDCARD constants for `_`) matches the symbol structurally."""
    if pattern.type == clingo.SymbolType.Function and pattern.name.startswith(WILDCARD) and not pattern.arguments:
        return True
    if pattern.type != symbol.type:
        return False
    if pattern.type != clingo.SymbolType.Function:
        return pattern == symbol
    if (pattern.name != symbol.name or pattern.positive != symbol.positive
            or len(pattern.arguments) != len(symbol.arguments)):
        return False
    return all(matches(p, s) for p, s in zip(pattern.arguments, symbol.arguments))


class _Index:
    def __init__(self, atoms: frozenset[clingo.Symbol]):
        self.atoms = atoms
        self.by_signature: dict[tuple[str, int], list[clingo.Symbol]] | None = None

    def of(self, signature: tuple[str, int]) -> list[clingo.Symbol]:
        if self.by_signature is None:
            self.by_signature = {}
            for atom in self.atoms:
                if atom.type == clingo.SymbolType.Function and atom.positive:
                    self.by_signature.setdefault((atom.name, len(atom.arguments)), []).append(atom)
        return self.by_signature.get(signature, [])

    def holds(self, expectation: Expectation) -> list[clingo.Symbol]:
        """The atoms the expectation matches (at most one when it has no wildcard)."""
        if not expectation.wild:
            return [expectation.pattern] if expectation.pattern in self.atoms else []
        return [a for a in self.of(expectation.signature) if matches(expectation.pattern, a)]


def expectation_failures(fixture: Fixture, outcome: Outcome) -> list[str]:
    """What the model gets wrong (the outcome has a model)."""
    assert outcome.atoms is not None
    index = _Index(outcome.atoms)
    failures: list[str] = []
    for expectation in fixture.must:
        if not index.holds(expectation):
            failures.append(f"{fixture.where(expectation.line)}: not derived: {expectation.text}")
    for expectation in fixture.must_not:
        found = index.holds(expectation)
        if found:
            shown = ", ".join(sorted(map(str, found))[:5]) + (", ..." if len(found) > 5 else "")
            failures.append(f"{fixture.where(expectation.line)}: derived but must not be: {expectation.text}"
                            + (f" (derived: {shown})" if expectation.wild else ""))
    for name, arity, line in fixture.exact:
        wanted = {e.pattern for e in fixture.must if e.signature == (name, arity)}
        derived = set(index.of((name, arity)))
        extra, missing = sorted(map(str, derived - wanted)), sorted(map(str, wanted - derived))
        if extra or missing:
            failures.append(f"{fixture.where(line)}: the {name}/{arity} atoms are not exactly the `must` ones"
                            + (f"; also derived: {', '.join(extra)}" if extra else "")
                            + (f"; not derived: {', '.join(missing)}" if missing else ""))
    for term, value, line in fixture.dl:
        if term not in outcome.assignment:
            failures.append(f"{fixture.where(line)}: no difference-logic value for {term}")
        elif outcome.assignment[term] != value:
            failures.append(f"{fixture.where(line)}: {term} = {outcome.assignment[term]}, expected {value}")
    return failures


def outcome_failures(fixture: Fixture, outcome: Outcome, timeout: float | None = None) -> list[str]:
    """The failures of a solved fixture: grounding errors (with clingo's messages), a timeout,
    no answer set, or expectations the model does not meet."""
    log = [f"  {m}" for m in outcome.messages]
    if outcome.error is not None:
        return [f"{fixture.name}: {outcome.error}", *log]
    if outcome.timed_out:
        return [f"{fixture.name}: solving timed out after {timeout} s"]
    if outcome.atoms is None:
        return [f"{fixture.name}: no answer set", *log]
    return expectation_failures(fixture, outcome)


def check(fixture: Fixture, kb: KB, statements: Sequence[ast.AST] | None = None,
          timeout: float | None = None) -> list[str]:
    """Every failure of the fixture with the KB (or with other statements, e.g. a mutant of it):
    [] when it passes."""
    failures = static_failures(fixture, kb)
    if failures:
        return failures
    outcome = solve(fixture, kb.statements if statements is None else statements, timeout)
    return outcome_failures(fixture, outcome, timeout)


def fixture_files(folder: str | os.PathLike) -> list[Path]:
    """The fixtures under a folder (every .lp file, sorted)."""
    return sorted(Path(folder).rglob("*.lp"))

