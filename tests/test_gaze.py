"""Gaze streams (docs/FORMATS.md "Gaze samples"): validation, merging by time, eye-movement events
(pymovements), what they land on (the KB), the trackers' readers and the generator."""

from __future__ import annotations

import json
import math
import random

import numpy as np
import pytest

pytest.importorskip("pymovements")

from situ.eye_movements import GazeSettings, classify, events_of
from situ.frame import FrameError
from situ.gaze import GazeFrame, GazeSampleError, GazeStream, angular_distances, is_gaze_error
from situ.pipeline import assess_records
from situ.sim.gaze_stream import Blink, Fixate, Pursue, Scene, interleave, match, synthesize
from situ.trackers import PupilCoreGaze, TobiiProGaze, read_gaze_file

ROAD = {"road": {"lanes": [-1, -2, -3]}}
EGO_SPEED = 25.0


def vehicle(vid, x, y, lane, speed, t, kind="car", dims=(4.5, 1.8, 1.5)):
    return {"ID": vid, "type": kind, "position": [x + speed * t, y, 0.0], "orientation": [0.0, 0.0, 0.0],
            "velocities": [speed, 0.0, 0.0], "acceleration": [0.0, 0.0, 0.0], "dimension": list(dims), "lane": lane}


def frames(duration=3.0, rate=10.0, extra=()):
    """The ego car on lane -3 at 25 m/s; a truck v1 100 m ahead on its lane, a car v3 40 m ahead on
    lane -2 (both at its speed), and `extra` vehicles (id, x0, y, lane, speed)."""
    out = []
    for k in range(int(duration * rate) + 1):
        t = round(k / rate, 6)
        vs = [vehicle("v1", 600.0, -8.0, -3, EGO_SPEED, t, "truck", (12.0, 2.5, 3.8)),
              vehicle("v3", 540.0, -4.8, -2, EGO_SPEED, t)]
        vs += [vehicle(vid, x0, y, lane, speed, t) for vid, x0, y, lane, speed in extra]
        out.append({"t": t, "ego": {"ID": "ego", "type": "car", "position": [500.0 + EGO_SPEED * t, -8.0, 0.0],
                                    "orientation": [0.0, 0.0, 0.0], "velocities": [EGO_SPEED, 0.0, 0.0],
                                    "indicator_left": False, "indicator_right": False, "acceleration": 0.0,
                                    "current_speed_limit": 120, "current_lane": -3},
                    "automation": {"takeover_request": False, "time_until_odd_boundary": 0.0, "criticality_level": 0,
                                   "takeover_reason": "", "ego_automation_state": True},
                    "vehicles": vs})
    return out


def assess(records, **kw):
    return list(assess_records(GazeStream(iter(records)), **kw))


def perceived(assessments):
    """vehicle -> the times of the frames at which the driver sensed it."""
    out: dict[str, list[float]] = {}
    for a in assessments:
        for e in a.awareness.fixated:
            out.setdefault(e, []).append(a.t)
    return out


# -- eye-movement events -------------------------------------------------------------------

def random_plan(seed, n=80):
    rng = random.Random(seed)
    plan = []
    for _ in range(n):
        if rng.random() < 0.15:
            plan.append(Pursue(rng.uniform(0.25, 0.5), rng.uniform(-20, 20), rng.uniform(-5, 5),
                               rng.choice([-1, 1]) * rng.uniform(25, 45)))
        else:
            plan.append(Fixate(rng.uniform(0.15, 0.6), rng.uniform(-30, 30), rng.uniform(-10, 5)))
        if rng.random() < 0.1:
            plan.append(Blink(rng.uniform(0.08, 0.15)))
    return plan


