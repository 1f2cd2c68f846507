"""`situ sagat plan|score|fit`: SAGAT freeze probes (validation against people; docs/SAGAT.md)."""

from __future__ import annotations

import argparse
import sys

from situ.paths import FILE, INPUT, declare


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("inputs", nargs="+", metavar="RECORDING",
                   help="recordings (JSON lines or bags; a directory stands for the recordings in it), or "
                        "one `situ batch` output directory, whose assessments are reused")
    p.add_argument("-c", "--const", action="append", default=[], metavar="NAME=VALUE",
                   help="override a KB #const for every drive (repeatable)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N",
                       help="single-threaded Dask worker processes on a local cluster (default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--no-progress", action="store_true", help="no progress on standard error")


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "sagat", help="SAGAT freeze probes: query sheets, scores against answers, fitting the KB constants",
        description="Validate and calibrate the driver model against people (SAGAT freeze probes). The queries "
                    "and their answers in both views are the KB's (kb/tasks/sagat.lp); see docs/SAGAT.md.")
    sub = p.add_subparsers(dest="sagat_command", required=True)

    plan = sub.add_parser(
        "plan", help="write the query sheet: drive,t,query,level,question,truth,predicted",
        description="Assess the recordings and freeze each at its take-over request, its take-over and just "
                    "before its lane change (found from the assessment), and at every --at time; write one row "
                    "per freeze time and query (question text from kb/messages/sagat/LANG.ini).")
    _common(plan)
    plan.add_argument("--at", type=float, action="append", default=[], metavar="T",
                      help="also freeze at the frame nearest T seconds (repeatable)")
    plan.add_argument("--only-at", action="store_true", help="freeze only at the --at times")
    plan.add_argument("--lang", default="en", help="language of the questions (default en)")
    plan.add_argument("--out", required=True, metavar="SHEET.csv", help="the query sheet")
    plan.set_defaults(func=run_plan)
    declare(plan, out=FILE)

    score = sub.add_parser(
        "score", help="score participants' answers against the truth and situ's prediction",
        description="Per participant and level (and `all`): n, the SAGAT score (answers equal to the truth), "
                    "situ's agreement (answers equal to its prediction), Cohen's kappa, error precision and "
                    "recall, the 'driver knows everything' baseline and the correlation of situ's score of "
                    "the level at the freezes with the participant's score.")
    _common(score)
    score.add_argument("--answers", required=True, metavar="ANSWERS.csv",
                       help="participant,drive,t,query,answer")
    score.add_argument("--out", required=True, metavar="SUMMARY.csv", help="the score summary")
    score.add_argument("--freezes", metavar="FREEZES.csv",
                       help="also write per participant, freeze and level the participant's and situ's score")
    score.add_argument("--report", metavar="REPORT.html",
                       help="also write an HTML page with the summary and its plots (situ.sagat_report)")
    score.set_defaults(func=run_score)
    declare(score, out=FILE, freezes=FILE, report=FILE, answers=INPUT)

    fit = sub.add_parser(
        "fit", help="the KB constants that best predict the answers (grid search on Dask)",
        description="Assess the drives at every point of the grid (one Dask task per point and drive) and "
                    "report per participant and for all the constants with the highest agreement (ties by kappa).")
    _common(fit)
    fit.add_argument("--answers", required=True, metavar="ANSWERS.csv", help="participant,drive,t,query,answer")
    fit.add_argument("--grid", action="append", default=[], required=True, metavar="NAME=V1,V2,...",
                     help="values of a KB #const to try, e.g. --grid retention_ms=2000,4000,8000 (repeatable)")
    fit.add_argument("--out", metavar="FIT.csv", help="every grid point's agreement and kappa, per participant")
    fit.set_defaults(func=run_fit)
    declare(fit, out=FILE, answers=INPUT)


def _consts(args, command: str):
    from situ.commands.run import parse_consts
    from situ.config import Config

    consts = parse_consts(args.const)
    Config(consts=consts)   # an unknown name fails here, naming the close ones
    return consts


def _report_errors(errors: dict, command: str) -> None:
    for drive, error in sorted(errors.items()):
        print(f"situ sagat {command}: {drive}: {error}", file=sys.stderr)


def _report_answer_problems(result: dict, command: str) -> None:
    """The answers left out (score and fit say it the same way): drives that are no recording,
    answers that match no query of the assessment (for fit: at any grid point, or at some)."""
    if result["unknown_drives"]:
        print(f"situ sagat {command}: the answers name drives that are no recording: "
              f"{', '.join(result['unknown_drives'])}", file=sys.stderr)
    where = " at any grid point" if command == "fit" else ""
    if result["unmatched"]:
        print(f"situ sagat {command}: {len(result['unmatched'])} answers match no query of the assessment"
              f"{where} (e.g. {result['unmatched'][0]})", file=sys.stderr)
    partly = result.get("unmatched_somewhere") or []
    if partly:
        print(f"situ sagat {command}: {len(partly)} answers match a query at some grid points only "
              f"(counted where they match; e.g. {partly[0]})", file=sys.stderr)


