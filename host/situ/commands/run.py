"""`situ run RECORDING`: assess a recording, one JSON line per frame."""

from __future__ import annotations

import sys
from pathlib import Path

from ..config import Config
from ..frame import FrameError


def register(sub) -> None:
    p = sub.add_parser("run", help="assess a recording (JSON lines or a ROS bag), one JSON object per frame")
    p.add_argument("recording", help="an input recording: a JSON-lines scenario (docs/FORMATS.md), a ROS 1 .bag, "
                                      "a ROS 2 bag directory or .mcap")
    p.add_argument("--out", help="write the assessments (for `situ report FILE`) to this file instead of standard output")
    p.add_argument("--skip-bad", action="store_true", help="skip bad frames (counted on stderr) instead of stopping")
    p.add_argument("--budget-ms", type=positive_ms, metavar="MS",
                   help="per-frame time budget (> 0); a late frame carries the previous assessment, marked stale")
    p.add_argument("--lang", default="en", metavar="LANG",
                   help="language of the divergences' messages (kb/messages/LANG.ini: en, de; default en)")
    p.add_argument("-c", "--const", action="append", default=[], metavar="NAME=VALUE",
                   help="override a KB #const, e.g. -c fixation_threshold=70 (repeatable)")
    p.add_argument("--sagat", action="store_true",
                   help="also answer the SAGAT queries (kb/tasks/sagat.lp) at every frame: the `sagat` list")
    p.add_argument("--out-bag", help="also write the assessments as a ROS bag (.bag: ROS 1; a directory or .mcap: ROS 2)")
    p.add_argument("--mcap", help="also write a Foxglove MCAP replay (scene boxes and the assessment)")
    from ..sinks.foxglove_live import add_arguments as add_live_arguments

    add_live_arguments(p)   # --live, --host, --port, --linger, --realtime
    p.add_argument("--recycle-every", type=int, default=1000, metavar="FRAMES",
                   help="assess in a child process replaced every FRAMES frames, so memory stays flat on "
                        "long recordings (clingo never frees a symbol); 0: in this process")
    p.add_argument("--max-rss-mb", type=float, default=1024.0, metavar="MB",
                   help="also replace the child process as soon as its resident memory passes MB "
                        "(big scenes intern ~1.2 MB of symbols per frame at 200 vehicles)")
    p.set_defaults(func=run)


def positive_ms(text: str) -> float:
    """An argparse type: a time budget in milliseconds, > 0 (0 or less would make every frame late)."""
    import argparse
    import math

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of milliseconds") from None
    if math.isinf(value) and value > 0:
        raise argparse.ArgumentTypeError(f"{text}: must be a finite number of milliseconds "
                                         f"(leave --budget-ms out for no deadline)")
    if not value > 0:
        raise argparse.ArgumentTypeError(
            f"{text}: must be more than 0 ms (with no time for a solve every frame would be late and empty)")
    return value


def parse_consts(items: list[str], option: str = "-c") -> dict[str, int]:
    """`-c NAME=VALUE` items -> {NAME: VALUE}; a malformed one is a ValueError naming `option`
    (each command reports it and exits with status 2). The names are checked by Config."""
    consts = {}
    for item in items:
        name, sep, value = item.partition("=")
        try:
            number = int(value)
        except ValueError:
            number = None
        if not sep or not name.strip() or number is None:
            raise ValueError(f"{option} {item}: expected NAME=INTEGER")
        consts[name.strip()] = number
    return consts


class _Roads:
    """Passes the records on to the assessor; a road line also goes to the sinks at once."""

    def __init__(self, records, sinks):
        self.records = iter(records)
        self.sinks = sinks

    def __iter__(self):
        return self

    def __next__(self):
        record = next(self.records)
        if isinstance(record, dict) and "road" in record:
            for sink in self.sinks:
                sink.write(record, None)
        return record


def plural(n: int, word: str) -> str:
    """1 frame, 2 frames."""
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


