"""A frame's program leaves out the statements that need an input predicate the frame has no fact of
(situ.stages.Inputs): e.g. the gaze stream's and mirrors' rules on a drive without a gaze stream.
What is left out grounds to nothing, so a frame's model is the one of the whole KB: the expected
models here are those of the same facts handed over as a plain list (no record of their predicates:
every statement is ground)."""

from __future__ import annotations

import pytest
from clingo import ast

from situ import Assessor
from situ.config import Config
from situ.reasoner import Reasoner
from situ.stages import Inputs

pytest.importorskip("pymovements")

from situ.gaze import GazeStream  # noqa: E402
from situ.sim.gaze_stream import Fixate, Scene, interleave, mirror_glance, synthesize  # noqa: E402
from test_gaze import ROAD, frames  # noqa: E402

KB = """
#const limit = 3.
a(X) :- in1(X).
b(X) :- a(X), X < limit.
c :- in2.
d(X) :- b(X), c.
e :- not in3.
f :- #count { X : in4(X) } = 0.
g(X) :- in1(X), not in2.
{ h(X) : in2 } :- in1(X).
:- in5, c.
#show a/1.
"""


def parsed(text):
    found = []
    ast.parse_string(text, found.append)
    return [s for s in found if s.ast_type != ast.ASTType.Program]


def heads(statements, kept):
    return {str(statements[i]).split(" :-")[0] for i in kept}


def test_inputs_are_what_the_kb_reads_and_never_derives():
    statements = parsed(KB)
    inputs = Inputs(statements)
    # in3 and in4 are read only under `not` and in an aggregate: they never keep a statement out
    assert inputs.inputs == {("in1", 1), ("in2", 0), ("in5", 0)}


def test_a_statement_waits_for_a_fact_of_each_positive_input_and_for_what_it_derives():
    statements = parsed(KB)
    inputs = Inputs(statements)
    everything = heads(statements, range(len(statements)))
    # nothing: only what needs no input (the #const, `e`, `f`, the #show) is left
    assert heads(statements, inputs.kept(set())) == {"#const limit = 3.", "e", "f", "#show a/1."}
    # in1 alone: a, b, g and the choice rule (its condition in2 is in the head, not the body); not c, d
    kept = heads(statements, inputs.kept({("in1", 1)}))
    assert kept == everything - {"c", "d(X)", "#false"}
    # in2 as well: c and d, which rests on b and c
    assert heads(statements, inputs.kept({("in1", 1), ("in2", 0)})) == everything - {"#false"}
    # the constraint needs in5 and c
    assert heads(statements, inputs.kept({("in2", 0), ("in5", 0)})) >= {"c", "#false"}
    # a predicate the KB derives is no input: its presence among the facts changes nothing
    assert inputs.kept({("a", 1)}) == inputs.kept(set())


@pytest.fixture(scope="module")
def reasoner():
    return Reasoner()


def frame_facts(records, config=None):
    """The facts of every frame of a drive, as the assessor made them (facts.Facts)."""
    assessor = Assessor(source="x.jsonl", config=config or Config(workers=1))
    found = []
    for record in records:
        if assessor.feed(record) is not None:
            found.append(assessor.facts)
    return found


def same_model(reasoner, facts, **kw):
    """The frame's model with its program left as Inputs says, against every statement ground."""
    pruned = reasoner.solve(facts, **kw)
    whole = reasoner.solve(list(facts))
    canon = {name: sorted(map(str, rows)) for name, rows in whole.atoms.items()}
    assert {name: sorted(map(str, rows)) for name, rows in pruned.atoms.items()} == canon
    assert {str(k): v for k, v in pruned.assignment.items()} == {str(k): v for k, v in whole.assignment.items()}
    return pruned


def gaze_drive():
    scene = frames(duration=2.0)
    plan = [Fixate(0.4, 0.0, -2.0), mirror_glance("left", 0.6), Fixate(0.5, target="v3"), Fixate(0.5, 0.0, -2.0)]
    samples, _ = synthesize(plan, scene=Scene(scene), seed=3)
    return list(GazeStream(iter(interleave(scene, samples, ROAD))))