def _report_provenance(result: dict, command: str) -> None:
    """Where the freezes came from, when a `situ batch` output was given: what was reused, what
    was assessed again and why."""
    batch = result.get("batch")
    if batch is None:
        return
    prov = result["provenance"]
    if prov["unanswered"]:
        print(f"situ sagat {command}: {batch} has no SAGAT answers (the batch ran without them): assessing "
              f"{len(prov['unanswered'])} drive(s) again from the recordings ({', '.join(prov['unanswered'])})",
              file=sys.stderr)
    if prov["missing"]:
        print(f"situ sagat {command}: {batch} has no assessments of {', '.join(prov['missing'])} (failed in the "
              "batch): assessing again", file=sys.stderr)
    print(f"situ sagat {command}: {len(prov['reused'])} drive assessment(s) reused from {batch}, "
          f"{len(prov['assessed'])} assessed", file=sys.stderr)


def _fmt(x) -> str:
    return "-" if x is None else f"{x:.3f}"


def run_plan(args) -> int:
    from situ import sagat

    try:
        consts = _consts(args, "plan")
        if args.only_at and not args.at:
            print("situ sagat plan: --only-at needs --at T", file=sys.stderr)
            return 2
        result = sagat.plan(args.inputs, args.out, at=args.at, consts=consts, defaults=not args.only_at,
                            language=args.lang, workers=args.workers, scheduler=args.scheduler,
                            progress=not args.no_progress)
    except ValueError as err:
        print(f"situ sagat plan: {err}", file=sys.stderr)
        return 2
    _report_provenance(result, "plan")
    _report_errors(result["errors"], "plan")
    freezes = {(r["drive"], r["t"]) for r in result["rows"]}
    print(f"situ sagat plan: {len(result['rows'])} queries at {len(freezes)} freezes of "
          f"{len(result['drives'])} drives -> {args.out}", file=sys.stderr)
    return 1 if result["errors"] else 0


def run_score(args) -> int:
    from situ import sagat

    import tempfile

    try:
        consts = _consts(args, "score")
        with tempfile.TemporaryDirectory(prefix="situ-sagat-") as tmp:
            freezes = args.freezes or (f"{tmp}/freezes.csv" if args.report else None)
            result = sagat.score(args.inputs, args.answers, args.out, consts=consts, freezes_out=freezes,
                                 workers=args.workers, scheduler=args.scheduler, progress=not args.no_progress)
            if args.report:
                from situ import sagat_report

                sagat_report.write_page(args.report, args.out, freezes=freezes)
    except (ValueError, OSError) as err:
        print(f"situ sagat score: {err}", file=sys.stderr)
        return 2
    _report_provenance(result, "score")
    _report_errors(result["errors"], "score")
    _report_answer_problems(result, "score")
    for row in result["rows"]:
        if row["level"] == sagat.ALL:
            print(f"{row['participant']}: n {row['n']}, SAGAT score {_fmt(row['sagat_score'])}, agreement "
                  f"{_fmt(row['agreement'])} (baseline {_fmt(row['baseline_agreement'])}), kappa "
                  f"{_fmt(row['kappa'])} (baseline {_fmt(row['baseline_kappa'])})")
    print(f"situ sagat score: {len(result['items'])} answers -> {args.out}", file=sys.stderr)
    return 1 if result["errors"] else 0


def run_fit(args) -> int:
    from situ import sagat

    try:
        consts = _consts(args, "fit")
        grid = sagat.parse_grid(args.grid)
        result = sagat.fit(args.inputs, args.answers, grid, consts=consts, out=args.out,
                           workers=args.workers, scheduler=args.scheduler, progress=not args.no_progress)
    except (ValueError, OSError) as err:
        print(f"situ sagat fit: {err}", file=sys.stderr)
        return 2
    _report_provenance(result, "fit")
    _report_errors(result["errors"], "fit")
    _report_answer_problems(result, "fit")
    for participant, row in result["best"].items():
        tied = result["ties"].get(participant)
        if tied:   # several points fit equally well: the answers do not tell them apart
            values = "; ".join(" ".join(f"{n}={r[n]}" for n in grid) for r in tied)
            print(f"{participant}: a tie of {len(tied)} grid points (agreement {_fmt(row['agreement'])}, kappa "
                  f"{_fmt(row['kappa'])}, n {row['n']}): {values}")
            continue
        values = " ".join(f"{n}={row[n]}" for n in grid)
        print(f"{participant}: {values} (agreement {_fmt(row['agreement'])}, kappa {_fmt(row['kappa'])}, "
              f"n {row['n']})")
    print(f"situ sagat fit: {len(result['points'])} grid points"
          + (f" -> {args.out}" if args.out else ""), file=sys.stderr)
    return 1 if result["errors"] else 0
