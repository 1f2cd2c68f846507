"""Write fixtures/handmade_takeover.jsonl: a small, hand-made take-over at a construction site.

3 lanes (-1 fast .. -3 slow), lane -3 ends at x = 900 m. The ego car drives on
-3 in automation; at t = 1.0 s a take-over request (reason construction_site)
and the chime (1.0-3.0 s); the driver checks the left lane, takes over at
t = 3.5 s and changes into the gap between v2 and v3 on lane -2 at t = 5.5 s.
v6 changes from -1 to -2 at t = 4.0 s while the driver looks elsewhere.
Run: python tools/make_handmade_takeover.py  (deterministic)
"""

import json
from pathlib import Path

RATE = 10           # frames per second
DURATION = 8.0
LANE_Y = {-1: -1.6, -2: -4.8, -3: -8.0}
LANE_END = 900.0

# id: (type, lane, x0, speed, (length, width, height))
VEHICLES = {
    "v1": ("truck", -3, 600.0, 22.0, (12.0, 2.5, 3.8)),
    "v2": ("car", -2, 466.0, 25.0, (4.5, 1.8, 1.5)),
    "v3": ("car", -2, 540.0, 25.0, (4.6, 1.8, 1.5)),
    "v4": ("car", -2, 420.0, 26.0, (4.4, 1.8, 1.5)),
    "v5": ("car", -1, 490.0, 33.0, (4.7, 1.9, 1.5)),
    "v6": ("car", -1, 560.0, 30.0, (4.5, 1.8, 1.5)),
    "v7": ("truck", -2, 620.0, 24.0, (16.5, 2.5, 4.0)),
    "v8": ("car", -3, 440.0, 25.0, (4.5, 1.8, 1.5)),
}

# When the driver looks at what (t_from, t_to, id).
GLANCES = [
    (0.0, 0.6, "v1"),
    (1.5, 1.9, "v3"),
    (2.1, 2.5, "v2"),
    (2.7, 3.0, "v6"),
    (3.1, 3.3, "v5"),
    (4.6, 5.0, "v3"),
    (5.1, 5.4, "v2"),
    (6.5, 6.8, "v6"),
]


def lane_of(vid, t):
    lane = VEHICLES[vid][1]
    if vid == "v6" and t >= 4.0:
        return -2
    return lane


def ego_lane(t):
    return -3 if t < 5.5 else -2


def fixation(vid, t):
    for start, end, target in GLANCES:
        if target == vid and start <= t < end:
            return 0.9, round((t - start) * 1000)
    return 0.02, 0


def main():
    out = [json.dumps({"road": {"lanes": [-1, -2, -3], "lane_ends": [{"lane": -3, "x": LANE_END}]}})]
    frames = int(DURATION * RATE)
    for k in range(frames):
        t = round(k / RATE, 3)
        ex = 500.0 + 25.0 * t
        tor = t >= 1.0
        automation = t < 3.5
        vehicles = []
        for vid, (vtype, _, x0, speed, dim) in VEHICLES.items():
            lane = lane_of(vid, t)
            p, ft = fixation(vid, t)
            vehicles.append({
                "ID": vid, "type": vtype, "position": [round(x0 + speed * t, 3), LANE_Y[lane], 0.0],
                "orientation": [0.0, 0.0, 0.0], "velocities": [speed, 0.0, 0.0],
                "acceleration": [0.0, 0.0, 0.0], "dimension": list(dim), "lane": lane,
                "fixation_probability": p, "fixation_time": ft})
        frame = {
            "t": t,
            "ego": {"ID": "ego", "type": "car", "position": [round(ex, 3), LANE_Y[ego_lane(t)], 0.0],
                    "orientation": [0.0, 0.0, 0.0], "velocities": [25.0, 0.0, 0.0],
                    "indicator_left": 4.5 <= t < 5.8, "indicator_right": False, "acceleration": 0.0,
                    "current_speed_limit": 120, "current_lane": ego_lane(t), "dimension": [4.8, 1.9, 1.5]},
            "automation": {"takeover_request": tor,
                           "time_until_odd_boundary": round(max(0.0, (LANE_END - ex) / 25.0), 3) if tor else 0.0,
                           "criticality_level": 2 if tor else 0,
                           "takeover_reason": "construction_site" if tor else "",
                           "ego_automation_state": automation},
            "vehicles": vehicles,
            "audio_signal": 1.0 <= t < 3.0,
        }
        out.append(json.dumps(frame))
    path = Path(__file__).resolve().parents[1] / "fixtures" / "handmade_takeover.jsonl"
    path.write_text("\n".join(out) + "\n", encoding="utf-8")
    print(f"wrote {path} ({frames} frames)")


if __name__ == "__main__":
    main()
