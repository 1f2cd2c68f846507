"""docs/FORMATS.md says what the code does: its examples are read and written by situ as they stand.

Every ```json block of the document is parsed. Input examples (road lines and frames) must be
accepted by situ.frame and assessed by situ.Assessor as one stream; the output examples' keys must be
the keys situ writes: every documented key is produced by a real run, and every key a real run
produces is documented.
"""

from __future__ import annotations

import copy
import json
import re

import pytest

from conftest import ROOT
from situ import Assessor, Config, assess_records
from situ.frame import LIMITS, parse_frame, parse_road
from situ.sources import record_kind

DOC = ROOT / "docs" / "FORMATS.md"

# keys whose names are data (vehicle ids), not part of the format
MAPS = ("awareness.vehicle_status",)
# objects whose keys beyond `kind` depend on their kind, an open vocabulary of the KB (the causes of
# tasks/explain.lp): the format is "a kind and its details"
OPEN = ("awareness.divergences[].because[]",)


def json_blocks() -> list[dict]:
    text = DOC.read_text(encoding="utf-8")
    blocks = re.findall(r"```json\n(.*?)```", text, flags=re.S)
    assert blocks, "docs/FORMATS.md has no ```json blocks"
    out = []
    for block in blocks:
        try:
            out.append(json.loads(block))
        except json.JSONDecodeError as err:   # pragma: no cover - the message is the point
            pytest.fail(f"docs/FORMATS.md: a json block does not parse ({err}):\n{block}")
    return out


def examples(kind: str) -> list[dict]:
    found = [b for b in json_blocks() if record_kind(b) == kind]
    assert found, f"docs/FORMATS.md has no {kind} example"
    return found


def test_every_json_block_is_a_road_line_a_frame_or_an_assessment():
    for block in json_blocks():
        assert record_kind(block) in ("road", "frame", "gaze_sample", "assessment"), block


def test_the_documented_gaze_sample_is_accepted():
    from situ.gaze import parse_gaze_sample
    for sample in examples("gaze_sample"):
        parse_gaze_sample(sample, source="FORMATS.md")


def test_the_documented_input_is_accepted_and_assessed():
    roads, frames = examples("road"), examples("frame")
    for road in roads:
        parse_road(road, source="FORMATS.md")
    # a complete stream: the road line, then the documented frame and two more a tenth of a second apart
    stream = [roads[0]]
    for k in range(3):
        for frame in frames:
            later = copy.deepcopy(frame)
            later["t"] = round(frame["t"] + 0.1 * k, 3)
            later["ego"]["position"][0] += 3.33 * k
            for v in later["vehicles"]:
                v["position"][0] += 2.5 * k
            stream.append(later)
    road = parse_road(roads[0])
    parse_frame(frames[0], source="FORMATS.md", road=road)
    out = [a.to_dict() for a in assess_records(stream, source="FORMATS.md")]
    assert [a["frame"] for a in out] == list(range(len(stream) - 1))
    assert "v1" in out[0]["world"]["entities"]


VIEWS = ("world", "driver")   # the two views have the same keys ("Both views have the same keys.")


def key_paths(value, prefix: str = "") -> set[str]:
    """Every key of a JSON value as a dotted path; list items as [], the keys of MAPS and the
    details of OPEN as *, both views as <view>."""
    paths = set()
    if isinstance(value, dict):
        for key, item in value.items():
            path = f"{prefix}.{key}" if prefix else ("<view>" if key in VIEWS else key)
            if prefix in MAPS or (prefix in OPEN and key != "kind"):
                path = f"{prefix}.*"
            paths.add(path)
            paths |= key_paths(item, path)
    elif isinstance(value, list):
        for item in value:
            paths |= key_paths(item, f"{prefix}[]")
    return paths


@pytest.fixture(scope="module")
def produced(handmade_records) -> set[str]:
    """The keys of real assessments: a whole drive, and late (stale) frames."""
    paths = set()
    for a in assess_records(handmade_records, source="handmade"):
        paths |= key_paths(a.to_dict())
    assessor = Assessor(source="handmade")
    assessor.feed(handmade_records[0])
    assessor.feed(handmade_records[1])
    assessor.config = Config(budget_ms=0.000001)
    late = assessor.feed(handmade_records[2])
    assert late.stale and late.late
    paths |= key_paths(late.to_dict())
    asked = Assessor(source="handmade", config=Config(sagat=True))     # situ run --sagat
    for record in handmade_records[:3]:
        a = asked.feed(record)
        if a is not None:
            paths |= key_paths(a.to_dict())
    return paths


def documented() -> set[str]:
    paths = set()
    for example in examples("assessment"):
        paths |= key_paths(example)
    return paths


@pytest.mark.slow   # a subprocess or many assessments: make test, not make check
def test_every_documented_output_key_is_produced(produced):
    missing = sorted(documented() - produced)
    assert not missing, f"docs/FORMATS.md documents output keys situ does not write: {missing}"


def test_every_output_key_is_documented(produced):
    undocumented = sorted(produced - documented())
    assert not undocumented, (f"situ writes output keys docs/FORMATS.md does not show in an example "
                              f"(add them, and say what they mean): {undocumented}")


def test_the_documented_ranges_are_the_code_s():
    text = DOC.read_text(encoding="utf-8")
    for name, limit in LIMITS.items():
        assert limit.text() in text, f"docs/FORMATS.md does not give the range of {name}: {limit.text()}"


def test_the_stale_example_is_a_real_first_late_frame_and_later_ones_repeat_the_last(handmade_records):
    """The documented late frame is what situ writes for a first frame that misses its budget
    (nothing to repeat yet: no score keys); a later late frame repeats the last assessment."""
    stale = [b for b in examples("assessment") if b.get("stale")]
    assert len(stale) == 1
    late = Assessor(source="handmade", config=Config(budget_ms=0.000001))
    late.feed(handmade_records[0])                       # the road line
    assert late.feed(handmade_records[1]).to_dict() == stale[0]
    assessor = Assessor(source="handmade")
    assessor.feed(handmade_records[0])
    computed = assessor.feed(handmade_records[1]).to_dict()
    assessor.config = Config(budget_ms=0.000001)
    for record in handmade_records[2:4]:
        repeated = assessor.feed(record).to_dict()
        assert repeated.pop("stale") is True and repeated.pop("late") is True
        assert (repeated.pop("frame"), repeated.pop("t")) == (record_index(handmade_records, record), record["t"])
        assert repeated == {k: v for k, v in computed.items() if k not in ("frame", "t")}


def record_index(records: list[dict], record: dict) -> int:
    """The frame number of a record (the road line does not count)."""
    return [r for r in records if "road" not in r].index(record)
