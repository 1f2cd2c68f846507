"""tools/kb_mutation.py on a tiny KB of its own (tmp_path/kb with its fixtures in kb/tests)."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TOOL = ROOT / "tools" / "kb_mutation.py"

MAIN = '#include "inputs.lp".\n#include "rules.lp".\n{count}#show.\n'
INPUTS = "#defined p/1.\n#defined q/1.\n"
RULES = """\
#const limit = 5.
r(X) :- p(X), not q(X).
s(X) :- p(X), X > limit.
"""
# r/1 is pinned by a fixture, s/1 by none
R_FIXTURE = "p(1). p(7). q(1).\n% must: r(7)\n% must_not: r(1)\n"
COUNT = "n(0).\nn(X+1) :- n(X), X < 3.\n"       # without `X < 3` grounding never ends
COUNT_FIXTURE = "% must: n(3)\n% must_not: n(4)\n"

S_SURVIVORS = ["kb/rules.lp:3 drop-rule - s(X)", "kb/rules.lp:3 drop-literal 2 X > limit",
               "kb/rules.lp:3 flip-comparison 2 X > limit -> X >= limit"]


def make_kb(tmp_path: Path, count: bool = False, rules: str = RULES) -> Path:
    kb = tmp_path / "kb"
    (kb / "tests" / "rules").mkdir(parents=True, exist_ok=True)
    (kb / "main.lp").write_text(MAIN.format(count='#include "count.lp".\n' if count else ""))
    (kb / "inputs.lp").write_text(INPUTS)
    (kb / "rules.lp").write_text(rules)
    (kb / "tests" / "rules" / "r.lp").write_text(R_FIXTURE)
    if count:
        (kb / "tests" / "count").mkdir(exist_ok=True)
        (kb / "count.lp").write_text(COUNT)
        (kb / "tests" / "count" / "c.lp").write_text(COUNT_FIXTURE)
    return kb


def tool(kb: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(TOOL), "--kb", str(kb), "--fixtures", str(kb / "tests"),
                           "--timeout", "1", "--quiet", *args],
                          capture_output=True, text=True, timeout=120, cwd=kb.parent)


def counts(output: str) -> dict[str, int]:
    line = next(l for l in output.splitlines() if l.startswith("mutants: "))
    return {k: int(v) for k, v in re.findall(r"(\w+): (\d+)", line)}


def survivor_ids(output: str) -> list[str]:
    return re.findall(r"^    (kb/\S+:\d+ .*\[[0-9a-f]{8}\])$", output, re.M)


def test_pinned_mutants_are_killed_the_others_survive_and_are_listed(tmp_path):
    kb = make_kb(tmp_path, count=True)
    done = tool(kb, "--goal", "0", "--verbose")
    assert done.returncode == 0, done.stdout + done.stderr
    out = done.stdout
    assert counts(out) == {"mutants": 16, "invalid": 6, "valid": 10, "killed": 7, "equivalent": 0, "survived": 3}
    assert "score: 7/10 = 0.700" in out
    ids = survivor_ids(out)
    assert [i.rsplit(" [", 1)[0] for i in ids] == S_SURVIVORS
    assert "        s(X) :- p(X); X >= limit." in out          # the mutated rule under its id
    # the r/1 mutants, pinned by the fixture, are killed; dropping `X < 3` is killed by the timeout
    assert re.search(r"killed +kb/rules.lp:2 drop-literal 2 not q\(X\) .*must not be: r\(1\)", out)
    assert re.search(r"killed +kb/count.lp:2 drop-literal 2 X < 3 .*timed out after 1.0 s", out)
    assert re.search(r"killed +kb/count.lp:2 flip-comparison 2 X < 3 -> X <= 3 .*must not be: n\(4\)", out)
    assert re.search(r"invalid +kb/rules.lp:2 drop-literal 1 p\(X\) .*unsafe variables", out)
    assert "elapsed: " in out


def test_the_exit_code_follows_the_goal(tmp_path):
    kb = make_kb(tmp_path)              # 10 mutants: 4 invalid, 3 killed, 3 survivors
    assert tool(kb, "--goal", "0.5").returncode == 0
    below = tool(kb, "--goal", "0.51")
    assert below.returncode == 1 and "score: 3/6 = 0.500 (goal 0.51): below the goal" in below.stdout
    assert tool(kb).returncode == 1     # the default goal, 0.95


def test_listed_equivalent_mutants_do_not_count(tmp_path):
    kb = make_kb(tmp_path)
    ids = survivor_ids(tool(kb, "--goal", "0").stdout)
    (kb / "tests" / "equivalent_mutants.txt").write_text(
        "# header\n\n" + "".join(f"{i}  # s/1 is not tested here\n" for i in ids))
    done = tool(kb)
    assert done.returncode == 0, done.stdout
    assert counts(done.stdout)["equivalent"] == 3 and counts(done.stdout)["survived"] == 0
    assert "score: 3/3 = 1.000" in done.stdout
    assert f"  {ids[0]}  # s/1 is not tested here" in done.stdout

    # the listing survives edits elsewhere in the file (new lines above the rule, other rules)
    (kb / "rules.lp").write_text("% a comment\n\n" + RULES + "t(X) :- p(X).\n")
    moved = tool(kb, "--goal", "0")
    assert moved.returncode == 0, moved.stdout
    assert counts(moved.stdout)["equivalent"] == 3
    assert "kb/rules.lp:5 drop-rule - s(X)" in moved.stdout         # printed with the new line


def test_a_stale_listing_is_an_error(tmp_path):
    kb = make_kb(tmp_path)
    ids = survivor_ids(tool(kb, "--goal", "0").stdout)
    (kb / "tests" / "equivalent_mutants.txt").write_text("".join(f"{i}  # untested\n" for i in ids))
    # the rule changes: its listings no longer name a mutant
    (kb / "rules.lp").write_text(RULES.replace("X > limit", "X > limit + 1"))
    done = tool(kb, "--goal", "0")
    assert done.returncode == 1
    assert "equivalent_mutants.txt:1: stale: no such mutant any more: kb/rules.lp:3 drop-rule - s(X)" in done.stdout
    assert counts(done.stdout)["equivalent"] == 0


def test_a_listed_mutant_that_is_killed_is_an_error(tmp_path):
    kb = make_kb(tmp_path)
    listing = next(l for l in tool(kb, "--list").stdout.splitlines() if l.startswith("kb/rules.lp:2 drop-rule"))
    (kb / "tests" / "equivalent_mutants.txt").write_text(f"{listing} # wrongly believed equivalent\n")
    done = tool(kb, "--goal", "0")
    assert done.returncode == 1
    assert "equivalent_mutants.txt:1: listed as equivalent but killed by" in done.stdout
    assert "not derived: r(7)" in done.stdout


def test_malformed_listing_is_an_error(tmp_path):
    kb = make_kb(tmp_path)
    (kb / "tests" / "equivalent_mutants.txt").write_text("kb/rules.lp:3 drop-rule - s(X) [00000000]\n")
    done = tool(kb, "--goal", "0")
    assert done.returncode == 2 and "equivalent_mutants.txt:1: expected `<mutant id> # <reason>`" in done.stderr


def test_list_and_file(tmp_path):
    kb = make_kb(tmp_path, count=True)
    listed = tool(kb, "--list")
    assert listed.returncode == 0
    assert "16 mutants of 4 rules (drop-rule 4, drop-literal 6, flip-comparison 2, negate-literal 4)" in listed.stdout
    assert "kb/count.lp:2 drop-literal 2 X < 3 [" in listed.stdout and "    n((X+1)) :- n(X)." in listed.stdout
    # listings about files not mutated this time are not stale
    (kb / "tests" / "equivalent_mutants.txt").write_text("kb/rules.lp:3 drop-rule - s(X) [00000000]  # other file\n")
    only = tool(kb, "--file", str(kb / "count.lp"))
    assert only.returncode == 0, only.stdout
    assert counts(only.stdout) == {"mutants": 6, "invalid": 2, "valid": 4, "killed": 4, "equivalent": 0, "survived": 0}


def test_a_failing_unmutated_kb_stops_the_run(tmp_path):
    kb = make_kb(tmp_path)
    (kb / "tests" / "rules" / "r.lp").write_text(R_FIXTURE + "% must: r(1)\n")
    done = tool(kb)
    assert done.returncode == 2
    assert "the unmutated KB fails" in done.stdout and "r.lp:4: not derived: r(1)" in done.stdout


@pytest.mark.parametrize("body, expected", [
    ("a(X) :- b(X), not c(X), X < 2.",
     [("drop-rule", "-", "a(X)"), ("drop-literal", "1", "b(X)"), ("negate-literal", "1", "b(X)"),
      ("drop-literal", "2", "not c(X)"), ("negate-literal", "2", "not c(X)"),
      ("drop-literal", "3", "X < 2"), ("flip-comparison", "3", "X < 2 -> X <= 2")]),
    ("n(N) :- N = #count { X: b(X), not c(X) }, d.",
     [("drop-rule", "-", "n(N)"), ("drop-literal", "1", "N = #count { X: b(X), not c(X) }"),
      ("drop-condition", "1.1.1", "b(X)"), ("negate-literal", "1.1.1", "b(X)"),
      ("drop-condition", "1.1.2", "not c(X)"), ("negate-literal", "1.1.2", "not c(X)"),
      ("drop-literal", "2", "d"), ("negate-literal", "2", "d")]),
])
def test_operators(body, expected):
    sys.path.insert(0, str(TOOL.parent))
    try:
        import kb_mutation
    finally:
        sys.path.pop(0)
    from clingo import ast
    rules: list = []
    ast.parse_string(body, lambda s: rules.append(s) if s.ast_type == ast.ASTType.Rule else None)
    assert [(op, where, detail) for op, where, detail, _ in kb_mutation.rule_mutants(rules[0])] == expected
