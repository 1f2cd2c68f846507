"""Fact-fixture unit tests of the KB.

Each .lp file under kb/tests/ (mirroring kb/: kb/tests/domain/gaps/ tests
kb/domain/gaps.lp) holds fixture facts and, in comments, what must and must not
be derived:

    % must: gap(world,gap("a","b"),1)
    % must: gap(world,gap("a",_),1)          (`_`: some derived atom matches)
    % must_not: gap(world,gap("a","c"),1)    (`_` allowed: no derived atom matches)
    % exact: gap/3                           (the gap/3 atoms are exactly the `must` ones)
    % dl: target(world,change_lane("ego",-3,-2,empty(-2)),1) = 60000
    % const: fixation_threshold=70

The fixture is solved with kb/main.lp as the host solves (clingo-dl, domain
heuristic, first model) and checked against every atom of the model (not only
the shown ones). The harness is situ.kbtest (tools/kb_mutation.py runs the same
fixtures against mutants of the KB); the tests at the end check the harness itself
on small KBs and fixtures of their own.
"""

from __future__ import annotations

from pathlib import Path

import clingo
import pytest
from clingodl import ClingoDLTheory

from situ import kbtest
from situ.kb import kb_dir, rewritten_program

HERE = Path(__file__).parent
FIXTURES = kbtest.fixture_files(HERE)
IDS = [str(p.relative_to(HERE)) for p in FIXTURES]


def test_every_rule_file_has_fixtures():
    kb = kb_dir()
    for rule_file in kb.rglob("*.lp"):
        rel = rule_file.relative_to(kb)
        if rel.parts[0] == "tests" or rel.name == "main.lp":
            continue
        folder = HERE / rel.with_suffix("")
        assert folder.is_dir() and any(folder.glob("*.lp")), f"no fixtures for kb/{rel} (expected in {folder})"


def test_no_rule_or_fixture_file_name_is_used_twice():
    # #include resolves the working directory first, so a name used twice under kb/ can
    # make `clingo` run from one folder read another file than the one meant
    names: dict[str, list[str]] = {}
    for path in sorted(kb_dir().rglob("*.lp")):
        names.setdefault(path.name, []).append(str(path.relative_to(kb_dir())))
    assert not {name: paths for name, paths in names.items() if len(paths) > 1}


def test_every_input_predicate_is_declared():
    """kb/main.lp with no facts grounds without a single warning (inputs.lp #defines every input)."""
    messages = []
    ctl = clingo.Control(["--warn=all"], logger=lambda code, text: messages.append(text))
    ClingoDLTheory().register(ctl)
    ctl.add("base", [], rewritten_program())
    ctl.ground([("base", [])])
    assert messages == []


@pytest.mark.parametrize("path", FIXTURES, ids=IDS)
def test_fixture(path: Path):
    failures = kbtest.check(kbtest.parse_fixture(path), kbtest.load_kb())
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("path", FIXTURES, ids=IDS)
def test_named_anonymous_variables_change_nothing(path: Path):
    """The host names the anonymous variables of positive body atoms (kb.name_anonymous_variables):
    the KB as written derives the same atoms and difference-logic values."""
    fixture = kbtest.parse_fixture(path)
    named = kbtest.solve(fixture, kbtest.load_kb().statements)
    as_written = kbtest.solve(fixture, kbtest.load_kb(name_anonymous=False).statements)
    assert named.atoms is not None and as_written.atoms is not None, named.messages + as_written.messages
    assert (as_written.atoms, as_written.assignment) == (named.atoms, named.assignment)


# ---------------------------------------------------------------------------
# The harness itself (situ.kbtest), on a small KB of its own.

RULES = """\
#const limit = 5.
#const lower = 0.
r(X) :- p(X), X > limit.
pair(X,Y) :- q(X,Y).
&diff{ x - 0 } <= V :- p(V).
&diff{ 0 - x } <= -V :- p(V).
"""


def small_kb(tmp_path: Path, rules: str = RULES) -> kbtest.KB:
    kb = tmp_path / "kb"
    kb.mkdir(exist_ok=True)
    (kb / "main.lp").write_text('#include "inputs.lp".\n#include "rules.lp".\n#show.\n')
    (kb / "inputs.lp").write_text("#defined p/1.\n#defined q/2.\n")
    (kb / "rules.lp").write_text(rules)
    return kbtest.load_kb(str(kb / "main.lp"))


def fixture(tmp_path: Path, text: str, name: str = "fixture.lp") -> kbtest.Fixture:
    path = tmp_path / name
    path.write_text(text)
    return kbtest.parse_fixture(path)


FACTS = "p(7).\nq(1,2).\nq(1,3).\n"


