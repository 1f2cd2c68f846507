"""The SUMO construction-site scenario, the driver gaze model and `situ simulate`.

The simulations run headless in this process through libsumo (a 30 s drive takes about half a
second); the tests that run the pipeline on them take longer (about 10 s per drive at 5 Hz).
"""

from __future__ import annotations

import functools
import json
import math

import pytest

pytest.importorskip("libsumo")
pytest.importorskip("sumolib")

from situ.frame import parse_frame, parse_road  # noqa: E402
from situ.sim.gaze_model import PROFILES, DriverModel, EgoPose, SceneObject  # noqa: E402
from situ.sim.scenario import RoadLayout, build_network  # noqa: E402
from situ.sources.sumo import SimulationConfig, SumoSimulation, centre_from_front  # noqa: E402

LANE_WIDTH = 3.2


@functools.lru_cache(maxsize=None)
def simulate(profile: str = "attentive", seed: int = 1, rate: float = 10.0):
    sim = SumoSimulation(SimulationConfig(profile=profile, seed=seed, rate=rate))
    records = list(sim.records())
    return records, sim.log


def frames(records):
    return [r for r in records if "road" not in r and "gaze_sample" not in r]


def lane_end_x(records) -> float:
    ends = records[0]["road"]["lane_ends"]
    assert [e["lane"] for e in ends] == [-3]
    return ends[0]["x"]


def neighbours(frame, lane):
    """The vehicles directly behind and ahead of the ego car (by centre station) on a lane."""
    ex = frame["ego"]["position"][0]
    on = [v for v in frame["vehicles"] if v["lane"] == lane]
    behind = [v for v in on if v["position"][0] < ex]
    ahead = [v for v in on if v["position"][0] >= ex]
    rear = max(behind, key=lambda v: v["position"][0]) if behind else None
    front = min(ahead, key=lambda v: v["position"][0]) if ahead else None
    return rear, front


def bumper_gaps(frame, rear, front):
    ego = frame["ego"]
    ex, half = ego["position"][0], ego["dimension"][0] / 2
    back = (ex - half) - (rear["position"][0] + rear["dimension"][0] / 2) if rear else math.inf
    ahead = (front["position"][0] - front["dimension"][0] / 2) - (ex + half) if front else math.inf
    return back, ahead


# -- the network --------------------------------------------------------------------------

def test_network_builds_and_maps_lanes_to_opendrive(tmp_path):
    net = build_network(cache_dir=tmp_path)
    assert net.exists() and net.suffix == ".xml"
    assert build_network(cache_dir=tmp_path) == net  # cached
    layout = RoadLayout.from_net(net)
    assert layout.lanes == [-1, -2, -3]
    assert layout.lane_ids["approach_0"] == -3 and layout.lane_ids["approach_2"] == -1
    assert layout.lane_ids["workzone_0"] == -2 and layout.lane_ids["workzone_1"] == -1
    internal = {k: v for k, v in layout.lane_ids.items() if k.startswith(":")}
    assert internal and set(internal.values()) <= {-1, -2}  # the lane being entered, never 0
    assert 0 not in layout.lane_ids.values()
    (end,) = layout.lane_ends
    assert end["lane"] == -3 and 1390 <= end["x"] <= 1400
    road = parse_road(layout.road_record())
    assert road.lanes == (-1, -2, -3)


def test_centre_from_front_bumper():
    # driving east (compass 90 degrees): the centre is half a length behind the front bumper
    x, y, yaw = centre_from_front(100.0, -4.8, 90.0, 4.0)
    assert (round(x, 9), round(y, 9), round(yaw, 9)) == (98.0, -4.8, 0.0)
    # heading slightly left (north of east): the centre is behind and to the right
    x, y, yaw = centre_from_front(100.0, -4.8, 80.0, 4.0)
    assert yaw > 0 and x < 98.1 and y < -4.8


# -- the scenario -------------------------------------------------------------------------

def test_records_follow_the_contract():
    records, _ = simulate()
    assert list(records[0]) == ["road"]
    road = parse_road(records[0])
    previous = None
    for index, record in enumerate(frames(records)):
        frame = parse_frame(record, source="sumo", index=index, road=road, previous_t=previous)
        previous = frame.t
        ego = record["ego"]
        for v in record["vehicles"]:
            assert v["lane"] in (-1, -2, -3)
            assert math.dist(v["position"][:2], ego["position"][:2]) <= 200.0  # sensor range
            assert 0.0 <= v["fixation_probability"] <= 1.0 and v["fixation_time"] >= 0
        ids = [v["ID"] for v in record["vehicles"]]
        assert ids == sorted(ids)
        assert record["gaze"]["direction"] != [0.0, 0.0, 0.0]
    assert 15 <= len({v["ID"] for r in frames(records) for v in r["vehicles"]}) <= 25
    assert {v["type"] for r in frames(records) for v in r["vehicles"]} >= {"car", "truck"}
    assert len(frames(records)) == 300  # 30 s at 10 Hz


