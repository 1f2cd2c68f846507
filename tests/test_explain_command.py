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
