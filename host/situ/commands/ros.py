"""`situ ros`: the live ROS 1 node; `situ ros-play`: publish a recording on the node's topics."""

from __future__ import annotations

import argparse
import os
import sys

from situ.paths import EITHER, declare

ROS_HINT = (
    "needs ROS 1 (rospy, genpy, std_msgs): on Debian bookworm run `bash .ci/ros.sh` "
    "(apt-get install python3-rospy python3-genpy python3-std-msgs ros-std-msgs python3-roslaunch ...) "
    "and use a Python that sees Debian's packages (the project's .venv does)"
)


def _const(text: str) -> tuple[str, int]:
    name, sep, value = text.partition("=")
    try:
        if not sep:
            raise ValueError
        return name.strip(), int(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected NAME=INTEGER, got {text!r}") from None


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "ros",
        help="run the live ROS 1 node (scene messages in, assessments out)",
        description=(
            "Run a rospy node named situ: it subscribes to situ_msgs/Scene (and the latched "
            "situ_msgs/Road), assesses each frame and publishes situ_msgs/Assessment, the "
            "attention target (std_msgs/String) and the JSON line. The options set defaults; the "
            "node's private parameters (~scene_topic, ~fixation_threshold, ~consts, ...) override "
            "them. Trailing ROS arguments (remappings like /situ/scene:=/sim/scene, __name:=situ2, "
            "_fixation_threshold:=70) are passed to rospy. Needs a running master (roscore)."
        ),
    )
    p.add_argument("--scene-topic", default=None, metavar="TOPIC", help="default /situ/scene")
    p.add_argument("--road-topic", default=None, metavar="TOPIC", help="default /situ/road")
    p.add_argument("--gaze-topic", default=None, metavar="TOPIC",
                   help="gaze samples (situ_msgs/GazeSample), merged with the scenes by time as `situ run "
                        "--gaze` merges a file; default /situ/gaze, '' subscribes to none")
    p.add_argument("--gaze-wait", type=float, default=None, metavar="S",
                   help="how long a scene waits for the gaze sample at or past its time, once samples "
                        "came (default 0.05)")
    p.add_argument("--gaze-param", action="append", default=[], metavar="NAME=VALUE",
                   help="an eye-movement detection threshold, e.g. fixation_velocity=30 (docs/FORMATS.md)")
    p.add_argument("--assessment-topic", default=None, metavar="TOPIC", help="default /situ/assessment")
    p.add_argument("--attention-topic", default=None, metavar="TOPIC", help="default /situ/attention_target")
    p.add_argument("--json-topic", default=None, metavar="TOPIC",
                   help="default /situ/assessment_json; '' publishes no JSON")
    p.add_argument("--wait-for-road", action="store_true", default=None,
                   help="assess no scene before a road has arrived")
    p.add_argument("-c", "--const", action="append", type=_const, default=[], metavar="NAME=VALUE",
                   help="override a KB #const, e.g. -c fixation_threshold=70 (repeatable)")
    from situ.commands.run import add_max_vehicles

    add_max_vehicles(p)   # also the private parameter ~max_vehicles
    p.add_argument("--name", default="situ", help="node name (default: situ)")
    from situ.sinks.foxglove_live import add_arguments as add_live_arguments

    add_live_arguments(p, linger=False, pace=False)   # --live, --host, --port
    p.add_argument("ros_args", nargs="*", metavar="ROS_ARG", help="ROS remappings and _param:=value")
    p.set_defaults(func=run)

    q = subparsers.add_parser(
        "ros-play",
        help="publish a scenario or recording on the ROS topics of `situ ros`",
        description=(
            "Publish the records of RECORDING (JSON lines or a bag) as situ_msgs/Road (latched) "
            "and situ_msgs/Scene in scene time (a stand-in for a simulator). For a ROS 1 bag, "
            "`rosbag play` works as well."
        ),
    )
    q.add_argument("recording", metavar="RECORDING")
    q.add_argument("--rate", type=float, default=1.0, help="speed factor, 0 = as fast as possible (default 1)")
    q.add_argument("--scene-topic", default="/situ/scene", metavar="TOPIC")
    q.add_argument("--road-topic", default="/situ/road", metavar="TOPIC")
    q.add_argument("--gaze-topic", default="/situ/gaze", metavar="TOPIC",
                   help="the recording's gaze sample lines (default /situ/gaze)")
    q.add_argument("--wait", type=float, default=1.0, metavar="S",
                   help="seconds to let subscribers connect before the first frame (default 1)")
    q.add_argument("ros_args", nargs="*", metavar="ROS_ARG")
    q.set_defaults(func=run_play)

    b = subparsers.add_parser(
        "ros-bag",
        help="convert a scenario (JSON lines or a bag) into a ROS 1 or ROS 2 bag",
        description=(
            "Write the records of INPUT as situ_msgs/Road and situ_msgs/Scene messages into the new "
            "bag OUTPUT: NAME.bag is a ROS 1 bag, NAME.mcap a bare MCAP file, NAME.db3 a bare sqlite3 "
            "file, any other name a ROS 2 bag directory (sqlite3 storage, or --format mcap). Bag time "
            "is --start plus the scenario's t. Needs no ROS installation."
        ),
    )
    b.add_argument("input", metavar="INPUT")
    b.add_argument("output", metavar="OUTPUT")
    b.add_argument("--format", choices=["ros1", "sqlite3", "mcap"], default=None, dest="fmt")
    b.add_argument("--start", type=float, default=1.0, metavar="S",
                   help="bag time of t=0 in seconds (default 1: ROS 1 tools skip time 0)")
    b.add_argument("--scene-topic", default="/situ/scene", metavar="TOPIC")
    b.add_argument("--road-topic", default="/situ/road", metavar="TOPIC")
    b.add_argument("--gaze-topic", default="/situ/gaze", metavar="TOPIC",
                   help="the recording's gaze sample lines, as situ_msgs/GazeSample (default /situ/gaze)")
    b.set_defaults(func=run_bag)
    declare(b, output=EITHER)


