"""The ego car's mirrors and the blind spot (issue 26): gaze streams from the generator
(situ.sim.gaze_stream) assessed end to end; the rules are kb/ec/mirrors.lp."""

from __future__ import annotations

import pytest

pytest.importorskip("pymovements")

from situ.frame import DEFAULT_MIRRORS, FrameError, parse_frame
from situ.gaze import GazeFrame, GazeStream
from situ.sim.gaze_stream import EYE, Fixate, Scene, interleave, mirror_direction, mirror_glance, shoulder_check, synthesize

from test_gaze import ROAD, assess, frames, perceived

# The ego car on lane -3 at 25 m/s (its centre at x = 500 + 25 t); lane -2 is the lane to its left.
# b: on -2, its centre 12 m behind the ego car's (11.7 m behind the driver's eyes, 0.3 m behind
# the centre): in the left mirror's view (mirror_exterior_near_cm = 600) and the interior mirror's
# (mirror_interior_neighbour_cm = 2000 is farther: no). c: on -2, 2.5 m behind the ego car's centre
# (2.2 m behind the eyes): in the left blind spot. Both at the ego car's speed.
BEHIND_LEFT = ("b", 488.0, -4.8, -2, 25.0)
BLIND_SPOT = ("c", 497.5, -4.8, -2, 25.0)


def drive(plan, extra, seed=3):
    scene = frames(duration=3.0, extra=extra)
    samples, planted = synthesize(plan, scene=Scene(scene), seed=seed)
    return assess(interleave(scene, samples, ROAD)), planted


def test_the_mirrors_default_to_the_contracts_placement():
    assert dict(DEFAULT_MIRRORS) == {"left": (0.5, 1.0, 1.1), "right": (0.5, -1.0, 1.1), "interior": (0.7, 0.0, 1.3)}
    # from the eyes of CONTRACT's example (-0.3, 0.4, 1.2): the left mirror 36.9 deg left, 5.7 down
    azimuth, elevation = mirror_direction("left", EYE)
    assert azimuth == pytest.approx(36.87, abs=0.01) and elevation == pytest.approx(-5.71, abs=0.01)


def test_a_mirror_glance_perceives_the_car_behind_left():
    plan = [Fixate(0.6, 0.0, -2.0), mirror_glance("left", 0.6), Fixate(1.6, 0.0, -2.0)]
    assessments, planted = drive(plan, [BEHIND_LEFT])
    glance = planted[2]          # fixation, saccade, the glance
    assert glance.kind == "fixation"
    seen = perceived(assessments)
    assert "b" in seen
    assert all(glance.onset <= t <= glance.offset + 0.1 for t in seen["b"])
    targets = {t for a in assessments for t in a.awareness.gaze_targets}
    assert {"mirror(left)", "road"} <= targets and "b" not in targets   # seen in the mirror, not directly


def test_without_the_glance_the_car_behind_left_is_unseen_and_the_left_mirror_named():
    plan = [Fixate(3.0, 0.0, -2.0)]
    assessments, _ = drive(plan, [BEHIND_LEFT])
    assert "b" not in perceived(assessments)
    last = assessments[-1]
    d = next(d for d in last.awareness.divergences if d.element == "b")
    assert d.kind == "unperceived_vehicle"
    causes = {c["kind"]: c for c in d.because}
    assert causes["mirror_never_checked"]["mirror"] == "left"
    assert d.message == "Car b behind you on the left lane — you never checked the left mirror"


def test_a_blind_spot_car_needs_the_shoulder_check():
    mirrors_only = [Fixate(0.4, 0.0, -2.0), mirror_glance("left", 0.6), Fixate(0.4, 0.0, -2.0),
                    mirror_glance("interior", 0.5), Fixate(1.2, 0.0, -2.0)]
    assessments, _ = drive(mirrors_only, [BEHIND_LEFT, BLIND_SPOT])
    seen = perceived(assessments)
    assert "b" in seen and "c" not in seen
    d = next(d for d in assessments[-1].awareness.divergences if d.element == "c")
    assert "in_blind_spot" in {c["kind"] for c in d.because}
    assert d.message == "Car c on the left lane in your blind spot — look over your shoulder"

    with_check = [Fixate(0.4, 0.0, -2.0), mirror_glance("left", 0.6), Fixate(0.4, 0.0, -2.0),
                  shoulder_check("left", 0.5), Fixate(1.2, 0.0, -2.0)]
    assessments, planted = drive(with_check, [BEHIND_LEFT, BLIND_SPOT])
    seen = perceived(assessments)
    check = planted[6]
    assert "b" in seen and "c" in seen
    assert all(check.onset <= t <= check.offset + 0.1 for t in seen["c"])
    assert any("shoulder(left)" in a.awareness.gaze_targets for a in assessments)


