"""Studies: assess many recordings in parallel and summarise every take-over in one table.

Each recording (a JSON-lines scenario or a bag; `situ.sources.read_records` dispatches on the file
kind) is one Dask task. A task assesses its drive frame by frame with the pipeline, writes the
assessments to ``DIR/drives/<name>.jsonl`` and returns the summary rows of its take-overs; the
client gathers the rows into ``DIR/summary.parquet`` and ``DIR/summary.csv``. A drive that fails
(unreadable file, bad frame) is a row with its error and does not stop the others.

A take-over episode starts at a frame whose input ``automation.takeover_request`` is true after a
frame where it was false (or at the first frame) and lasts until the next such frame or the end of
the drive. Per episode (times in seconds after the TOR):

- ``takeover_time``: TOR -> the first frame whose world events contain ``takeover_manual``;
- ``lane_change_time``: TOR -> the first frame with the ego car's lane change in the world view
  (the KB's ``ego_lane_change``, structured in the output, whatever the ego car's id);
- ``left_lane_fixation_time``: TOR -> the first frame at which the driver fixated (awareness
  ``fixated``) a vehicle whose world relation lane is ``left``;
- ``relevant_fixation_times``: per task-relevant vehicle at the TOR (the KB's ``relevant/2``, the
  output's ``awareness.relevant``; tuned with ``-c relevance_ahead_cm=...``) the time to its first
  fixation (JSON object, null for never), with their count, mean and max;
- per score level of the KB (every number in ``awareness``: l1, l2, l3 and any a rule adds) the
  minimum and mean, and the divergences (distinct kind/element pairs, counts per kind: a column
  ``div_<kind>`` for every kind that occurs in the study)
  over the window from the TOR frame to the lane-change frame (both included; to the end of the
  episode when there is no lane change);
- ``lane_change_in_projection``: the executed change's from/to lanes were among the world
  ``lane_changes`` of a frame between the TOR and the change (``..._location_in_projection``: with
  the same location too; ``lane_change_in_driver_projection``: in the driver's view).

A drive without a TOR gives one row whose window is the whole drive.

A parameter sweep (``sweep={"fixation_threshold": [50, 60, 70], "retention_ms": [4000, 8000]}``)
assesses every drive under every combination of the KB #const values (one task per drive and
setting): the rows get a ``setting`` column (``fixation_threshold=50,retention_ms=4000``) and one
``c_<name>`` column per swept constant, and the per-frame files go to
``DIR/drives/<setting>/<name>.jsonl``.

A study directory is always consistent. A run first writes ``DIR/batch.json`` with
``"complete": false`` (and the inputs and settings it assesses) and removes the old summary; each
drive, once finished, leaves ``<name>.result.json`` beside its ``<name>.jsonl`` (its summary rows,
written last and atomically); only when every drive is finished are ``summary.*`` and
``batch.json`` (``"complete": true``) written. A run that was killed leaves a directory that says
it is incomplete (`situ report` refuses it, see ``study_problem``); ``resume=True`` (`situ batch
--resume`) assesses only the drives without a finished result and writes the summary of all.
"""

from __future__ import annotations

import contextlib
import dataclasses
import itertools
import json
import os
import re
import sys
import time
import uuid
from collections import Counter
from pathlib import Path
from typing import Any, Iterable

from situ import terms

RECORDING_SUFFIXES = (".jsonl", ".ndjson", ".bag", ".mcap", ".db3")
# The fixed columns; the score levels (<level>_min, <level>_mean) and the divergence kinds
# (div_<kind>) come from what the KB derives (see summary_columns).
BASE_COLUMNS = [
    "drive", "path", "status", "error", "frames", "duration",
    "tor_index", "tor_frame", "tor_t",
    "takeover_t", "takeover_time",
    "lane_change_t", "lane_change_time", "lane_change_from", "lane_change_to", "lane_change_location",
    "lane_change_in_projection", "lane_change_location_in_projection", "lane_change_in_driver_projection",
    "left_lane_fixation_time",
    "relevant_vehicles", "relevant_fixated", "relevant_fixation_mean", "relevant_fixation_max",
    "relevant_fixation_times",
    "window_start_t", "window_end_t", "window_frames",
    "divergences", "divergence_frames", "divergence_kinds",
]
_INT_COLUMNS = [
    "frames", "tor_index", "tor_frame", "lane_change_from", "lane_change_to", "relevant_vehicles",
    "relevant_fixated", "window_frames", "divergences", "divergence_frames",
]
_BOOL_COLUMNS = [
    "lane_change_in_projection", "lane_change_location_in_projection", "lane_change_in_driver_projection",
]
_STR_COLUMNS = [
    "drive", "path", "status", "error", "lane_change_location", "relevant_fixation_times", "divergence_kinds",
]


