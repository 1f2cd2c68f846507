"""The README's recipe for a new divergence kind, followed word for word on a copy of the KB: its
code blocks become the files they name, its #include line goes where it says, and the new kind
then has a real message and a cause in `situ run`'s output."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def recipe() -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    start = text.index("Adding a divergence kind end to end")
    return text[start:text.index("KB constants are tuned", start)]


def blocks(text: str) -> list[tuple[str, str, str]]:
    """(language, the file its first line names, its text) of every fenced block of the recipe."""
    found = []
    for lang, body in re.findall(r"```(\w+)\n(.*?)\n\s*```", text, flags=re.S):
        body = "\n".join(line[3:] if line.startswith("   ") else line for line in body.splitlines())
        first = body.splitlines()[0]
        m = re.match(r"^[%#]\s*(kb/\S+?)(?:,| --|$)", first)
        assert m, f"a block of the recipe does not say which file it is: {first!r}"
        found.append((lang, m.group(1), body + "\n"))
    return found


def apply_recipe(kb: Path) -> dict[str, str]:
    """Apply the recipe to the KB copy `kb`; the templates added, by language file."""
    text = recipe()
    [include] = re.findall(r"`(#include \"[^\"]+\"\.)` after `([^`]+)`", text)
    main = kb / "main.lp"
    lines = main.read_text(encoding="utf-8").splitlines()
    at = next(i for i, line in enumerate(lines) if f'"{include[1]}"' in line)
    main.write_text("\n".join(lines[:at + 1] + [include[0]] + lines[at + 1:]) + "\n", encoding="utf-8")
    templates = {}
    for lang, name, body in blocks(text):
        target = kb.parent / name
        if lang == "ini":              # lines under [messages] of an existing file
            added = [line for line in body.splitlines() if line.strip() and not line.startswith("#")]
            ini = target.read_text(encoding="utf-8")
            assert "\n[messages]\n" in ini
            target.write_text(ini.replace("\n[messages]\n", "\n[messages]\n" + "\n".join(added) + "\n", 1),
                              encoding="utf-8")
            templates[target.name] = added
        else:                          # a new file
            assert not target.exists(), target
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(body, encoding="utf-8")
    return templates


@pytest.fixture(scope="module")
def kb_copy(tmp_path_factory):
    root = tmp_path_factory.mktemp("recipe")
    shutil.copytree(ROOT / "kb", root / "kb")
    templates = apply_recipe(root / "kb")
    return root / "kb", templates


def test_the_recipe_names_every_part(kb_copy):
    kb, templates = kb_copy
    assert (kb / "tasks" / "fast_approach.lp").exists()
    assert list((kb / "tests" / "tasks" / "fast_approach").glob("*.lp"))
    assert sorted(templates) == ["de.ini", "en.ini"]
    assert all(line.startswith("fast_approach.closing_in = ") for lines in templates.values() for line in lines)


def test_the_recipe_fixture_passes_on_the_kb_with_the_recipe(kb_copy, monkeypatch):
    from situ import kbtest

    kb, _ = kb_copy
    monkeypatch.setenv("SITU_KB", str(kb))
    loaded = kbtest.load_kb(str(kb / "main.lp"))
    for path in (kb / "tests" / "tasks" / "fast_approach").glob("*.lp"):
        assert kbtest.check(kbtest.parse_fixture(path), loaded) == []


@pytest.mark.parametrize("lang", ["en", "de"])
def test_the_new_kind_gets_its_message_and_its_cause(kb_copy, tmp_path, lang):
    """`situ run fixtures/default.jsonl` (its first frames) on the KB with the recipe: v2, a car on the
    lane left of the ego car and faster than it (frame 0: 29.11... m/s against the ego's 26.664), is a
    fast_approach with the cause closing_in, its closing speed the difference of the two speeds and
    the message the template with the car's words, not `default`'s `Check v2`."""
    kb, _ = kb_copy
    lines = (ROOT / "fixtures" / "default.jsonl").read_text(encoding="utf-8").splitlines()
    recording = tmp_path / "first.jsonl"
    recording.write_text("\n".join(lines[:4]) + "\n", encoding="utf-8")
    frame0 = json.loads(lines[1])
    env = {**os.environ, "SITU_KB": str(kb), "PYTHONPATH": str(ROOT / "host")}
    done = subprocess.run([sys.executable, "-m", "situ.cli", "run", str(recording), "--lang", lang,
                           "--recycle-every", "0"], capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    first = json.loads(done.stdout.splitlines()[0])
    found = {d["element"]: d for d in first["awareness"]["divergences"] if d["kind"] == "fast_approach"}
    assert found, first["awareness"]["divergences"]
    ego_speed = frame0["ego"]["velocities"][0]
    for element, d in found.items():
        vehicle = next(v for v in frame0["vehicles"] if v["ID"] == element)
        assert vehicle["position"][0] < frame0["ego"]["position"][0]          # behind
        [cause] = d["because"]
        assert cause["kind"] == "closing_in"
        assert cause["closing_speed"] == pytest.approx(vehicle["velocities"][0] - ego_speed, abs=0.011)
        assert cause["closing_speed"] > 0
        # lanes are numbered -1 (leftmost) to -3: one more is the lane to the left (kb/messages [words])
        where = {0: "same", 1: "left", -1: "right"}[vehicle["lane"] - frame0["ego"]["current_lane"]]
        side = {"en": {"same": "in your lane", "left": "on the left lane", "right": "on the right lane"},
                "de": {"same": "auf Ihrer Spur", "left": "auf der linken Spur",
                       "right": "auf der rechten Spur"}}[lang][where]
        kind = {"en": "Car", "de": "Pkw"}[lang] if vehicle["type"] == "car" else None
        words = {"en": f"{kind} {element} {side} is closing in from behind, {cause['closing_speed']:.1f} m/s "
                       f"faster than you",
                 # German HMIs: km/h (3.6 km/h per m/s), no decimals (de.ini's [format] and |km/h)
                 "de": f"{kind} {element} {side} kommt von hinten näher, {cause['closing_speed'] * 3.6:.0f} km/h "
                       f"schneller als Sie"}
        assert d["message"] == words[lang]
