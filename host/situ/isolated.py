"""An Assessor in a child process that is replaced every N frames.

clingo interns every symbol it ever creates in a global table and never frees
it (about 80 bytes each). Every frame brings new symbols (positions, frame
numbers), so one process assessing a long drive grows without bound: about
0.1 MB per frame at 20 vehicles. IsolatedAssessor keeps clingo out of the
calling process: a child process assesses the frames, and every
`recycle_every` frames, or as soon as the child's resident memory passes
`max_rss_mb` (big scenes intern more symbols per frame: about 1.2 MB per frame
at 200 vehicles), its state (the carried fluents, the Kalman memory, the
perception's dwell times; plain data, see Assessor.snapshot) is handed to a
fresh child and the old one exits, taking its symbols with it.

A child that cannot start (the KB does not load: check_kb's KBError, with
clingo's messages) or that dies reports it to the parent as an exception, never
as a traceback of the child or a broken pipe.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import traceback
from pathlib import Path

from .config import Config
from .frame import FrameError


class KBError(RuntimeError):
    """The knowledge base does not load: clingo's messages (``FILE:LINE:COL-COL: error: ...``)."""

    def __init__(self, messages: list[str]):
        self.messages = list(messages)
        super().__init__("\n".join(self.messages))

    def __reduce__(self):
        return (KBError, (self.messages,))


class AssessorDied(RuntimeError):
    """The assessor's child process ended without answering (killed, out of memory, a crash)."""


def check_kb(path: str | os.PathLike | None = None, clingo_args: tuple[str, ...] = ()) -> None:
    """Parse and ground the KB (kb.main_file(), i.e. $SITU_KB or kb/, or `path`) once without facts,
    as the reasoner does; raise KBError with clingo's messages when that fails (a syntax error, a
    missing #include, unsafe variables). About 20 ms; the assessor's own loading prints clingo's
    messages through clingo's default logger and raises a bare RuntimeError("syntax error")."""
    import clingo
    from clingo import ast
    from clingodl import ClingoDLTheory

    from .kb import main_file

    messages: list[str] = []

    def log(_code, message: str) -> None:
        messages.append(_relative(message.rstrip()))

    file = Path(path) if path is not None else main_file()
    if not file.is_file():
        raise KBError([f"{_relative(str(file))}: the knowledge base's main file is missing"
                       + (" (SITU_KB is set)" if os.environ.get("SITU_KB") and path is None else "")])
    theory = ClingoDLTheory()
    ctl = clingo.Control(["--warn=none", *clingo_args], logger=log)
    theory.register(ctl)
    try:
        with ast.ProgramBuilder(ctl) as builder:
            ast.parse_files([str(file)], lambda stm: theory.rewrite_ast(stm, builder.add), logger=log)
        ctl.ground([("base", [])])
    except RuntimeError as err:
        errors = [m for m in messages if ": error: " in m] or messages or [str(err)]
        raise KBError(errors) from None


def _relative(message: str) -> str:
    """Paths under the working directory as relative paths (kb/tasks/x.lp:3:1-5: error: ...)."""
    cwd = os.getcwd().rstrip(os.sep) + os.sep
    return message.replace(cwd, "") if cwd != os.sep else message


def resident_mb(pid: int | str = "self") -> float:
    """The resident set size of a process (this one by default) now (Linux /proc), in MB."""
    with open(f"/proc/{pid}/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2 ** 20


def _serve(conn, config: Config, source: str, state) -> None:
    try:
        check_kb(clingo_args=tuple(config.clingo_args()))
        from .pipeline import Assessor

        assessor = Assessor(config=config, source=source)
        if state is not None:
            assessor.restore(state)
    except KBError as err:
        failed = ("kb_error", err.messages)
    except Exception:   # noqa: BLE001 - told to the parent, which raises it
        failed = ("error", traceback.format_exc())
    else:
        failed = None
    while True:
        try:
            kind, payload = conn.recv()
        except (EOFError, OSError, KeyboardInterrupt):   # the parent went away
            return
        if failed is not None:      # the assessor could not start: say so to every request
            if kind == "stop":
                return
            conn.send(failed)
            continue
        if kind == "feed":
            try:
                result = assessor.feed(payload)
                conn.send(("ok", (result, resident_mb())))
            except FrameError as err:
                conn.send(("frame_error", err))
            except Exception:  # reported in the parent with the child's traceback
                conn.send(("error", traceback.format_exc()))
        elif kind == "config":
            assessor.config = payload
            conn.send(("ok", None))
        elif kind == "snapshot":
            conn.send(("ok", assessor.snapshot()))
        else:
            conn.close()
            return


class IsolatedAssessor:
    """Like Assessor.feed, with the work done in a child process recycled every `recycle_every` frames
    or when its resident memory passes `max_rss_mb` (None: no limit)."""

    def __init__(self, config: Config | None = None, source: str = "<input>", recycle_every: int = 5000,
                 max_rss_mb: float | None = 1024.0):
        self.config = config or Config()
        self.source = source
        self.recycle_every = recycle_every
        self.max_rss_mb = max_rss_mb
        self.child_rss_mb = 0.0       # the child's resident memory after the last frame
        self.recycles = 0
        self._context = mp.get_context("spawn")
        self._since = 0
        self._start(None)

    def _start(self, state) -> None:
        self._conn, child = self._context.Pipe()
        self._process = self._context.Process(target=_serve, args=(child, self.config, self.source, state),
                                              daemon=True)
        self._process.start()
        child.close()

    def _call(self, kind, payload=None):
        try:
            self._conn.send((kind, payload))
            status, value = self._conn.recv()
        except (EOFError, OSError) as err:   # BrokenPipeError, ConnectionResetError: the child is gone
            self._process.join(timeout=5)
            code = self._process.exitcode
            raise AssessorDied(f"the assessor process ended unexpectedly (exit code {code})") from err
        if status == "frame_error":
            raise value
        if status == "kb_error":
            raise KBError(value)
        if status == "error":
            raise RuntimeError(f"the assessor process failed:\n{value}")
        return value

    def feed(self, record: dict):
        over_memory = self.max_rss_mb is not None and self.child_rss_mb > self.max_rss_mb
        if self._since >= self.recycle_every or (over_memory and self._since):
            self.recycle()
        result, self.child_rss_mb = self._call("feed", record)
        if result is not None:
            self._since += 1
        return result

    def recycle(self) -> None:
        """Hand the state to a fresh child process and let the old one go."""
        state = self._call("snapshot")
        self._stop()
        self._start(state)
        self._since = 0
        self.child_rss_mb = 0.0
        self.recycles += 1

    def _stop(self) -> None:
        try:
            self._conn.send(("stop", None))
        except (BrokenPipeError, OSError):
            pass
        self._process.join(timeout=5)
        if self._process.is_alive():
            self._process.kill()
        self._conn.close()

    def close(self) -> None:
        self._stop()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