# --------------------------------------------------------------------------- inputs


def discover_inputs(inputs: Iterable[str | os.PathLike]) -> list[Path]:
    """The recordings named on the command line; a directory stands for the recordings in it
    (a ROS 2 bag directory, one with metadata.yaml, is one recording)."""
    found: list[Path] = []
    for item in inputs:
        p = Path(item)
        if p.is_dir() and not (p / "metadata.yaml").exists():
            inner = sorted(
                q for q in p.iterdir()
                if (q.is_file() and q.name.endswith(RECORDING_SUFFIXES))
                or (q.is_dir() and (q / "metadata.yaml").exists())
            )
            found.extend(inner)
        else:
            found.append(p)  # a missing file: input_problem says so (run_batch refuses it)
    return found


def input_problem(inputs: Iterable[str | os.PathLike]) -> str | None:
    """Why the inputs cannot be assessed, said before any cluster starts: an input that does not
    exist, or a file of assessments (docs/FORMATS.md: each command wants one kind of file); None
    when they can (a recording that turns out broken is its drive's error row)."""
    from situ.sources import ASSESSMENTS, assessments_not_recording, file_kind

    for item in inputs:
        if not Path(item).exists():
            return f"{item}: no such file or directory"
    for p in discover_inputs(inputs):
        if file_kind(p) == ASSESSMENTS:
            return assessments_not_recording("situ", p).removeprefix("situ: ")
    return None


def drive_name(path: Path) -> str:
    name = path.name
    for suffix in RECORDING_SUFFIXES:
        if name.endswith(suffix):
            return name[: -len(suffix)] or name
    return path.stem or name


def drive_names(paths: list[Path]) -> list[str]:
    """One unique, file-system-safe name per recording (the file name without its suffix)."""
    names: list[str] = []
    seen: Counter[str] = Counter()
    for p in paths:
        base = re.sub(r"[^A-Za-z0-9._-]+", "_", drive_name(p)) or "drive"
        seen[base] += 1
        names.append(base if seen[base] == 1 else f"{base}-{seen[base]}")
    return names


from situ.sources import EmptyRecording, content_problem, read_records  # noqa: E402  (dispatches on the file kind)

# --------------------------------------------------------------------------- per-frame digest


def _location_str(loc: Any, to: Any = None) -> str | None:
    """A lane-change location as the event spells it: gap(R,F), behind(R), ahead(F), empty(L), ids
    that are no plain word as JSON strings (docs/FORMATS.md)."""
    if loc is None:
        return None
    if isinstance(loc, str):
        return loc.replace(" ", "")
    kind = loc.get("kind")
    if kind == "gap":
        return terms.write(terms.Term("gap", (loc.get("rear"), loc.get("front"))))
    if kind == "behind":
        return terms.write(terms.Term("behind", (loc.get("rear"),)))
    if kind == "ahead":
        return terms.write(terms.Term("ahead", (loc.get("front"),)))
    if kind == "empty":
        lane = loc.get("lane", to)
        return "empty" if lane is None else f"empty({lane})"
    return str(kind)


