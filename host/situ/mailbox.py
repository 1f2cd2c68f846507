"""A latest-only mailbox between a fast producer and a slower consumer (the ROS node's scenes, the
live view's frames): the consumer always gets the newest item, the producer never waits."""

from __future__ import annotations

import threading
from typing import Any


class LatestSlot:
    """A mailbox holding only the newest item: put() replaces what is there (counted as dropped),
    take() waits for an item. Never grows, so a slow consumer sees fresh data."""

    def __init__(self) -> None:
        self._cond = threading.Condition()
        self._item: Any = None
        self._full = False
        self.dropped = 0
        self.received = 0

    def put(self, item: Any) -> None:
        with self._cond:
            if self._full:
                self.dropped += 1
            self._item, self._full = item, True
            self.received += 1
            self._cond.notify()

    def take(self, timeout: float | None = None) -> tuple[bool, Any]:
        """(True, item) or (False, None) after ``timeout`` seconds without one."""
        with self._cond:
            if not self._full and not self._cond.wait_for(lambda: self._full, timeout):
                return False, None
            item, self._item, self._full = self._item, None, False
            return True, item

    def wake(self) -> None:
        with self._cond:
            self._cond.notify_all()
