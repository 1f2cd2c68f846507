"""S1: the Kalman memory and perception from a gaze ray."""

import math

import pytest

from situ.frame import Vehicle
from situ.memory import Memory
from situ.perception import Perception, angular_distance


def vehicle(x, y, vid="v", length=4.5, width=1.8):
    return Vehicle(vid, "car", (x, y, 0.75), (0, 0, 0), (25.0, 0, 0), (0, 0, 0), (length, width, 1.5), -1, None, None)


def test_prediction_extrapolates_at_constant_velocity():
    m = Memory()
    m.predict(0.0)
    m.update("a", (100.0, -1.6), (25.0, 0.0), "car", 4.5, 1.8, -1)
    m.predict(2.0)
    row = m.rows()[0]
    assert row.x == pytest.approx(150.0)
    assert row.y == pytest.approx(-1.6)
    assert row.lane == -1


def test_update_pulls_towards_the_sensed_position_and_uncertainty_grows_unseen():
    m = Memory(process_noise=0.5, measurement_noise=0.3)
    m.predict(0.0)
    m.update("a", (100.0, 0.0), (25.0, 0.0), "car", 4.5, 1.8, -1)
    var0 = m.cov[0, 0, 0, 0]
    m.predict(3.0)
    assert m.cov[0, 0, 0, 0] > var0             # unseen: less sure where it is
    m.update("a", (170.0, 0.0), (20.0, 0.0), "car", 4.5, 1.8, -1)   # it braked
    row = m.rows()[0]
    assert (row.x, row.vx) == (170.0, 20.0)     # a fixation: the belief is the sensed state
    assert m.cov[0, 0, 0, 0] == pytest.approx(0.3 ** 2)


def test_a_watched_car_braking_is_believed_at_its_new_speed():
    """Algorithm 1 updates the estimate "with the sensed one": a car fixated every frame while it
    brakes from 30 to 21 m/s (3 m/s^2) is believed at 21 m/s once the driver looks away, and 2 s
    later where it really is (constant speed after the braking)."""
    m = Memory()
    x, v = 0.0, 30.0
    for k in range(31):                    # 3 s at 10 Hz, fixated every frame
        t = k * 0.1
        m.predict(t)
        m.update("a", (x, 0.0), (v, 0.0), "car", 4.5, 1.8, -1)
        x, v = x + v * 0.1 - 0.5 * 3.0 * 0.01 if v > 21.0 else x + v * 0.1, max(21.0, v - 0.3)
    sensed_x, sensed_v = m.rows()[0].x, m.rows()[0].vx
    assert sensed_v == pytest.approx(21.0)
    m.predict(3.0 + 2.0)                    # looked away for 2 s; it keeps 21 m/s
    assert m.rows()[0].x == pytest.approx(sensed_x + 2.0 * 21.0)


def test_retain_drops_forgotten_vehicles():
    m = Memory()
    m.predict(0.0)
    for e in "abc":
        m.update(e, (10.0, 0.0), (1.0, 0.0), "car", 4.5, 1.8, -1)
    m.retain({"a", "c"})
    assert [r.id for r in m.rows()] == ["a", "c"]
    m.predict(1.0)
    assert [round(r.x, 6) for r in m.rows()] == [11.0, 11.0]


def test_angular_distance_to_a_box():
    v = vehicle(50.0, 0.0)
    assert angular_distance((0, 0, 1.2), (1, 0, 0), v) == 0.0          # the ray hits the box
    side = angular_distance((0, 0, 0.75), (1, 0.1, 0), v)              # 5.7 deg off the centre line
    assert side == pytest.approx(math.atan(0.1) - math.atan(0.9 / 47.75), abs=0.002)


def test_fixation_probability_from_a_gaze_ray_and_no_host_decision():
    """From a gaze ray the host computes probabilities only: the duration is unknown (None), the
    KB counts it (kb/ec/epistemic.lp, dwell/3); given probabilities and times pass as given."""
    from situ.frame import Automation, Ego, Frame, Gaze

    ego = Ego("ego", "car", (0, 0, 0), (0, 0, 0), (25, 0, 0), False, False, 0.0, 120, -1, (4.8, 1.9, 1.5))
    auto = Automation(False, 0.0, 0, "", True)
    near, far = vehicle(50.0, 0.0, "near"), vehicle(50.0, 6.0, "far")
    p = Perception(accuracy_deg=0.6)
    gaze = Gaze((0, 0, 1.2), (1, 0, 0))
    out = [p.fixations(Frame(k, k * 0.1, ego, auto, (near, far), gaze=gaze)) for k in range(4)]
    assert out[-1]["near"] == (1.0, None) and out[-1]["far"][0] < 1e-6 and out[-1]["far"][1] is None
    given = Vehicle("g", "car", (9, 0, 0.75), (0, 0, 0), (25.0, 0, 0), (0, 0, 0), (4.5, 1.8, 1.5), -1, 0.503, 340.7)
    assert p.fixations(Frame(5, 0.5, ego, auto, (given,)))["g"] == (0.503, 340.7)


def test_no_rounding_moves_a_probability_or_duration_across_a_threshold():
    from situ.units import ms_down, ppm

    assert ppm(0.503) == 503000 and ppm(0.5) == 500000 and ppm(0.07) == 70000
    assert ppm(0.5000001) == 500001 > 500000          # above 0.5 stays above 50 % (P > 50 * 10000)
    assert ppm(0.4999999) == 500000                   # not above stays not above
    assert ppm(1.0) == 1_000_000 and ppm(0.0) == 0
    assert ms_down(149.9) == 149 < 150 and ms_down(150.0) == 150   # D >= fixation_min_ms as on the float


def test_a_lane_that_only_ends_is_a_lane():
    """A road line with lane ends but no lane list: the ending lane is fed as a lane even when no
    vehicle uses it, so the KB can project a lane change into it and knows where it ends."""
    from situ.facts import Symbols, frame_symbols
    from situ.frame import parse_frame, parse_road

    road = parse_road({"road": {"lane_ends": [{"lane": -3, "x": 900.0}]}})
    record = {"t": 0.0, "ego": {"ID": "ego", "type": "car", "position": [500.0, -4.8, 0.0], "orientation": [0, 0, 0],
                                "velocities": [25.0, 0, 0], "indicator_left": False, "indicator_right": False,
                                "acceleration": 0.0, "current_speed_limit": 120, "current_lane": -2},
              "automation": {"takeover_request": False, "time_until_odd_boundary": 30.0, "criticality_level": 0,
                             "takeover_reason": "", "ego_automation_state": True}, "vehicles": []}
    frame = parse_frame(record, road=road)
    facts = {str(s) for s in frame_symbols(frame, road, 0, None, [], {}, [], Symbols())}
    assert {"lane(-2)", "lane(-3)", "lane_end(-3,90000)"} <= facts
