"""`situ bench`: per-frame cost of the full pipeline, the baseline and the clingo CLI floor."""

from __future__ import annotations

import json
import platform
import sys


def register(sub) -> None:
    p = sub.add_parser("bench", help="benchmark the per-frame pipeline for 20..400 vehicles")
    p.add_argument("--vehicles", type=int, nargs="+", default=[20, 50, 100, 200, 400])
    p.add_argument("--frames", type=int, default=200, help="frames per vehicle count")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--attentive", action="store_true",
                   help="an attentive driver: every vehicle fixated every 4 frames, so the driver view is as large as the world")
    p.add_argument("--no-baseline", action="store_true", help="skip the straightforward baseline")
    p.add_argument("--no-cli", action="store_true", help="skip the clingo command-line floor")
    p.add_argument("--json", help="also write the figures as JSON to this file")
    p.add_argument("--soak", type=int, metavar="FRAMES",
                   help="instead: a long run of FRAMES frames (e.g. 100000); prints the RSS at 1,000 frames and after")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..bench import bench, soak, summary, target_text
    from ..isolated import check_kb

    check_kb()    # a KB that does not load: clingo's messages (KBError, see cli.main), not a traceback
    if args.soak:
        result = soak(args.soak, vehicles=args.vehicles[0] if len(args.vehicles) == 1 else 20, seed=args.seed,
                      report=lambda line: print(line, file=sys.stderr, flush=True))
        base = 1000 if 1000 in result["rss_mb"] else min(result["rss_mb"])   # shorter soaks: the first checkpoint
        print(f"soak: {result['frames']} frames in {result['seconds']:.0f} s; peak RSS at the end "
              f"{result['rss_mb'][result['frames']]:.1f} MB vs {result['rss_mb'][base]:.1f} MB after {base:,} frames: "
              f"{100 * result['growth']:+.1f}% ({target_text('soak_growth', 100 * result['growth'], '%')})")
        if args.json:
            with open(args.json, "w", encoding="utf-8") as f:
                json.dump(result, f, indent=2)
        return 0

    print(f"situ bench: {platform.processor() or platform.machine()}, Python {platform.python_version()}, "
          f"one core, each vehicle count in a fresh process, {args.frames} frames per size", file=sys.stderr)
    results = bench(tuple(args.vehicles), frames=args.frames, seed=args.seed,
                    baseline=not args.no_baseline, cli=not args.no_cli, attentive=args.attentive)
    text = summary(results)
    try:          # the map projection (issue: real roads): its own figure, with its target
        from ..maps import bench_projection

        proj = bench_projection(vehicles=200, frames=min(args.frames, 200), repeats=3)
        ms = proj["median_s"] * 1000
        text += (f"\nmap projection (fixtures/maps/highway_merge_split.xodr): {ms:.3f} ms per frame at 200 vehicles, "
                 f"median of {proj['repeats']} runs (target <= 1 ms: {'met' if ms <= 1.0 else 'not met'})")
    except ImportError as err:      # sumolib is in the `sim` extra
        text += f"\nmap projection: not measured ({err})"
    print(text)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"results": results, "summary": text}, f, indent=2)
    return 0