def _import_ros() -> bool:
    try:
        import genpy  # noqa: F401
        import rospy  # noqa: F401
        import std_msgs.msg  # noqa: F401
    except ImportError as err:
        print(f"situ ros: {err}; {ROS_HINT}", file=sys.stderr)
        return False
    return True


def _master_hint(prog: str) -> None:
    import rosgraph

    if not rosgraph.is_master_online():
        uri = os.environ.get("ROS_MASTER_URI", "http://localhost:11311 (ROS_MASTER_URI unset)")
        print(f"{prog}: no ROS master at {uri} yet; start `roscore` (waiting for it)", file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    if not _import_ros():
        return 1
    from situ.config import Config
    from situ.ros_node import run_node

    defaults = {}
    for key in ("scene_topic", "road_topic", "gaze_topic", "gaze_wait", "assessment_topic", "attention_topic",
                "json_topic", "wait_for_road"):
        value = getattr(args, key)
        if value is not None:
            defaults[key] = value
    try:
        from situ.eye_movements import GazeSettings

        gaze_settings = GazeSettings.from_items(args.gaze_param)
        if args.gaze_wait is not None and not 0 <= args.gaze_wait < float("inf"):
            raise ValueError(f"--gaze-wait {args.gaze_wait}: expected a number of seconds >= 0")
        config = Config(consts=dict(args.const), max_vehicles=args.max_vehicles)
    except ValueError as err:
        print(f"situ ros: {err}", file=sys.stderr)
        return 2
    if args.const:
        defaults["consts"] = dict(args.const)  # checked against the KB with the parameters
    from situ.commands.run import kb_problem

    messages = kb_problem(config)
    if messages:                  # clingo's own words, first and alone
        print("\n".join(messages), file=sys.stderr)
        return 2
    _master_hint("situ ros")
    from situ.sinks.foxglove_live import open_live

    live = (lambda: open_live(args)) if args.live else None
    return run_node([sys.argv[0], *args.ros_args], name=args.name, base_config=config, defaults=defaults,
                    live=live, gaze_settings=gaze_settings)


def run_play(args: argparse.Namespace) -> int:
    """Exit status 0; 1 for a bad frame or road (the frames before it are published: one line on
    standard error names the file, the frame and the field); 2 when the recording cannot be read."""
    from situ.commands.run import recording_problem

    problem = recording_problem("situ ros-play", args.recording)
    if problem:
        print(problem, file=sys.stderr)
        return 2
    if not _import_ros():
        return 1
    from situ.frame import FrameError
    from situ.ros_node import Played, play
    from situ.sources import read_raw_records
    from situ.sources.bags import BagError

    _master_hint("situ ros-play")
    played = Played()
    try:
        play(
            read_raw_records(args.recording),
            rate=args.rate,
            scene_topic=args.scene_topic,
            road_topic=args.road_topic,
            gaze_topic=args.gaze_topic,
            argv=[sys.argv[0], *args.ros_args],
            wait=args.wait,
            source=args.recording,
            played=played,
        )
    except FrameError as err:
        print(f"situ ros-play: bad input: {err} (stopped after publishing {_frames(played.sent)})",
              file=sys.stderr)
        return 1
    except (BagError, OSError) as err:
        print(f"situ ros-play: {args.recording}: {err}", file=sys.stderr)
        return 2
    print(f"situ ros-play: published {_frames(played.sent)}", file=sys.stderr)
    return 0


def _frames(n: int) -> str:
    return f"{n} frame" if n == 1 else f"{n} frames"


def run_bag(args: argparse.Namespace) -> int:
    from situ.frame import FrameError
    from situ.rosmsg import MessageError
    from situ.sources import read_raw_records
    from situ.sources.bags import BagError, convert_records_to_bag

    try:
        frames = convert_records_to_bag(
            args.output, read_raw_records(args.input), args.fmt,
            scene_topic=args.scene_topic, road_topic=args.road_topic, gaze_topic=args.gaze_topic,
            start=args.start, source=args.input,
        )
    except FrameError as err:     # a record that does not fit the messages, a line that is no JSON
        print(f"situ ros-bag: bad input: {err}", file=sys.stderr)
        return 1
    except (MessageError, BagError, FileExistsError, FileNotFoundError, ValueError) as err:
        print(f"situ ros-bag: {err}", file=sys.stderr)
        return 1
    print(f"situ ros-bag: wrote {frames} frames to {args.output}", file=sys.stderr)
    return 0