@pytest.mark.parametrize("precision_deg", [0.1, 0.3])
def test_planted_fixations_and_pursuits_are_found(precision_deg):
    # 120 Hz, Pupil Core's 0.6 deg accuracy (a constant error per event, which moves no velocity),
    # sample noise of 0.1 and 0.3 deg RMS sample to sample. Why the bounds: the Savitzky-Golay
    # derivative over 5 samples (40 ms) turns white noise of sigma = 0.15 deg per axis (0.3 RMS-S2S)
    # into a velocity noise of sigma * 120 Hz / sqrt(10) ~ 5.7 deg/s per axis, so a fixation sample
    # crosses the 20 deg/s threshold by chance with p ~ exp(-20^2 / (2 * 5.7^2)) ~ 2e-3, too rarely
    # to cut a fixation of 18+ samples into pieces shorter than 100 ms; a saccade of >= 2 deg
    # (planted: mostly tens of degrees) peaks above 70 deg/s. A planted event is missed only when
    # a blink or the smoothing window at a saccade eats half of it: the shortest planted events are
    # 150 ms against 40 ms of smoothing on each side, so at most a few in a hundred. Fixations:
    # >= 0.9; pursuits (fewer, and their onsets blur into the saccade before them): >= 0.8.
    samples, planted = synthesize(random_plan(7), rate=120, accuracy_deg=0.6, precision_deg=precision_deg, seed=11)
    t = np.array([s["gaze_sample"]["t"] for s in samples])
    d = np.array([s["gaze_sample"]["direction"] for s in samples])
    c = np.array([s["gaze_sample"]["confidence"] for s in samples])
    events = events_of(t, classify(t, d, c, GazeSettings()))
    fp, fr = match(events, planted, "fixation")
    pp, pr = match(events, planted, "pursuit")
    print(f"\nprecision {precision_deg} deg: fixations precision {fp:.3f} recall {fr:.3f}; "
          f"pursuits precision {pp:.3f} recall {pr:.3f}")
    assert fp >= 0.9 and fr >= 0.9
    assert pp >= 0.8 and pr >= 0.8


def test_saccade_samples_are_no_event():
    samples, planted = synthesize([Fixate(0.3, 20.0), Fixate(0.3, -20.0)], seed=1)
    t = np.array([s["gaze_sample"]["t"] for s in samples])
    d = np.array([s["gaze_sample"]["direction"] for s in samples])
    labels = classify(t, d, np.ones(len(t)), GazeSettings())
    saccade = next(p for p in planted if p.kind == "saccade")
    middle = (t > saccade.onset + 0.01) & (t < saccade.offset - 0.01)
    assert middle.any() and (labels[middle] == 0).all()


def test_blinks_are_no_event():
    samples, planted = synthesize([Fixate(0.4, 0.0), Blink(0.15), Fixate(0.4, 0.0)], seed=2)
    t = np.array([s["gaze_sample"]["t"] for s in samples])
    d = np.array([s["gaze_sample"]["direction"] for s in samples])
    c = np.array([s["gaze_sample"]["confidence"] for s in samples])
    labels = classify(t, d, c, GazeSettings())
    blink = next(p for p in planted if p.kind == "blink")
    assert (labels[(t >= blink.onset) & (t < blink.offset)] == 0).all()
    assert [k for k, _, _ in events_of(t, labels)] == ["fixation", "fixation"]


def test_a_blink_at_the_end_of_the_samples():
    # the detector sees the samples up to a frame: a blink may be the last of them
    samples, _ = synthesize([Fixate(0.4, 0.0), Blink(0.05)], seed=2)
    t = np.array([s["gaze_sample"]["t"] for s in samples])
    d = np.array([s["gaze_sample"]["direction"] for s in samples])
    c = np.array([s["gaze_sample"]["confidence"] for s in samples])
    assert c[-1] == 0.0
    assert [k for k, _, _ in events_of(t, classify(t, d, c, GazeSettings()))] == ["fixation"]


def test_thresholds_are_settable():
    samples, _ = synthesize([Pursue(0.5, 0.0, 0.0, 30.0)], seed=3)
    t = np.array([s["gaze_sample"]["t"] for s in samples])
    d = np.array([s["gaze_sample"]["direction"] for s in samples])
    c = np.ones(len(t))
    assert [k for k, _, _ in events_of(t, classify(t, d, c, GazeSettings()))] == ["pursuit"]
    # 30 deg/s is below a fixation threshold of 40 deg/s: a fixation then
    settings = GazeSettings.from_items(["fixation_velocity=40"])
    assert [k for k, _, _ in events_of(t, classify(t, d, c, settings))] == ["fixation"]
    with pytest.raises(ValueError, match="fixation_velocity"):
        GazeSettings.from_items(["fixation_velocty=40"])