def test_vehicles_sit_on_their_lanes():
    records, _ = simulate()
    for record in frames(records):
        for v in [record["ego"] | {"lane": record["ego"]["current_lane"]}] + record["vehicles"]:
            centre = -(abs(v["lane"]) - 0.5) * LANE_WIDTH
            # within the lane, or crossing into it during a lane change
            assert abs(v["position"][1] - centre) <= LANE_WIDTH / 2 + 0.05, (record["t"], v["ID"])


def test_the_ego_lane_ends_at_the_construction_site():
    records, _ = simulate()
    end = lane_end_x(records)
    assert frames(records)[0]["ego"]["current_lane"] == -3
    for record in frames(records):
        for v in record["vehicles"]:
            if v["lane"] == -3:
                assert v["position"][0] < end
    # the traffic on the right lane has merged before the closure
    last = frames(records)[-1]
    assert last["ego"]["position"][0] > end
    assert all(v["lane"] != -3 for v in last["vehicles"] if v["position"][0] > end)


def test_takeover_request_audio_and_takeover():
    records, log = simulate()
    fs = frames(records)
    tor = [r for r in fs if r["automation"]["takeover_request"]]
    assert tor, "no take-over request"
    first = tor[0]
    assert abs(first["t"] - log.tor) < 0.11
    a = first["automation"]
    assert a["takeover_reason"] == "construction_site" and a["ego_automation_state"]
    assert 11.0 <= a["time_until_odd_boundary"] <= 12.0
    assert a["criticality_level"] >= 1
    # the time budget is the distance to the lane end over the speed
    ego = first["ego"]
    front = ego["position"][0] + ego["dimension"][0] / 2
    assert a["time_until_odd_boundary"] == pytest.approx((lane_end_x(records) - front) / ego["velocities"][0], abs=0.01)
    # the chime sounds for about 2 s from the request
    audio = [r["t"] for r in fs if r["audio_signal"]]
    assert audio[0] == first["t"] and 1.9 <= audio[-1] - audio[0] + 0.1 <= 2.1
    # the driver takes over after a reaction time, and the automation stays off
    manual = [r for r in fs if not r["automation"]["ego_automation_state"]]
    assert manual and manual[0]["t"] - first["t"] > 1.0
    assert all(not r["automation"]["ego_automation_state"] for r in fs if r["t"] >= manual[0]["t"])
    assert not manual[0]["automation"]["takeover_request"]


def test_ego_changes_into_a_gap_on_the_left_lane():
    records, log = simulate()
    fs = frames(records)
    lanes = [r["ego"]["current_lane"] for r in fs]
    switch = lanes.index(-2)
    assert set(lanes[:switch]) == {-3} and set(lanes[switch:]) == {-2}  # once, -3 -> -2
    takeover = next(r["t"] for r in fs if not r["automation"]["ego_automation_state"])
    assert fs[switch]["t"] > takeover
    assert fs[switch]["ego"]["position"][0] < lane_end_x(records)
    assert any(r["ego"]["indicator_left"] for r in fs[switch - 10:switch])
    # into a gap: a vehicle behind and one ahead on the new lane, with room on both sides,
    # and nobody alongside during the manoeuvre
    rear, front = neighbours(fs[switch], -2)
    assert rear is not None and front is not None
    back, ahead = bumper_gaps(fs[switch], rear, front)
    assert back > 10.0 and ahead > 10.0
    for r in fs[switch - 15:switch + 15]:
        for v in r["vehicles"]:
            if v["lane"] == -2:
                overlap = abs(v["position"][0] - r["ego"]["position"][0]) < (v["dimension"][0] + 4.8) / 2
                assert not overlap, (r["t"], v["ID"])
    assert (log.lane_change_from, log.lane_change_to) == (-3, -2)


@pytest.mark.parametrize("profile", ["distracted", "late_left"])
def test_other_profiles_take_over_later_and_still_change_lanes(profile):
    records, log = simulate(profile)
    _, attentive = simulate()
    assert log.takeover > attentive.takeover
    assert log.lane_change_request > attentive.lane_change_request
    assert log.lane_change is not None and (log.lane_change_from, log.lane_change_to) == (-3, -2)


# -- determinism --------------------------------------------------------------------------

