"""Write the small tracker samples of fixtures/gaze/ (`python tools/make_tracker_samples.py`):

- pupil_core_gaze_positions.csv: Pupil Player's gaze_positions.csv layout (its documented columns,
  millimetres in the world camera's frame: x right, y down, z forward; binocular, with
  eye_center0/1_3d and gaze_normal0/1), 120 Hz, on Pupil's own clock (starting at 5432.1 s);
- tobii_pro_gaze_data.jsonl: the Tobii Pro SDK's gaze data dicts (the keys of
  tobii_research's gaze data callback, as_dictionary), one JSON object per line, 120 Hz,
  system_time_stamp in microseconds, positions in mm in the user coordinate system (x to the
  user's right, y up, z towards the user).

The eye movements come from situ.sim.gaze_stream (fixations, saccades, a pursuit, a blink, noise at
Pupil Core's 0.6 deg accuracy), seeded: the files are the same on every run. Each format's rows are
the inverse of its reader's transform (situ.trackers) at the reader's default pose, so reading a
file back gives the generated rays.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from situ.sim.gaze_stream import Blink, Fixate, Pursue, synthesize
from situ.trackers import DEFAULT_POSES, PUPIL_COLUMNS

ROOT = Path(__file__).resolve().parents[1] / "fixtures" / "gaze"
PLAN = [Fixate(0.4, 0.0, -2.0), Fixate(0.3, 12.0, -1.0), Pursue(0.3, -5.0, 0.0, 30.0), Blink(0.12),
        Fixate(0.5, -8.0, -3.0), Fixate(0.3, 25.0, 0.0)]


def local(pose, origin, direction):
    """Ego-frame ray -> the tracker's forward-left-up frame (m)."""
    from situ.gaze import rotation
    x, y, z, roll, pitch, yaw = pose
    r = rotation(roll, pitch, yaw)
    return r.T @ (np.array(origin) - np.array([x, y, z])), r.T @ np.array(direction)


def main() -> None:
    ROOT.mkdir(parents=True, exist_ok=True)
    samples, _ = synthesize(PLAN, rate=120, seed=26)
    # Pupil Core: forward, left, up (m) -> camera x right = -left, y down = -up, z forward (mm)
    with open(ROOT / "pupil_core_gaze_positions.csv", "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(PUPIL_COLUMNS)
        for k, s in enumerate(samples):
            g = s["gaze_sample"]
            o, d = local(DEFAULT_POSES["pupil"], g["origin"], g["direction"])
            cam = lambda v: np.array([-v[1], -v[2], v[0]]) * 1000.0   # noqa: E731
            centre, normal = cam(o), cam(d) / 1000.0
            eyes = [centre + np.array([-31.0, 0.0, 0.0]), centre + np.array([31.0, 0.0, 0.0])]
            point = centre + normal * 1500.0            # the gaze point 1.5 m away
            confidence = 0.97 if g["confidence"] > 0 else 0.0
            row = [f"{5432.1 + g['t']:.6f}", k // 4, confidence, 0.5, 0.5, f"{5432.1 + g['t']:.6f}-0 {5432.1 + g['t']:.6f}-1"]
            row += [f"{v:.4f}" for v in point]
            for e in eyes:
                n = (point - e) / np.linalg.norm(point - e)
                row += [f"{v:.4f}" for v in e] + [f"{v:.6f}" for v in n]
            w.writerow(row)
    # Tobii Pro: forward, left, up (m) -> user coordinate system x = -left, y = up, z = -forward (mm)
    with open(ROOT / "tobii_pro_gaze_data.jsonl", "w", encoding="utf-8") as f:
        for s in samples:
            g = s["gaze_sample"]
            o, d = local(DEFAULT_POSES["tobii"], g["origin"], g["direction"])
            ucs = lambda v: np.array([-v[1], v[2], -v[0]]) * 1000.0   # noqa: E731
            centre, normal = ucs(o), ucs(d) / 1000.0
            valid = 1 if g["confidence"] > 0 else 0
            nan = float("nan")
            data = {"device_time_stamp": int(round(g["t"] * 1e6)) + 813_349_118,
                    "system_time_stamp": int(round(g["t"] * 1e6)) + 523_967_055_208}
            for eye, dx in (("left", -31.0), ("right", 31.0)):
                origin = centre + np.array([dx, 0.0, 0.0])
                # the gaze point: where the ray from the eye meets the tracker's plane z = 0 ... or 600 mm on
                point = origin + normal * (origin[2] / max(-normal[2], 1e-6) if normal[2] < 0 else 600.0)
                data[f"{eye}_gaze_point_on_display_area"] = [0.5, 0.5] if valid else [nan, nan]
                data[f"{eye}_gaze_point_in_user_coordinate_system"] = ([round(v, 4) for v in point] if valid
                                                                       else [nan, nan, nan])
                data[f"{eye}_gaze_point_validity"] = valid
                data[f"{eye}_pupil_diameter"] = 3.4 if valid else nan
                data[f"{eye}_pupil_validity"] = valid
                data[f"{eye}_gaze_origin_in_user_coordinate_system"] = [round(v, 4) for v in origin]
                data[f"{eye}_gaze_origin_in_trackbox_coordinate_system"] = [0.5, 0.5, 0.5]
                data[f"{eye}_gaze_origin_validity"] = valid
            f.write(json.dumps(data) + "\n")
    print(f"wrote {ROOT / 'pupil_core_gaze_positions.csv'} and {ROOT / 'tobii_pro_gaze_data.jsonl'} "
          f"({len(samples)} samples each)")


if __name__ == "__main__":
    main()
