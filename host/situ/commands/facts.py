"""`situ facts RECORDING --frame N`: the facts the host feeds the KB for frame N, as a .lp file.

For inspecting the KB with the clingo command line:
    situ facts fixtures/default.jsonl --frame 42 > /tmp/f42.lp
    python -m clingodl kb/main.lp /tmp/f42.lp
The frames before N are assessed first, so the carried state is included. That state depends on
the KB constants: `situ facts -c NAME=VALUE` computes it with the same overrides as
`situ run -c NAME=VALUE` (and the file's second line says to give clingo the same -c).
"""

from __future__ import annotations

import sys


def register(sub) -> None:
    p = sub.add_parser("facts", help="print the input facts of one frame (for python -m clingodl kb/main.lp FILE)")
    p.add_argument("recording")
    p.add_argument("--frame", type=int, required=True, help="frame number (0-based, as in the output)")
    p.add_argument("--out", help="write to this file instead of standard output")
    p.add_argument("-c", "--const", action="append", default=[], metavar="NAME=VALUE",
                   help="override a KB #const for the frames before N too, as situ run -c does (the carried "
                        "state depends on it); give clingo the same -c (repeatable)")
    p.set_defaults(func=run)
    from ..paths import FILE, declare

    declare(p, out=FILE)


def run(args) -> int:
    from ..config import Config
    from ..frame import FrameError
    from ..pipeline import Assessor
    from ..sources import read_records
    from ..sources.bags import BagError
    from .run import frame_problem, kb_problem, parse_consts, recording_problem

    try:
        config = Config(consts=parse_consts(args.const))
    except ValueError as err:     # not NAME=INTEGER, or no #const of the KB (with the close names)
        print(f"situ facts: {err}", file=sys.stderr)
        return 2
    problem = recording_problem("situ facts", args.recording, (args.out,))
    if problem:
        print(problem, file=sys.stderr)
        return 2
    problem = frame_problem("situ facts", args.recording, args.frame)
    if problem:                   # counted, not assessed: said before any work
        print(problem, file=sys.stderr)
        return 2
    messages = kb_problem(config)
    if messages:                  # clingo's own words, first and alone
        print("\n".join(messages), file=sys.stderr)
        return 2
    assessor = Assessor(config=config, source=args.recording)
    try:
        from ..progress import Progress

        with Progress(f"situ facts: up to frame {args.frame}", args.frame + 1) as progress:
            for record in read_records(args.recording):
                result = assessor.feed(record)
                progress.update(assessor.frames_seen)
                if result is not None and result.frame == args.frame:
                    break
            else:
                print(f"situ facts: {args.recording} has no frame {args.frame} "
                      f"(it has {assessor.frames_seen}, numbered from 0)", file=sys.stderr)
                return 1
    except FrameError as err:
        print(f"situ facts: bad input: {err}", file=sys.stderr)
        return 1
    except (OSError, BagError) as err:
        print(f"situ facts: {err}", file=sys.stderr)
        return 2
    header = f"% facts of frame {args.frame} of {args.recording} (situ facts)\n"
    if config.consts:             # the carried state was computed with these: clingo needs them too
        header += (f"% computed with {' '.join(config.clingo_args())}: solve with "
                   f"python -m clingodl kb/main.lp FILE {' '.join(config.clingo_args())}\n")
    text = header + "".join(f"{s}.\n" for s in assessor.facts)
    if args.out:
        try:
            with open(args.out, "w", encoding="utf-8") as f:
                f.write(text)
        except OSError as err:
            print(f"situ facts: cannot write {args.out}: {err.strerror}", file=sys.stderr)
            return 2
    else:
        sys.stdout.write(text)
    return 0