def test_angular_distance_matches_geometry():
    # a box 2 m wide at 20 m ahead, 5 m to the left of the ray: the ray point nearest its centre is
    # (20, 0, 0), the box point nearest that is (20, 4, 0): atan(4/20), as situ.perception measures
    origins = np.zeros((1, 3))
    directions = np.array([[1.0, 0.0, 0.0]])
    centres = np.array([[[20.0, 5.0, 0.0], [20.0, 0.5, 0.0]]])
    halves = np.array([[1.0, 1.0, 1.0], [1.0, 1.0, 1.0]])
    theta = angular_distances(origins, directions, centres, halves)
    assert theta[0, 0] == pytest.approx(math.atan2(4.0, 20.0), abs=1e-12)
    assert theta[0, 1] == 0.0   # the ray passes through the second box


def test_angular_distances_agree_with_perception():
    from situ.frame import Vehicle
    from situ.perception import angular_distance
    rng = np.random.default_rng(3)
    origins = rng.normal(0, 2, (40, 3))
    directions = rng.normal(0, 1, (40, 3))
    centres = rng.normal(0, 30, (40, 5, 3))
    halves = rng.uniform(0.5, 6, (5, 3))
    theta = angular_distances(origins, directions, centres, halves)
    for n in range(40):
        for m in range(5):
            v = Vehicle("v", "car", tuple(centres[n, m]), (0, 0, 0), (0, 0, 0), (0, 0, 0), tuple(2 * halves[m]),
                        -1, None, None)
            assert theta[n, m] == pytest.approx(angular_distance(tuple(origins[n]), tuple(directions[n]), v), abs=1e-9)


# -- what the events land on (the KB decides) ---------------------------------------------

def test_a_fixation_perceives_what_it_landed_on():
    scene = frames()
    plan = [Fixate(0.2, 0.0, 10.0), Fixate(0.8, target="v1"), Fixate(0.6, -25.0, -2.0),
            Fixate(0.8, target="v3"), Fixate(0.4, 30.0, 0.0)]
    samples, planted = synthesize(plan, scene=Scene(scene), seed=5, start=0.0)
    seen = perceived(assess(interleave(scene, samples, ROAD)))
    on_v1 = next(p for p in planted if p.target == "v1")
    on_v3 = next(p for p in planted if p.target == "v3")
    # sensed in the frames after the fixation has lasted its minimum (100 ms), until it ends
    assert seen["v1"] and all(on_v1.onset + 0.1 <= t <= on_v1.offset + 0.1 for t in seen["v1"])
    assert seen["v3"] and all(on_v3.onset + 0.1 <= t <= on_v3.offset + 0.1 for t in seen["v3"])
    assert len(seen["v1"]) >= 5


def test_a_saccade_across_a_vehicle_perceives_nothing():
    # back and forth between two empty directions left and right of v3 (40 m ahead, one lane left:
    # about 4 deg left of the ego axis): every saccade sweeps across it
    scene = frames()
    plan = [Fixate(0.25, 25.0, -1.7) if k % 2 == 0 else Fixate(0.25, -20.0, -1.7) for k in range(10)]
    samples, _ = synthesize(plan, scene=Scene(scene), seed=6)
    records = interleave(scene, samples, ROAD)
    windows = [r.window for r in GazeStream(iter(records)) if isinstance(r, GazeFrame)]
    assert all(kind == "fixation" for w in windows for kind, _ in w.segments)
    assert "v3" not in perceived(assess(records))


def test_pursuit_of_a_passing_car_perceives_it():
    # v5 overtakes one lane left at 45 m/s (20 m/s faster than the ego car): from 8 to 11.5 m ahead
    # of the eyes its bearing changes at 45..23 deg/s, between the fixation and saccade thresholds
    # v5's x(t) = 487.7 + 45 t; the eyes' x(t) = 499.7 + 25 t: 8 m ahead at t = 1.0
    scene = frames(extra=[("v5", 487.7, -4.8, -2, 45.0)])
    plan = [Fixate(0.9, 0.0, 5.0), Pursue(0.175, target="v5"), Fixate(1.9, 0.0, 8.0)]
    samples, planted = synthesize(plan, scene=Scene(scene), seed=8)
    records = interleave(scene, samples, ROAD)
    windows = [r.window for r in GazeStream(iter(records)) if isinstance(r, GazeFrame)]
    assert any(kind == "pursuit" for w in windows for kind, _ in w.segments)
    seen = perceived(assess(records))
    assert "v5" in seen and all(1.0 <= t <= 1.3 for t in seen["v5"])