def test_plain_directives_pass_and_fail(tmp_path):
    kb = small_kb(tmp_path)
    good = fixture(tmp_path, FACTS + "% must: r(7)\n% must_not: r(1)\n% dl: x = 7\n")
    assert kbtest.check(good, kb) == []
    bad = fixture(tmp_path, FACTS + "% must: r(1)\n% must_not: r(7)\n% dl: x = 8\n", "bad.lp")
    failures = kbtest.check(bad, kb)
    assert [f.split(": ", 1)[1] for f in failures] == ["not derived: r(1)", "derived but must not be: r(7)",
                                                       "x = 7, expected 8"]
    assert failures[0].startswith(f"{bad.name}:4:")


def test_wildcards(tmp_path):
    kb = small_kb(tmp_path)
    good = fixture(tmp_path, FACTS + '% must: pair(1,_)\n% must: pair(_,_)\n% must_not: pair(2,_)\n'
                                     '% must_not: r("_")\n% must_not: pair(_,1)\n')
    assert not good.errors and good.must[0].wild and not good.must_not[1].wild
    assert kbtest.check(good, kb) == []
    bad = fixture(tmp_path, FACTS + "% must: pair(2,_)\n% must_not: pair(_,3)\n% must_not: r(_)\n", "bad.lp")
    failures = kbtest.check(bad, kb)
    assert len(failures) == 3
    assert failures[0] == f"{bad.name}:4: not derived: pair(2,_)"
    assert failures[1] == f"{bad.name}:5: derived but must not be: pair(_,3) (derived: pair(1,3))"
    assert failures[2] == f"{bad.name}:6: derived but must not be: r(_) (derived: r(7))"


def test_wildcards_keep_names_with_underscores():
    assert kbtest._replace_wildcards('must_not(a_b,_,"_",f(_),_X)') == (
        f'must_not(a_b,{kbtest.WILDCARD}0,"_",f({kbtest.WILDCARD}1),_X)', 2)


def test_exact(tmp_path):
    kb = small_kb(tmp_path)
    good = fixture(tmp_path, FACTS + "% must: pair(1,2)\n% must: pair(1,3)\n% exact: pair/2\n% exact: r/1\n"
                                     "% must: r(7)\n")
    assert kbtest.check(good, kb) == []
    bad = fixture(tmp_path, FACTS + "% must: pair(1,2)\n% must: pair(1,4)\n% exact: pair/2\n", "bad.lp")
    failures = kbtest.check(bad, kb)
    assert failures[-1] == (f"{bad.name}:6: the pair/2 atoms are not exactly the `must` ones; "
                            "also derived: pair(1,3); not derived: pair(1,4)")
    none = fixture(tmp_path, "q(1,2).\n% exact: r/1\n", "none.lp")     # exact with no must: no r/1 at all
    assert kbtest.check(none, kb) == []
    wild = fixture(tmp_path, FACTS + "% must: pair(1,_)\n% exact: pair/2\n", "wild.lp")
    assert len(wild.errors) == 1 and wild.errors[0].startswith(f"{wild.name}:4: ") and "wildcard" in wild.errors[0]
    assert kbtest.check(wild, kb) == wild.errors


@pytest.mark.parametrize("line", [
    "% Must: r(7)", "% MUST_NOT: r(1)", "% mustnot: r(1)", "% must-not: r(1)", "% must not: r(1)",
    "% mus: r(7)", "%must_nott: r(1)", "% Exact: r/1", "% DL: x = 7", "% cnst: limit=3",
    "% must: r(7", "% must: r(7))", "% must: R", "% must: 7", "% must: _", "% must_not: r(X)", "% must:",
    "% dl: x", "% dl: x = a", "% dl: x = 7.5", "% dl: f( = 7",
    "% const: limit", "% const: limit=abc", "% const: Limit=3", "% const: limit=3 lower=1",
    "% exact: pair", "% exact: pair/x", "% exact: pair/2, r/1",
])
def test_malformed_directive_is_an_error_with_file_and_line(tmp_path, line):
    kb = small_kb(tmp_path)
    fx = fixture(tmp_path, FACTS + "% must: r(7)\n" + line + "\n")
    assert len(fx.errors) == 1, fx.errors
    assert fx.errors[0].startswith(f"{fx.name}:5: ")
    assert kbtest.check(fx, kb) == fx.errors


@pytest.mark.parametrize("line", [
    "% not: a missed lane change; l3 = 0.", "% Note: the ego car is alone.", "% Gaps: none across the ego.",
    "% Input : p/1", "% Sensing: a fixation", "% To: be checked", "% If: so", "% Forgetting: not fixated",
    "% Constant: speed", "% example: see below", "%* must: r(1) *%", "%% must: r(1)", "% e.g. must: r(1)",
])
def test_prose_is_no_directive(tmp_path, line):
    fx = fixture(tmp_path, FACTS + "% must: r(7)\n" + line + "\n")
    assert fx.errors == [] and len(fx.must) == 1


