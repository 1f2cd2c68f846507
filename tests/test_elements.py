"""Elements read back whatever the ids (docs/FORMATS.md, "Elements and other term texts"): an id
inside a gap or lane change that is not a plain word is a JSON string, so `gap("v2,v3",v4)` is
the gap between "v2,v3" and "v4", and every reader (scene view, report, Foxglove, SAGAT, batch)
gets the ids back as they are."""

from __future__ import annotations

import json
from pathlib import Path

import clingo
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from situ import batch, sagat, terms
from situ import scene_view as sv
from situ.assessment import element_text, text
from situ.pipeline import assess_records

ROOT = Path(__file__).resolve().parents[1]

# any id the input can have: any text but NUL (frame.py rejects it: clingo strings end there)
ids = st.text(st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00"), min_size=1, max_size=12)
lanes = st.integers(-6, 6).filter(lambda n: n != 0)


def S(x):
    return clingo.String(x)


def F(name, *args):
    return clingo.Function(name, list(args))


def N(n):
    return clingo.Number(n)


def test_the_issue_example_reads_back():
    # a vehicle called "v2,v3" in the gap behind v3: before, change_lane(-3,-2,gap(v2,v3,v3))
    element = element_text(F("change_lane", N(-3), N(-2), F("gap", S("v2,v3"), S("v3"))))
    assert element == 'change_lane(-3,-2,gap("v2,v3",v3))'
    kind, (l1, l2, loc) = sv.parse_element(element)
    assert (kind, l1, l2) == ("lane_change", "-3", "-2")
    assert sv.parse_element(loc) == ("gap", ["v2,v3", "v3"])
    # plain words stay bare, as the contract's examples write them
    assert element_text(F("gap", S("v1"), S("v3"))) == "gap(v1,v3)"
    assert element_text(S("v 5")) == "v 5"        # a vehicle's element is its id as it is


@settings(max_examples=300, deadline=None)
@given(ids, ids, lanes, lanes)
def test_any_ids_round_trip_through_every_element(a, b, l1, l2):
    for loc, expected in ((F("gap", S(a), S(b)), ("gap", [a, b])),
                          (F("behind", S(a)), None), (F("ahead", S(b)), None), (F("empty", N(l2)), None)):
        element = element_text(F("change_lane", N(l1), N(l2), loc))
        kind, (r1, r2, location) = sv.parse_element(element)
        assert (kind, int(r1), int(r2)) == ("lane_change", l1, l2)
        # the location reads back to the same term, and writes back to the same text
        assert terms.parse(location) == terms.parse(text(loc)) and terms.write(terms.parse(location)) == text(loc)
        if expected:
            assert sv.parse_element(location) == expected
    # an id in its place: an id of digits reads as a number, its text is the id
    got = terms.parse(text(F("behind", S(a))))
    assert got.name == "behind" and [str(x) for x in got.args] == [a]
    assert sv.parse_element(element_text(F("gap", S(a), S(b)))) == ("gap", [a, b])
    # a vehicle: its id, whatever it spells, when the frame's ids are given
    assert sv.parse_element(element_text(S(a)), {a, b}) == ("vehicle", [a])


@settings(max_examples=200, deadline=None)
@given(ids, ids)
def test_sagat_queries_and_batch_locations_read_back(a, b):
    assert sagat.split_query(text(F("where", S(a)))) == ("where", [a])
    assert sagat.split_query(text(F("between", S(a), S(b)))) == ("between", [a, b])
    # the summary's lane_change_location is spelled as the element's location
    assert batch._location_str({"kind": "gap", "rear": a, "front": b}) == text(F("gap", S(a), S(b)))
    assert batch._location_str({"kind": "behind", "rear": a}) == text(F("behind", S(a)))


def test_a_vehicle_whose_id_reads_as_a_gap_is_that_vehicle_in_its_frame():
    assert sv.parse_element("gap(a,b)", {"gap(a,b)", "a"}) == ("vehicle", ["gap(a,b)"])
    assert sv.parse_element("gap(a,b)", {"a", "b"}) == ("gap", ["a", "b"])
    # texts written before ids were quoted still read
    assert sv.parse_element("change_lane(-2,-1,gap(car-1,car-2))") == \
        ("lane_change", ["-2", "-1", 'gap("car-1","car-2")'])
    assert sv.parse_element("v 1") == ("vehicle", ["v 1"])     # not v1: the id as it is


WEIRD = {"v1": "v1,x", "v2": "v2,v3", "v3": "v3", "v4": "gap(v2,v3)", "v5": 'say "hi"', "v6": "\u202ev6",
         "v7": "side.left"}


def _renamed(records):
    out = []
    for r in records:
        r = json.loads(json.dumps(r))
        for v in r.get("vehicles") or []:
            v["ID"] = WEIRD.get(v["ID"], v["ID"])
        out.append(r)
    return out


def test_the_handmade_take_over_with_awkward_ids_has_the_same_elements():
    """Every element of the hand-made take-over, with ids that hold commas, parentheses, quotes and
    a bidi override, reads back to the ids of the drive with the plain ids."""
    recs = [json.loads(line) for line in (ROOT / "fixtures" / "handmade_takeover.jsonl").read_text().splitlines()
            if line.strip()]
    plain = [a.to_dict() for a in assess_records(recs)]
    weird = [a.to_dict() for a in assess_records(_renamed(recs))]
    back = {w: p for p, w in WEIRD.items()}

    def read(element, frame_ids):
        kind, parts = sv.parse_element(element, frame_ids)
        if kind == "lane_change":
            l1, l2, loc = parts
            loc_kind, loc_parts = sv.parse_element(loc)
            inner = terms.parse(loc)
            args = loc_parts if loc_kind == "gap" else list(inner.args)
            return kind, l1, l2, inner.name, [back.get(x, x) if isinstance(x, str) else x for x in args]
        return kind, [back.get(x, x) for x in parts]

    seen = set()
    for p, w in zip(plain, weird):
        ids_p = {q["id"] for v in ("world", "driver") for q in p[v]["positions"]}
        ids_w = {q["id"] for v in ("world", "driver") for q in w[v]["positions"]}
        got = sorted((d["kind"], repr(read(d["element"], ids_w))) for d in w["awareness"]["divergences"])
        want = sorted((d["kind"], repr(read(d["element"], ids_p))) for d in p["awareness"]["divergences"])
        assert got == want, f"frame {p['frame']}"
        seen.update(k for k, _ in got)
    assert {"phantom_gap", "missed_lane_change", "impossible_lane_change", "wrong_lane"} <= seen
    # and the elements are written as the contract says
    elements = {d["element"] for a in weird for d in a["awareness"]["divergences"]}
    assert 'change_lane(-3,-2,gap("v2,v3",v3))' in elements


@pytest.mark.parametrize("override", ["\u202e", "\u202a", "\u202b", "\u202c", "\u202d", "\u2066", "\u2067",
                                      "\u2068", "\u2069", "\u200e", "\u200f", "\u061c"])
def test_bidi_controls_in_ids_do_not_reach_the_message(override):
    from situ.messages import Messages
    for lang in ("en", "de"):
        m = Messages(lang)
        car = f"{override}v6"
        msg = m.render("unperceived_vehicle", car, [{"kind": "never_fixated", "type": "car", "side": "left",
                                                     "position": "ahead"}])
        assert override not in msg and "v6" in msg
        msg = m.render("impossible_lane_change", f'change_lane(-3,-2,behind("{car}"))',
                       [{"kind": "location_taken", "vehicle": car, "direction": "left"}])
        assert override not in msg and "v6" in msg
    # the designer's own text (a right-to-left mark in a template) is kept as written
    assert Messages("en")._format.vformat("x\u200f{element}", (), {"element": "\u200fa\u202e"}) == "x\u200fa"
