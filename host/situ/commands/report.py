"""`situ report`: a self-contained HTML report of a batch or of one drive's assessments."""

from __future__ import annotations

import argparse
import sys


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
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from situ import report

    records = None
    if args.input:
        from situ.batch import read_records

        records = list(read_records(args.input))
    try:
        path = report.write_report(args.results, args.out, records=records, max_drives=args.max_drives,
                                   title=args.title)
    except ValueError as err:
        print(f"situ report: {err}", file=sys.stderr)
        return 2
    print(f"situ report: wrote {path}", file=sys.stderr)
    return 0