def test_same_seed_gives_identical_records():
    def run(seed):
        sim = SumoSimulation(SimulationConfig(profile="distracted", seed=seed, rate=10, duration=20))
        return [json.dumps(r, separators=(",", ":")) for r in sim.records()]

    first = run(7)
    assert run(7) == first
    assert run(8) != first


def test_bundled_fixture_is_up_to_date():
    """fixtures/construction_site.jsonl is what `situ simulate --record ... --seed 1 --rate 10` writes."""
    from situ.sim.scenario import REPO_ROOT

    path = REPO_ROOT / "fixtures" / "construction_site.jsonl"
    records, _ = simulate("attentive", 1, 10.0)
    expected = "".join(json.dumps(r, separators=(",", ":")) + "\n" for r in records)
    assert path.read_text(encoding="utf-8") == expected, (
        "regenerate: situ simulate --record fixtures/construction_site.jsonl --profile attentive --seed 1 --rate 10")
    assert path.stat().st_size < 1_500_000


# -- the gaze model -----------------------------------------------------------------------

def _scene(t):
    ego = EgoPose(x=100.0 + 27 * t, y=-8.0, yaw=0.0, lane=-3)
    objects = [
        SceneObject("ahead", ego.x + 40, -8.0, -3, 4.5, 1.8, 1.5),
        SceneObject("left_behind", ego.x - 30, -4.8, -2, 4.5, 1.8, 1.5),
        SceneObject("left_beside", ego.x + 5, -4.8, -2, 16.5, 2.55, 4.0, "truck"),
        SceneObject("far_left", ego.x + 80, -1.6, -1, 4.5, 1.8, 1.5),
    ]
    return ego, objects


def _drive(profile, seed, tor=5.0, until=15.0, dt=0.05):
    model = DriverModel(profile, seed)
    samples = []
    for i in range(1, int(until / dt) + 1):
        t = round(i * dt, 6)
        if t >= tor:
            model.notify_tor(tor)
        ego, objects = _scene(t)
        model.step(t, ego, objects)
        samples.append(model.sample(t, ego, objects))
    return model, samples


def test_gaze_model_is_seeded_and_bounded():
    a, sa = _drive("attentive", 3)
    b, sb = _drive("attentive", 3)
    assert a.log == b.log and sa == sb
    c, _ = _drive("attentive", 4)
    assert c.log != a.log
    for s in sa:
        assert abs(math.sqrt(sum(d * d for d in s.direction)) - 1.0) < 1e-9
        for p, ms in s.fixations.values():
            assert 0.0 <= p <= 1.0 and ms >= 0
    # a fixated vehicle gets a high probability and a growing fixation time
    hits = [(s.target, s.fixations[s.target]) for s in sa if s.target and s.aoi]
    assert hits and max(p for _, (p, _) in hits) > 0.8
    assert max(ms for _, (_, ms) in hits) > 200


def test_gaze_model_orients_to_the_hmi_after_the_chime():
    model, _ = _drive("attentive", 1)
    after = [entry for entry in model.log if entry[0] >= 5.0]
    assert after[0][2] == "hmi" and after[0][0] <= 5.0 + PROFILES["attentive"].orienting_latency + 0.25


def test_profiles_differ_as_described():
    def share(log, aoi, t0, t1):
        total = sum(min(e, t1) - max(s, t0) for s, e, a, _ in log if e > t0 and s < t1)
        return sum(min(e, t1) - max(s, t0) for s, e, a, _ in log if a == aoi and e > t0 and s < t1) / total

    attentive, _ = _drive("attentive", 2)
    distracted, _ = _drive("distracted", 2)
    late, _ = _drive("late_left", 2)
    # before the request the distracted driver is mostly on the secondary task
    assert share(distracted.log, "secondary", 0.0, 5.0) > 0.6 > share(attentive.log, "secondary", 0.0, 5.0)
    assert distracted.takeover_time > attentive.takeover_time
    # the late_left driver does not look left until left_check_delay after the request
    delay = PROFILES["late_left"].left_check_delay
    assert not [e for e in late.log if e[2] in ("mirror_left", "left_lane") and 5.0 <= e[0] < 5.0 + delay]
    assert [e for e in attentive.log if e[2] in ("mirror_left", "left_lane") and 5.0 <= e[0] < 5.0 + delay]


# -- with the pipeline --------------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def assessed(profile: str):
    pipeline = pytest.importorskip("situ.pipeline")
    records, log = simulate(profile, 1, 5.0)
    assessor = pipeline.Assessor(source=f"sumo:{profile}")
    out = []
    for record in records:
        a = assessor.feed(record)
        if a is not None:
            out.append(a.to_dict())
    return records, log, out


