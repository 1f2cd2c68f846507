"""Fact-fixture unit tests of the KB.

Each .lp file under kb/tests/ (mirroring kb/: kb/tests/domain/gaps/ tests
kb/domain/gaps.lp) holds fixture facts and, in comments, what must and must not
be derived:

    % must: gap(world,gap("a","b"),1)
    % must_not: gap(world,gap("a","c"),1)
    % dl: target(world,change_lane("ego",-3,-2,empty(-2)),1) = 60000
    % const: fixation_threshold=70

The fixture is solved with kb/main.lp as the host solves (clingo-dl, domain
heuristic, first model) and checked against every atom of the model (not only
the shown ones).
"""

from __future__ import annotations

import re
from pathlib import Path

import clingo
import pytest
from clingodl import ClingoDLTheory

from situ.kb import kb_dir, rewritten_program
from situ.reasoner import BASE_ARGS

HERE = Path(__file__).parent
FIXTURES = sorted(p for p in HERE.rglob("*.lp"))
LINE = re.compile(r"^%\s*(must|must_not|dl|const):\s*(.+?)\s*$")


def expectations(path: Path):
    must, must_not, dl, consts = [], [], [], []
    for line in path.read_text(encoding="utf-8").splitlines():
        m = LINE.match(line.strip())
        if not m:
            continue
        kind, body = m.groups()
        if kind == "must":
            must.append(clingo.parse_term(body))
        elif kind == "must_not":
            must_not.append(clingo.parse_term(body))
        elif kind == "dl":
            term, value = body.rsplit("=", 1)
            dl.append((clingo.parse_term(term.strip()), int(value)))
        else:
            consts.append(body)
    return must, must_not, dl, consts


def solve(path: Path, consts: list[str], name_anonymous: bool = True):
    theory = ClingoDLTheory()
    args = BASE_ARGS + [a for c in consts for a in ("-c", c)]
    ctl = clingo.Control(args)
    theory.register(ctl)
    ctl.add("base", [], rewritten_program(name_anonymous=name_anonymous))
    ctl.load(str(path))
    ctl.ground([("base", [])])
    theory.prepare(ctl)
    result = {}

    def on_model(m):
        theory.on_model(m)
        result["atoms"] = set(m.symbols(atoms=True))
        result["dl"] = dict(theory.assignment(m.thread_id))

    answer = ctl.solve(on_model=on_model)
    assert answer.satisfiable, f"{path.name}: no answer set"
    return result["atoms"], result["dl"]


def test_every_rule_file_has_fixtures():
    kb = kb_dir()
    for rule_file in kb.rglob("*.lp"):
        rel = rule_file.relative_to(kb)
        if rel.parts[0] == "tests" or rel.name == "main.lp":
            continue
        folder = HERE / rel.with_suffix("")
        assert folder.is_dir() and any(folder.glob("*.lp")), f"no fixtures for kb/{rel} (expected in {folder})"


def test_every_input_predicate_is_declared():
    """kb/main.lp with no facts grounds without a single warning (inputs.lp #defines every input)."""
    messages = []
    ctl = clingo.Control(["--warn=all"], logger=lambda code, text: messages.append(text))
    ClingoDLTheory().register(ctl)
    ctl.add("base", [], rewritten_program())
    ctl.ground([("base", [])])
    assert messages == []


@pytest.mark.parametrize("path", FIXTURES, ids=[str(p.relative_to(HERE)) for p in FIXTURES])
def test_fixture(path: Path):
    must, must_not, dl, consts = expectations(path)
    assert must or dl, f"{path.name}: a fixture must state at least one atom or value that must be derived"
    atoms, assignment = solve(path, consts)
    missing = [str(a) for a in must if a not in atoms]
    unwanted = [str(a) for a in must_not if a in atoms]
    assert not missing, f"not derived: {missing}"
    assert not unwanted, f"derived but must not be: {unwanted}"
    for term, value in dl:
        assert term in assignment, f"no difference-logic value for {term}"
        assert assignment[term] == value, f"{term} = {assignment[term]}, expected {value}"


@pytest.mark.parametrize("path", FIXTURES, ids=[str(p.relative_to(HERE)) for p in FIXTURES])
def test_named_anonymous_variables_change_nothing(path: Path):
    """The host names the anonymous variables of positive body atoms (kb.name_anonymous_variables):
    the KB as written derives the same atoms and difference-logic values."""
    consts = expectations(path)[3]
    assert solve(path, consts, name_anonymous=False) == solve(path, consts)