@pytest.mark.parametrize("line,meant", [
    ("% mustnot r(1)", "% must_not: r(1)"), ("% must r(7)", "% must: r(7)"), ("% must foo", "% must: foo"),
    ("% must_not pair(1,_)", "% must_not: pair(1,_)"), ("% must not r(1)", "% must_not: r(1)"),
    ("% Must r(7)", "% must: r(7)"), ("%must r(7)", "% must: r(7)"), ("% exact pair/2", "% exact: pair/2"),
    ("% const limit=3", "% const: limit=3"), ("% dl x = 7", "% dl: x = 7"),
])
def test_a_directive_without_its_colon_is_an_error_with_did_you_mean(tmp_path, line, meant):
    """Silently ignored, `% mustnot r(1)` would leave the fixture requiring less than it says."""
    kb = small_kb(tmp_path)
    fx = fixture(tmp_path, FACTS + "% must: r(7)\n" + line + "\n")
    assert fx.errors == [f"{fx.name}:5: not a directive (no colon): {line!r}; did you mean `{meant}`? "
                         f"(directives: must, must_not, dl, const, exact, lower case, the colon right after "
                         f"the keyword)"]
    assert kbtest.check(fx, kb) == fx.errors


@pytest.mark.parametrize("line", [
    "% must speed up a little to be a safe headway ahead of b.", "% must be seen first", "% exact match of gaps",
    "% const values come from the paper", "% did x = 7 happen", "% a must r(1)", "% mustard r(1)",
])
def test_prose_that_starts_like_a_directive_is_none(tmp_path, line):
    fx = fixture(tmp_path, FACTS + "% must: r(7)\n" + line + "\n")
    assert fx.errors == [] and len(fx.must) == 1


def test_facts_of_unknown_predicates_fail(tmp_path):
    kb = small_kb(tmp_path)
    fx = fixture(tmp_path, "p(7).\nqq(1,2).\npair(5,6).\np(1;2).\nr(1,2).\n% must: r(7)\n")
    failures = kbtest.check(fx, kb)
    assert len(failures) == 2, failures
    assert failures[0].startswith(f"{fx.name}:2: fact of unknown predicate qq/2") and "close: q/2" in failures[0]
    assert failures[1].startswith(f"{fx.name}:5: fact of unknown predicate r/2") and "r/1" in failures[1]


def test_unknown_const_fails_with_the_close_names(tmp_path):
    kb = small_kb(tmp_path)
    overridden = fixture(tmp_path, FACTS + "% const: limit=10\n% must_not: r(7)\n% must: pair(1,2)\n")
    assert kbtest.check(overridden, kb) == []
    unknown = fixture(tmp_path, FACTS + "% const: limt=10\n% must: r(7)\n", "unknown.lp")
    assert kbtest.check(unknown, kb) == [f"{unknown.name}:4: the KB has no #const limt; close: limit"]


def test_kb_errors_name_the_kb_file_and_line(tmp_path):
    kb = small_kb(tmp_path, RULES + "bad(X) :- not p(X).\n")
    failures = kbtest.check(fixture(tmp_path, FACTS + "% must: r(7)\n"), kb)
    assert "grounding stopped because of errors" in failures[0]
    rules = str(tmp_path / "kb" / "rules.lp")
    assert any(f"{rules}:7:1-20: error: unsafe variables in" in f for f in failures), failures
    assert not any("<block>" in f for f in failures)


def test_kb_syntax_error_names_the_kb_file_and_line(tmp_path):
    with pytest.raises(kbtest.KBError, match=r"rules\.lp:3:\d+(-\d+)?: error: syntax error"):
        small_kb(tmp_path, "#const limit = 5.\nr(X) :- p(X).\nr(X :- p(X).\n")


def test_unsatisfiable_fixture_fails(tmp_path):
    kb = small_kb(tmp_path, RULES + ":- r(7).\n")
    fx = fixture(tmp_path, FACTS + "% must: pair(1,2)\n")
    assert kbtest.check(fx, kb) == [f"{fx.name}: no answer set"]


def test_a_fixture_must_require_something(tmp_path):
    kb = small_kb(tmp_path)
    fx = fixture(tmp_path, FACTS + "% must_not: r(1)\n")
    assert len(kbtest.check(fx, kb)) == 1 and "at least one" in kbtest.check(fx, kb)[0]


def test_fixture_syntax_error_names_file_and_line(tmp_path):
    kb = small_kb(tmp_path)
    fx = fixture(tmp_path, "p(7).\nq(1,.\n% must: r(7)\n")
    failures = kbtest.check(fx, kb)
    assert failures and f"{fx.path}:2:" in failures[0], failures


def test_close_keyword():
    assert kbtest.close_keyword("mustnot") == "must_not"
    assert kbtest.close_keyword("Exact") == "exact"
    assert kbtest.close_keyword("dll") == "dl"
    for word in ("not", "so", "to", "note", "gaps", "input", "sensing"):
        assert kbtest.close_keyword(word) is None, word
