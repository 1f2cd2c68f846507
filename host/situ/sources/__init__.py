"""Sources of records (docs/FORMATS.md dicts): JSON-lines files, ROS bags, the SUMO simulator, and
JSON-lines recordings in map coordinates (projected onto the ego car's route: sources/maps.py).

Also what a file holds, for the commands that tell a user they gave one command another's file:
input recordings (a road line and frames: `situ run`, `situ facts`, `situ batch`) and assessments
(`situ run` / `situ simulate` output: `situ report`)."""

from __future__ import annotations

from pathlib import Path
from typing import Iterable, Iterator

from ..frame import FrameError, UnreadableRecord, is_assessment_record, is_frame_record, is_road_record
from .jsonl import JsonlRecords, read_jsonl_records

#: What a file holds (see file_kind).
RECORDING, ASSESSMENTS = "recording", "assessments"


def read_records(path: str | Path, gaze: str | Path | None = None, *, gaze_format: str = "auto",
                 gaze_settings=None, tracker_pose=None, gaze_offset: float = 0.0) -> Iterator[dict]:
    """The records of a recording, whatever its kind (chosen by its name). The gaze sample lines of
    a JSON-lines recording, and those of a gaze file (`gaze`: situ's gaze sample lines or a tracker's
    export, situ.trackers), merged by time, become GazeFrames (situ.gaze)."""
    records = _read_records(path)
    if gaze is None and not isinstance(records, JsonlRecords) and not _is_bag(Path(path)):
        return records
    from ..gaze import GazeStream
    samples = None
    if gaze is not None:
        from ..trackers import read_gaze_file
        samples = read_gaze_file(gaze, gaze_format, tracker_pose=tracker_pose, offset=gaze_offset)
    return GazeStream(records, samples, settings=gaze_settings)


def read_raw_records(path: str | Path) -> Iterator[dict]:
    """The records of a recording as stored: its gaze sample lines are records of their own
    (``{"gaze_sample": ...}``), not merged into frames (what `situ ros-play` and `ros-bag` pass on)."""
    return _read_records(path)


def _read_records(path: str | Path) -> Iterator[dict]:
    p = Path(path)
    name = p.name.lower()
    if p.is_file() and not name.endswith((".bag", ".mcap", ".db3")):
        from .maps import map_of, read_map_records
        if map_of(p) is not None:      # a road line naming a map: positions in map coordinates
            return read_map_records(p)
    if name.endswith((".jsonl", ".json", ".ndjson")) or name == "-":
        return read_jsonl_records(p)
    if name.endswith((".bag", ".mcap", ".db3")) or (p.is_dir() and (p / "metadata.yaml").exists()):
        from .bags import read_bag_records  # needs the rosbags library
        return read_bag_records(p)
    return read_jsonl_records(p)


def record_kind(record) -> str | None:
    """``"road"``, ``"frame"`` (an input frame), ``"gaze_sample"`` (an eye tracker's sample: situ.gaze),
    ``"assessment"`` (an output line) or None."""
    if is_road_record(record):
        return "road"
    if isinstance(record, dict) and "gaze_sample" in record:
        return "gaze_sample"
    if is_frame_record(record):
        return "frame"
    if is_assessment_record(record):
        return "assessment"
    return None


def file_kind(path: str | Path, lines: int = 5) -> str | None:
    """RECORDING when the first readable JSON lines of a JSON-lines file are a road line or input
    frames, ASSESSMENTS when they are assessments, None when it cannot tell (not a JSON-lines file,
    unreadable, empty, or something else). Reads at most `lines` lines; never raises."""
    p = Path(path)
    if not p.is_file() or p.name.lower().endswith((".bag", ".mcap", ".db3")):
        return None
    records = read_jsonl_records(p)
    try:
        for _ in range(lines):
            try:
                kind = record_kind(next(records))
            except FrameError:   # an unreadable line: look at the next one
                continue
            if kind in ("road", "frame", "gaze_sample"):
                return RECORDING
            if kind == "assessment":
                return ASSESSMENTS
            return None
    except (StopIteration, OSError):
        return None
    finally:
        records.close()
    return None


class EmptyRecording(ValueError):
    """A recording with no frame to assess (an empty file, or a road line only)."""


def _is_bag(path: Path) -> bool:
    return path.name.lower().endswith((".bag", ".mcap", ".db3")) or (path.is_dir() and (path / "metadata.yaml").exists())


def _raw_records(path: Path) -> Iterator[dict]:
    """The records as stored, not projected onto a map (what content_problem looks at)."""
    if _is_bag(path):
        from .bags import read_bag_records
        return read_bag_records(path)
    return read_jsonl_records(path)


def content_problem(path: str | Path) -> str | None:
    """Why the recording at `path` has no frame to assess, found by reading (not assessing) it up
    to its first frame: "an empty recording" (no frames: nothing, or a road line only), or "not a
    JSON-lines recording" (no line of it is a JSON object); else None. A frame need not be valid
    here: the assessment names the frame and the field of a bad one. A file that cannot be read
    at all (a broken bag) is left to the command that reads it (None)."""
    p = Path(path)
    road = False
    unreadable = None
    records = iter(_raw_records(p))
    try:
        while True:
            try:
                record = next(records)
            except StopIteration:
                break
            except FrameError as err:      # a line that is not a JSON object: look on
                unreadable = unreadable or err
                continue
            if is_road_record(record):
                road = True
                continue
            return None                    # a frame (valid or not)
    except Exception:                      # noqa: BLE001 - unreadable: the reader says why later
        return None
    finally:
        close = getattr(records, "close", None)
        if close is not None:
            close()
    if unreadable is not None and not road:
        return (f"{path} is not a JSON-lines recording (docs/FORMATS.md): no line holds a JSON object "
                f"({unreadable.source}: {unreadable.problem})")
    if road:
        return f"{path}: an empty recording: a road line and no frames"
    return f"{path}: an empty recording: no frames"


def frame_count(path: str | Path) -> int:
    """The frames of a recording (lines that stand for a frame, readable or not), counted without
    assessing them."""
    count = 0
    records = iter(_raw_records(Path(path)))
    while True:
        try:
            record = next(records)
        except StopIteration:
            return count
        except FrameError as err:
            if err.frame is not None:
                count += 1
            continue
        if not is_road_record(record):
            count += 1


def assessments_not_recording(command: str, path: str | Path) -> str:
    """What a command that reads input frames says when given a file of assessments."""
    return (f"{command}: {path} holds assessments (the output of situ run / situ simulate --out), not input "
            f"frames; `situ report {path}` reads it; record inputs with `situ simulate --record`")


def recording_not_assessments(command: str, path: str | Path) -> str:
    """What a command that reads assessments says when given an input recording."""
    return (f"{command}: {path} is an input recording (a road line and frames, for `situ run`), not "
            f"assessments; assess it first: `situ run {path} --out assessed.jsonl`, then "
            f"`{command} assessed.jsonl --input {path}`")


def unreadable_as_records(records: Iterable[dict]) -> Iterator[dict]:
    """The records, with an UnreadableRecord in the place of each line the source could not read
    (a FrameError raised by next(), after which the source goes on, as read_jsonl_records does).
    Fed to an Assessor, it raises that FrameError under the frame number the line would have had, so
    skipping bad frames numbers the frames after it as the input does."""
    iterator = iter(records)
    while True:
        try:
            record = next(iterator)
        except StopIteration:
            return
        except FrameError as err:
            if err.frame is None:      # not a frame's line (the road's): nothing to stand in for
                raise
            yield UnreadableRecord(err)
            continue
        yield record