def test_a_glance_to_the_right_mirror_does_not_show_the_left_lanes():
    plan = [Fixate(0.6, 0.0, -2.0), mirror_glance("right", 0.6), Fixate(1.6, 0.0, -2.0)]
    assessments, _ = drive(plan, [BEHIND_LEFT])
    assert "b" not in perceived(assessments)
    assert any("mirror(right)" in a.awareness.gaze_targets for a in assessments)


def test_mirrors_set_in_the_ego_record_move_the_target():
    # the left mirror moved 40 cm up: a glance at the default place lands on no mirror
    moved = {"left": [0.5, 1.0, 1.5]}
    scene = frames(duration=3.0, extra=[BEHIND_LEFT])
    for f in scene:
        f["ego"]["mirrors"] = moved
    plan = [Fixate(0.6, 0.0, -2.0), mirror_glance("left", 0.6), Fixate(1.6, 0.0, -2.0)]
    samples, _ = synthesize(plan, scene=Scene(scene), seed=3)
    assert "b" not in perceived(assess(interleave(scene, samples, ROAD)))
    plan = [Fixate(0.6, 0.0, -2.0), mirror_glance("left", 0.6, mirrors={"left": (0.5, 1.0, 1.5)}), Fixate(1.6, 0.0, -2.0)]
    samples, _ = synthesize(plan, scene=Scene(scene), seed=3)
    assert "b" in perceived(assess(interleave(scene, samples, ROAD)))


@pytest.mark.parametrize("mirrors, field, problem", [
    ([0.5, 1.0, 1.1], "ego.mirrors", "expected an object naming interior, left, right"),
    ({"lefft": [0.5, 1.0, 1.1]}, "ego.mirrors.lefft", "did you mean 'left'?"),
    ({"left": [0.5, 1.0]}, "ego.mirrors.left", "expected a list of 3 numbers"),
    ({"right": [0.5, "x", 1.1]}, "ego.mirrors.right[1]", "expected a number"),
    ({"interior": [0.7, 0.0, 100.0]}, "ego.mirrors.interior[2]", "outside the supported range [-50, 50] m"),
])
def test_bad_mirrors_are_named(mirrors, field, problem):
    record = frames(duration=0.0)[0]
    record["ego"]["mirrors"] = mirrors
    with pytest.raises(FrameError) as err:
        parse_frame(record, index=4)
    assert err.value.field == field and err.value.frame == 4 and problem in str(err.value)


def test_mirrors_in_the_ego_record_are_parsed():
    record = frames(duration=0.0)[0]
    record["ego"]["mirrors"] = {"right": [0.4, -1.1, 1.0]}
    mirrors = dict(parse_frame(record).ego.mirrors)
    assert mirrors["right"] == (0.4, -1.1, 1.0) and mirrors["left"] == (0.5, 1.0, 1.1)


def test_the_german_messages_name_the_mirror_and_the_blind_spot():
    from situ.messages import Messages
    de = Messages("de")
    assert de.render("unperceived_vehicle", "b", [{"kind": "mirror_never_checked", "mirror": "left", "type": "car",
                                                    "position": "behind", "side": "left"}]) == \
        "Pkw b hinter Ihnen auf der linken Spur — Sie haben nie in den linken Außenspiegel geschaut"
    assert de.render("unperceived_vehicle", "c", [{"kind": "in_blind_spot", "type": "car", "side": "left"}]) == \
        "Pkw c auf der linken Spur im toten Winkel — Schulterblick"
