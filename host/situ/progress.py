"""A progress line on standard error for the long commands (`situ run`, `situ facts`, `situ explain`).

Only on a terminal: one line rewritten in place (`situ run: 120 of 300 frames (40%)`), at most once
per `every` seconds, erased at the end so the command's own last line stands alone. Redirected to a
file or a pipe, standard error gets nothing from it (logs and tests see only the commands' lines).
"""

from __future__ import annotations

import sys
import time


class Progress:
    def __init__(self, label: str, total: int | None, stream=None, every: float = 1.0, clock=time.monotonic):
        self.label = label
        self.total = total
        self.stream = stream if stream is not None else sys.stderr
        self.every = every
        self.clock = clock
        self.enabled = bool(getattr(self.stream, "isatty", lambda: False)())
        self.last = clock()
        self.shown = False

    def update(self, done: int) -> None:
        if not self.enabled:
            return
        now = self.clock()
        if now - self.last < self.every:
            return
        self.last = now
        text = f"{self.label}: {done} of {self.total} frames" if self.total else f"{self.label}: {done} frames"
        if self.total:
            text += f" ({100 * done // self.total}%)"
        self.stream.write("\r" + text + "\033[K")
        self.stream.flush()
        self.shown = True

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        if self.shown:
            self.stream.write("\r\033[K")
            self.stream.flush()
            self.shown = False
