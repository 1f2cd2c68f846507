"""benchmarks/split_floor.py and idle_rules.py measure designs 3 and 4 of issue 17 (the KB split along
the carried state; only the rules that can fire grounded), ground_once_floor.py designs 7 and 8 of
issue 24 (ground once over externals; only the numeric rules per frame); their figures hold only if
what they ground shows what the whole KB shows, which each checks on every frame. These tests check that those
checks hold and can fail. frame_churn.py counts what changes between frames."""

from __future__ import annotations

import sys
from pathlib import Path

import clingo
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import frame_churn  # noqa: E402
import ground_once_floor  # noqa: E402
import idle_rules  # noqa: E402
import split_floor  # noqa: E402


def test_the_stages_show_what_the_whole_kb_shows():
    (whole, carry, output), per_frame = split_floor.jobs(20, 3)     # SystemExit if they differ
    assert len(per_frame) == 3
    assert carry + output == whole and 0 < carry < output


def test_the_carry_stage_reads_nothing_the_output_stage_derives():
    statements, carry, output, derived = split_floor.stages()
    read = set().union(*(split_floor.head_and_body(s)[1] for s in carry))
    made_later = set().union(*(split_floor.head_and_body(s)[0] for s in output))
    assert split_floor.CARRIED <= derived
    assert not read & made_later
    assert not derived & made_later


def test_a_rule_moved_out_of_the_carry_stage_is_caught(monkeypatch):
    """The check in jobs() can fail: the carry stage without the rule deriving sense/2 shows less."""
    real = split_floor.split

    def broken(statements):
        carry, output, derived = real(statements)
        moved = [s for s in carry if ("sense", 2) in split_floor.head_and_body(s)[0]]
        assert moved
        return [s for s in carry if s not in moved], output, derived

    monkeypatch.setattr(split_floor, "split", broken)
    with pytest.raises(SystemExit, match="do not show what the whole KB shows"):
        split_floor.jobs(20, 2)


def test_leave_out_drops_exactly_those_files():
    def where(statements):
        return {(s.location.begin.filename.rsplit("/kb/", 1)[-1], s.location.begin.line, str(s)) for s in statements}

    whole = where(split_floor.stages()[0])
    smaller = where(split_floor.stages(("tasks/explain.lp", "tasks/sagat.lp"))[0])
    assert smaller < whole
    dropped = {file for file, _, _ in whole - smaller}
    assert dropped == {"tasks/explain.lp", "tasks/sagat.lp"}


def test_the_rules_that_cannot_fire_derive_nothing_shown():
    total, left_out, whole, less = idle_rules.measure(20, 3)     # SystemExit if the shown atoms differ
    assert len(left_out) == len(whole) == len(less) == 3
    assert all(0 < n < total for n in left_out)


def test_leaving_out_rules_after_a_choice_is_caught(monkeypatch):
    """Whether a rule below a choice fires is known only after the solve: left out on the oracle's
    word, it lets the solver choose lane changes the whole KB rules out (frame 10 of the scene)."""
    monkeypatch.setattr(idle_rules, "choice_dependent", lambda statements, parts: set())
    with pytest.raises(SystemExit, match="the shown atoms differ"):
        idle_rules.measure(20, 12)


def test_churn_sets_aside_only_the_frame_argument():
    frame = clingo.Number(7)
    assert frame_churn.without_frame(clingo.parse_term('holds_at(driver,known("v1"),true,7)'), frame) \
        == clingo.parse_term('holds_at(driver,known("v1"),true)')
    assert frame_churn.without_frame(clingo.parse_term("clock(7,350)"), frame) == clingo.parse_term("clock(7,350)")
    assert frame_churn.without_frame(clingo.parse_term("lane(-1)"), frame) == clingo.parse_term("lane(-1)")


def test_churn_counts_new_atoms_only():
    rows = frame_churn.churn(20, 4)
    assert len(rows) == 3
    for atoms, new, new_by_name, by_name in rows:
        assert 0 < new < atoms == sum(by_name.values()) and new == sum(new_by_name.values())
        assert by_name["lane"] > new_by_name["lane"] == 0          # the road stays
        assert new_by_name["rear"] == by_name["rear"] > 0          # the vehicles move


def test_the_ground_once_split_shows_what_the_whole_kb_shows():
    """benchmarks/ground_once_floor.py (issue 24, designs 7 and 8): P per frame and G over externals
    together show the whole program's atoms (checked inside measure, SystemExit otherwise)."""
    directives, p, g, derived, direct = ground_once_floor.split(ground_once_floor.program())
    assert set(map(str, direct)) <= set(map(str, p)) and 0 < len(g) < len(p)
    assert not any(ground_once_floor.computes_with_numbers(s) for s in g)
    (frame, medians, externals), = ground_once_floor.measure(20, [12], 1, (directives, p, g, derived, direct))
    assert frame == 12 and externals > 0 and set(medians) == {"whole", "per-frame", "solve G", "numeric only"}


def test_a_broken_ground_once_split_is_caught():
    """The check can fail: the rules deriving lane_of/4 (read by numeric rules) moved to the ground-once
    part leave the per-frame part without the atoms it needs."""
    directives, p, g, derived, direct = ground_once_floor.split(ground_once_floor.program())
    moved = [s for s in p if ("lane_of", 4) in ground_once_floor.head_and_body(s)[0]]
    assert moved
    p = [s for s in p if s not in moved]
    with pytest.raises(SystemExit, match="the split differs from the whole program"):
        list(ground_once_floor.measure(20, [12], 1, (directives, p, g + moved, derived, direct)))


def test_computes_with_numbers_sees_arithmetic_comparisons_and_sums():
    def one(text):
        found = []
        clingo.ast.parse_string(text, found.append)
        return found[-1]
    assert ground_once_floor.computes_with_numbers(one("p(X+1) :- q(X)."))
    assert ground_once_floor.computes_with_numbers(one("p(X) :- q(X), X < 3."))
    assert ground_once_floor.computes_with_numbers(one("p(S) :- S = #sum{ X : q(X) }."))
    assert not ground_once_floor.computes_with_numbers(one("p(N) :- N = #count{ X : q(X) }."))
    assert not ground_once_floor.computes_with_numbers(one("p(X) :- q(X), not r(X)."))
