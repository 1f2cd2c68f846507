"""`situ run RECORDING`: assess a recording, one JSON line per frame."""

from __future__ import annotations

import math
import sys
from pathlib import Path

from ..config import Config
from ..frame import FrameError
from ..paths import EITHER, FILE, declare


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
    add_gaze_arguments(p)
    p.add_argument("--ahead-workers", type=_whole, default=1, metavar="N",
                   help="assess the output stages of frames ahead in N worker processes while the carry stage "
                        "runs in order (same bytes; default 1: all in one process, benchmarks/RESULTS.md)")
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
    add_max_vehicles(p)
    p.set_defaults(func=run)
    declare(p, out=FILE, out_bag=EITHER, mcap=FILE)


def add_gaze_arguments(p) -> None:
    """The options of a gaze stream (docs/FORMATS.md, "Gaze samples")."""
    p.add_argument("--gaze", metavar="FILE",
                   help="gaze samples of their own, merged with the recording by time: situ's gaze sample lines, "
                        "a Pupil Labs Core gaze_positions.csv or Tobii Pro SDK gaze data (JSON lines)")
    p.add_argument("--gaze-format", default="auto", choices=("auto", "situ", "pupil", "tobii"),
                   help="the format of --gaze FILE (default: from its name and first line)")
    p.add_argument("--gaze-offset", type=float, default=0.0, metavar="S",
                   help="a tracker's export: the recording time (s) of its first sample (default 0)")
    p.add_argument("--tracker-pose", metavar="X,Y,Z,ROLL,PITCH,YAW",
                   help="a tracker's export: its frame in the ego car's (m, rad); default: docs/FORMATS.md")
    p.add_argument("--gaze-param", action="append", default=[], metavar="NAME=VALUE",
                   help="an eye-movement detection threshold, e.g. fixation_velocity=30 (docs/FORMATS.md)")


def gaze_options(args) -> dict:
    """read_records' gaze keywords from the command line (raises ValueError)."""
    from ..eye_movements import GazeSettings
    pose = None
    if args.tracker_pose:
        try:
            pose = tuple(float(v) for v in args.tracker_pose.split(","))
        except ValueError:
            pose = ()
        if len(pose) != 6 or not all(math.isfinite(v) for v in pose):
            raise ValueError(f"--tracker-pose {args.tracker_pose}: expected six numbers X,Y,Z,ROLL,PITCH,YAW")
    if args.gaze is not None and not Path(args.gaze).is_file():
        raise ValueError(f"--gaze {args.gaze}: no such file")
    return {"gaze": args.gaze, "gaze_format": args.gaze_format, "gaze_offset": args.gaze_offset,
            "tracker_pose": pose, "gaze_settings": GazeSettings.from_items(args.gaze_param)}


def add_max_vehicles(parser) -> None:
    """--max-vehicles N: the most vehicles a frame may list (Config.max_vehicles)."""
    from ..config import MAX_VEHICLES

    parser.add_argument("--max-vehicles", type=_whole, default=MAX_VEHICLES, metavar="N",
                        help=f"the most vehicles a frame may list; a frame with more is a bad frame (default "
                             f"{MAX_VEHICLES}: more than a car's sensors see in a jam on 14 lanes, docs/FORMATS.md)")


def _whole(text: str) -> int:
    import argparse

    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 0, got {text!r}")
    return value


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
    assessments, one of the outputs, an empty recording, not JSON lines at all), or None. Reads
    the file up to its first frame; assesses nothing."""
    from ..sources import ASSESSMENTS, assessments_not_recording, content_problem, file_kind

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
    empty = content_problem(path)      # read up to the first frame, not assessed
    if empty:
        return f"{command}: {empty}"
    return None


def frame_problem(command: str, recording: str, frame: int) -> str | None:
    """Why `recording` has no frame number `frame` (negative, or past its last frame: counted by
    reading it, not assessing it), or None."""
    from ..sources import frame_count
    from ..sources.bags import BagError

    if frame < 0:
        return f"{command}: --frame {frame}: frames are numbered from 0"
    try:
        frames = frame_count(recording)
    except (OSError, BagError) as err:
        return f"{command}: {err}"
    if frame >= frames:
        return f"{command}: {recording} has no frame {frame} (it has {frames}, numbered from 0)"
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
                        max_vehicles=args.max_vehicles, sagat=args.sagat, workers=args.ahead_workers)
        gaze = gaze_options(args)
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
        from ..gaze import is_gaze_error
        what = "gaze data" if is_gaze_error(err) else "bad frame"
        print(f"situ: skipped {what}: {err}", file=sys.stderr)

    try:
        out = open(args.out, "w", encoding="utf-8") if args.out else sys.stdout
    except OSError as err:
        print(f"situ run: cannot write {args.out}: {err.strerror}", file=sys.stderr)
        return 2
    sinks = []
    frames = late = 0
    status = 0
    from ..progress import Progress
    from ..sources import frame_count

    progress = Progress("situ run", None)
    if progress.enabled:          # on a terminal only: counting the frames first costs a read
        try:
            progress.total = frame_count(args.recording)
        except Exception:         # noqa: BLE001 - a count for the progress line only
            progress.total = None
    try:
        sinks = open_sinks(args)
        # an unreadable line stands in the stream for its frame: skipped, it keeps the numbering
        records = _Roads(unreadable_as_records(read_records(args.recording, **gaze)), sinks)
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
            progress.update(frames)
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
        progress.close()
        for sink in sinks:
            sink.close()
        if out is not sys.stdout:
            out.close()
    summary = f"situ: {plural(frames, 'frame')} assessed"
    from ..gaze import is_gaze_error
    bad_gaze = sum(1 for err in skipped if is_gaze_error(err))
    if len(skipped) > bad_gaze:
        summary += f", {plural(len(skipped) - bad_gaze, 'bad frame')} skipped"
    if bad_gaze:
        summary += f", {plural(bad_gaze, 'gaze data problem')} skipped"
    if late:
        summary += f", {late} late (stale)"
    print(summary, file=sys.stderr)
    return status
