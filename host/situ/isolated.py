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

Ctrl-C is the parent's: a terminal sends SIGINT to the whole process group, so
the children ignore it (from their first instruction when started from the
main thread, see children_ignore_sigint) and print nothing; the parent, on its
KeyboardInterrupt, closes them (close() ends a child that is still working at
once). call_in_child runs one function in a fresh process the same way (the
benchmarks' vehicle counts).
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import signal
import threading
import traceback
from collections import deque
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


def ignore_sigint() -> None:
    """In a child process: leave Ctrl-C to the parent, which closes the child (no KeyboardInterrupt
    traceback from the child)."""
    with contextlib.suppress(ValueError):   # not the main thread: it keeps what it inherited
        signal.signal(signal.SIGINT, signal.SIG_IGN)


@contextlib.contextmanager
def children_ignore_sigint():
    """Processes started inside ignore SIGINT from their first instruction: a spawned child
    inherits an ignored signal, and Python then installs no KeyboardInterrupt handler, so a Ctrl-C
    while the child still imports prints no traceback either. Signal handlers belong to the main
    thread: elsewhere this does nothing (the child's target calls ignore_sigint() first thing). A
    Ctrl-C in the few milliseconds of the start itself is lost."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    try:
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    except ValueError:      # not the main interpreter
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous if previous is not None else signal.SIG_DFL)


def _end_process(process, wait: float) -> None:
    """Wait up to `wait` s for a child to exit, then terminate it (then kill it)."""
    process.join(timeout=wait)
    if process.is_alive():
        process.terminate()
        process.join(timeout=5)
    if process.is_alive():
        process.kill()
        process.join(timeout=5)


def _call(conn, fn, args) -> None:
    ignore_sigint()
    try:
        try:
            result = ("ok", fn(*args))
        except Exception as err:  # noqa: BLE001 - raised again in the parent
            result = ("raise", err)
        try:
            conn.send(result)
        except Exception:  # noqa: BLE001 - an exception that does not pickle: its traceback
            if result[0] != "raise":
                raise
            conn.send(("error", "".join(traceback.format_exception(result[1]))))
    except (EOFError, OSError):   # the parent went away
        pass


def call_in_child(fn, *args):
    """fn(*args) in a fresh spawned process (its clingo symbols die with it): its result, or its
    exception raised here (a RuntimeError with the child's traceback if the exception does not
    pickle). The child ignores Ctrl-C; an interrupt (any exception) here ends it at once.
    `fn` and the arguments must pickle (a module-level function)."""
    context = mp.get_context("spawn")
    conn, child = context.Pipe(duplex=False)
    process = context.Process(target=_call, args=(child, fn, args), daemon=True)
    with children_ignore_sigint():
        process.start()
    child.close()
    answered = False
    try:
        try:
            status, value = conn.recv()
        except EOFError:
            process.join(timeout=5)
            raise AssessorDied(f"the child process ended without an answer (exit code {process.exitcode})") \
                from None
        answered = True
    finally:
        conn.close()
        _end_process(process, 5.0 if answered else 0.0)
    if status == "raise":
        raise value
    if status == "error":
        raise RuntimeError(f"the child process failed:\n{value}")
    return value


def _serve(conn, config: Config, source: str, state) -> None:
    ignore_sigint()
    from . import ahead
    ahead.FORK_HERE = True          # its own daemonic child: the assessor may fork output workers
    try:
        _serve_requests(conn, config, source, state)
    except (EOFError, OSError):     # the parent went away (closed its end, exited): nothing to say
        pass


def _serve_requests(conn, config: Config, source: str, state) -> None:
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
        if kind == "next" and failed is None:   # records of IsolatedAssessor.stream, until another message
            kind, payload = _stream(conn, assessor, payload)
            if kind is None:
                return
        if kind == "end":           # the end of a stream (answered): no answer of its own
            continue
        if failed is not None:      # the assessor could not start: say so to every request
            if kind == "stop":
                return
            conn.send(failed)
            continue
        if kind == "feed":
            record, index = payload
            try:
                result = assessor.feed(record, index=index)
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


def _stream(conn, assessor, first):
    """Assess the records of "next" messages pipelined (Assessor.stream), one answer per record in
    order; return the first other message, (None, None) when the parent went away. A thread reads
    the records as they come, so the parent's sending records never waits on this process's
    sending answers (both directions of the pipe full: a deadlock with big frames)."""
    import queue

    after: list = []
    inbox: queue.Queue = queue.Queue()

    def reader():
        while True:
            try:
                message = conn.recv()
            except (EOFError, OSError):
                inbox.put((None, None))
                return
            inbox.put(message)
            if message[0] != "next":
                return

    threading.Thread(target=reader, name="situ-records", daemon=True).start()

    def records():
        payload = first
        while True:
            yield payload
            kind, payload = inbox.get()
            if kind != "next":
                after.append((kind, payload))
                return

    source = records()
    while not after:
        try:
            for _, result, text in assessor.stream(source):
                conn.send(("ok", (result, text, resident_mb())))
        except FrameError as err:     # answered; the next records go on in a new stream
            conn.send(("frame_error", err))
        except Exception:  # noqa: BLE001 - reported in the parent with the child's traceback
            conn.send(("error", traceback.format_exc()))
            for _ in source:          # the records in flight: the parent stops at the error
                pass
    return after[0]


_NONE = object()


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
        self._in_flight: deque = deque()   # records sent by stream(), not answered yet
        self._ended = False                # "end" sent after the last of them
        self._waiting = _NONE              # the next record, read from the source, not sent yet
        self._unreadable: FrameError | None = None   # the source's error, due after those in flight
        self._unanswered = 0               # requests sent (or being sent) to the child, not answered yet
        self.WINDOW = self._window()
        self._start(None)

    def _start(self, state) -> None:
        self._conn, child = self._context.Pipe()
        self._process = self._context.Process(target=_serve, args=(child, self.config, self.source, state),
                                              daemon=True)
        with children_ignore_sigint():   # Ctrl-C is the parent's (see the module's docstring)
            self._process.start()
        child.close()
        self._unanswered = 0

    #: the requests the child answers ("end" and "stop" it does not)
    _ANSWERED = frozenset({"feed", "next", "config", "snapshot"})

    def _call(self, kind, payload=None):
        self._send(kind, payload)
        return self._answer()

    def _send(self, kind, payload) -> None:
        if kind in self._ANSWERED:
            self._unanswered += 1    # counted first: a send cut short by Ctrl-C leaves the child busy
        try:
            self._conn.send((kind, payload))
        except (EOFError, OSError) as err:   # BrokenPipeError, ConnectionResetError: the child is gone
            self._died(err)

    def _died(self, err):
        self._process.join(timeout=5)
        code = self._process.exitcode
        raise AssessorDied(f"the assessor process ended unexpectedly (exit code {code})") from err

    def _answer(self):
        try:
            status, value = self._conn.recv()
        except (EOFError, OSError) as err:
            self._died(err)
        self._unanswered -= 1
        if status == "frame_error":
            raise value
        if status == "kb_error":
            raise KBError(value)
        if status == "error":
            raise RuntimeError(f"the assessor process failed:\n{value}")
        return value

    def feed(self, record: dict, index: int | None = None):
        """Assessor.feed in the child (`index`: the frame's number, see Assessor.feed)."""
        if self._due():
            self.recycle()
        result, self.child_rss_mb = self._call("feed", (record, index))
        if result is not None:
            self._since += 1
        return result

    #: records sent ahead to the child by stream(): it reads frame t+1 while it drains frame t
    WINDOW = 2

    def _window(self) -> int:
        """Records sent ahead: 2, or, when the child assesses frames ahead in worker processes
        (an offline stream, ahead.py), more than it holds in flight, so that it never waits for a
        record while this process waits for its answer."""
        from .ahead import cores
        from .pipeline import ahead_window

        if self.config.budget_ms is not None:
            return 2
        n = self.config.workers if self.config.workers is not None else cores()
        return 2 if n <= 1 else ahead_window(n) + 3

    def _due(self) -> bool:
        """Whether the child is due to be replaced (frames or memory)."""
        over_memory = self.max_rss_mb is not None and self.child_rss_mb > self.max_rss_mb
        return self._since + len(self._in_flight) >= self.recycle_every or (over_memory and self._since > 0)

    def stream(self, records):
        """Like Assessor.stream, in the child: (record, assessment, JSON) per record, pipelined
        (WINDOW records ahead), the child replaced as feed() replaces it, before the record
        after the ones in flight. A FrameError comes after the assessments before it; a new
        stream() goes on with the records in flight."""
        records = iter(records)
        while True:
            while self._unreadable is None and len(self._in_flight) < self.WINDOW:
                if self._waiting is _NONE:
                    try:
                        self._waiting = next(records)
                    except StopIteration:
                        break
                    except FrameError as err:    # the source's: after the records in flight
                        self._unreadable = err
                        break
                if self._due():
                    if self._in_flight:          # their answers first
                        break
                    self.recycle()
                self._send("next", self._waiting)
                self._in_flight.append(self._waiting)
                self._ended = False
                self._waiting = _NONE
            if not self._in_flight:
                if self._unreadable is not None:
                    err, self._unreadable = self._unreadable, None
                    raise err
                return
            if len(self._in_flight) < self.WINDOW:
                self._end_stream()       # no record follows for now: the child answers the last one
            record = self._in_flight.popleft()
            result, text, self.child_rss_mb = self._answer()   # a FrameError raises here, in order
            if result is not None:
                self._since += 1
            yield record, result, text

    def _end_stream(self) -> None:
        """Tell the child that no record follows: it holds the last record's answer back until it
        has the next record (the next frame grounds while this one drains), or this."""
        if self._in_flight and not self._ended:
            self._send("end", None)
            self._ended = True

    def recycle(self) -> None:
        """Hand the state to a fresh child process and let the old one go."""
        self._end_stream()
        while self._in_flight:          # the answers still due (stream())
            self._in_flight.popleft()
            self._answer()
        state = self._call("snapshot")
        self._stop()
        self._start(state)
        self._since = 0
        self.child_rss_mb = 0.0
        self.recycles += 1

    def _stop(self) -> None:
        """End the child: an idle one is told to stop and exits; one still working on a request
        (the parent was interrupted, or left a stream) is ended at once, its answers unread."""
        busy = self._unanswered > 0
        if not busy:
            try:
                self._conn.send(("stop", None))
            except (BrokenPipeError, OSError):
                pass
        self._conn.close()
        _end_process(self._process, 0.0 if busy else 5.0)
        self._unanswered = 0
        self._in_flight.clear()

    def close(self) -> None:
        """End the child process (at once if it is still working: nothing of it is needed)."""
        if not self._conn.closed:
            self._stop()

    @property
    def alive(self) -> bool:
        """Whether the child process runs (False after close(), or when it died)."""
        return not self._conn.closed and self._process.is_alive()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
