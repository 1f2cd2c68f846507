"""The live view: the scene and the assessment over the Foxglove WebSocket protocol, while the drive runs.

    from situ.sinks.foxglove_live import FoxgloveLiveSink
    sink = FoxgloveLiveSink(port=8765)            # ws://127.0.0.1:8765; Foxglove: Open connection ->
    for record in records:                        #   Foxglove WebSocket -> ws://127.0.0.1:8765
        sink.write(record, assessor.feed(record))
    sink.close()

The channels and the scene are the MCAP replay's (situ.sinks.foxglove_scene): ``/scene``
(foxglove.SceneUpdate), ``/assessment`` (JSON, situ.Assessment: plot ``/assessment.awareness.l1``
...), ``/tf``; the server is foxglove-sdk's (``foxglove.start_server``, its own Context).

The assessment never waits for the view. ``write`` only drops the frame into a latest-only mailbox
(situ.mailbox.LatestSlot); a thread of the sink builds the scene and logs it, always the newest
frame (frames it could not get to are skipped and counted). Logging never blocks on a client:
foxglove-sdk keeps a bounded queue per client and drops the oldest data message when it is full
(``message_backlog_size``, 1024 by default; the sink uses ``BACKLOG`` messages, a few frames, so a
client that falls behind catches up with the newest frame instead of replaying stale ones). Its
control queue has the same size and a client that lets it fill is disconnected; the view sends
control messages only when a client connects.

Stopping never waits on a client either. foxglove-sdk's ``stop()`` closes every connection
gracefully and blocks (in native code, where Ctrl-C cannot reach it) until each client took its
close frame: a viewer that never reads would hold the process forever. The sink stops the server
from a thread of its own and waits for it at most ``stop_timeout`` seconds (``STOP_TIMEOUT``), a
wait Ctrl-C ends; a server that did not stop by then is left to the process's exit, which ends it.
"""

from __future__ import annotations

import sys
import threading
import time
from typing import Any

from situ.mailbox import LatestSlot

from .foxglove_scene import FoxgloveScene

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8765
BACKLOG = 32   # messages per client (a frame is 3: /scene, /assessment, /tf)
STOP_TIMEOUT = 5.0   # seconds close() waits for the server to stop (for its clients to take the close)


class LiveViewError(RuntimeError):
    """The live view's server cannot start (the port is taken, a bad host)."""


class _Listener:
    """foxglove.websocket.ServerListener: counts the subscriptions."""

    def __init__(self) -> None:
        self._cond = threading.Condition()
        self.subscriptions = 0

    def on_subscribe(self, client, channel) -> None:
        with self._cond:
            self.subscriptions += 1
            self._cond.notify_all()

    def on_unsubscribe(self, client, channel) -> None:
        with self._cond:
            self.subscriptions = max(self.subscriptions - 1, 0)

    def wait(self, timeout: float | None) -> bool:
        with self._cond:
            return self._cond.wait_for(lambda: self.subscriptions > 0, timeout)