def test_lane_change_goes_into_a_gap_the_world_view_projected():
    records, log, out = assessed("attentive")
    change = next(d for d in out for e in d["world"]["events"] if e.startswith("change_lane(ego,"))
    event = next(e for e in change["world"]["events"] if e.startswith("change_lane(ego,"))
    assert event.startswith("change_lane(ego,-3,-2,gap(")
    rear, front = event[len("change_lane(ego,-3,-2,gap("):-2].split(",")
    # the same neighbours as in the simulated scene
    frame = next(r for r in frames(records) if r["t"] == change["t"])
    sim_rear, sim_front = neighbours(frame, -2)
    assert (rear, front) == (sim_rear["ID"], sim_front["ID"])
    # ... and the world view listed that lane change as possible before it happened
    before = [d for d in out if d["t"] < change["t"]]
    listed = [d["t"] for d in before for c in d["world"]["lane_changes"]
              if c["from"] == -3 and c["to"] == -2 and c["location"].get("kind") == "gap"
              and c["location"].get("rear") == rear and c["location"].get("front") == front]
    assert listed, f"gap({rear},{front}) never projected as possible before {change['t']}"
    assert min(listed) <= log.lane_change_request


def test_attentive_driver_diverges_less_than_distracted_after_the_tor():
    def divergences(profile):
        _, log, out = assessed(profile)
        return sum(len(d["awareness"]["divergences"]) for d in out if d["t"] >= log.tor)

    assert divergences("attentive") < divergences("distracted")


# -- the command --------------------------------------------------------------------------

def test_situ_simulate_command(tmp_path, capsys):
    pytest.importorskip("situ.pipeline")
    from situ.cli import main

    record, out = tmp_path / "rec.jsonl", tmp_path / "out.jsonl"
    code = main(["simulate", "--duration", "2", "--rate", "5", "--record", str(record), "--out", str(out)])
    assert code == 0
    captured = capsys.readouterr()
    assert captured.out == ""
    assert "situ: t=" in captured.err and "real time" in captured.err
    lines = record.read_text().splitlines()
    assert json.loads(lines[0]) == {"road": {"lanes": [-1, -2, -3], "lane_ends": [{"lane": -3, "x": 1396.0}]}}
    assert len(lines) == 1 + 10
    assessments = [json.loads(x) for x in out.read_text().splitlines()]
    assert len(assessments) == 10 and {"world", "driver", "awareness"} <= set(assessments[0])


def test_live_assessments_equal_the_replay_of_the_recording(tmp_path, capsys):
    """`situ simulate --record R --out A` then `situ run R` gives A again, byte for byte."""
    pytest.importorskip("situ.pipeline")
    from situ.cli import main

    record, live, replay = tmp_path / "rec.jsonl", tmp_path / "live.jsonl", tmp_path / "replay.jsonl"
    args = ["simulate", "--profile", "late_left", "--seed", "3", "--duration", "14", "--rate", "2", "--quiet"]
    assert main(args + ["--record", str(record), "--out", str(live)]) == 0
    assert main(["run", str(record), "--out", str(replay)]) == 0
    capsys.readouterr()
    assert live.read_bytes() == replay.read_bytes() and live.stat().st_size > 0


def test_situ_simulate_writes_assessments_to_stdout(capsys):
    pytest.importorskip("situ.pipeline")
    from situ.cli import main

    assert main(["simulate", "--duration", "1", "--rate", "5", "--quiet"]) == 0
    captured = capsys.readouterr()
    lines = captured.out.splitlines()
    assert len(lines) == 5 and all(json.loads(x)["t"] > 0 for x in lines)


# -- mirror checks before the lane change ---------------------------------------------------

def _kb_has_mirror_rules() -> bool:
    """The KB decides what a fixation on a mirror perceives (issue 26's mirror rules)."""
    from situ.kb import kb_dir

    return any("mirror" in p.name for p in kb_dir().rglob("*.lp") if "tests" not in p.parts)


LEFT_MIRROR_BEHIND = (2.0, 60.0)   # m behind the ego centre: what a passenger car's left mirror shows


@functools.lru_cache(maxsize=None)
def mirror_drive(mirror_check: bool, gaze_rate: float | None):
    """The attentive driver (seed 1) on the construction site, with or without mirror checks, its
    eye data per frame or as a 120 Hz gaze stream; 22 s at 5 Hz take the lane change in."""
    from situ.gaze import GazeStream
    from situ.pipeline import assess_records

    sim = SumoSimulation(SimulationConfig(profile="attentive", seed=1, duration=22.0, rate=5.0,
                                          gaze_rate=gaze_rate, mirror_check=mirror_check))
    records = list(sim.records())
    out = [a.to_dict() for a in assess_records(GazeStream(iter(records)) if gaze_rate else records)]
    return records, sim.log, out


