"""`situ report`: a self-contained HTML report of a batch or of one drive's assessments."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "report",
        help="write a self-contained HTML report (plots embedded) of a batch or one drive",
        description=(
            "RESULTS is a `situ batch` output directory or one assessment JSON-lines file (`situ run` output). "
            "The report shows L1/L2/L3 over time with the TOR, take-over and lane change marked, a bird's-eye "
            "view of the road at those frames, and for a batch the distributions across drives."
        ),
    )
    p.add_argument("results", metavar="RESULTS", help="batch output directory or assessment .jsonl")
    p.add_argument("--out", default="report.html", metavar="FILE", help="the HTML file (default: report.html)")
    p.add_argument("--input", metavar="RECORDING",
                   help="for a single assessment file: its input recording (exact TOR times, ego position)")
    p.add_argument("--max-drives", type=int, default=12, metavar="N",
                   help="per-drive sections for at most N drives (default 12; -1: all)")
    p.add_argument("--title", help="the report's title")
    p.add_argument("--sagat", metavar="SUMMARY.csv",
                   help="add the SAGAT section: the summary of `situ sagat score --out SUMMARY.csv`")
    p.set_defaults(func=run)
    from situ.paths import FILE, declare

    declare(p, out=FILE)


def results_problem(results: str) -> str | None:
    """Why RESULTS is not something to report on (missing, an input recording, a directory of
    recordings), or None."""
    from situ.sources import RECORDING, file_kind, recording_not_assessments

    path = Path(results)
    if not path.exists():
        return f"situ report: {results}: no such file or directory"
    if path.is_dir():
        from situ.batch import study_problem

        problem = study_problem(path)
        if problem:
            return f"situ report: {problem}"
        if (path / "summary.parquet").exists() or (path / "summary.csv").exists():
            return None
        if (path / "metadata.yaml").exists():
            return (f"situ report: {results} is a ROS 2 bag (an input recording), not assessments; "
                    f"assess it first: `situ run {results} --out assessed.jsonl`")
        if any(file_kind(f) == RECORDING for f in sorted(path.iterdir())[:50] if f.is_file()):
            return (f"situ report: {results} holds input recordings, not a `situ batch` output; assess them "
                    f"first: `situ batch {results} --out results/`, then `situ report results/`")
        return None
    if path.suffix.lower() in (".bag", ".mcap", ".db3"):
        return (f"situ report: {results} is a bag; `situ report` reads assessments as JSON lines "
                f"(`situ run RECORDING --out assessed.jsonl`) or a `situ batch` output directory")
    if file_kind(path) == RECORDING:
        return recording_not_assessments("situ report", results)
    return None


def run(args: argparse.Namespace) -> int:
    problem = results_problem(args.results)
    if problem:
        print(problem, file=sys.stderr)
        return 2
    from situ import report

    problem = report.output_problem(args.out)
    if problem:                   # as situ run --out: no directory is created
        print(f"situ report: {problem}", file=sys.stderr)
        return 2

    records = None
    if args.input:
        from situ.frame import FrameError
        from situ.sources import ASSESSMENTS, assessments_not_recording, file_kind, read_records
        from situ.sources.bags import BagError

        if not Path(args.input).exists():
            print(f"situ report: --input {args.input}: no such file or directory", file=sys.stderr)
            return 2
        if file_kind(args.input) == ASSESSMENTS:
            print(assessments_not_recording("situ report --input", args.input), file=sys.stderr)
            return 2
        try:
            records = list(read_records(args.input))
            on_map = report.map_of_recording(args.input)
        except (FrameError, BagError, OSError) as err:
            print(f"situ report: --input {args.input}: {err}", file=sys.stderr)
            return 2
    else:
        on_map = None
    try:
        if args.sagat and not Path(args.sagat).is_file():
            raise ValueError(f"--sagat {args.sagat}: no such file (write it with situ sagat score --out)")
        path = report.write_report(args.results, args.out, records=records, max_drives=args.max_drives,
                                   title=args.title, sagat=args.sagat, on_map=on_map)
    except ValueError as err:
        print(f"situ report: {err}", file=sys.stderr)
        return 2
    print(f"situ report: wrote {path}", file=sys.stderr)
    return 0