class FoxgloveLiveSink:
    """A sink (``write(record, assessment)``, ``close()``) serving the drive live over WebSocket.

    ``port=0`` picks a free port (``self.port``, ``self.url``). ``linger`` seconds: keep serving
    after close() was called, so clients get the last frames. ``pace``: with True, write() waits
    until the frame's t has passed in wall time since the first frame (a recording watched at
    its own speed). ``stop_timeout``: close() waits at most that long for the server to stop."""

    def __init__(self, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT, *, name: str = "situ",
                 backlog: int = BACKLOG, linger: float = 0.0, pace: bool = False,
                 stop_timeout: float = STOP_TIMEOUT, log=None):
        import foxglove

        self._log = log or (lambda text: print(text, file=sys.stderr, flush=True))
        self._context = foxglove.Context()
        self._view = FoxgloveScene(self._context)
        self._listener = _Listener()
        self.server = foxglove.start_server(
            name=name, host=host, port=port, context=self._context, server_listener=self._listener,
            message_backlog_size=backlog,
        )
        self.host = host
        self.port = self.server.port
        self.url = f"ws://{host}:{self.port}"
        self.linger = linger
        self.pace = pace
        self.stop_timeout = stop_timeout
        self._t0: tuple[float, float] | None = None
        self._slot = LatestSlot()
        self._road: dict | None = None
        self._road_lock = threading.Lock()
        self._stopping = False
        self._closed = False
        self.frames = 0       # frames logged
        self.errors = 0
        self._thread = threading.Thread(target=self._run, name="situ-live-view", daemon=True)
        self._thread.start()

    # -- the assessing side ---------------------------------------------------------------------

    def write(self, record: dict, assessment: Any = None) -> None:
        if self._closed:
            raise ValueError("write() after close()")
        if "road" in record:
            with self._road_lock:
                self._road = record
            self._slot.wake()
            return
        if assessment is None:
            return
        if self.pace:
            self._wait_for(record)
        self._slot.put((record, assessment))

    def _wait_for(self, record: dict) -> None:
        t = record.get("t")
        if not isinstance(t, (int, float)):
            return
        now = time.monotonic()
        if self._t0 is None or t < self._t0[1]:   # the first frame, or time went back (a new drive)
            self._t0 = (now, float(t))
            return
        delay = self._t0[0] + (float(t) - self._t0[1]) - now
        if delay > 0:
            time.sleep(delay)

    @property
    def skipped(self) -> int:
        """Frames the view skipped because a newer one was waiting."""
        return self._slot.dropped

    def wait_for_subscriber(self, timeout: float | None = None) -> bool:
        """Wait until a client has subscribed to a channel (True) or the timeout passed."""
        return self._listener.wait(timeout)

    def close(self, interrupted: bool | None = None) -> None:
        """Log the newest frame still waiting, keep serving ``linger`` seconds, stop the server.

        Closed because of Ctrl-C (``interrupted``; by default: a KeyboardInterrupt is on its way
        through the caller, as in a ``finally`` or ``__exit__``), it neither waits for the view
        nor lingers; Ctrl-C during the linger ends it. The server's stop is waited for at most
        ``stop_timeout`` seconds, and Ctrl-C ends that wait too (see the module's doc)."""
        if self._closed:
            return
        if interrupted is None:
            interrupted = isinstance(sys.exc_info()[1], KeyboardInterrupt)
        self._closed = True
        self._stopping = True
        self._slot.wake()
        try:
            self._thread.join(timeout=1.0 if interrupted else 30.0)
            if self.linger > 0 and not interrupted:
                self._log(f"situ: live view: lingering {self.linger:g} s for the viewers on {self.url} "
                          "(Ctrl-C to stop)")
                time.sleep(self.linger)
        except KeyboardInterrupt:   # Ctrl-C ends the linger (or the wait for the view), not the shutdown
            pass
        self._stop_server()
        self._log(f"situ: live view: {self.frames} frames shown"
                  + (f", {self.skipped} skipped (a newer frame was waiting)" if self.skipped else "")
                  + (f", {self.errors} could not be shown" if self.errors else ""))

    def _stop_server(self) -> None:
        """server.stop(), waited for at most stop_timeout seconds; Ctrl-C ends the wait."""
        stopper = threading.Thread(target=self.server.stop, name="situ-live-stop", daemon=True)
        stopper.start()
        try:
            stopper.join(self.stop_timeout)   # a lock wait: a signal (Ctrl-C) interrupts it
        except KeyboardInterrupt:
            pass
        if stopper.is_alive():
            self._log(f"situ: live view: the server did not stop within {self.stop_timeout:g} s "
                      "(a viewer does not read); leaving it to the exit")

    def __enter__(self) -> "FoxgloveLiveSink":
        return self

    def __exit__(self, kind, value, tb) -> None:
        self.close(interrupted=kind is not None and issubclass(kind, KeyboardInterrupt))

    # -- the view's thread ------------------------------------------------------------------------

    def _take_road(self) -> None:
        with self._road_lock:
            road, self._road = self._road, None
        if road is not None:
            self._view.set_road(road)

    def _run(self) -> None:
        while True:
            self._take_road()
            ok, item = self._slot.take(timeout=0.1)
            if ok:
                self._take_road()   # a road that came with this frame goes first
                try:
                    if self._view.log(*item):
                        self.frames += 1
                except Exception as err:  # noqa: BLE001 - the view must not stop the assessment
                    self.errors += 1
                    if self.errors == 1:
                        self._log(f"situ: live view: cannot show a frame: {err!r}")
            elif self._stopping:
                return


def add_arguments(parser, *, linger: bool = True, pace: bool = True) -> None:
    """--live, --host, --port (and --linger, --realtime) for a command."""
    parser.add_argument("--live", action="store_true",
                        help="serve the scene and the assessment live over the Foxglove WebSocket protocol "
                             "(Foxglove: Open connection -> Foxglove WebSocket -> ws://HOST:PORT)")
    parser.add_argument("--host", default=DEFAULT_HOST,
                        help=f"with --live: the address to listen on (default {DEFAULT_HOST}; 0.0.0.0: every "
                             "interface)")
    parser.add_argument("--port", type=int, default=DEFAULT_PORT,
                        help=f"with --live: the WebSocket port (default {DEFAULT_PORT}; 0: a free one)")
    if linger:
        parser.add_argument("--linger", type=float, default=0.0, metavar="S",
                            help="with --live: keep serving S seconds after the last frame")
    if pace:
        parser.add_argument("--realtime", action="store_true",
                            help="with --live: show the frames at the recording's own speed (t), not as fast "
                                 "as they are assessed")


def open_live(args, log=None) -> FoxgloveLiveSink:
    """The live sink a command's --live/--host/--port/--linger/--realtime ask for; prints its URL.
    Raises LiveViewError (with the reason) when the server cannot start (e.g. the port is taken)."""
    log = log or (lambda text: print(text, file=sys.stderr, flush=True))
    try:
        sink = FoxgloveLiveSink(args.host, args.port, linger=getattr(args, "linger", 0.0) or 0.0,
                                pace=bool(getattr(args, "realtime", False)), log=log)
    except Exception as err:  # noqa: BLE001 - foxglove's own error: an address in use, a bad host
        raise LiveViewError(f"cannot serve the live view on {args.host}:{args.port}: {err}") from err
    log(f"situ: live view on {sink.url} (Foxglove: Open connection -> Foxglove WebSocket -> {sink.url})")
    return sink