def recording_problem(command: str, recording: str, outputs=()) -> str | None:
    """Why `recording` cannot be read as an input recording (missing, a directory, a file of
    assessments, one of the outputs), or None."""
    from ..sources import ASSESSMENTS, assessments_not_recording, file_kind

    path = Path(recording)
    if not path.exists():
        return f"{command}: {recording}: no such file or directory"
    is_bag_dir = path.is_dir() and (path / "metadata.yaml").exists()
    if path.is_dir() and not is_bag_dir:
        return (f"{command}: {recording} is a directory; `{command}` reads one recording (JSON lines or a bag); "
                f"`situ batch {recording} --out results/` assesses every recording in a directory")
    for out in outputs:
        if out and Path(out).resolve() == path.resolve():
            return f"{command}: the output {out} is the recording itself; writing it would destroy the input"
    if file_kind(path) == ASSESSMENTS:
        return assessments_not_recording(command, recording)
    return None


def kb_problem(config: Config) -> list[str] | None:
    """clingo's messages when the KB does not load (see isolated.check_kb), else None."""
    from ..isolated import KBError, check_kb

    try:
        check_kb(clingo_args=tuple(config.clingo_args()))
    except KBError as err:
        return err.messages
    return None


def run(args) -> int:
    from ..isolated import AssessorDied, KBError
    from ..pipeline import assessed_records
    from ..sinks import open_sinks
    from ..sinks.foxglove_live import LiveViewError
    from ..sources import read_records, unreadable_as_records
    from ..sources.bags import BagError

    from ..messages import MessageError, Messages

    try:
        config = Config(consts=parse_consts(args.const), budget_ms=args.budget_ms, language=args.lang,
                        sagat=args.sagat)
    except ValueError as err:
        print(f"situ: {err}", file=sys.stderr)
        return 2
    problem = recording_problem("situ run", args.recording, (args.out, args.out_bag, args.mcap))
    if problem:
        print(problem, file=sys.stderr)
        return 2
    messages = kb_problem(config)
    if messages:                  # clingo's own words, first and alone
        print("\n".join(messages), file=sys.stderr)
        return 2
    try:
        Messages(args.lang)       # the templates of that language exist
    except MessageError as err:
        print(f"situ: {err}", file=sys.stderr)
        return 2
    skipped = []

    def on_skip(err):
        skipped.append(err)
        print(f"situ: skipped bad frame: {err}", file=sys.stderr)

    try:
        out = open(args.out, "w", encoding="utf-8") if args.out else sys.stdout
    except OSError as err:
        print(f"situ run: cannot write {args.out}: {err.strerror}", file=sys.stderr)
        return 2
    sinks = []
    frames = late = 0
    status = 0
    try:
        sinks = open_sinks(args)
        # an unreadable line stands in the stream for its frame: skipped, it keeps the numbering
        records = _Roads(unreadable_as_records(read_records(args.recording)), sinks)
        for record, assessment, text in assessed_records(records, source=args.recording, config=config,
                                                         skip_bad=args.skip_bad, on_skip=on_skip,
                                                         recycle_every=args.recycle_every or None,
                                                         max_rss_mb=args.max_rss_mb):
            out.write(text + "\n")
            out.flush()   # a later bad frame loses nothing already computed
            for sink in sinks:
                sink.write(record, assessment)
            frames += 1
            late += assessment.late
    except FrameError as err:
        print(f"situ: bad input: {err}", file=sys.stderr)
        print(f"situ: stopped after {plural(frames, 'assessed frame')} (use --skip-bad to skip bad frames)",
              file=sys.stderr)
        status = 1
    except KBError as err:        # the KB changed under a running assessment
        print(str(err), file=sys.stderr)
        return 2
    except AssessorDied as err:
        print(f"situ run: {err}", file=sys.stderr)
        status = 1
    except (FileNotFoundError, IsADirectoryError, BagError, FileExistsError, LiveViewError) as err:
        print(f"situ run: {err}", file=sys.stderr)
        status = 2
    finally:
        for sink in sinks:
            sink.close()
        if out is not sys.stdout:
            out.close()
    summary = f"situ: {plural(frames, 'frame')} assessed"
    if skipped:
        summary += f", {plural(len(skipped), 'bad frame')} skipped"
    if late:
        summary += f", {late} late (stale)"
    print(summary, file=sys.stderr)
    return status
