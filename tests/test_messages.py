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
