"""`situ batch`: assess a study's recordings in parallel (Dask) and summarise the take-overs."""

from __future__ import annotations

import argparse
import sys


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "batch",
        help="assess many recordings in parallel and write a summary table",
        description=(
            "Assess every recording (JSON lines or bags; a directory stands for the recordings in it) "
            "as one Dask task each. Writes DIR/drives/<name>.jsonl (the per-frame assessments), "
            "DIR/summary.parquet and DIR/summary.csv (a row per drive and take-over) and DIR/batch.json. "
            "A drive that fails is a row with its error; the exit code is 1 if any drive failed."
        ),
    )
    p.add_argument("inputs", nargs="+", metavar="INPUT", help="recordings or directories of recordings")
    p.add_argument("--out", metavar="DIR", help="output directory (required unless --bench)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N",
                       help="single-threaded worker processes on a local cluster (default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="use a running Dask scheduler, e.g. tcp://scheduler-host:8786 (DIR must be "
                            "reachable by its workers)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on standard error")
    p.add_argument("--bench", action="store_true",
                   help="time the batch on 1 and 2 local workers (or --bench-workers) and print the speed-up")
    p.add_argument("--bench-workers", default="1,2", metavar="N,M,...",
                   help="worker counts for --bench (default: 1,2)")
    p.add_argument("--bench-repeat", type=int, default=1, metavar="K",
                   help="for --bench: alternate the worker counts K times and keep the best time of each")
    p.add_argument("-c", "--const", action="append", default=[], metavar="NAME=VALUE",
                   help="override a KB #const for every drive, e.g. -c retention_ms=4000 (repeatable); "
                        "task relevance is the KB's: -c relevance_ahead_cm=... -c relevance_behind_cm=...")
    from situ.commands.run import add_max_vehicles

    add_max_vehicles(p)
    p.add_argument("--resume", action="store_true",
                   help="go on with the run in --out DIR that did not finish (killed): assess only the drives "
                        "without a finished result, then write the summary of all (the same inputs and "
                        "options as that run)")
    p.add_argument("--sweep", action="append", default=[], metavar="NAME=V1,V2,...",
                   help="a parameter sweep: assess every drive under every combination of the values of "
                        "the KB #consts given (repeatable, e.g. --sweep fixation_threshold=50,60,70 "
                        "--sweep retention_ms=4000,8000); the summary gets a row per drive and setting "
                        "(columns setting, c_NAME), the per-frame files go to DIR/drives/<setting>/")
    p.add_argument("--sagat", action="store_true",
                   help="also answer the SAGAT queries (kb/tasks/sagat.lp) at every frame of every drive")
    p.set_defaults(func=run)
    from situ.paths import DIRECTORY, declare

    declare(p, out=DIRECTORY)


def run(args: argparse.Namespace) -> int:
    from situ import batch
    from situ.commands.run import parse_consts
    from situ.config import Config

    from situ.commands.run import kb_problem

    try:
        config = Config(consts=parse_consts(args.const), max_vehicles=args.max_vehicles, sagat=args.sagat)
    except ValueError as err:
        print(f"situ batch: {err}", file=sys.stderr)
        return 2
    problem = batch.input_problem(args.inputs)
    if problem:                   # before a cluster starts: a missing input, a file of assessments
        print(f"situ batch: {problem}", file=sys.stderr)
        return 2
    try:
        sweep = batch.parse_sweep(args.sweep) if args.sweep else None
    except ValueError as err:
        print(f"situ batch: {err}", file=sys.stderr)
        return 2
    if sweep:
        both = sorted(set(sweep) & set(config.consts))
        if both:
            print(f"situ batch: {', '.join(both)}: given with -c and --sweep; sweep it or fix it",
                  file=sys.stderr)
            return 2
        if args.bench:
            print("situ batch: --bench times a plain batch; drop --sweep", file=sys.stderr)
            return 2
        first = batch.sweep_settings(sweep)[0]   # the KB loads with the swept constants
        sweep_check = Config(consts={**config.consts, **first})
    else:
        sweep_check = config
    messages = kb_problem(sweep_check)
    if messages:                  # clingo's own words, not an error row per drive
        print("\n".join(messages), file=sys.stderr)
        return 2
    if args.bench:
        counts = tuple(int(x) for x in args.bench_workers.split(",") if x.strip())
        try:
            result = batch.bench_scaling(args.inputs, workers=counts, repeat=args.bench_repeat, config=config)
        except ValueError as err:
            print(f"situ batch: {err}", file=sys.stderr)
            return 2
        return 0 if all(r["failed"] == 0 for r in result["runs"]) else 1
    if not args.out:
        print("situ batch: --out DIR is required", file=sys.stderr)
        return 2
    try:
        df = batch.run_batch(
            args.inputs, args.out, workers=args.workers, scheduler=args.scheduler,
            progress=not args.no_progress, config=config, sweep=sweep, resume=args.resume,
        )
    except ValueError as err:
        print(f"situ batch: {err}", file=sys.stderr)
        return 2
    keys = ["setting", "drive"] if sweep else ["drive"]
    drives = df.drop_duplicates(keys)
    failed = drives[drives["status"] != "ok"]
    what = "drive runs" if sweep else "drives"
    settings = f" ({len(batch.sweep_settings(sweep))} settings)" if sweep else ""
    resumed = batch.resumed_drives(args.out) if args.resume else 0
    print(f"situ batch: {len(drives) - len(failed)} {what} ok, {len(failed)} failed{settings}"
          + (f" ({resumed} finished before, not assessed again)" if args.resume else "")
          + f"; {len(df)} rows -> {args.out}/summary.parquet, summary.csv", file=sys.stderr)
    for _, row in failed.iterrows():
        where = f"{row['setting']}/" if sweep else ""
        print(f"  {where}{row['drive']}: {row['error']}", file=sys.stderr)
    return 1 if len(failed) else 0
