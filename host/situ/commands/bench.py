"""`situ bench`: per-frame cost of the full pipeline, the baseline and the clingo CLI floor; with
--e2e, `situ run` end to end (bench_e2e.py)."""

from __future__ import annotations

import json
import os
import platform
import sys


def register(sub) -> None:
    p = sub.add_parser("bench", help="benchmark the per-frame pipeline for 20..400 vehicles")
    p.add_argument("--vehicles", type=int, nargs="+",
                   help="vehicle counts (default 20 50 100 200 400; 20 200 with --e2e)")
    p.add_argument("--frames", type=int, help="frames per vehicle count (default 200; 300 with --e2e)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--attentive", action="store_true",
                   help="an attentive driver: every vehicle fixated every 4 frames, so the driver view is as large as the world")
    p.add_argument("--no-baseline", action="store_true", help="skip the straightforward baseline")
    p.add_argument("--no-cli", action="store_true", help="skip the clingo command-line floor")
    p.add_argument("--json", help="also write the figures as JSON to this file")
    instead = p.add_mutually_exclusive_group()
    instead.add_argument("--soak", type=int, metavar="FRAMES",
                         help="instead: a long run of FRAMES frames (e.g. 100000); prints the RSS at 1,000 frames and after")
    instead.add_argument("--e2e", action="store_true",
                         help="instead: end to end: `situ run` of this checkout and of a baseline commit on the same "
                              "attentive recordings (3 lanes, 25-35 m/s, every vehicle fixated every 7th frame), "
                              "interleaved; the ratios of issue 24's targets, each with met or not met")
    p.add_argument("--baseline", default=None, metavar="REV",
                   help="with --e2e: the commit to compare with (default c0e0cc0; a git worktree of it is made)")
    p.add_argument("--baseline-dir", metavar="DIR", help="with --e2e: a checkout of the baseline to use as it is")
    p.add_argument("--repeat", type=int, default=3, metavar="N", help="with --e2e: interleaved rounds (default 3)")
    p.add_argument("--absolute", action="store_true",
                   help="with --e2e: instead, this checkout alone: p50/p95/p99 per frame, frames/s, the clingo "
                        "floor and the issue-17 targets (the attentive scenes and the bundled SUMO scenario)")
    p.set_defaults(func=run)
    from ..paths import FILE, declare

    declare(p, json=FILE)


def run(args) -> int:
    from ..bench import bench, soak, summary, target_text
    from ..isolated import check_kb

    check_kb()    # a KB that does not load: clingo's messages (KBError, see cli.main), not a traceback
    vehicles = args.vehicles or ([20, 200] if args.e2e else [20, 50, 100, 200, 400])
    frames = args.frames if args.frames is not None else 300 if args.e2e else 200
    if args.e2e and not args.absolute:
        return run_targets(vehicles, frames, args)
    if args.e2e:
        return run_e2e(vehicles, frames, args.seed, args.json)
    if args.soak:
        result = soak(args.soak, vehicles=vehicles[0] if len(vehicles) == 1 else 20, seed=args.seed,
                      report=lambda line: print(line, file=sys.stderr, flush=True))
        base = 1000 if 1000 in result["rss_mb"] else min(result["rss_mb"])   # shorter soaks: the first checkpoint
        print(f"soak: {result['frames']} frames in {result['seconds']:.0f} s; peak RSS at the end "
              f"{result['rss_mb'][result['frames']]:.1f} MB vs {result['rss_mb'][base]:.1f} MB after {base:,} frames: "
              f"{100 * result['growth']:+.1f}% ({target_text('soak_growth', 100 * result['growth'], '%')}) — measured: "
              f"the peak RSS of situ's process and its assessor's over {result['frames']:,} frames, against the "
              f"RSS after {base:,} frames and the target of situ.bench.TARGETS")
        if args.json:
            with open(args.json, "w", encoding="utf-8") as f:
                json.dump(result, f, indent=2)
        return 0

    print(f"situ bench: {platform.processor() or platform.machine()}, Python {platform.python_version()}, "
          f"one core, each vehicle count in a fresh process, {frames} frames per size", file=sys.stderr)
    results = bench(tuple(vehicles), frames=frames, seed=args.seed,
                    baseline=not args.no_baseline, cli=not args.no_cli, attentive=args.attentive)
    text = summary(results)
    try:          # the map projection (issue: real roads): its own figure, with its target
        from ..maps import bench_projection

        proj = bench_projection(vehicles=200, frames=min(frames, 200), repeats=3)
        ms = proj["median_s"] * 1000
        projection = (f"map projection (fixtures/maps/highway_merge_split.xodr): {ms:.3f} ms per frame at 200 "
                      f"vehicles, median of {proj['repeats']} runs (target <= 1 ms: {'met' if ms <= 1.0 else 'not met'})")
    except ImportError as err:      # sumolib is in the `sim` extra
        projection = f"map projection: not measured ({err})"
    *figures, last = text.split("\n")
    text = "\n".join([*figures, projection, last])   # the last line says what was measured against what
    print(text)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"results": results, "summary": text}, f, indent=2)
    return 0


def run_targets(vehicles: list[int], frames: int, args) -> int:
    from ..bench_e2e import BASELINE, E2EError, baseline_tree, bench_targets, targets_summary

    rev = args.baseline or BASELINE
    print(f"situ bench --e2e: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}; `situ run` of this checkout against "
          f"{args.baseline_dir or rev}, interleaved, {args.repeat} rounds, {frames} frames per scene", file=sys.stderr)
    try:
        with baseline_tree(rev, args.baseline_dir) as tree:
            result = bench_targets(tree, tuple(vehicles), frames=frames, repeat=args.repeat, seed=args.seed,
                                   report=lambda line: print(line, file=sys.stderr, flush=True))
    except E2EError as err:
        print(f"situ bench: {err}", file=sys.stderr)
        return 1
    label = rev
    if args.baseline_dir:           # its commit, if it is a git checkout
        import subprocess
        head = subprocess.run(["git", "-C", args.baseline_dir, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True)
        label = head.stdout.strip() if head.returncode == 0 and head.stdout.strip() else args.baseline_dir
    text = targets_summary(result, label)
    print(text)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"result": result, "summary": text}, f, indent=2)
    return 0


def run_e2e(vehicles: list[int], frames: int, seed: int, json_path: str | None) -> int:
    from ..bench_e2e import E2EError, bench_e2e, summary

    print(f"situ bench --e2e: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}, `situ run` on each recording as a subprocess, "
          f"up to {frames} frames per scene", file=sys.stderr)
    try:
        results = bench_e2e(tuple(vehicles), frames=frames, seed=seed,
                            report=lambda line: print(line, file=sys.stderr, flush=True))
    except E2EError as err:
        print(f"situ bench: {err}", file=sys.stderr)
        return 1
    text = summary(results)
    print(text)
    if json_path:
        with open(json_path, "w", encoding="utf-8") as f:
            json.dump({"results": results, "summary": text}, f, indent=2)
    return 0