def test_ego_frame_samples_follow_the_ego_pose():
    # a fixation on v6, alongside ahead one lane left (4 m ahead, at the ego car's speed), in the ego
    # frame, between scene frames 0.5 s apart (the car moves 12.5 m): samples 0.2..0.3 s after the
    # first frame. Rays from where the eyes were at either frame would pass 5 m or more behind or
    # ahead of v6; with the ego pose (and v6) interpolated at each sample's time, they go through it.
    from situ.eye_movements import FIXATION
    from situ.frame import parse_frame
    from situ.gaze import GazeSample, _pose, window_of
    scene = frames(rate=2.0, extra=[("v6", 504.0, -4.8, -2, EGO_SPEED)])
    samples, _ = synthesize([Fixate(0.1, target="v6")], scene=Scene(scene), start=0.2, seed=9, precision_deg=0.0,
                            accuracy_deg=0.0)
    gaze = [GazeSample(s["gaze_sample"]["t"], "ego", tuple(s["gaze_sample"]["origin"]),
                       tuple(s["gaze_sample"]["direction"]), 1.0) for s in samples]
    before, after = (_pose(parse_frame(f, index=k)) for k, f in enumerate(scene[:2]))
    window = window_of(gaze, np.full(len(gaze), FIXATION), before, after)
    assert len(gaze) >= 10 and dict((vid, a) for _, vid, a in window.angles)["v6"] == 0
    assert window.segments == (("fixation", int(len(gaze) * 1000 / 120)),)


# -- validation -----------------------------------------------------------------------------

def sample_line(t, confidence=1.0, direction=(1.0, 0.0, 0.0), frame="ego"):
    return {"gaze_sample": {"t": t, "frame": frame, "origin": [-0.3, 0.4, 1.2], "direction": list(direction),
                            "confidence": confidence}}


def write_recording(path, records):
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    return path


def run_records(path, skip_bad, **kw):
    from situ.sources import read_records
    skipped = []
    out = list(assess_records(read_records(path, **kw), source=str(path), skip_bad=skip_bad, on_skip=skipped.append))
    return out, skipped


@pytest.mark.parametrize("bad, field, problem", [
    (sample_line(0.25, confidence=float("nan")), "gaze_sample.confidence", "finite"),
    (sample_line(0.25, confidence=1.5), "gaze_sample.confidence", "outside [0, 1]"),
    (sample_line(0.25, direction=(float("nan"), 0, 0)), "gaze_sample.direction[0]", "finite"),
    (sample_line(0.25, frame="head"), "gaze_sample.frame", "ego"),
    (sample_line(0.05), "gaze_sample.t", "times must increase: 0.05 after"),
])
def test_a_bad_sample_is_named_and_skipped(tmp_path, bad, field, problem):
    scene = frames(duration=0.5)
    good = [sample_line(round(0.005 + k / 120, 6)) for k in range(60)]
    records = interleave(scene, good, ROAD)
    position = next(i for i, r in enumerate(records) if "t" in r and r["t"] == 0.2) + 1   # after frame 2
    records.insert(position, bad)
    path = write_recording(tmp_path / "rec.jsonl", records)
    with pytest.raises(FrameError) as caught:
        run_records(path, skip_bad=False)
    err = caught.value
    assert isinstance(err, GazeSampleError) and err.field == field and problem in err.problem
    assert f"rec.jsonl:{position + 1}" in str(err)                  # the line
    assessments, skipped = run_records(path, skip_bad=True)
    assert [a.frame for a in assessments] == list(range(len(scene)))   # nothing else lost
    assert len(skipped) == 1 and is_gaze_error(skipped[0])


def test_an_unknown_sample_field_is_said_once():
    said = []
    scene = frames(duration=0.2)
    odd = [sample_line(round(k / 120, 6)) for k in range(1, 20)]
    for s in odd:
        s["gaze_sample"]["confidnce"] = 1.0
    records = list(GazeStream(iter(interleave(scene, odd, ROAD)), on_unknown=said.append))
    assert len(said) == 1 and "gaze_sample.confidnce" in said[0] and "did you mean 'confidence'" in said[0]
    # the samples are still used: every frame after the first sample (at 1/120 s) carries them
    assert sum(isinstance(r, GazeFrame) for r in records) == len(scene) - 1


