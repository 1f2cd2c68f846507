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
    x = m.rows()[0].x
    assert 170.0 - 1.0 < x <= 170.0             # the fixation all but resets the belief
    assert m.cov[0, 0, 0, 0] < 0.3 ** 2 + 1e-9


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


def test_fixation_probability_and_dwell_time():
    from situ.frame import Automation, Ego, Frame, Gaze

    ego = Ego("ego", "car", (0, 0, 0), (0, 0, 0), (25, 0, 0), False, False, 0.0, 120, -1, (4.8, 1.9, 1.5))
    auto = Automation(False, 0.0, 0, "", True)
    near, far = vehicle(50.0, 0.0, "near"), vehicle(50.0, 6.0, "far")
    p = Perception(accuracy_deg=0.6, threshold=0.5)
    gaze = Gaze((0, 0, 1.2), (1, 0, 0))
    out = [p.fixations(Frame(k, k * 0.1, ego, auto, (near, far), gaze=gaze)) for k in range(4)]
    assert out[-1]["near"][0] == 1.0 and out[-1]["far"][0] < 1e-6
    assert [round(o["near"][1]) for o in out] == [0, 100, 200, 300]
    assert out[-1]["far"][1] == 0.0
