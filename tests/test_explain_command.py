"""`situ explain RECORDING --frame N`: one frame's divergences, their causes and the atoms they rest on."""

from __future__ import annotations

from pathlib import Path

from situ.cli import main

HANDMADE = Path(__file__).resolve().parents[1] / "fixtures" / "handmade_takeover.jsonl"


def test_explain_a_frame(capsys):
    # frame 45 (t = 4.5 s): v6 changed lanes at 4.0 s unseen (last looked at 2.9 s)
    assert main(["explain", str(HANDMADE), "--frame", "45"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("frame 45, t = 4.50 s")
    block = out.split("wrong_lane v6", 1)[1].split("\n\n", 1)[0]
    assert "message: Car v6 changed lanes (-1 → -2)" in block
    assert "because: changed_lane_unseen (from = -1, last_fixation = 2.9" in block
    assert "rests on:" in block
    assert 'holds_at(world,last_lane_change("v6"),lc(-1,-2,4000),45)' in block
    assert 'lane_of(driver,"v6",-1,45)' in block and 'lane_of(world,"v6",-2,45)' in block


def test_explain_in_german_and_errors(capsys):
    assert main(["explain", str(HANDMADE), "--frame", "45", "--lang", "de"]) == 0
    assert "hat die Spur gewechselt" in capsys.readouterr().out
    assert main(["explain", str(HANDMADE), "--frame", "999"]) == 2   # counted before any assessment
    assert "has no frame 999" in capsys.readouterr().err
    assert main(["explain", str(HANDMADE), "--frame", "3", "--lang", "xx"]) == 2
    assert "no message templates for language 'xx'" in capsys.readouterr().err


def _block(out: str, head: str) -> list[str]:
    """The `rests on` lines of the divergence `head` ("wrong_lane v6")."""
    block = out.split(head, 1)[1].split("\n\n", 1)[0]
    return block.split("rests on:\n", 1)[1].splitlines()


def test_rests_on_lists_the_literals_of_the_rules_that_derived_the_divergence_and_its_causes(capsys):
    """kb/tasks/awareness.lp: divergence(wrong_lane,E,..) :- weight(E,W,T), lane_of(driver,E,LD,T),
    lane_of(world,E,LW,T), LD != LW; kb/tasks/explain.lp: its cause changed_lane_unseen rests on the
    helper changed_unseen/6, itself on holds_at(world,last_lane_change(E),..) and holds_at(driver,
    last_fixation(E),..). Nothing else: not every atom that mentions v6 (sagat/5, free/4, gap/3, the
    other kinds' causes)."""
    assert main(["explain", str(HANDMADE), "--frame", "45", "--atoms", "0"]) == 0
    out = capsys.readouterr().out
    lines = _block(out, "wrong_lane v6")
    signatures = [line.split(":", 1)[0].strip() for line in lines]
    assert signatures == ["holds_at/4", "lane_of/4", "weight/3"]
    atoms = " ".join(line.split(":", 1)[1] for line in lines).split()
    assert sorted(a for a in atoms if a.startswith("holds_at")) == [
        'holds_at(driver,last_fixation("v6"),2900,45)', 'holds_at(world,last_lane_change("v6"),lc(-1,-2,4000),45)']
    assert sorted(a for a in atoms if a.startswith("lane_of")) == ['lane_of(driver,"v6",-1,45)',
                                                                  'lane_of(world,"v6",-2,45)']
    assert [a for a in atoms if a.startswith("weight")] and all('"v6"' in a for a in atoms)
    # a negated literal of the rule is listed as such: v4 was never perceived
    assert 'not perceived_ever/2: not perceived_ever("v4",45)' in [line.strip() for line in
                                                                   _block(out, "unperceived_vehicle v4")]