def test_sample_times_must_increase(tmp_path):
    records = [ROAD, sample_line(0.01), sample_line(0.02), sample_line(0.015)] + frames(duration=0.2)
    path = write_recording(tmp_path / "rec.jsonl", records)
    with pytest.raises(GazeSampleError, match="times must increase: 0.015 after 0.02"):
        run_records(path, skip_bad=False)
    scene = frames(duration=0.2)
    records = [ROAD, sample_line(0.01), scene[0], scene[1], sample_line(0.05), scene[2]]
    path = write_recording(tmp_path / "rec2.jsonl", records)
    with pytest.raises(GazeSampleError, match="older than the frame before it") as caught:
        run_records(path, skip_bad=False)
    assert "rec2.jsonl:5" in str(caught.value)


def test_a_stream_that_stops_is_named_and_the_frames_go_on(tmp_path):
    scene = frames(duration=2.0)
    samples = [sample_line(round(k / 120, 6)) for k in range(1, 60)]   # up to 0.49 s
    path = write_recording(tmp_path / "rec.jsonl", interleave(scene, samples, ROAD))
    with pytest.raises(FrameError, match="the gaze stream stopped") as caught:
        run_records(path, skip_bad=False)
    assert caught.value.frame == 15 and caught.value.field == "gaze_sample"   # t = 1.5: 1.01 s after 0.49
    assessments, skipped = run_records(path, skip_bad=True)
    assert len(assessments) == len(scene) and len(skipped) == 1


def test_one_kind_of_eye_data(tmp_path):
    scene = frames(duration=0.5)
    scene[3]["vehicles"][0]["fixation_probability"] = 0.9
    samples = [sample_line(round(k / 120, 6)) for k in range(1, 60)]
    path = write_recording(tmp_path / "rec.jsonl", interleave(scene, samples, ROAD))
    with pytest.raises(FrameError, match="one kind of eye data") as caught:
        run_records(path, skip_bad=False)
    assert caught.value.frame == 3 and caught.value.field == "fixation_probability"


def test_a_gaze_file_is_merged_by_time(tmp_path):
    scene = frames(duration=2.0)
    samples, _ = synthesize([Fixate(0.8, target="v1"), Fixate(0.6, 20.0), Fixate(0.6, target="v3")],
                            scene=Scene(scene), seed=4)
    together = write_recording(tmp_path / "together.jsonl", interleave(scene, samples, ROAD))
    alone = write_recording(tmp_path / "scene.jsonl", [ROAD] + scene)
    gaze = write_recording(tmp_path / "gaze.jsonl", samples)
    a, _ = run_records(together, skip_bad=False)
    b, _ = run_records(alone, skip_bad=False, gaze=gaze)
    assert [x.to_json() for x in a] == [x.to_json() for x in b]
    assert any(x.awareness.fixated for x in a)


def test_sample_lines_take_no_frame_number(tmp_path):
    # an unreadable line after gaze samples keeps the frame number it would have had
    scene = frames(duration=0.3)
    lines = [json.dumps(ROAD), json.dumps(scene[0]), json.dumps(sample_line(0.05)), "{not json",
             json.dumps(scene[2]), json.dumps(scene[3])]
    path = tmp_path / "rec.jsonl"
    path.write_text("\n".join(lines) + "\n")
    assessments, skipped = run_records(path, skip_bad=True)
    assert [a.frame for a in assessments] == [0, 2, 3]
    assert skipped[0].frame == 1


# -- the trackers' formats ------------------------------------------------------------------

