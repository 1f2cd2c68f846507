"""The message templates (kb/messages/*.ini) are the only place message text lives."""

from __future__ import annotations

import re
import shutil

import pytest

from situ.kb import kb_dir
from situ.messages import MessageError, Messages, languages

KINDS = ("unperceived_vehicle", "forgotten_vehicle", "position_error", "wrong_lane", "phantom_gap",
         "impossible_lane_change", "missed_lane_change")


def kb_causes() -> set[tuple[str, str]]:
    """Every (kind, cause) a rule of tasks/explain.lp can derive (because(kind-or-K, _, cause, T))."""
    text = (kb_dir() / "tasks" / "explain.lp").read_text(encoding="utf-8")
    out = set()
    for kind, cause in re.findall(r"^because\((\w+),[^:]*?,\s*(\w+),\s*T\)\s*:-", text, re.M):
        for k in (KINDS if kind == "K" else (kind,)):
            if not (kind == "K" and k not in ("impossible_lane_change", "missed_lane_change")):
                out.add((k, cause))
    return out


def test_both_languages_have_a_template_for_every_cause():
    causes = kb_causes()
    assert ("wrong_lane", "changed_lane_unseen") in causes and len(causes) >= 20
    assert set(languages()) >= {"en", "de"}
    for language in ("en", "de"):
        m = Messages(language)
        missing = [f"{k}.{c}" for k, c in sorted(causes) if f"{k}.{c}" not in m.templates]
        assert not missing, f"{language}: no template for {missing}"


def test_rendering_words_units_and_unknown_fields():
    m = Messages("en")
    text = m.render("unperceived_vehicle", "t3", [{"kind": "never_fixated", "type": "truck", "side": "left",
                                                   "position": "behind"}])
    assert text == "Truck t3 behind you on the left lane — not seen yet"
    text = m.render("position_error", "c1", [{"kind": "braked_unseen", "type": "car", "side": "same",
                                              "speed_then": 30.0, "speed_now": 21.0}])
    assert text == "Car c1 in your lane braked (30 → 21 m/s) since you last looked"
    # a detail the cause lacks shows as "?"; a kind without a template falls back to default
    assert "?" in m.render("wrong_lane", "v", [{"kind": "changed_lane_unseen"}])
    assert m.render("a_new_kind", "v9", [{"kind": "anything"}]) == "Check v9"


def test_a_designer_edits_the_text_without_touching_code(tmp_path, monkeypatch):
    kb = tmp_path / "kb"
    shutil.copytree(kb_dir(), kb, ignore=shutil.ignore_patterns("tests"))
    ini = kb / "messages" / "en.ini"
    ini.write_text(ini.read_text(encoding="utf-8").replace(
        "— not seen yet", "— LOOK!"), encoding="utf-8")
    monkeypatch.setenv("SITU_KB", str(kb))
    m = Messages("en")
    assert m.render("unperceived_vehicle", "v", [{"kind": "never_fixated", "type": "car", "side": "same",
                                                  "position": "ahead"}]).endswith("— LOOK!")


def test_an_unknown_language_is_a_clear_error():
    with pytest.raises(MessageError, match="no message templates for language 'xx'.*available: de, en"):
        Messages("xx")


# --------------------------------------------------------------------------- where a car is (issue 25.7)

def _two_over_drive() -> list[dict]:
    """Three lanes (-1 left, -3 right); the ego car on -3 at 25 m/s. Car "B" drives 30 m ahead on
    -2 (the lane next to the ego's) and is looked at for the first second; at t = 2.0 it moves,
    unseen, to -1, two lanes to the left of the ego car."""
    frames = [{"road": {"lanes": [-1, -2, -3]}}]
    for i in range(31):
        t = round(i * 0.1, 1)
        lane = -2 if t < 2.0 else -1
        y = {-1: -1.6, -2: -4.8}[lane]
        frames.append({
            "t": t,
            "ego": {"ID": "ego", "type": "car", "position": [100.0 + 25 * t, -8.0, 0.0], "orientation": [0.0, 0.0, 0.0],
                    "velocities": [25.0, 0.0, 0.0], "indicator_left": False, "indicator_right": False,
                    "acceleration": 0.0, "current_speed_limit": 120, "current_lane": -3},
            "automation": {"takeover_request": False, "time_until_odd_boundary": 60.0, "criticality_level": 0,
                           "takeover_reason": "none", "ego_automation_state": True},
            "vehicles": [{"ID": "B", "type": "car", "position": [130.0 + 25 * t, y, 0.0],
                          "orientation": [0.0, 0.0, 0.0], "velocities": [25.0, 0.0, 0.0],
                          "acceleration": [0.0, 0.0, 0.0], "dimension": [4.5, 1.8, 1.5], "lane": lane,
                          "fixation_probability": 0.9 if t <= 1.0 else 0.0,
                          "fixation_time": 100 * (i + 1) if t <= 1.0 else 0}],
        })
    return frames


@pytest.mark.parametrize("language, where", [("en", "now two lanes to the left"),
                                             ("de", "jetzt zwei Spuren weiter links")])
def test_a_car_two_lanes_over_is_said_to_be_there(language, where):
    from situ import Config
    from situ.pipeline import assess_records
    out = [a.to_dict() for a in assess_records(_two_over_drive(), config=Config(language=language))]
    found = [(a["t"], d) for a in out for d in a["awareness"]["divergences"]
             if d["kind"] == "wrong_lane" and d["element"] == "B"]
    assert found, "no wrong_lane for B"
    t, d = found[0]
    cause = next(c for c in d["because"] if c["kind"] == "changed_lane_unseen")
    assert (cause["from"], cause["to"], cause["side"], cause["lanes_over"]) == (-2, -1, "far_left", 2)
    assert d["message"].endswith(where) and "?" not in d["message"], d["message"]


