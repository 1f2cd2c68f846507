"""`situ simulate`: run the SUMO construction-site take-over through the full pipeline.

The scenario (fixtures/sumo/construction_site/) is simulated headless with libsumo; a seeded driver
model (situ.sim.gaze_model) supplies the gaze and decides when the driver takes over and changes
lanes. Each recorded frame goes through situ.pipeline.Assessor; the assessments are written as JSON
lines to standard output (or --out), a summary per simulated second to standard error, and with
--record the input records themselves (docs/FORMATS.md JSON lines; replay them with `situ run`).

Regenerate the bundled scenario file with

    situ simulate --record fixtures/construction_site.jsonl --profile attentive --seed 1 --rate 10
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

DEFAULT_RATE = 10.0


def register(sub) -> None:
    p = sub.add_parser(
        "simulate",
        help="simulate the construction-site take-over in SUMO and assess it live",
        description="Simulate the take-over at a construction site (SUMO, headless) with a simulated "
                    "driver, assess every recorded frame, and write the assessments as JSON lines.",
    )
    p.add_argument("--profile", default="attentive",
                   help="driver profile: attentive, distracted or late_left (default: attentive)")
    p.add_argument("--no-mirror-check", action="store_true",
                   help="a driver who never looks in a mirror or over the shoulder (the profile without "
                        "those looks): the lane change starts unchecked")
    p.add_argument("--gaze-rate", type=float, default=None, metavar="HZ",
                   help="the driver's eyes as a tracker's gaze sample stream at HZ (e.g. 120) in the ego car's "
                        "frame instead of per-frame fixation probabilities: the KB decides what each fixation "
                        "landed on, a mirror glance included; --record interleaves the sample lines")
    p.add_argument("--seed", type=int, default=1, help="seed of the driver model (default: 1)")
    p.add_argument("--duration", type=float, default=30.0, metavar="S",
                   help="simulated seconds (default: 30)")
    p.add_argument("--rate", type=float, default=DEFAULT_RATE, metavar="HZ",
                   help=f"frames per second recorded and assessed (default: {DEFAULT_RATE:g}); a whole "
                        "number of simulation steps (20 Hz) apart")
    p.add_argument("--record", metavar="FILE.jsonl",
                   help="write the input records (a recording, for `situ run FILE`) to FILE")
    p.add_argument("--out", metavar="FILE",
                   help="write the assessments (for `situ report FILE`) to FILE instead of standard output")
    p.add_argument("--no-assess", action="store_true",
                   help="only simulate (and --record); do not run the pipeline")
    p.add_argument("--quiet", action="store_true", help="no per-second summary on standard error")
    p.add_argument("--traffic-seed", type=int, default=42, help="SUMO's random seed (default: 42)")
    p.add_argument("--step-length", type=float, default=0.05, metavar="S", help="SUMO step (default: 0.05)")
    p.add_argument("--tor-budget", type=float, default=12.0, metavar="S",
                   help="time before the ODD boundary when the take-over request starts (default: 12)")
    p.add_argument("-c", "--const", action="append", default=[], metavar="NAME=VALUE",
                   help="override a KB #const, e.g. -c fixation_threshold=70 (repeatable)")
    p.add_argument("--map", metavar="FILE.xodr",
                   help="run the take-over on this map (OpenDRIVE, imported by netconvert, or a SUMO "
                        ".net.xml) with generated traffic; records are in map coordinates")
    from ..sinks.foxglove_live import add_arguments as add_live_arguments

    add_live_arguments(p)   # --live, --host, --port, --linger, --realtime: the drive in Foxglove as it runs
    p.set_defaults(func=run)
    from ..paths import FILE, declare

    declare(p, record=FILE, out=FILE)


def _dump(record: dict) -> str:
    return json.dumps(record, separators=(",", ":"), ensure_ascii=False)


def _summary(record: dict, assessment: dict | None) -> str:
    ego, auto = record["ego"], record["automation"]
    parts = [f"t={record['t']:6.1f}s", f"lane {ego['current_lane']:>2}",
             f"auto {'on ' if auto['ego_automation_state'] else 'off'}"]
    if auto["takeover_request"]:
        parts.append(f"TOR {auto['time_until_odd_boundary']:4.1f}s c{auto['criticality_level']}")
    else:
        parts.append("TOR  -       ")
    parts.append("audio" if record.get("audio_signal") else "     ")
    if assessment is not None:
        aw = assessment["awareness"]
        levels = aw.get("levels") or ["l1", "l2", "l3"]   # a level may be null (l3 without a lane-change task)
        parts.append(" ".join(f"{level} {'  -' if aw.get(level) is None else format(aw[level], '.2f')}"
                              for level in levels))
        top = aw["divergences"][0] if aw["divergences"] else None
        parts.append(f"top {top['kind']} {top['element']} ({top['priority']})" if top else "top -")
    return "situ: " + "  ".join(parts)


def run(args) -> int:
    from .run import parse_consts, plural

    if args.record and args.out and Path(args.record).resolve() == Path(args.out).resolve():
        print(f"situ simulate: --record and --out name the same file ({args.out}): the input records "
              "and the assessments must go to different files", file=sys.stderr)
        return 2
    if args.no_assess and getattr(args, "live", False):
        print("situ simulate: --live shows the assessments, but --no-assess makes none", file=sys.stderr)
        return 2
    if args.no_assess and args.out:
        print("situ simulate: --out writes assessments, but --no-assess makes none (use --record FILE)",
              file=sys.stderr)
        return 2
    try:
        from ..sources.sumo import SimulationConfig, SumoSimulation
        from ..sim.gaze_model import PROFILES
    except ImportError as err:
        print(f"situ simulate: SUMO is not available ({err}); pip install eclipse-sumo libsumo sumolib",
              file=sys.stderr)
        return 2
    if args.profile not in PROFILES:
        print(f"situ simulate: unknown profile {args.profile!r} (known: {', '.join(sorted(PROFILES))})",
              file=sys.stderr)
        return 2
    if args.rate <= 0 or args.duration <= 0 or args.step_length <= 0 or (args.gaze_rate is not None
                                                                         and not args.gaze_rate > 0):
        print("situ simulate: --rate, --duration, --step-length and --gaze-rate must be positive", file=sys.stderr)
        return 2
    every = max(1, round(1.0 / (args.rate * args.step_length)))
    if abs(every * args.step_length * args.rate - 1.0) > 1e-6:
        print(f"situ simulate: recording every {every} steps of {args.step_length:g} s "
              f"({1.0 / (every * args.step_length):g} Hz)", file=sys.stderr)
    assessor = None
    from ..frame import FrameError

    if not args.no_assess:
        from ..config import Config
        from ..pipeline import Assessor
        from .run import kb_problem

        try:
            sim_config = Config(consts=parse_consts(args.const))
        except ValueError as err:
            print(f"situ simulate: {err}", file=sys.stderr)
            return 2
        messages = kb_problem(sim_config)
        if messages:              # clingo's own words, first and alone
            print("\n".join(messages), file=sys.stderr)
            return 2
        assessor = Assessor(config=sim_config, source="sumo:construction_site")
    config = SimulationConfig(profile=args.profile, seed=args.seed, duration=args.duration, rate=args.rate,
                              traffic_seed=args.traffic_seed, step_length=args.step_length,
                              tor_budget=args.tor_budget, gaze_rate=args.gaze_rate,
                              mirror_check=not args.no_mirror_check)
    if getattr(args, "map", None):
        if not Path(args.map).is_file():
            print(f"situ simulate: --map {args.map}: no such file", file=sys.stderr)
            return 2
        config.map = Path(args.map)
    try:
        simulation = SumoSimulation(config)
    except (RuntimeError, ValueError) as err:
        print(f"situ simulate: {err}", file=sys.stderr)
        return 2
    to_road = _map_view(simulation, args)   # records in map coordinates -> road coordinates (--map)
    live = None
    if getattr(args, "live", False):
        from ..sinks.foxglove_live import LiveViewError, open_live

        try:
            live = open_live(args)
        except LiveViewError as err:
            print(f"situ simulate: {err}", file=sys.stderr)
            return 2
    out = None
    if assessor is not None:
        out = open(args.out, "w", encoding="utf-8") if args.out else sys.stdout
    record_file = open(args.record, "w", encoding="utf-8", newline="\n") if args.record else None
    frames = skipped = 0
    last_second = None
    sim_t = 0.0
    start = time.perf_counter()
    stream = None
    if args.gaze_rate:   # the samples merged with the frames as `situ run` merges them (situ.gaze)
        from ..gaze import GazeStream

        stream = GazeStream(iter(()), source="sumo:construction_site")

    def assessed(raw):
        if stream is None:
            return [to_road(raw)]
        return stream.push(raw if "gaze_sample" in raw else to_road(raw))

    try:
        for raw in simulation.records():
            if record_file is not None:
                record_file.write(_dump(_relative_map(raw, args.record)) + "\n")
            for record in assessed(raw):
                frames, skipped, sim_t, last_second = _one(record, assessor, live, out, args, frames, skipped,
                                                           sim_t, last_second)
    finally:
        if live is not None:
            live.close()
        if record_file is not None:
            record_file.close()
        if out is not None and out is not sys.stdout:
            out.close()
        elif out is not None:
            out.flush()
    wall = time.perf_counter() - start
    log = simulation.log
    events = ", ".join(f"{name} {value:.2f}s" for name, value in
                       (("TOR", log.tor), ("take-over", log.takeover),
                        ("lane change start", log.lane_change_request), ("lane change", log.lane_change))
                       if value is not None)
    print(f"situ: {frames} frames, {sim_t:.1f} simulated s in {wall:.1f} wall s "
          f"({sim_t / wall if wall > 0 else float('inf'):.2f}x real time); {events or 'no take-over'}"
          + (f"; {plural(skipped, 'bad frame')} skipped" if skipped else ""),
          file=sys.stderr)
    if log.stopped is not None:
        print(f"situ simulate: stopped at {log.stopped:.1f} s of {args.duration:g} s: {log.stop_reason}",
              file=sys.stderr)
    return 0


def _one(record, assessor, live, out, args, frames, skipped, sim_t, last_second):
    """Assess one record of the simulation and write what comes of it; the counters after it."""
    from ..frame import FrameError, SkippedRecord

    if isinstance(record, SkippedRecord) and assessor is None:
        return frames, skipped + 1, sim_t, last_second
    try:
        assessment = assessor.feed(record) if assessor is not None else None
    except FrameError as err:   # a live source skips bad frames and logs them
        print(f"situ simulate: skipped bad frame: {err}", file=sys.stderr)
        return frames, skipped + 1, sim_t, last_second
    if live is not None:   # hands the frame over; the view never holds up the simulation
        live.write(record, assessment)
    if "road" in record:
        return frames, skipped, sim_t, last_second
    sim_t = record["t"]
    if assessment is not None:
        out.write(assessment.to_json() + "\n")
    second = int(sim_t)
    if not args.quiet and second != last_second:
        last_second = second
        print(_summary(record, assessment.to_dict() if assessment is not None else None),
              file=sys.stderr, flush=True)
    return frames + 1, skipped, sim_t, last_second


def _map_view(simulation, args):
    """For --map: a function from the simulation's records (map coordinates) to the road-aligned
    records the assessor takes (the road line of the ego car's planned route, frames projected onto
    it; what is left out is said on standard error); else the identity."""
    if getattr(simulation, "scenario", None) is None:
        return lambda record: record
    from ..maps import MapProjection, build_route

    scenario = simulation.scenario
    projection = MapProjection(scenario.network, build_route(scenario.network, scenario.route_edges))
    frames = [0]

    def to_road(record: dict) -> dict:
        if "road" in record:
            return projection.road_record()
        index = frames[0]
        frames[0] += 1
        try:
            out, warnings = projection.project(record, index)
        except ValueError:
            return record   # the assessor reports it as a bad frame
        if not args.quiet:
            for warning in warnings:
                print(f"situ simulate: {warning}", file=sys.stderr)
        return out

    return to_road


def _relative_map(record: dict, record_path: str | None) -> dict:
    """A road line naming a map, with the map's path relative to the recording's folder."""
    import os

    road = record.get("road") if isinstance(record, dict) else None
    if not record_path or not isinstance(road, dict) or "map" not in road:
        return record
    folder = Path(record_path).resolve().parent
    return {"road": {"map": os.path.relpath(Path(road["map"]).resolve(), folder)}}
