"""JSON-lines scenarios (CONTRACT.md): an optional road line, then one frame per line."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Iterator

from ..frame import FrameError


def read_jsonl_records(path: str | Path) -> Iterator[dict]:
    """Yield the records of a JSON-lines file lazily; blank lines are skipped.

    A line that is not a JSON object raises FrameError naming the line."""
    source = str(path)
    frames = 0
    with open(path, encoding="utf-8") as stream:
        for number, line in enumerate(stream, start=1):
            if not line.strip():
                continue
            try:
                record = json.loads(line)
            except json.JSONDecodeError as err:
                raise FrameError(f"{source}:{number}", frames, "", f"not valid JSON ({err.msg})") from None
            if not isinstance(record, dict):
                raise FrameError(f"{source}:{number}", frames, "", "a line must hold a JSON object")
            if "road" not in record:
                frames += 1
            yield record