def test_every_language_says_where_a_far_car_is():
    for language in languages():
        m = Messages(language)
        for side in ("far_left", "far_right"):
            for n in (2, 3, 7):
                text = m.render("wrong_lane", "B", [{"kind": "changed_lane_unseen", "from": -2, "to": -1,
                                                     "type": "car", "side": side, "lanes_over": n}])
                assert "?" not in text and "{" not in text, (language, text)
    assert Messages("en").render("unperceived_vehicle", "c5", [
        {"kind": "never_fixated", "type": "car", "side": "far_right", "lanes_over": 3, "position": "ahead"}]) \
        == "Car c5 ahead three lanes to the right — not seen yet"


# --------------------------------------------------------------------------- ids are not words (issue 25.9)

@pytest.mark.parametrize("language", ["en", "de"])
def test_an_id_that_spells_a_word_key_is_shown_as_it_is(language):
    m = Messages(language)
    never = {"kind": "never_fixated", "type": "car", "side": "left", "position": "ahead"}
    plain = m.render("unperceived_vehicle", "c1", [never])
    for car in ("side.left", "type.truck", "position.ahead", "direction.left", "left", "car"):
        # the same message as for a car called c1, with the id in its place
        assert m.render("unperceived_vehicle", car, [never]) == plain.replace("c1", car)
    taken = {"kind": "location_taken", "direction": "left"}
    plain = m.render("impossible_lane_change", "change_lane(-3,-2,behind(c1))", [{**taken, "vehicle": "c1"}])
    got = m.render("impossible_lane_change", "change_lane(-3,-2,behind(side.left))", [{**taken, "vehicle": "side.left"}])
    assert got == plain.replace("c1", "side.left")
    # both vehicles of a gap, one of them called like a word
    got = m.render("missed_lane_change", "change_lane(-3,-2,gap(a,b))",
                   [{"kind": "vehicle_absent", "vehicle": ["side.right", "type.car"], "direction": "left"}])
    assert "side.right, type.car" in got


# --------------------------------------------------------------------------- numbers (issue 25.10)

def test_german_numbers_have_a_decimal_comma_and_german_units():
    de, en = Messages("de"), Messages("en")
    forgotten = [{"kind": "retention_passed", "type": "car", "side": "left", "position": "ahead",
                  "last_fixation": 1.0}]
    assert de.render("forgotten_vehicle", "c1", forgotten).endswith("seit 1,0 s nicht angesehen")
    assert en.render("forgotten_vehicle", "c1", forgotten).endswith("since 1.0 s")
    moved = [{"kind": "moved_in_unseen", "vehicle": "c2", "t": 4.0}]
    assert de.render("phantom_gap", "gap(a,b)", moved) == "c2 ist bei 4,0 s in die Lücke gefahren"
    short = [{"kind": "too_short", "short_by": 42.0, "direction": "left"}]
    assert de.render("impossible_lane_change", "change_lane(-2,-1,gap(a,b))", short).endswith("42 m zu kurz")
    # speeds as a German HMI shows them: km/h (30 m/s = 108 km/h, 21 m/s = 75.6 km/h)
    braked = [{"kind": "braked_unseen", "type": "car", "side": "same", "speed_then": 30.0, "speed_now": 21.0}]
    assert "(108 → 76 km/h)" in de.render("position_error", "c1", braked)
    # no decimal point in any German message over these values; a lane id keeps its sign
    assert "→ -1" in de.render("wrong_lane", "c1", [{"kind": "changed_lane_unseen", "from": -2, "to": -1,
                                                     "side": "left", "type": "car"}])


def test_the_number_format_is_a_setting_of_the_language_file(tmp_path, monkeypatch):
    kb = tmp_path / "kb"
    shutil.copytree(kb_dir(), kb, ignore=shutil.ignore_patterns("tests"))
    ini = kb / "messages" / "en.ini"
    ini.write_text(ini.read_text(encoding="utf-8").replace("decimal = .", "decimal = ,")
                   .replace("{speed_then:.0f} → {speed_now:.0f} m/s", "{speed_then:.0f|mph} → {speed_now:.0f|mph} mph"),
                   encoding="utf-8")
    monkeypatch.setenv("SITU_KB", str(kb))
    m = Messages("en")
    assert m.render("forgotten_vehicle", "c1", [{"kind": "retention_passed", "last_fixation": 2.5}]).endswith("2,5 s")
    # 30 m/s = 67.1 mph, 21 m/s = 47.0 mph
    assert "(67 → 47 mph)" in m.render("position_error", "c1", [{"kind": "braked_unseen", "speed_then": 30.0,
                                                                 "speed_now": 21.0}])
    ini.write_text(ini.read_text(encoding="utf-8").replace("|mph}", "|furlongs}"), encoding="utf-8")
    with pytest.raises(MessageError, match="position_error.braked_unseen: no display unit 'furlongs'"):
        Messages("en")
    ini.write_text(ini.read_text(encoding="utf-8").replace("|furlongs}", "}").replace("thousands = ,", "grouping = ,"),
                   encoding="utf-8")
    with pytest.raises(MessageError, match=r"\[format\] has no setting grouping"):
        Messages("en")