def test_pupil_core_reader(tmp_path):
    from situ.trackers import PUPIL_COLUMNS
    path = tmp_path / "gaze_positions.csv"
    header = ",".join(PUPIL_COLUMNS)
    # binocular: eyes 30 mm either side of the camera, 20 mm behind; looking at a point 1 m straight
    # ahead of the camera (z forward), 100 mm up (y down: -100)
    row = ["100.0", "1", "0.95", "0.5", "0.4", "x",
           "0", "-100", "1000", "-30", "0", "-20", "0", "0", "1", "30", "0", "-20", "0", "0", "1"]
    monocular_no_point = ["100.5", "2", "0.2", "0.5", "0.5", "x", "", "", "", "-30", "0", "-20", "0", "0", "1",
                          "", "", "", "", "", ""]
    path.write_text(header + "\n" + ",".join(row) + "\n" + ",".join(monocular_no_point) + "\n")
    records = list(read_gaze_file(path, tracker_pose=(0.0, 0.0, 1.0, 0.0, 0.0, 0.0), offset=2.0))
    first, second = (r["gaze_sample"] for r in records)
    assert first["t"] == 2.0 and second["t"] == 2.5 and first["frame"] == "ego"
    assert first["confidence"] == 0.95
    # origin: the eyes' midpoint (0, 0, -20 mm) -> forward -0.02 m, at the pose (0, 0, 1)
    assert first["origin"] == pytest.approx([-0.02, 0.0, 1.0])
    # direction: (0, -100, 1020) mm in the camera -> forward 1.02, left 0, up 0.1
    assert first["direction"] == pytest.approx([1.02, 0.0, 0.1])
    assert second["direction"] == pytest.approx([0.001, 0.0, 0.0])   # the normal (0, 0, 1), in m
    bad = tmp_path / "bad.csv"
    bad.write_text(header + "\n" + ",".join(row[:2] + ["1.7"] + row[3:]) + "\n")
    with pytest.raises(FrameError, match="bad.csv:2") as caught:
        list(read_gaze_file(bad))
    assert caught.value.field == "confidence"


def test_tobii_pro_reader(tmp_path):
    path = tmp_path / "gaze.jsonl"
    base = {"device_time_stamp": 1, "left_gaze_point_on_display_area": [0.5, 0.5],
            "left_pupil_diameter": 3.0, "left_pupil_validity": 1, "right_gaze_point_on_display_area": [0.5, 0.5],
            "right_pupil_diameter": 3.0, "right_pupil_validity": 1}
    # eyes 600 mm in front of the tracker (z towards the user), looking 500 mm past it to the user's
    # right: the gaze points are at z = 100 mm, x = +500 mm (user's right)
    valid = dict(base, system_time_stamp=5_000_000,
                 left_gaze_origin_in_user_coordinate_system=[-30.0, 0.0, 600.0],
                 right_gaze_origin_in_user_coordinate_system=[30.0, 0.0, 600.0],
                 left_gaze_point_in_user_coordinate_system=[470.0, 0.0, 100.0],
                 right_gaze_point_in_user_coordinate_system=[530.0, 0.0, 100.0],
                 left_gaze_origin_validity=1, right_gaze_origin_validity=1,
                 left_gaze_point_validity=1, right_gaze_point_validity=1)
    blink = dict(valid, system_time_stamp=5_008_333, left_gaze_point_validity=0, right_gaze_point_validity=0)
    path.write_text(json.dumps(valid) + "\n" + json.dumps(blink) + "\n")
    first, second = (r["gaze_sample"] for r in read_gaze_file(path, tracker_pose=(0.5, 0.4, 1.0, 0, 0, 0)))
    assert first["t"] == 0.0 and second["t"] == pytest.approx(0.008333)
    assert first["origin"] == pytest.approx([0.5 - 0.6, 0.4, 1.0])
    assert first["direction"] == pytest.approx([0.5, -0.5, 0.0])     # ahead and to the right
    assert second["confidence"] == 0.0


def test_the_bundled_tracker_samples_read():
    from pathlib import Path
    root = Path(__file__).resolve().parents[1] / "fixtures" / "gaze"
    pupil = list(PupilCoreGaze(root / "pupil_core_gaze_positions.csv", 0.0, (-0.3, 0.4, 1.2, 0, 0, 0)))
    tobii = list(TobiiProGaze(root / "tobii_pro_gaze_data.jsonl", 0.0, (0.4, 0.4, 1.0, 0, 0, 0)))
    assert len(pupil) > 100 and len(tobii) > 100
    for records in (pupil, tobii):
        t = np.array([r["gaze_sample"]["t"] for r in records])
        assert (np.diff(t) > 0).all()
        d = np.array([r["gaze_sample"]["direction"] for r in records])
        c = np.array([r["gaze_sample"]["confidence"] for r in records])
        kinds = {k for k, _, _ in events_of(t, classify(t, d, c, GazeSettings()))}
        assert "fixation" in kinds