def _behind_on_target_lane(frame) -> set[str]:
    """From the geometry: the vehicles on the lane left of the ego's, in the left mirror's view."""
    ex, lane = frame["ego"]["position"][0], frame["ego"]["current_lane"]
    lo, hi = LEFT_MIRROR_BEHIND
    return {v["ID"] for v in frame["vehicles"] if v["lane"] == lane + 1 and lo < ex - v["position"][0] < hi}


@pytest.mark.parametrize("gaze_rate", [
    None,
    pytest.param(120.0, marks=pytest.mark.skipif(not _kb_has_mirror_rules(),
                                                 reason="the KB's mirror rules are not merged yet")),
], ids=["per-frame", "gaze-stream"])
def test_the_no_mirror_check_driver_misses_the_cars_behind_on_the_target_lane(gaze_rate):
    """Before changing to the left lane the attentive driver looks in the left mirror (or over the
    shoulder) and perceives the cars coming up behind on it; with --no-mirror-check the same driver
    never does: those cars are unperceived (a divergence each, missed in L1's vehicle status) when the
    lane change starts. Which cars: those on the target lane 2-60 m behind the ego car at that moment
    (in the left mirror's view, and behind the blind spot's 6 m)."""
    results = {}
    for check in (True, False):
        records, log, out = mirror_drive(check, gaze_rate)
        assert log.lane_change_request is not None and log.lane_change_to == -2
        at = max((f for f in frames(records) if f["t"] <= log.lane_change_request), key=lambda f: f["t"])
        behind = _behind_on_target_lane(at)
        seen = set().union(*(a["awareness"]["fixated"] for a in out if a["t"] <= at["t"]))
        now = next(a for a in out if a["t"] == at["t"])
        unperceived = {d["element"] for d in now["awareness"]["divergences"] if d["kind"] == "unperceived_vehicle"}
        status = {v: now["awareness"]["vehicle_status"].get(v) for v in behind}
        results[check] = (log, behind, seen, unperceived, status)
    log, behind, seen, unperceived, status = results[True]
    assert behind, "the scenario has cars coming up on the target lane"
    assert behind <= seen and not behind & unperceived
    assert "missed" not in status.values(), status
    log, behind, seen, unperceived, status = results[False]
    assert behind and not behind & seen and behind <= unperceived
    assert set(status.values()) == {"missed"}, status     # their part of L1: not perceived
    # the unchecked lane change: no look in a mirror or over the shoulder, started when the
    # profile's patience ran out
    from situ.sim.gaze_model import MIRROR_CHECKS

    assert not [f for f in log.fixations if f[2] in MIRROR_CHECKS]
    assert log.lane_change_request >= log.takeover + PROFILES["attentive"].lane_change_max_delay - 0.05


def test_a_gaze_stream_aims_mirror_glances_at_the_mirrors():
    """situ simulate --gaze-rate: 120 Hz gaze sample lines in the ego frame, from the eyes; during a
    fixation on the left mirror the ray points at the left mirror's default place (CONTRACT); the
    frames carry no per-frame eye data (a recording uses one kind)."""
    from situ.sim.gaze_model import EYE_EGO, MIRRORS_EGO

    sim = SumoSimulation(SimulationConfig(profile="attentive", seed=1, duration=16.0, rate=5.0, gaze_rate=120.0))
    records = list(sim.records())
    samples = [r["gaze_sample"] for r in records if "gaze_sample" in r]
    assert len(samples) == round(16.0 * 120)
    assert all(s["frame"] == "ego" and s["origin"] == list(EYE_EGO) for s in samples)
    assert not any("gaze" in f or any("fixation_probability" in v for v in f["vehicles"]) for f in frames(records))
    m = MIRRORS_EGO["mirror_left"]
    aim = [m[i] - EYE_EGO[i] for i in range(3)]
    on_mirror = [f for f in sim.log.fixations if f[2] == "mirror_left"]
    assert on_mirror
    start, end = on_mirror[0][0], on_mirror[0][1]
    inside = [s for s in samples if start + 0.05 <= s["t"] <= end - 0.05]
    assert inside
    for s in inside:
        d = s["direction"]
        cos = sum(a * b for a, b in zip(aim, d)) / math.hypot(*aim) / math.hypot(*d)
        assert math.degrees(math.acos(min(1.0, cos))) < 3.0   # the fixation's error: ~0.6 deg per axis