def gaze_rules(reasoner):
    """The statements that read a gaze stream's facts (gaze_segment/4, gaze_angle/4, ...) in a
    plain positive body atom."""
    stream = {sig for sig in reasoner.inputs.inputs if sig[0].startswith("gaze_")}
    assert len(stream) == 5
    return {i for i, needs in enumerate(reasoner.inputs.needs) if needs & stream}


def test_without_a_gaze_stream_its_rules_are_left_out_and_the_models_are_the_same(reasoner, handmade_records):
    gaze = gaze_rules(reasoner)
    assert len(gaze) >= 8
    for facts in frame_facts(handmade_records[:45])[::4]:
        assert not gaze & reasoner.staged_for(facts).kept
        same_model(reasoner, facts)


def test_with_a_gaze_stream_its_rules_are_ground_and_the_models_are_the_same(reasoner):
    gaze = gaze_rules(reasoner)
    facts = frame_facts(gaze_drive())
    assert any(("gaze_mirror_angle", 4) in f.signatures for f in facts)      # the mirror glance
    for f in facts[1::2]:
        kept = reasoner.staged_for(f).kept
        assert ("gaze_stream", 1) in f.signatures and gaze & kept
        if ("gaze_mirror_angle", 4) not in f.signatures:     # no glance in this frame's window
            assert not all(i in kept for i in gaze)
        same_model(reasoner, f)


def test_a_control_loaded_for_other_predicates_is_loaded_again(reasoner, handmade_records, monkeypatch):
    """stream() loads the next frame's Control for the predicates of the frame before: a frame that
    brings a predicate they lacked (the first gaze window, a frame's first memory row) gets a
    Control of its own; one that lacks some of theirs grounds in the whole program loaded."""
    import situ.reasoner as module
    made = []

    class Counted(module.Loaded):
        def __init__(self, *args, **kw):
            made.append(args)
            super().__init__(*args, **kw)

    monkeypatch.setattr(module, "Loaded", Counted)
    without = frame_facts(handmade_records[:3])[-1]
    with_gaze = frame_facts(gaze_drive())[5]
    assert not with_gaze.signatures <= without.signatures
    loaded = reasoner.load(like=without)
    made.clear()
    same_model(reasoner, with_gaze, loaded=loaded)
    assert len(made) == 2 and made[0][1] is reasoner.staged_for(with_gaze)   # loaded again (and the whole)
    whole = reasoner.load()                               # every statement: covers any frame
    made.clear()
    same_model(reasoner, without, loaded=whole)
    assert len(made) == 1 and made[0][1] is reasoner.staged      # only same_model's own whole solve


def test_the_same_models_check_fails_when_a_statement_that_fires_is_left_out(reasoner, monkeypatch):
    """The checks above catch a pruning that leaves out too much (here: what derives gaze_target/2)."""
    facts = frame_facts(gaze_drive())[8]
    real = Inputs.kept
    target = {i for i, s in enumerate(reasoner.statements) if ("gaze_target", 2) in _derives(s)}
    assert target

    def too_few(self, present):
        return tuple(i for i in real(self, present) if i not in target)

    monkeypatch.setattr(Inputs, "kept", too_few)
    fresh = Reasoner()
    with pytest.raises(AssertionError):
        same_model(fresh, facts)


def _derives(statement):
    from situ.stages import head_and_body
    return head_and_body(statement)[0]



def test_a_stream_whose_predicates_change_every_frame_has_the_bytes_of_feed(handmade_records):
    """The chime (audio/2) on every other frame: each frame with it brings a predicate the Control
    loaded ahead (for the frame before) lacks, so it loads its own; each frame without it grounds in
    the Control loaded for more. (That load runs on the reasoning thread while the drain thread loads
    the next one: Reasoner._ast keeps them from using the KB's AST at once; without it clingo crashed
    in program_builder_add in about 1 run in 3 of test_mirrors.py's first test.)"""
    records = [dict(r) for r in handmade_records[:61]]
    for k, record in enumerate(records[1:]):
        record["audio_signal"] = True if k % 2 else None
    config = Config(workers=1)
    fed = [a.to_json() for a in map(Assessor(source="x.jsonl", config=config).feed, records) if a is not None]
    streamed = [text for _, a, text in Assessor(source="x.jsonl", config=config).stream(records) if a is not None]
    assert streamed == fed
