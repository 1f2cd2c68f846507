"""JSON-lines scenarios (docs/FORMATS.md): an optional road line, then one frame per line."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Iterator

from ..frame import FrameError


class JsonlRecords:
    """The records of a JSON-lines file, read lazily; blank lines are skipped.

    A line that is not a JSON object raises FrameError naming the line (``FILE:LINE``) and the frame
    number it would have had; the iteration goes on after it with the next line, so a caller that
    skips bad frames loses nothing valid after a bad line (a generator could not do that: once it
    raises, it is finished). The file is opened by the first next() (a missing file raises
    FileNotFoundError there) and closed at its end, or by close()."""

    def __init__(self, path: str | Path):
        self.path = path
        self.source = str(path)
        self._stream = None
        self._done = False
        self._number = 0      # the line last read (1-based)
        self._frames = 0      # the frame records (and unreadable lines) before the next line

    def __iter__(self) -> JsonlRecords:
        return self

    def __next__(self) -> dict:
        if self._done:
            raise StopIteration
        if self._stream is None:
            self._stream = open(self.path, "rb")   # decoded line by line: one bad byte spoils one line
        for raw in self._stream:
            self._number += 1
            if not raw.strip():
                continue
            try:
                text = raw.decode("utf-8")
                record = json.loads(text.removeprefix("\ufeff") if self._number == 1 else text)   # a BOM
            except UnicodeDecodeError as err:
                problem = f"not UTF-8 text (byte {err.object[err.start]:#04x} at column {err.start + 1})"
            except json.JSONDecodeError as err:
                problem = f"not valid JSON ({err.msg})"
            else:
                if isinstance(record, dict):
                    if "road" not in record and "gaze_sample" not in record:   # a frame
                        self._frames += 1
                    return record
                problem = "a line must hold a JSON object"
            index = self._frames
            self._frames += 1      # an unreadable line stands for a frame (its number is not reused)
            raise FrameError(f"{self.source}:{self._number}", index, "", problem)
        self.close()
        raise StopIteration

    @property
    def line(self) -> int:
        """The number (1-based) of the line read last."""
        return self._number

    def close(self) -> None:
        self._done = True
        if self._stream is not None:
            self._stream.close()

    def __enter__(self) -> JsonlRecords:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self) -> None:
        stream = getattr(self, "_stream", None)
        if stream is not None:
            stream.close()


def read_jsonl_records(path: str | Path) -> Iterator[dict]:
    """The records of a JSON-lines file (see JsonlRecords): a bad line raises FrameError and the
    iteration can go on after it."""
    return JsonlRecords(path)
