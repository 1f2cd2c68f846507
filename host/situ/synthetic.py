"""Synthetic take-over drives (docs/FORMATS.md records) for tests, benchmarks and demos.

A drive on a three-lane carriageway (OpenDRIVE lanes -1 fast, -2 middle, -3 right): the ego car
drives automated on lane -3, which ends at a construction site; the automation issues a take-over
request (TOR), the driver glances at the traffic on the lanes to the left, takes over (the sensed
automation state drops to false) and changes to lane -2. Everything is drawn from one seed, so the
same seed always gives the same records.

    from situ.synthetic import takeover_drive, write_drive
    records = takeover_drive(seed=3)            # list of dicts, road line first
    write_drive("drive3.jsonl", records)
"""

from __future__ import annotations

import json
import math
import random
from pathlib import Path

LANE_WIDTH = 3.5
LANES = (-1, -2, -3)


def lane_y(lane: int) -> float:
    """Centre line offset of a right-hand lane (reference line at the median, y to the left)."""
    return -(abs(lane) - 0.5) * LANE_WIDTH


def takeover_drive(
    seed: int = 0,
    *,
    rate: float = 10.0,
    duration: float = 10.0,
    tor_at: float = 1.5,
    vehicles_per_lane: int = 3,
) -> list[dict]:
    """The records of one synthetic take-over drive: the road line, then one frame per 1/rate s."""
    rng = random.Random(seed)
    dt = 1.0 / rate
    n_frames = int(round(duration * rate))
    ego_speed = 30.0 + rng.uniform(-2.0, 2.0)
    ego_x0 = 600.0
    lane_end_x = ego_x0 + ego_speed * (tor_at + 9.0) + 60.0
    takeover_delay = rng.uniform(1.0, 2.5)  # TOR -> driver takes over
    lc_start = tor_at + takeover_delay + rng.uniform(0.5, 1.5)
    lc_duration = 2.0

    # Traffic: a few vehicles on each lane, spaced so that gaps exist on lane -2.
    vehicles = []
    n = 0
    for lane in LANES:
        x = ego_x0 - rng.uniform(20.0, 70.0)
        speed = {-1: 36.0, -2: 31.0, -3: 24.0}[lane] + rng.uniform(-1.5, 1.5)
        for _ in range(vehicles_per_lane if lane != -3 else 1):
            n += 1
            truck = lane == -3 or rng.random() < 0.25
            if lane == -3:  # a slow truck well ahead on the ego lane
                x = ego_x0 + rng.uniform(70.0, 90.0)
            vehicles.append(
                {
                    "ID": f"v{n}",
                    "type": "truck" if truck else "car",
                    "lane": lane,
                    "x0": x,
                    "speed": speed,
                    "dimension": [12.0, 2.5, 3.8] if truck else [4.6, 1.8, 1.5],
                }
            )
            x += rng.uniform(70.0, 130.0) if lane == -2 else rng.uniform(35.0, 80.0)

    # Gaze: before the TOR the driver is looking at nothing in particular (a secondary task);
    # after it, a scan of the vehicles on the left lanes, nearest first, in random dwell times.
    left = sorted(
        (v for v in vehicles if v["lane"] in (-2, -1)),
        key=lambda v: (v["lane"] != -2, abs(v["x0"] - ego_x0)),
    )
    tail = left[2:]
    rng.shuffle(tail)
    left = left[:2] + tail
    missed = set()
    if len(left) > 3 and rng.random() < 0.5:
        missed.add(left[-1]["ID"])  # one vehicle the driver never looks at
    fixations = []  # (start, end, id)
    t = tor_at + rng.uniform(0.3, 0.9)
    for v in left:
        if v["ID"] in missed:
            continue
        dwell = rng.uniform(0.3, 0.6)
        fixations.append((t, t + dwell, v["ID"]))
        t += dwell + rng.uniform(0.1, 0.4)
    ahead = next(v for v in vehicles if v["lane"] == -3)
    fixations.append((0.2, 0.6, ahead["ID"]))

    records: list[dict] = [
        {"road": {"lanes": list(LANES), "lane_ends": [{"lane": -3, "x": round(lane_end_x, 2)}]}}
    ]
    for i in range(n_frames):
        t = round(i * dt, 6)
        ego_x = ego_x0 + ego_speed * t
        # lateral position: lane -3 until lc_start, then a smooth move to lane -2
        s = min(max((t - lc_start) / lc_duration, 0.0), 1.0)
        s = 0.5 - 0.5 * math.cos(math.pi * s)
        ego_y = lane_y(-3) + s * (lane_y(-2) - lane_y(-3))
        ego_lane = -3 if ego_y < (lane_y(-3) + lane_y(-2)) / 2 else -2
        vy = 0.0 if s in (0.0, 1.0) else LANE_WIDTH / lc_duration
        tor = t >= tor_at
        automated = t < tor_at + takeover_delay
        frame_vehicles = []
        for v in vehicles:
            fix = [f for f in fixations if f[2] == v["ID"] and f[0] <= t < f[1]]
            frame_vehicles.append(
                {
                    "ID": v["ID"],
                    "type": v["type"],
                    "position": [round(v["x0"] + v["speed"] * t, 3), round(lane_y(v["lane"]), 3), 0.0],
                    "orientation": [0.0, 0.0, 0.0],
                    "velocities": [round(v["speed"], 3), 0.0, 0.0],
                    "acceleration": [0.0, 0.0, 0.0],
                    "dimension": v["dimension"],
                    "lane": v["lane"],
                    "fixation_probability": 0.95 if fix else 0.0,
                    "fixation_time": int(round((t - fix[0][0]) * 1000)) if fix else 0,
                }
            )
        records.append(
            {
                "t": t,
                "ego": {
                    "ID": "ego",
                    "type": "car",
                    "position": [round(ego_x, 3), round(ego_y, 3), 0.0],
                    "orientation": [0.0, 0.0, round(math.atan2(vy, ego_speed), 5)],
                    "velocities": [round(ego_speed, 3), round(vy, 3), 0.0],
                    "indicator_left": lc_start - 0.8 <= t < lc_start + lc_duration,
                    "indicator_right": False,
                    "acceleration": 0.0,
                    "current_speed_limit": 120,
                    "current_lane": ego_lane,
                    "dimension": [4.8, 1.9, 1.5],
                },
                "automation": {
                    "takeover_request": tor,
                    "time_until_odd_boundary": round(max((lane_end_x - ego_x) / ego_speed, 0.0), 3),
                    "criticality_level": 2 if tor else 0,
                    "takeover_reason": "construction_site" if tor else "",
                    "ego_automation_state": automated,
                },
                "vehicles": frame_vehicles,
                "audio_signal": tor_at <= t < tor_at + 1.0,
            }
        )
    return records


def write_drive(path: str | Path, records: list[dict]) -> Path:
    """Write records as JSON lines."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", encoding="utf-8") as f:
        for r in records:
            f.write(json.dumps(r, separators=(",", ":")) + "\n")
    return path


def write_study(directory: str | Path, n: int, *, broken: int = 0, **kwargs) -> list[Path]:
    """Write n drives (drive_000.jsonl ...) and `broken` unreadable ones; return their paths."""
    directory = Path(directory)
    paths = [write_drive(directory / f"drive_{i:03d}.jsonl", takeover_drive(seed=i, **kwargs)) for i in range(n)]
    for j in range(broken):
        p = directory / f"broken_{j:03d}.jsonl"
        good = takeover_drive(seed=1000 + j, **kwargs)
        with p.open("w", encoding="utf-8") as f:
            for r in good[:4]:
                f.write(json.dumps(r) + "\n")
            if j % 2 == 0:  # a truncated line: not JSON
                f.write('{"t": 0.9, "ego": {"ID": "ego", "position": [1.0, 2.0\n')
            else:  # valid JSON, but a frame without an ego car
                bad = dict(good[4])
                del bad["ego"]
                f.write(json.dumps(bad) + "\n")
        paths.append(p)
    return paths