def scores(awareness: dict) -> dict[str, float | None]:
    """The score levels of an assessment's awareness (`levels` names them: l1, l2, l3, and any
    level a rule of the KB adds; a level is None where it does not apply). Files without
    `levels`: the numeric entries."""
    levels = awareness.get("levels")
    if levels is None:
        levels = [k for k, v in awareness.items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
    return {k: awareness.get(k) for k in levels}


def digest(record: dict, assessment: dict) -> dict:
    """The few facts of one frame the summary needs (keeps a long drive small in memory)."""
    world = assessment.get("world") or {}
    driver = assessment.get("driver") or {}
    aw = assessment.get("awareness") or {}
    def changes(view: dict) -> list[tuple[int, int, str | None]]:
        return [(c.get("from"), c.get("to"), _location_str(c.get("location"), c.get("to")))
                for c in view.get("lane_changes") or []]

    change = world.get("ego_lane_change")
    return {
        "frame": assessment.get("frame"),
        "t": float(assessment.get("t", record.get("t", 0.0))),
        "tor": bool((record.get("automation") or {}).get("takeover_request")),
        "events": list(world.get("events") or []),
        "ego_lc": None if not change else (change.get("from"), change.get("to"),
                                           _location_str(change.get("location"), change.get("to"))),
        "lane": {r.get("id"): r.get("lane") for r in world.get("relations") or []},
        "relevant": list(aw.get("relevant") or []),
        "world_lc": changes(world),
        "driver_lc": changes(driver),
        "fixated": list(aw.get("fixated") or []),
        "scores": scores(aw),
        "divs": [(d.get("kind"), d.get("element")) for d in aw.get("divergences") or []],
    }


# --------------------------------------------------------------------------- summary


def _r(x: float | None, nd: int = 6) -> float | None:
    return None if x is None else round(float(x), nd)


def _stats(values: list[Any]) -> tuple[float | None, float | None]:
    vals = [float(v) for v in values if v is not None]
    if not vals:
        return None, None
    return _r(min(vals)), _r(sum(vals) / len(vals))


def _empty_row() -> dict:
    return {c: None for c in BASE_COLUMNS}


def summarise(digests: list[dict]) -> list[dict]:
    """The summary rows of one drive (one per take-over episode, or one for a drive without a TOR)."""
    n = len(digests)
    base = _empty_row()
    base["status"] = "ok"
    base["frames"] = n
    if n:
        base["duration"] = _r(digests[-1]["t"] - digests[0]["t"])
    starts = [i for i, d in enumerate(digests) if d["tor"] and (i == 0 or not digests[i - 1]["tor"])]
    if not starts:
        row = dict(base)
        _window_stats(row, digests)
        return [row]
    rows = []
    for k, i in enumerate(starts):
        end = starts[k + 1] if k + 1 < len(starts) else n
        episode = digests[i:end]
        t0 = digests[i]["t"]
        row = dict(base)
        row.update(tor_index=k, tor_frame=digests[i]["frame"], tor_t=_r(t0))

        take = next((d for d in episode if "takeover_manual" in d["events"]), None)
        if take is not None:
            row.update(takeover_t=_r(take["t"]), takeover_time=_r(take["t"] - t0))

        lc_at, lc = next(((j, d["ego_lc"]) for j, d in enumerate(episode) if d["ego_lc"]), (None, None))
        window = episode[: lc_at + 1] if lc_at is not None else episode
        if lc is not None:
            d = episode[lc_at]
            row.update(
                lane_change_t=_r(d["t"]), lane_change_time=_r(d["t"] - t0),
                lane_change_from=lc[0], lane_change_to=lc[1], lane_change_location=lc[2],
            )
            before = episode[:lc_at] or digests[max(i - 1, 0): i]
            row["lane_change_in_projection"] = any(
                (f, to) == lc[:2] for d in before for f, to, _ in d["world_lc"]
            )
            row["lane_change_location_in_projection"] = (
                None if lc[2] is None else any(c == lc for d in before for c in d["world_lc"])
            )
            row["lane_change_in_driver_projection"] = any(
                (f, to) == lc[:2] for d in before for f, to, _ in d["driver_lc"]
            )

        left = next(
            (d for d in episode if any(d["lane"].get(v) == "left" for v in d["fixated"])), None
        )
        if left is not None:
            row["left_lane_fixation_time"] = _r(left["t"] - t0)

        relevant = sorted(digests[i]["relevant"])
        times: dict[str, float | None] = {v: None for v in relevant}
        for d in episode:
            for v in d["fixated"]:
                if v in times and times[v] is None:
                    times[v] = _r(d["t"] - t0)
        seen = [x for x in times.values() if x is not None]
        row.update(
            relevant_vehicles=len(relevant),
            relevant_fixated=len(seen),
            relevant_fixation_mean=_r(sum(seen) / len(seen)) if seen else None,
            relevant_fixation_max=_r(max(seen)) if seen else None,
            relevant_fixation_times=json.dumps(times, sort_keys=True),
        )
        _window_stats(row, window)
        rows.append(row)
    return rows


def _window_stats(row: dict, window: list[dict]) -> None:
    if not window:
        return
    row.update(window_start_t=_r(window[0]["t"]), window_end_t=_r(window[-1]["t"]), window_frames=len(window))
    levels = sorted({level for d in window for level in d["scores"]})
    for level in levels:
        row[f"{level}_min"], row[f"{level}_mean"] = _stats([d["scores"].get(level) for d in window])
    distinct = sorted({(k, e) for d in window for k, e in d["divs"]}, key=lambda p: (str(p[0]), str(p[1])))
    kinds = Counter(k for k, _ in distinct)
    row["divergences"] = len(distinct)
    row["divergence_frames"] = sum(len(d["divs"]) for d in window)
    row["divergence_kinds"] = json.dumps(dict(sorted(kinds.items())), sort_keys=True)
    for k, n in kinds.items():
        row[f"div_{k}"] = n


def error_row(name: str, path: str, error: str, frames: int = 0) -> dict:
    row = _empty_row()
    row.update(drive=name, path=path, status="error", error=error, frames=frames)
    return row


def summary_columns(rows: list[dict]) -> tuple[list[str], list[str], list[str]]:
    """(all columns, the score columns, the divergence-kind columns) of these rows: the fixed
    columns, then <level>_min/<level>_mean for every score level and div_<kind> for every
    divergence kind the KB derived in the study (sorted)."""
    seen = {c for row in rows for c in row}
    levels = sorted({c[:-4] for c in seen if c.endswith("_min") and f"{c[:-4]}_mean" in seen})
    score_columns = [f"{level}_{stat}" for level in levels for stat in ("min", "mean")]
    kind_columns = sorted(c for c in seen if c.startswith("div_"))
    base = BASE_COLUMNS
    sweep = sweep_columns(rows)
    if sweep:  # a sweep: the setting and its constants right after the drive
        base = BASE_COLUMNS[:1] + sweep + BASE_COLUMNS[1:]
    return base + score_columns + kind_columns, score_columns, kind_columns


def sweep_columns(rows: list[dict]) -> list[str]:
    """``setting`` and the ``c_<name>`` columns of a sweep's rows in the sweep's order ([] for a
    batch without a sweep)."""
    names: dict[str, None] = {}
    for row in rows:
        for c in row:
            if c.startswith("c_"):
                names.setdefault(c)
    if not names and not any("setting" in row for row in rows):
        return []
    return ["setting", *names]


def summary_frame(rows: list[dict]):
    """The rows as a pandas DataFrame with typed columns (kinds that a drive did not show count 0)."""
    import pandas as pd

    columns, _, kind_columns = summary_columns(rows)
    sweep = sweep_columns(rows)
    const_columns = [c for c in sweep if c.startswith("c_")]
    str_columns = _STR_COLUMNS + [c for c in sweep if c == "setting"]
    filled = [{**{k: (0 if row.get("status") == "ok" else None) for k in kind_columns}, **row} for row in rows]
    df = pd.DataFrame(filled, columns=columns)
    for c in _INT_COLUMNS + kind_columns + const_columns:
        df[c] = df[c].astype("Int64")
    for c in _BOOL_COLUMNS:
        df[c] = df[c].astype("boolean")
    for c in str_columns:
        df[c] = df[c].astype("string")
    for c in columns:
        if c not in _INT_COLUMNS + kind_columns + const_columns + _BOOL_COLUMNS + str_columns:
            df[c] = df[c].astype("float64")
    return df


def write_summary(rows: list[dict], out_dir: str | os.PathLike):
    """Write DIR/summary.parquet and DIR/summary.csv; return the DataFrame."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    df = summary_frame(rows)
    df.to_parquet(out / "summary.parquet", index=False)
    df.to_csv(out / "summary.csv", index=False)
    return df


# --------------------------------------------------------------------------- parameter sweeps


def parse_value_lists(items: Iterable[str], option: str, usage: str) -> dict[str, list[int]]:
    """``NAME=V1,V2,...`` items of a command-line option -> {NAME: [V1, V2, ...]} in the order given;
    a malformed item or a name given twice is a ValueError naming the option (shared by
    --sweep and situ sagat fit's --grid)."""
    out: dict[str, list[int]] = {}
    for item in items:
        name, sep, values = item.partition("=")
        name = name.strip()
        try:
            vals = [int(v) for v in values.split(",") if v.strip()]
        except ValueError:
            vals = []
        if not sep or not name or not vals:
            raise ValueError(f"{option} {item}: expected {usage}")
        if name in out:
            raise ValueError(f"{option} {name} given twice")
        out[name] = vals
    return out


def parse_sweep(items: Iterable[str]) -> dict[str, list[int]]:
    """``["fixation_threshold=50,60,70", "retention_ms=4000,8000"]`` -> {name: [values]} (in the
    order given; a name given twice is an error). The names must be #consts of the KB
    (situ.kb.UnknownConstant, a ValueError, names the close ones)."""
    sweep = parse_value_lists(items, "--sweep", "NAME=V1,V2,... (integers)")
    for name, vals in sweep.items():
        if len(set(vals)) != len(vals):
            raise ValueError(f"--sweep {name}={','.join(map(str, vals))}: a value is repeated")
    from situ.kb import UnknownConstant, check_consts

    try:
        check_consts({name: vals[0] for name, vals in sweep.items()})
    except UnknownConstant as err:      # named as given: --sweep NAME=..., not -c
        raise UnknownConstant(str(err).replace("-c ", "--sweep ", 1)) from None
    return sweep


def sweep_settings(sweep: dict[str, list[int]] | None) -> list[dict[str, int]]:
    """Every combination of the swept values (the last name varies fastest); [{}] without a sweep."""
    if not sweep:
        return [{}]
    names = list(sweep)
    return [dict(zip(names, combo)) for combo in itertools.product(*(sweep[n] for n in names))]


def setting_name(setting: dict[str, int]) -> str:
    """``fixation_threshold=50,retention_ms=4000``: the setting's column value and directory name."""
    return ",".join(f"{k}={v}" for k, v in setting.items())


def _with_setting(config: Any, setting: dict[str, int] | None):
    if not setting:
        return config
    from situ.config import Config

    config = config if config is not None else Config()
    return dataclasses.replace(config, consts={**config.consts, **setting})


def _mark_setting(row: dict, setting: dict[str, int] | None) -> dict:
    if setting:
        row["setting"] = setting_name(setting)
        for k, v in setting.items():
            row[f"c_{k}"] = v
    return row


# --------------------------------------------------------------------------- one drive (a Dask task)


def _assessor(config: Any, source: str):
    """An assessor for one drive: in a recycled child process where this worker may have children
    (clingo never frees a symbol, so a long-lived worker would grow with every drive), else here."""
    import multiprocessing

    from situ.config import Config
    from situ.isolated import IsolatedAssessor
    from situ.pipeline import Assessor

    config = config if config is not None else Config()
    if multiprocessing.current_process().daemon:
        return contextlib.nullcontext(Assessor(config=config, source=source))
    return IsolatedAssessor(config=config, source=source, recycle_every=1000)


def assess_drive(
    path: str,
    name: str,
    out_dir: str,
    config: Any = None,
    setting: dict[str, int] | None = None,
) -> dict:
    """Assess one recording; write DIR/drives/<name>.jsonl (DIR/drives/<setting>/<name>.jsonl for a
    sweep's setting, whose constants override the config's); return its summary rows.

    Never raises for a bad drive: the error becomes the drive's row. The per-frame file is written
    under a name of its own per attempt (.<name>.jsonl.<pid>-<id>.tmp) and renamed when the drive
    is complete, so DIR/drives/*.jsonl holds only complete drives, whole from one attempt, even
    when Dask runs the task again after a worker died (or twice at once); a failed drive leaves
    <name>.jsonl.partial for inspection."""
    started = time.perf_counter()
    started_wall = time.time()
    drives = _drives_dir(out_dir, setting)
    drives.mkdir(parents=True, exist_ok=True)
    final = drives / f"{name}.jsonl"
    partial = drives / f"{name}.jsonl.partial"
    attempt = drives / f".{name}.jsonl.{os.getpid()}-{uuid.uuid4().hex[:8]}.tmp"
    result_file = drives / f"{name}{RESULT_SUFFIX}"
    result_file.unlink(missing_ok=True)   # first: the drive is not finished until it is written again
    final.unlink(missing_ok=True)
    partial.unlink(missing_ok=True)
    config = _with_setting(config, setting)
    digests: list[dict] = []
    try:
        try:
            with _assessor(config, str(path)) as assessor, attempt.open("w", encoding="utf-8") as out:
                # streamed: offline, the output stages of frames ahead are assessed on every core
                for record, a, text in assessor.stream(read_records(path)):
                    if a is None:
                        continue
                    d = a.to_dict()
                    out.write(text + "\n")
                    digests.append(digest(record, d))
            if not digests:       # nothing to summarise: the drive failed, it is no take-over
                raise EmptyRecording(content_problem(path) or f"{path}: an empty recording: no frames")
            rows = summarise(digests)
            os.replace(attempt, final)
        except Exception as err:  # noqa: BLE001 - a failed drive is a row, not a failed study
            rows = [error_row(name, str(path), _error_text(err), frames=len(digests))]
            with contextlib.suppress(OSError):
                os.replace(attempt, partial)
    finally:
        with contextlib.suppress(OSError):
            attempt.unlink(missing_ok=True)
    _remove_stale_attempts(drives, name, started_wall)
    for row in rows:
        row["drive"], row["path"] = name, str(path)
        _mark_setting(row, setting)
    result = {
        "drive": name,
        "setting": setting_name(setting) if setting else None,
        "rows": rows,
        "frames": len(digests),
        "elapsed": time.perf_counter() - started,
        "pid": os.getpid(),
    }
    # the drive is finished (for --resume) once this is written, after its per-frame file
    _write_atomically(result_file, json.dumps(result, default=_plain) + "\n")
    return result


RESULT_SUFFIX = ".result.json"   # a finished drive's summary rows, beside its <name>.jsonl


def _drives_dir(out_dir: str | os.PathLike, setting: dict[str, int] | None) -> Path:
    drives = Path(out_dir) / "drives"
    return drives / setting_name(setting) if setting else drives


def _plain(value: Any) -> Any:
    """json.dumps' fallback for the numpy and pandas scalars a row may hold."""
    if hasattr(value, "item"):
        return value.item()
    return None if value is None or value != value else str(value)


def _write_atomically(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}-{uuid.uuid4().hex[:8]}.tmp")
    with tmp.open("w", encoding="utf-8") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _finished_result(out_dir: Path, name: str, setting: dict[str, int] | None) -> dict | None:
    """The result a finished drive left (see assess_drive), or None: none, unreadable, or an ok
    drive whose per-frame file is missing."""
    drives = _drives_dir(out_dir, setting)
    try:
        result = json.loads((drives / f"{name}{RESULT_SUFFIX}").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(result, dict) or not isinstance(result.get("rows"), list) or not result["rows"]:
        return None
    if result["rows"][0].get("status") == "ok" and not (drives / f"{name}.jsonl").is_file():
        return None
    return result


def _remove_stale_attempts(drives: Path, name: str, before: float) -> None:
    """Remove what earlier attempts at this drive left (a worker killed mid-drive); an attempt
    still writing (a file touched since this one started) is left alone."""
    for p in drives.glob(f".{name}.jsonl.*.tmp"):
        with contextlib.suppress(OSError):
            if p.stat().st_mtime < before:
                p.unlink()


def _error_text(err: BaseException) -> str:
    text = str(err).strip() or repr(err)
    return f"{type(err).__name__}: {text}".splitlines()[0][:500]


def _warm_up(path: str | None = None, config: Any = None) -> int:
    """Import the pipeline in a worker and assess a few frames, so timing excludes start-up."""
    if path:
        with _assessor(config, "warm-up") as assessor, contextlib.suppress(Exception):
            for k, record in enumerate(read_records(path)):
                assessor.feed(record)
                if k >= 3:
                    break
    return os.getpid()


# --------------------------------------------------------------------------- the study (client side)


class SchedulerUnreachable(ValueError):
    """--scheduler ADDRESS: no Dask scheduler answers there."""


@contextlib.contextmanager
def dask_client(workers: int | None = None, scheduler: str | None = None):
    """A dask.distributed Client: to ADDRESS, or on a LocalCluster of `workers` single-threaded
    worker processes (default: one per core)."""
    import logging

    from distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler)
        except (OSError, ValueError) as err:   # a timeout (an OSError), an address that is none
            raise SchedulerUnreachable(f"cannot reach the scheduler at {scheduler} ({err})") from None
        with client:
            yield client
        return
    n = workers or os.cpu_count() or 1
    import dask

    # Non-daemonic workers may start the isolated assessor's child process (see _assessor).
    with dask.config.set({"distributed.worker.daemon": False}), LocalCluster(
        n_workers=n,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.WARNING,
    ) as cluster, Client(cluster) as client:
        yield client


def _progress(iterable, total: int, enabled: bool):
    from tqdm import tqdm

    return tqdm(iterable, total=total, disable=not enabled, unit="drive", file=sys.stderr, desc="batch")


def run_on_client(
    client,
    paths: list[Path],
    names: list[str],
    out_dir: Path,
    *,
    config: Any = None,
    progress: bool = True,
    settings: list[dict[str, int]] | None = None,
    resume: bool = False,
) -> list[dict]:
    """Submit one task per drive (per drive and setting for a sweep) to `client`; return the
    results in input order (setting by setting). With ``resume``, a drive that has a finished
    result in `out_dir` (see _finished_result) is not assessed again: its result is taken, with
    ``"resumed": True``."""
    from distributed import as_completed

    token = uuid.uuid4().hex[:8]
    settings = settings or [{}]
    jobs = [(setting, str(p), name) for setting in settings for p, name in zip(paths, names)]
    futures = {}
    results: dict[int, dict] = {}
    for k, (setting, path, name) in enumerate(jobs):
        done = _finished_result(out_dir, name, setting or None) if resume else None
        if done is not None:
            results[k] = {**done, "resumed": True}
            continue
        label = f"{setting_name(setting)}/{name}" if setting else name
        fut = client.submit(assess_drive, path, name, str(out_dir), config, setting or None,
                            key=f"assess-{label}-{token}", pure=False)
        futures[fut] = k
    for fut in _progress(as_completed(futures), len(futures), progress):
        k = futures[fut]
        setting, path, name = jobs[k]
        try:
            results[k] = fut.result()
        except Exception as err:  # noqa: BLE001 - e.g. a worker died too often (KilledWorker)
            results[k] = {"drive": name, "setting": setting_name(setting) if setting else None,
                          "rows": [_mark_setting(error_row(name, path, _error_text(err)), setting)],
                          "frames": 0, "elapsed": None, "pid": None}
        fut.release()
    return [results[k] for k in range(len(jobs))]


def run_batch(
    inputs: Iterable[str | os.PathLike],
    out_dir: str | os.PathLike,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    config: Any = None,
    progress: bool = True,
    sweep: dict[str, list[int]] | None = None,
    resume: bool = False,
):
    """Assess every recording (under every setting of `sweep`, see parse_sweep), write
    DIR/drives/*.jsonl (DIR/drives/<setting>/*.jsonl), DIR/summary.{parquet,csv} and
    DIR/batch.json (run metadata and timings); return the summary DataFrame. The directory says
    it is incomplete until the end (see the module's doc); ``resume``: go on with an incomplete
    (or complete) run of the same inputs and settings in DIR, assessing only the drives without
    a finished result."""
    inputs = list(inputs)
    problem = input_problem(inputs)
    if problem:                   # before a cluster starts or anything is written
        raise ValueError(problem)
    paths = [p.absolute() for p in discover_inputs(inputs)]
    if not paths:
        raise ValueError("no recordings found in the inputs")
    names = drive_names(paths)
    out = Path(out_dir).absolute()
    study = _study(paths, config, sweep)
    if resume:
        problem = resume_problem(out, study)
        if problem:
            raise ValueError(problem)
    started = time.perf_counter()
    with dask_client(workers, scheduler) as client:
        out.mkdir(parents=True, exist_ok=True)   # once the scheduler answers
        _mark_incomplete(out, study, keep_results=resume)
        n_workers = len(client.scheduler_info(n_workers=-1).get("workers", {}))
        results = run_on_client(
            client, paths, names, out, config=config, progress=progress,
            settings=sweep_settings(sweep), resume=resume,
        )
    wall = time.perf_counter() - started
    df = write_summary([row for r in results for row in r["rows"]], out)
    meta = {
        "complete": True,
        "study": study,
        "inputs": [str(p) for p in paths],
        "scheduler": scheduler or "local",
        "workers": n_workers,
        "wall_seconds": round(wall, 3),
        # the -c overrides every drive ran with (a sweep's setting adds its own): situ sagat reads
        # them to reuse these assessments when its constants are the same
        "consts": dict(getattr(config, "consts", None) or {}),
        **({"sweep": sweep, "settings": [setting_name(s) for s in sweep_settings(sweep)]} if sweep else {}),
        "drives": [
            {"drive": r["drive"], **({"setting": r.get("setting")} if sweep else {}), "frames": r["frames"],
             "seconds": None if r["elapsed"] is None else round(r["elapsed"], 3),
             "status": r["rows"][0]["status"], **({"resumed": True} if r.get("resumed") else {})}
            for r in results
        ],
    }
    _write_atomically(out / "batch.json", json.dumps(meta, indent=2, default=_plain) + "\n")
    return df


def _study(paths: list[Path], config: Any, sweep: dict[str, list[int]] | None) -> dict:
    """What a run assesses: the inputs and the settings (a resumed run must have the same)."""
    from situ.config import Config

    return {"inputs": [str(p) for p in paths], "config": dataclasses.asdict(config or Config()),
            "sweep": {k: list(v) for k, v in (sweep or {}).items()}}


def _mark_incomplete(out: Path, study: dict, keep_results: bool = False) -> None:
    """Before any drive is touched: DIR says its run is incomplete, and no old summary is left to
    list drives that are being assessed again; nor (unless resuming) an old drive's result that
    a later --resume would take as this run's."""
    _write_atomically(out / "batch.json", json.dumps(
        {"complete": False, "study": study,
         "note": "this `situ batch` run has not finished (killed, or still running); "
                 "`situ batch ... --resume` finishes it"}, indent=2) + "\n")
    for name in ("summary.parquet", "summary.csv"):
        (out / name).unlink(missing_ok=True)
    if not keep_results:
        for p in (out / "drives").rglob(f"*{RESULT_SUFFIX}"):
            p.unlink(missing_ok=True)


def _read_meta(out: Path) -> dict | None:
    try:
        meta = json.loads((out / "batch.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return meta if isinstance(meta, dict) else None


def resume_problem(out: Path, study: dict) -> str | None:
    """Why `situ batch --resume` cannot go on in DIR with these inputs and settings, or None."""
    meta = _read_meta(Path(out))
    if meta is None or not isinstance(meta.get("study"), dict):
        return (f"--resume: {out} holds no `situ batch` run to resume (no batch.json of this version); "
                "run without --resume")
    old = meta["study"]
    for key, what in (("inputs", "recordings"), ("config", "settings (-c, --max-vehicles)"), ("sweep", "sweep")):
        if json.dumps(old.get(key), sort_keys=True) != json.dumps(study[key], sort_keys=True, default=_plain):
            return (f"--resume: {out} was started with other {what}; resume it with the same inputs and "
                    "options, or run without --resume")
    return None


def resumed_drives(out: str | os.PathLike) -> int:
    """How many drives of DIR's last run were taken from before (--resume), not assessed again."""
    meta = _read_meta(Path(out)) or {}
    return sum(1 for d in meta.get("drives", []) if isinstance(d, dict) and d.get("resumed"))


def study_problem(out: str | os.PathLike) -> str | None:
    """Why the study directory DIR cannot be reported on as it is (its run has not finished, or
    its summary lists a drive whose file is missing), or None."""
    out = Path(out)
    meta = _read_meta(out)
    if meta is not None and meta.get("complete") is False:
        return (f"{out}: the `situ batch` run that writes it has not finished (killed, or still running): "
                f"its drives and summary are incomplete; finish it with `situ batch INPUTS --out {out} "
                "--resume` (the same inputs and options)")
    return None


# --------------------------------------------------------------------------- scaling benchmark


def bench_scaling(
    inputs: Iterable[str | os.PathLike],
    *,
    workers: tuple[int, ...] = (1, 2),
    repeat: int = 1,
    config: Any = None,
    out=sys.stdout,
) -> dict:
    """Time the same batch on local clusters of 1 and 2 (or `workers`) workers, in one run.

    Cluster start-up and each worker's first import of the pipeline are outside the timing (a
    warm-up assesses a few frames on every worker); the timed part is the whole per-drive work:
    reading, assessing, writing the per-frame file and summarising. With repeat > 1 the worker
    counts alternate (1, 2, 1, 2, ...) and the best time of each counts, which damps the effect
    of other load on the machine. Prints one line per run and the speed-up; returns
    {"runs": [best run per worker count], "speedup": float}."""
    import tempfile

    inputs = list(inputs)
    problem = input_problem(inputs)
    if problem:
        raise ValueError(problem)
    paths = [p.absolute() for p in discover_inputs(inputs)]
    if not paths:
        raise ValueError("no recordings found in the inputs")
    names = drive_names(paths)
    best: dict[int, dict] = {}
    for _ in range(max(repeat, 1)):
        for n in workers:
            with tempfile.TemporaryDirectory(prefix=f"situ-bench-{n}w-") as tmp, dask_client(n) as client:
                client.run(_warm_up, str(paths[0]), config)
                t = time.perf_counter()
                results = run_on_client(client, paths, names, Path(tmp), config=config,
                                        progress=False)
                wall = time.perf_counter() - t
            frames = sum(r["frames"] for r in results)
            failed = sum(r["rows"][0]["status"] != "ok" for r in results)
            run = {"workers": n, "seconds": wall, "drives": len(paths), "frames": frames, "failed": failed,
                   "frames_per_second": frames / wall if wall else None}
            print(f"workers={n}: {len(paths)} drives, {frames} frames in {wall:.2f} s "
                  f"= {frames / wall:.1f} frames/s ({len(paths) / wall:.2f} drives/s)"
                  + (f", {failed} failed" if failed else ""), file=out, flush=True)
            if n not in best or wall < best[n]["seconds"]:
                best[n] = run
    runs = [best[n] for n in workers]
    speedup = runs[0]["seconds"] / runs[-1]["seconds"] if len(runs) > 1 else 1.0
    if len(runs) > 1:
        print(f"speed-up {runs[-1]['workers']} vs {runs[0]['workers']} workers: {speedup:.2f}x"
              + (f" (best of {repeat})" if repeat > 1 else ""), file=out, flush=True)
    return {"runs": runs, "speedup": speedup}
