"""JSON-lines scenarios (docs/FORMATS.md): an optional road line, then one frame per line."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any, Iterator

from ..frame import FrameError


#: How deeply a line's JSON may nest (objects and arrays). A frame is 4 levels deep (the frame,
#: ``vehicles``, a vehicle, its ``position``), an assessment 6; a deeper line is rejected before
#: anything else handles it: Python's recursion (a copy, pickling it to the assessor's child
#: process) fails at a few hundred levels, with a traceback instead of an error naming the line.
MAX_DEPTH = 64


class JSONLineError(ValueError):
    """A line that is no JSON value situ can read; ``problem`` says why, in the words of an error."""

    def __init__(self, problem: str):
        super().__init__(problem)
        self.problem = problem


def parse_json_line(text: str) -> Any:
    """The JSON value of one line. Raises JSONLineError for every line that does not give one:
    not JSON, and also JSON that Python's reader cannot take, which would otherwise escape as
    another exception (a traceback, and the frames before it lost): a value nested more deeply
    than the interpreter's recursion limit (RecursionError) and an integer of more digits than
    ``sys.get_int_max_str_digits()`` (ValueError, 4300 by default); and a value nested more than
    MAX_DEPTH levels, which Python's reader takes but what follows it does not. Every reader of JSON lines
    (recordings, assessments, a study's drives) goes through it."""
    try:
        value = json.loads(text)
    except json.JSONDecodeError as err:
        raise JSONLineError(f"not valid JSON ({err.msg})") from None
    except RecursionError:
        raise JSONLineError(f"not readable JSON (nested more than {MAX_DEPTH} levels deep; a frame is 4)") from None
    except ValueError as err:   # int("1" * 100_000): Exceeds the limit (4300 digits) ...
        if "digits" in str(err):
            limit = sys.get_int_max_str_digits() if hasattr(sys, "get_int_max_str_digits") else 4300
            raise JSONLineError(f"not readable JSON (a number of more than {limit} digits)") from None
        raise JSONLineError(f"not readable JSON ({err})") from None
    if _deeper_than(value, MAX_DEPTH):
        raise JSONLineError(f"not readable JSON (nested more than {MAX_DEPTH} levels deep; a frame is 4)")
    return value


def _deeper_than(value: Any, limit: int) -> bool:
    """Whether objects and arrays nest in ``value`` more than ``limit`` levels (no recursion)."""
    stack = [(value, 1)] if isinstance(value, (dict, list)) else []
    while stack:
        item, depth = stack.pop()
        if depth > limit:
            return True
        for child in (item.values() if isinstance(item, dict) else item):
            if isinstance(child, (dict, list)):
                stack.append((child, depth + 1))
    return False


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
                record = parse_json_line(text.removeprefix("\ufeff") if self._number == 1 else text)   # a BOM
            except UnicodeDecodeError as err:
                problem = f"not UTF-8 text (byte {err.object[err.start]:#04x} at column {err.start + 1})"
            except JSONLineError as err:
                problem = err.problem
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
