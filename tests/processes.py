"""The processes a test started, read from /proc (Linux): for the tests that Ctrl-C a command and
check that nothing of it keeps running."""

from __future__ import annotations

import time
from pathlib import Path


def running(match) -> list[tuple[int, str]]:
    """(pid, command line) of the running processes (not zombies) whose /proc stat fields (state,
    ppid, pgrp, session, ...) and command line satisfy ``match(fields, cmdline)``."""
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            stat = (proc / "stat").read_text()
            fields = stat[stat.rindex(")") + 2:].split()
            if fields[0] == "Z":
                continue
            cmdline = (proc / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            if match(fields, cmdline):
                found.append((int(proc.name), cmdline))
        except (OSError, ValueError):
            continue
    return found


def alive_in_session(sid: int) -> list[str]:
    """The command lines of the processes of session `sid` that still run."""
    return [cmd for _, cmd in running(lambda fields, _: int(fields[3]) == sid)]


def wait_gone(sid: int, timeout: float) -> list[str]:
    """Wait up to `timeout` s for session `sid` to have no process left; what is left."""
    deadline = time.monotonic() + timeout
    while (left := alive_in_session(sid)) and time.monotonic() < deadline:
        time.sleep(0.1)
    return left


def kill_session(proc) -> None:
    """SIGKILL whatever is left of the session `proc` leads (started with start_new_session=True)
    and reap `proc`: the clean-up of a test that signalled it."""
    import os
    import signal

    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait(10)
