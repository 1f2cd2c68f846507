"""Benchmarks: where every millisecond of a frame goes (`situ bench`).

Generates highway scenes of N vehicles on 3 lanes (seeded), runs the full
per-frame pipeline (perception, memory, facts, grounding, solving with
clingo-dl, draining, comparison) and prints per vehicle count the median and
95th-percentile ms per frame, frames per second, the split across stages
(host before the solve: perception, memory, facts; loading: a fresh Control
with the KB's statements; grounding; solving; freeing the frame's program;
draining: copying the model out and building the assessment),
the ground program size and the peak memory (each vehicle count in a fresh
process). In the same run: the
straightforward baseline (a new problem text per frame, parsed by a fresh
clingo-dl control, no caching of the KB or of symbols) and the clingo
command line alone on the same frame programs (the floor the host adds to).
"""

from __future__ import annotations

import random
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from .config import Config
from .frame import Road, parse_frame, parse_road
from .kb import main_file
from .pipeline import Assessor

LANES = (-1, -2, -3)
LANE_Y = {-1: -1.6, -2: -4.8, -3: -8.0}


def scene_stream(vehicles: int, frames: int, seed: int = 1, rate: float = 20.0, renew_every: int = 0,
                 attentive: bool = False, speeds: tuple[float, float] = (24.0, 27.0), fixate_every: int = 4):
    """A road record, then `frames` frames: N vehicles spread over 3 lanes around the ego car.

    With renew_every > 0, one vehicle is replaced by a new one (a new id) every that many frames,
    as on a long drive where traffic comes and goes. The driver glances at one of the 8 nearest
    vehicles every 0.3 s; an attentive driver fixates every vehicle every `fixate_every` frames
    (staggered), so the driver view is as large as the world. Speeds are drawn from `speeds` (m/s)."""
    rng = random.Random(seed)
    per_lane = max(1, vehicles // 3)
    spacing = 30.0
    traffic = []
    for k in range(vehicles):
        lane = LANES[k % 3]
        slot = k // 3
        x0 = 500.0 + (slot - per_lane / 2) * spacing + rng.uniform(-5, 5)
        traffic.append({"id": f"v{k}", "lane": lane, "x0": x0, "speed": rng.uniform(*speeds),
                        "type": "truck" if rng.random() < 0.15 else "car"})
    yield {"road": {"lanes": list(LANES), "lane_ends": [{"lane": -3, "x": 5000.0}]}}
    look = None
    fresh = vehicles
    for f in range(frames):
        t = round(f / rate, 4)
        ego_x = 500.0 + 25.0 * t
        if renew_every and f and f % renew_every == 0 and traffic:
            k = rng.randrange(len(traffic))
            old = traffic[k]
            traffic[k] = {**old, "id": f"v{fresh}", "x0": ego_x + rng.uniform(-100, 100) - 25.0 * t,
                          "speed": 25.0}
            fresh += 1
        if f % 6 == 0:   # a new glance every 0.3 s, at one of the 8 nearest vehicles
            near = sorted(traffic, key=lambda v: abs(v["x0"] + v["speed"] * t - ego_x))[:8]
            look = rng.choice(near)["id"] if near else None
        vs = []
        for k, v in enumerate(traffic):
            seen = (f + k) % fixate_every == 0 if attentive else v["id"] == look
            length, width = (12.0, 2.5) if v["type"] == "truck" else (4.5, 1.8)
            vs.append({"ID": v["id"], "type": v["type"],
                       "position": [round(v["x0"] + v["speed"] * t, 3), LANE_Y[v["lane"]], 0.0],
                       "orientation": [0.0, 0.0, 0.0], "velocities": [v["speed"], 0.0, 0.0],
                       "acceleration": [0.0, 0.0, 0.0], "dimension": [length, width, 1.5], "lane": v["lane"],
                       "fixation_probability": 0.9 if seen else 0.05,
                       "fixation_time": 200 if seen else 0})
        tor = f >= 10
        yield {
            "t": t,
            "ego": {"ID": "ego", "type": "car", "position": [ego_x, LANE_Y[-2], 0.0], "orientation": [0.0, 0.0, 0.0],
                    "velocities": [25.0, 0.0, 0.0], "indicator_left": False, "indicator_right": False,
                    "acceleration": 0.0, "current_speed_limit": 120, "current_lane": -2, "dimension": [4.8, 1.9, 1.5]},
            "automation": {"takeover_request": tor, "time_until_odd_boundary": 8.0 if tor else 0.0,
                           "criticality_level": 2 if tor else 0, "takeover_reason": "construction_site" if tor else "",
                           "ego_automation_state": f < frames // 2},
            "vehicles": vs,
            "audio_signal": 10 <= f < 40,
        }


# Issue 24's attentive scenes: 3 lanes, vehicles at 25-35 m/s, every vehicle fixated every 7th frame.
ATTENTIVE_SPEEDS = (25.0, 35.0)
ATTENTIVE_EVERY = 7


def attentive_records(vehicles: int, frames: int = 300, seed: int = 1) -> list[dict]:
    """The attentive scene of issue 24's targets (`situ bench --e2e`): a road line, then `frames` frames."""
    return list(scene_stream(vehicles, frames, seed, attentive=True, speeds=ATTENTIVE_SPEEDS,
                             fixate_every=ATTENTIVE_EVERY))


def scene_records(vehicles: int, frames: int, seed: int = 1, rate: float = 20.0,
                  attentive: bool = False) -> list[dict]:
    return list(scene_stream(vehicles, frames, seed, rate, attentive=attentive))


def soak(frames: int = 100_000, vehicles: int = 20, seed: int = 1, recycle_every: int = 1000, report=None) -> dict:
    """Assess `frames` frames of a long drive (traffic renewed every 2 s) and watch the memory:
    the resident set of this process plus the assessor's child process (isolated.py)."""
    from .isolated import IsolatedAssessor, resident_mb

    assessor = IsolatedAssessor(source="soak", recycle_every=recycle_every)
    rss: dict[int, float] = {}
    peak = 0.0
    t0 = time.perf_counter()
    checkpoints = {1_000} | {frames * k // 10 for k in range(1, 11)}
    n = 0
    try:
        for record in scene_stream(vehicles, frames, seed, renew_every=40):
            if assessor.feed(record) is None:
                continue
            n += 1
            if n % 100 == 0 or n in checkpoints:
                peak = max(peak, resident_mb() + resident_mb(assessor._process.pid))
            if n in checkpoints:
                rss[n] = peak
                if report:
                    report(f"soak: {n:7d} frames  peak RSS {peak:7.1f} MB (this process and the assessor's)  "
                           f"{n / (time.perf_counter() - t0):6.1f} frames/s")
    finally:
        assessor.close()
    base = rss.get(1_000, rss[min(rss)])
    return {"frames": n, "rss_mb": rss, "growth": rss[n] / base - 1.0, "seconds": time.perf_counter() - t0}


WARM_UP = 5    # frames left out of the medians (imports, caches)


def _frames(records: list[dict]):
    road = parse_road(records[0])
    out, previous = [], None
    for i, r in enumerate(records[1:]):
        frame = parse_frame(r, index=i, road=road, previous_t=previous)
        previous = frame.t
        out.append(frame)
    return road, out


def _percentile(values: list[float], q: float) -> float:
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


# host_before: perception, memory, facts; load: a fresh Control with the KB's statements; ground;
# solve; free: clingo releasing the frame's program; drain: the model copied out, the assessment built
STAGES = ("host_before", "load", "ground", "solve", "free", "drain")
CLINGO_STAGES = ("load", "ground", "solve", "free")
CLI_FRAMES = range(10, 15)   # the frames whose programs the clingo command line solves again


def run_pipeline(road: Road, frames, config: Config, capture: list | None = None) -> dict:
    """The full pipeline frame by frame; with `capture`, the facts of CLI_FRAMES are appended to it."""
    assessor = Assessor(config=config, road=road)
    per_frame, stages = [], {k: [] for k in STAGES}
    for i, frame in enumerate(frames):
        # the ground program's size, read from clingo's statistics (a few ms) on the last frame only
        assessor.reasoner.statistics = i == len(frames) - 1
        t0 = time.perf_counter()
        assessor.step(frame)
        per_frame.append(time.perf_counter() - t0)
        if capture is not None and i in CLI_FRAMES:
            capture.append(list(assessor.facts))
        for k in stages:
            stages[k].append(assessor.timings[k])
    warm = per_frame[WARM_UP:] or per_frame
    median = statistics.median(warm)
    reasoner = [g + s for g, s in zip(stages["ground"][WARM_UP:], stages["solve"][WARM_UP:])] or [0.0]
    clingo_work = [sum(x) for x in zip(*(stages[k][WARM_UP:] for k in CLINGO_STAGES))] or [0.0]
    host = [t - c for t, c in zip(warm, clingo_work)]
    return {
        "per_frame_ms": [x * 1000 for x in per_frame],
        "median_ms": median * 1000,
        "reasoner_ms": statistics.median(reasoner) * 1000,
        # everything but clingo's work on the frame's program, per frame (median)
        "host_ms": statistics.median(host) * 1000 if host else 0.0,
        "p95_ms": _percentile(warm, 0.95) * 1000,
        "fps": 1.0 / median,
        "stages_ms": {k: statistics.median(v[WARM_UP:] or v) * 1000 for k, v in stages.items()},
        "ground_atoms": assessor.sizes.get("atoms"),
        "ground_rules": assessor.sizes.get("rules"),
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    }


def run_baseline(road: Road, frames) -> dict:
    """The paper's straightforward way: per frame a new problem text (KB + facts), parsed and solved afresh."""
    import clingo
    from clingo import ast
    from clingodl import ClingoDLTheory

    from .facts import Symbols, frame_symbols
    from .memory import Memory
    from .perception import Perception

    perception, memory = Perception(), Memory()
    carried, previous, per_frame = [], None, []
    for frame in frames:
        t0 = time.perf_counter()
        fixations = perception.fixations(frame)
        memory.predict(frame.t)
        facts = frame_symbols(frame, road, frame.index, previous, memory.rows(), fixations, carried, Symbols())
        program = "".join(f"{s}.\n" for s in facts)
        theory = ClingoDLTheory()
        ctl = clingo.Control(["--heuristic=Domain", "--opt-mode=ignore", "--warn=none"])
        theory.register(ctl)
        with ast.ProgramBuilder(ctl) as builder:
            ast.parse_files([str(main_file())], lambda s: theory.rewrite_ast(s, builder.add))
            ast.parse_string(program, lambda s: theory.rewrite_ast(s, builder.add))
        ctl.ground([("base", [])])
        theory.prepare(ctl)
        found = []
        ctl.solve(on_model=lambda m: found.append([s for s in m.symbols(shown=True)]))
        carried = [s.arguments[:3] for s in found[-1] if s.name == "holds_at"]
        known = {f.arguments[0].string for w, f, _ in carried if w.name == "driver" and f.name == "known"}
        for v in frame.vehicles:
            if v.id in known:
                memory.update(v.id, v.position[:2], v.velocities[:2], v.type, v.dimension[0], v.dimension[1], v.lane)
        memory.retain(known)
        previous = frame.index
        per_frame.append(time.perf_counter() - t0)
    warm = per_frame[WARM_UP:] or per_frame
    return {"median_ms": statistics.median(warm) * 1000, "fps": 1.0 / statistics.median(warm)}


def run_cli_floor(programs: list[list]) -> dict | None:
    """The clingo-dl command line alone on the same frame programs (its own reported solving time)."""
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, facts in enumerate(programs):
            path = Path(tmp) / f"frame{k}.lp"
            path.write_text("".join(f"{s}.\n" for s in facts), encoding="utf-8")
            out = subprocess.run([sys.executable, "-m", "clingodl", str(main_file()), str(path),
                                  "--heuristic=Domain", "--opt-mode=ignore", "--quiet=2", "--stats"],
                                 capture_output=True, text=True)
            for line in out.stdout.splitlines():
                if line.startswith("Time"):
                    times.append(float(line.split(":")[1].split("s")[0]))
                    break
    if not times:
        return None
    return {"median_ms": statistics.median(times) * 1000}


def bench_size(n: int, frames: int = 200, baseline_frames: int = 30, seed: int = 1,
               baseline: bool = True, cli: bool = True, attentive: bool = False) -> dict:
    """The figures for one vehicle count (run in a fresh process by bench())."""
    road, fs = _frames(scene_records(n, frames, seed, attentive=attentive))
    programs: list = []
    row = {"vehicles": n, "frames": len(fs), **run_pipeline(road, fs, Config(), capture=programs if cli else None)}
    per_frame = row.pop("per_frame_ms")
    if baseline:
        # side by side on the same frames: the pipeline's median over the baseline's frames
        base = run_baseline(road, fs[:baseline_frames])
        same = statistics.median(per_frame[WARM_UP:baseline_frames] or per_frame)
        row["baseline_median_ms"] = base["median_ms"]
        row["speedup_vs_baseline"] = base["median_ms"] / same
    if cli:
        floor = run_cli_floor(programs)
        row["cli_median_ms"] = floor["median_ms"] if floor else None
    return row


def bench(counts=(20, 50, 100, 200, 400), frames: int = 200, baseline_frames: int = 30, seed: int = 1,
          baseline: bool = True, cli: bool = True, attentive: bool = False) -> list[dict]:
    """Every vehicle count in a fresh process, one after the other: clingo keeps every symbol it
    made, so in one process the later sizes would pay for the earlier ones' symbol table and the
    peak memory would add up (`situ run` recycles its assessor process the same way). Ctrl-C
    ends that process at once (isolated.call_in_child)."""
    from .isolated import call_in_child

    results = []
    for n in counts:
        row = call_in_child(bench_size, n, frames, baseline_frames, seed, baseline, cli, attentive)
        results.append(row)
        print(_line(row), file=sys.stderr, flush=True)
    return results


def _line(r: dict) -> str:
    s = r["stages_ms"]
    text = (f"{r['vehicles']:4d} vehicles: median {r['median_ms']:7.2f} ms  p95 {r['p95_ms']:7.2f} ms  "
            f"{r['fps']:7.1f} frames/s | host {s['host_before']:.2f} load {s['load']:.2f} "
            f"ground {s['ground']:.2f} solve {s['solve']:.2f} free {s['free']:.2f} drain {s['drain']:.2f} ms "
            f"| ground {r['ground_atoms']} atoms "
            f"{r['ground_rules']} rules | peak RSS {r['peak_rss_mb']:.0f} MB")
    if "baseline_median_ms" in r:
        text += f" | baseline {r['baseline_median_ms']:.2f} ms ({r['speedup_vs_baseline']:.1f}x)"
    if r.get("cli_median_ms") is not None:
        text += f" | clingo CLI {r['cli_median_ms']:.2f} ms"
    return text


#: The targets the summaries check (issue 8; issue 17: bench_e2e.summary): figure -> (comparison, bound).
TARGETS = {
    "ratio_200_vs_20": ("<=", 12.0),     # time per frame at 200 vehicles / at 20 vehicles
    "fps_20": (">=", 300.0),             # frames per second at 20 vehicles
    "host_share_20": ("<=", 30.0),       # % of a frame outside clingo's work on the frame's program
    "fps_200": (">=", 30.0),             # frames per second at 200 vehicles
    "soak_growth": ("<=", 10.0),         # % RSS growth from 1,000 frames to the end of a soak
    # issue 17, end to end (`situ run` on a recording, bench_e2e.py), attentive driver:
    "fps_e2e_200": (">=", 30.0),         # frames per second at 200 vehicles, process start included
    "fps_e2e_20": (">=", 100.0),         # frames per second at 20 vehicles, process start included
    "p99_e2e_20": ("<=", 33.0),          # ms per frame (between output lines), 99th percentile, 20 vehicles
}


def met(name: str, value: float) -> bool:
    """Whether `value` meets the target TARGETS[name]."""
    op, bound = TARGETS[name]
    return value <= bound if op == "<=" else value >= bound


def target_text(name: str, value: float, unit: str = "") -> str:
    """"target <= 12x: met" or "target >= 300: not met"."""
    op, bound = TARGETS[name]
    return f"target {op} {bound:g}{unit}: {'met' if met(name, value) else 'not met'}"


class Verdicts:
    """The targets a summary judges: calling it gives target_text and counts the verdict;
    last_line() counts the targets met (or says which runs have targets)."""

    def __init__(self) -> None:
        self.met: list[bool] = []

    def __call__(self, name: str, value: float, unit: str = "") -> str:
        self.met.append(met(name, value))
        return target_text(name, value, unit)

    def last_line(self, no_targets: str, measured: str = "", against: str = "") -> str:
        """The summary's last line: the targets met, then what was measured against what."""
        what = f" — measured: {measured}, against: {against}" if measured else ""
        if self.met:
            return f"targets: {sum(self.met)} of {len(self.met)} met{what}"
        return f"no targets for these vehicle counts: {no_targets}{what}"


def shown(name: str, value: float, decimals: int = 0) -> str:
    """`value` with `decimals` decimals, or more when rounding would put it on the other side of its
    target (299.6 frames/s is not "300 frames/s ... not met" but "299.6")."""
    while decimals < 3 and met(name, round(value, decimals)) != met(name, value):
        decimals += 1
    return f"{value:.{decimals}f}"


def summary(results: list[dict]) -> str:
    """The figures against their targets, each target followed by "met" or "not met", and a last
    line counting the targets met."""
    by = {r["vehicles"]: r for r in results}
    lines, target = [], Verdicts()

    if 20 in by and 200 in by:
        ratio = by[200]["median_ms"] / by[20]["median_ms"]
        lines.append(f"time per frame at 200 vs 20 vehicles: {shown('ratio_200_vs_20', ratio, 1)}x "
                     f"({target('ratio_200_vs_20', ratio, 'x')})")
    if 20 in by:
        r = by[20]
        strict = 1 - r["reasoner_ms"] / r["median_ms"]
        share = 100 * r["host_ms"] / r["median_ms"]
        lines.append(f"20 vehicles: {shown('fps_20', r['fps'])} frames/s ({target('fps_20', r['fps'])}); "
                     f"host share {shown('host_share_20', share)}% of a frame "
                     f"({target('host_share_20', share, '%')}; everything but clingo's loading, grounding, "
                     f"solving and freeing of the frame's program; {100 * strict:.0f}% counting all but "
                     f"grounding and solving)")
    if 200 in by:
        fps = by[200]["fps"]
        lines.append(f"200 vehicles: {shown('fps_200', fps)} frames/s ({target('fps_200', fps)})")
    for n in (20, 200):
        if n in by:
            lines.append(f"{n} vehicles: grounding and solving alone take {by[n]['reasoner_ms']:.1f} ms: at most "
                         f"{1000 / by[n]['reasoner_ms']:.0f} frames/s with no host work at all "
                         f"(see benchmarks/grounding_floor.py)")
    sizes = ", ".join(str(r["vehicles"]) for r in results)
    against = "the targets of situ.bench.TARGETS"
    if any("baseline_median_ms" in r for r in results):
        against += ", the straightforward baseline (a new program text per frame)"
    if any(r.get("cli_median_ms") is not None for r in results):
        against += " and clingo's command line on the same frame programs"
    lines.append(target.last_line("the targets are for 20 and 200 vehicles (situ bench --vehicles 20 200)",
                                  f"situ's time per frame at {sizes} vehicles (one core, a fresh process per size)",
                                  against))
    return "\n".join(lines)
