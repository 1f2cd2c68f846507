"""SAGAT freeze probes: validate and calibrate the driver model against people.

The queries are KB rules (kb/tasks/sagat.lp) answered in both views at every frame: the world
view's answer is the truth, the driver view's situ's prediction of the driver's answer (the
assessment's top-level ``sagat`` list). This module is the study side (docs/SAGAT.md):

- ``plan``: assess recordings, freeze them at the take-over request, the take-over and the lane
  change of each drive (or at given times) and write the query sheet
  ``drive,t,query,level,question,truth,predicted`` (question text from the templates of
  kb/messages/sagat/<language>.ini, never from code);
- ``score``: compare participants' answers ``participant,drive,t,query,answer`` with truth and
  prediction: per participant and level the SAGAT score, situ's agreement, Cohen's kappa, error
  precision and recall, the "driver knows everything" baseline, and the correlation of situ's
  L1-L3 at the freeze with the participant's score;
- ``fit``: the KB constants that best predict the answers, by a grid search on Dask.

Each drive is one Dask task (``freeze_drive``, the per-drive task pattern of situ.batch): it
assesses the recording with ``Config(consts=...)`` and returns the SAGAT answers and the scores
at its freeze frames. Nothing here knows a query's name: queries, levels and answers are the KB's.
"""

from __future__ import annotations

import csv
import math
import os
import string
import sys
import time
import uuid
from collections import Counter, defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

from . import terms
from .kb import kb_constants, kb_dir
from .messages import read_templates

SHEET_COLUMNS = ["drive", "t", "query", "level", "question", "truth", "predicted"]
ANSWER_COLUMNS = ["participant", "drive", "t", "query", "answer"]
SUMMARY_COLUMNS = ["participant", "level", "n", "sagat_score", "agreement", "kappa",
                   "error_precision", "error_recall"]
# Beyond the contract's columns: the baseline "the driver knows everything" (predicted = truth)
# and situ's score of the level at the freezes against the participant's score there.
EXTRA_COLUMNS = ["baseline_agreement", "baseline_kappa", "kappa_by_query", "freezes", "situ_score_mean", "situ_score_r"]
# The columns of `situ sagat fit --out` after the participant, the grid's constants and n.
FIT_METRICS = ["agreement", "kappa", "sagat_score", "error_precision", "error_recall"]
FREEZE_COLUMNS = ["participant", "drive", "t", "level", "n", "sagat_score", "agreement", "situ_score"]
ALL = "all"
UNKNOWN = "unknown"      # a blank answer: the participant does not know
TIME_DIGITS = 3          # freeze times in the sheet, in seconds


class SagatError(ValueError):
    """A malformed sheet, answers file, grid or question template file."""


# --------------------------------------------------------------------------- queries and questions


def split_query(query: str) -> tuple[str, list[str]]:
    """A query's text as the assessment writes it (docs/FORMATS.md: ids bare when plain words, else
    JSON strings), e.g. "where(v3)" -> ("where", ["v3"]), 'where("v 3")' -> ("where", ["v 3"]),
    "at_most(-2,between(a,b))" -> ("at_most", ["-2", "between(a,b)"]): string arguments unquoted,
    the others as their text."""
    query = query.strip()
    term = terms.try_parse(query)
    if isinstance(term, terms.Term):
        return term.name, [a if isinstance(a, str) else terms.write(a) for a in term.args]
    if isinstance(term, str):
        return term, []
    open_at = query.find("(")
    if open_at < 0 or not query.endswith(")"):
        return query, []
    return query[:open_at], [query[open_at + 1:-1]]


def query_kind(query: str) -> str:
    """The query's name (its functor): the answers of one kind share their answer categories."""
    return split_query(query)[0]


def normal_answer(answer: Any) -> str:
    """An answer as compared: without spaces (at(-2, behind) = at(-2,behind)); blank = unknown."""
    if answer is None:
        return UNKNOWN
    text = "".join(str(answer).split())
    return text or UNKNOWN


def _number_text(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


def template_fields(consts: dict[str, int] | None = None) -> dict[str, str]:
    """The KB constants a question may name (with the run's overrides), and for NAME_cm / NAME_ms
    NAME_m / NAME_s in metres / seconds."""
    values = {**kb_constants(), **(consts or {})}
    fields: dict[str, str] = {}
    for name, value in values.items():
        fields[name] = str(value)
        if name.endswith("_cm"):
            fields[name[:-3] + "_m"] = _number_text(value / 100)
        elif name.endswith("_ms"):
            fields[name[:-3] + "_s"] = _number_text(value / 1000)
    return fields


class _Fields(string.Formatter):
    def get_value(self, key, args, kwargs):
        if isinstance(key, int):
            return args[key] if key < len(args) else "?"
        return kwargs.get(key, "?")


class Questions:
    """The question templates of one language: kb/messages/sagat/<language>.ini."""

    def __init__(self, language: str = "en", path: str | os.PathLike | None = None,
                 consts: dict[str, int] | None = None):
        self.path = Path(path) if path else kb_dir() / "messages" / "sagat" / f"{language}.ini"
        if not self.path.exists():
            found = sorted(p.stem for p in self.path.parent.glob("*.ini"))
            raise SagatError(f"no SAGAT questions for language {language!r} ({self.path}); "
                             f"available: {', '.join(found) or 'none'}")
        self.templates, self.words = read_templates(self.path, "questions", SagatError)
        self.fields = template_fields(consts)
        self._format = _Fields()

    def question(self, query: str) -> str:
        name, args = split_query(query)
        template = self.templates.get(name, self.templates.get("default", "{query}?"))
        words = [self.words.get(a, a) for a in args]
        try:
            return self._format.format(template, name, *words, query=query, **self.fields)
        except (ValueError, IndexError) as err:
            raise SagatError(f"{self.path}: the question of {name!r} does not format: {err}") from None


# --------------------------------------------------------------------------- one drive (a Dask task)


def _time_key(t: float) -> float:
    return round(float(t), TIME_DIGITS)


def _probe(d: dict) -> dict:
    """What a freeze keeps of an assessment: the SAGAT answers and the scores (l1, l2, l3, ...)."""
    aw = d.get("awareness") or {}
    levels = aw.get("levels") or []
    return {"frame": d.get("frame"), "t": d.get("t"), "sagat": list(d.get("sagat") or []),
            "scores": {k: aw.get(k) for k in levels}}


class _Freezer:
    """The freezes of one drive, fed its assessments (dicts) in order: the logic that
    freeze_drive (assessing a recording) and freeze_file (reading a batch's assessments) share."""

    def __init__(self, times: Iterable[float] | None, defaults: bool):
        self.wanted = sorted({float(t) for t in times or []})
        self.defaults = defaults
        self.nearest: dict[float, tuple[float, dict]] = {}
        self.freezes: list[dict] = []
        self.previous: dict | None = None
        self.frames = 0
        self.answered = False     # did any frame carry SAGAT answers?

    def feed(self, d: dict) -> bool:
        """Take one assessment; False when the rest of the drive is not needed."""
        self.frames += 1
        probe = _probe(d)
        self.answered = self.answered or bool(probe["sagat"])
        world = d.get("world") or {}
        if self.defaults:
            events = world.get("events") or []
            for event, reason in (("takeover_request_start", "tor"), ("takeover_manual", "takeover")):
                if event in events:
                    self.freezes.append({**probe, "reason": reason, "at": _time_key(probe["t"])})
            if world.get("ego_lane_change") and self.previous is not None:
                self.freezes.append({**self.previous, "reason": "lane_change", "at": _time_key(self.previous["t"])})
        for t in self.wanted:
            gap = abs(probe["t"] - t)
            if t not in self.nearest or gap < self.nearest[t][0]:
                self.nearest[t] = (gap, probe)
        self.previous = probe
        # every time asked for is behind: the rest of the drive is not needed
        return self.defaults or not self.wanted or probe["t"] < self.wanted[-1]

    def result(self, path, name: str, consts: dict | None, error: str | None, started: float, **extra) -> dict:
        freezes = list(self.freezes)
        for t in self.wanted:
            if t in self.nearest:
                gap, probe = self.nearest[t]
                freezes.append({**probe, "reason": "at", "at": _time_key(t), "off_by": round(gap, 6)})
        return {"drive": name, "path": str(path), "consts": dict(consts or {}), "frames": self.frames,
                "freezes": freezes, "error": error, "elapsed": time.perf_counter() - started,
                "answered": self.answered, **extra}


def _error_text(err: BaseException) -> str:
    return f"{type(err).__name__}: {str(err).strip() or repr(err)}".splitlines()[0][:500]


def freeze_drive(path: str, name: str, consts: dict[str, int] | None = None,
                 times: Iterable[float] | None = None, defaults: bool = True) -> dict:
    """Assess one recording and return its freezes (one Dask task; never raises for a bad drive).

    Default freezes (``defaults``), found from the assessment whatever the ego car's id: the frame
    of each world event ``takeover_request_start`` (reason ``tor``) and ``takeover_manual``
    (``takeover``), and for each lane change of the ego car (``world.ego_lane_change``) the frame
    before it (``lane_change``: the driver is about to change lanes, the ego car still on its
    lane). ``times``: the frame nearest each time (seconds; reason ``at``), keyed by the time as
    asked, so answers join on it exactly."""
    from .batch import _assessor
    from .config import Config
    from .sources import read_records

    started = time.perf_counter()
    freezer = _Freezer(times, defaults)
    error = None
    try:
        config = Config(consts=dict(consts or {}), language=None, sagat=True)
        with _assessor(config, str(path)) as assessor:
            for record in read_records(path):
                a = assessor.feed(record)
                if a is not None and not freezer.feed(a.to_dict()):
                    break
    except Exception as err:  # noqa: BLE001 - a broken drive is reported, the study goes on
        error = _error_text(err)
    return freezer.result(path, name, consts, error, started, reused=None)


def freeze_file(assessments: str | os.PathLike, name: str, consts: dict[str, int] | None = None,
                times: Iterable[float] | None = None, defaults: bool = True, recording: str | None = None) -> dict:
    """freeze_drive from assessments already made (a `situ batch` output's drives/<name>.jsonl):
    nothing is assessed again. The result's ``answered`` is False when no frame carries SAGAT
    answers (the batch ran without them)."""
    import json

    started = time.perf_counter()
    freezer = _Freezer(times, defaults)
    error = None
    try:
        with open(assessments, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    d = json.loads(line)
                except json.JSONDecodeError as err:
                    raise SagatError(f"{assessments}:{number}: not an assessment (JSON): {err}") from None
                if not freezer.feed(d):
                    break
    except (OSError, SagatError) as err:
        error = _error_text(err)
    return freezer.result(recording or assessments, name, consts, error, started, reused=str(assessments))


@dataclass
class Study:
    """The drives a SAGAT command freezes: the recordings, and for a `situ batch` output directory
    the assessments it already made (``runs``: per setting, the constants it ran with, every KB
    default filled in, and the directory of its drives/<name>.jsonl)."""
    paths: list[Path]
    names: list[str]
    runs: list[tuple[dict[str, int], Path]]
    batch: Path | None = None


def is_batch_output(path: str | os.PathLike) -> bool:
    """Is `path` a `situ batch` output directory (batch.json and drives/)?"""
    p = Path(path)
    return p.is_dir() and (p / "batch.json").is_file() and (p / "drives").is_dir()


def batch_study(directory: str | os.PathLike) -> Study:
    """The drives of a `situ batch` output: its recordings (batch.json's inputs, named as the
    batch named them) and its assessments per setting (a sweep: drives/<setting>/)."""
    import json

    from .batch import drive_names, setting_name, sweep_settings

    d = Path(directory)
    try:
        meta = json.loads((d / "batch.json").read_text(encoding="utf-8"))
        paths = [Path(p) for p in meta["inputs"]]
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise SagatError(f"{d / 'batch.json'}: not the metadata of a `situ batch` run ({err})") from None
    defaults, base = kb_constants(), dict(meta.get("consts") or {})
    if meta.get("sweep"):
        runs = [({**defaults, **base, **s}, d / "drives" / setting_name(s)) for s in sweep_settings(meta["sweep"])]
    else:
        runs = [({**defaults, **base}, d / "drives")]
    return Study(paths, drive_names(paths), runs, d)


def study_of(inputs: Iterable[str | os.PathLike]) -> Study:
    """The recordings of the inputs, or the drives of one `situ batch` output directory."""
    inputs = list(inputs)
    batches = [i for i in inputs if is_batch_output(i)]
    if not batches:
        paths, names = recordings(inputs)
        return Study(paths, names, [])
    if len(inputs) > 1:
        raise SagatError(f"{batches[0]}: a `situ batch` output directory is the only input; got also "
                         f"{', '.join(str(i) for i in inputs if i != batches[0])}")
    return batch_study(batches[0])


def reusable(study: Study, consts: dict[str, int] | None) -> Path | None:
    """The directory of the batch's assessments made with these constants (the KB's defaults
    filled in on both sides), or None."""
    wanted = {**kb_constants(), **(consts or {})}
    return next((d for ran, d in study.runs if ran == wanted), None)


def run_freezes(paths: list[Path] | Study, names: list[str] | None, grid: list[dict[str, int]],
                times: dict[str, list[float]] | None = None, *, defaults: bool = True,
                workers: int | None = None, scheduler: str | None = None,
                progress: bool = False) -> dict[tuple[int, str], dict]:
    """The freezes of every grid point (a consts dict) and drive: {(point, drive): result}.

    Given a Study of a `situ batch` output, a point whose constants the batch ran with reads the
    batch's assessments (freeze_file, nothing assessed again); a drive the batch has no SAGAT
    answers for, or that it did not assess, is assessed again from its recording (the result's
    ``unanswered`` or ``missing`` says why). Every other (point, drive) is freeze_drive, one Dask
    task each, on a local cluster of `workers` single-threaded processes (or a running scheduler),
    which starts only when something is to be assessed."""
    study = paths if isinstance(paths, Study) else Study(list(paths), list(names or []), [])
    times = times or {}
    results: dict[tuple[int, str], dict] = {}
    jobs: list[tuple[int, str, Path, dict]] = []
    for k, consts in enumerate(grid):
        ran = reusable(study, consts) if study.runs else None
        for path, name in zip(study.paths, study.names):
            note: dict[str, Any] = {}
            if ran is not None:
                done = ran / f"{name}.jsonl"
                if done.is_file():
                    found = freeze_file(done, name, consts, times.get(name), defaults, recording=str(path))
                    if found["answered"] or found["error"]:
                        results[(k, name)] = found
                        continue
                    note = {"unanswered": str(done)}    # the batch ran without SAGAT answers
                else:
                    note = {"missing": str(done)}       # the drive failed in the batch
            jobs.append((k, name, path, note))
    if jobs:
        results.update(_assess_freezes(jobs, grid, times, defaults, workers, scheduler, progress))
    return results


def _assess_freezes(jobs, grid, times, defaults, workers, scheduler, progress) -> dict[tuple[int, str], dict]:
    from distributed import as_completed

    from .batch import dask_client

    results: dict[tuple[int, str], dict] = {}
    token = uuid.uuid4().hex[:8]
    with dask_client(workers, scheduler) as client:
        futures = {}
        for k, name, path, note in jobs:
            fut = client.submit(freeze_drive, str(path), name, grid[k], times.get(name), defaults,
                                key=f"sagat-{k}-{name}-{token}", pure=False)
            futures[fut] = (k, name, str(path), note)
        done = 0
        for fut in as_completed(futures):
            k, name, path, note = futures[fut]
            try:
                results[(k, name)] = {**fut.result(), **note}
            except Exception as err:  # noqa: BLE001 - e.g. a worker died
                results[(k, name)] = {"drive": name, "path": path, "consts": grid[k], "frames": 0,
                                      "freezes": [], "error": f"{type(err).__name__}: {err}", **note}
            fut.release()
            done += 1
            if progress:
                print(f"\rsagat: {done}/{len(futures)} drive assessments", end="", file=sys.stderr, flush=True)
        if progress:
            print(file=sys.stderr)
    return results


def provenance(found: dict[tuple[int, str], dict]) -> dict[str, list[str]]:
    """Where the freezes came from: {"reused": [...], "assessed": [...], "unanswered": [...],
    "missing": [...]}, each a list of "drive" (or "drive@point" for several points)."""
    points = {k for k, _ in found}
    out: dict[str, list[str]] = {"reused": [], "assessed": [], "unanswered": [], "missing": []}
    for (k, name), r in sorted(found.items()):
        label = name if len(points) == 1 else f"{name}@{k}"
        out["reused" if r.get("reused") else "assessed"].append(label)
        for why in ("unanswered", "missing"):
            if r.get(why):
                out[why].append(label)
    return out


def recordings(inputs: Iterable[str | os.PathLike]) -> tuple[list[Path], list[str]]:
    """The recordings (a directory stands for the recordings in it) and their drive names, as
    situ batch names them."""
    from .batch import discover_inputs, drive_names, input_problem

    inputs = list(inputs)
    problem = input_problem(inputs)   # a missing input, a file of assessments: before any work
    if problem:
        raise SagatError(problem)
    paths = [p.absolute() for p in discover_inputs(inputs)]
    if not paths:
        raise SagatError("no recordings found in the inputs")
    return paths, drive_names(paths)


# --------------------------------------------------------------------------- the query sheet


def sheet_rows(results: list[dict], questions: Questions) -> list[dict]:
    """One row per freeze time and query, sorted by drive, time and query (a time that is the
    freeze of several moments is asked once)."""
    rows = []
    for result in results:
        seen = set()
        for freeze in sorted(result["freezes"], key=lambda f: f["at"]):
            if freeze["at"] in seen:
                continue
            seen.add(freeze["at"])
            for probe in freeze["sagat"]:
                rows.append({"drive": result["drive"], "t": freeze["at"], "query": probe["query"],
                             "level": probe["level"], "question": questions.question(probe["query"]),
                             "truth": probe["truth"], "predicted": probe["predicted"]})
    rows.sort(key=lambda r: (r["drive"], r["t"], r["query"]))
    return rows


def write_csv(path: str | os.PathLike, rows: list[dict], columns: list[str]) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow({c: _csv_value(row.get(c)) for c in columns})


def _csv_value(v: Any) -> Any:
    if v is None:
        return ""
    if isinstance(v, float):
        return "" if math.isnan(v) else round(v, 6)
    return v


def plan(inputs: Iterable[str | os.PathLike], out: str | os.PathLike, *, at: Iterable[float] = (),
         consts: dict[str, int] | None = None, defaults: bool = True, language: str = "en",
         workers: int | None = None, scheduler: str | None = None, progress: bool = False) -> dict:
    """Write the query sheet of the recordings (or of a `situ batch` output, whose assessments
    are reused); return {"rows", "drives", "errors", "provenance"}."""
    questions = Questions(language, consts=consts)
    study = study_of(inputs)
    _one_setting(study, consts)
    times = {name: sorted(set(at)) for name in study.names} if at else {}
    found = run_freezes(study, None, [dict(consts or {})], times, defaults=defaults, workers=workers,
                        scheduler=scheduler, progress=progress)
    results = [found[(0, name)] for name in study.names]
    rows = sheet_rows(results, questions)
    write_csv(out, rows, SHEET_COLUMNS)
    return {"rows": rows, "drives": results, "errors": {r["drive"]: r["error"] for r in results if r["error"]},
            "provenance": provenance(found), "batch": study.batch}


def _one_setting(study: Study, consts: dict[str, int] | None) -> None:
    """plan and score freeze one setting: of a sweep's output, the one that -c names."""
    if len(study.runs) > 1 and reusable(study, consts) is None:
        settings = [d.name for _, d in study.runs]
        raise SagatError(f"{study.batch} is a sweep of {len(settings)} settings ({'; '.join(settings)}): "
                         f"name one with -c, e.g. -c {settings[0].replace(',', ' -c ')}")


# --------------------------------------------------------------------------- answers and scores


def _answered(inputs: Iterable[str | os.PathLike], answers: list[dict]) -> tuple[Study, list[str]]:
    """The drives that the answers name (only those are frozen: a Study of the recordings or of a
    `situ batch` output), and the drives the answers name that are no drive of the inputs."""
    study = study_of(inputs)
    asked = {a["drive"] for a in answers}
    keep = [(p, n) for p, n in zip(study.paths, study.names) if n in asked]
    if not keep:
        raise SagatError(f"the answers name no drive of the recordings (answers: {', '.join(sorted(asked)) or 'none'}; "
                         f"recordings: {', '.join(study.names)})")
    chosen = Study([p for p, _ in keep], [n for _, n in keep], study.runs, study.batch)
    return chosen, sorted(asked - set(study.names))


def read_answers(path: str | os.PathLike) -> list[dict]:
    """The participants' answers (participant,drive,t,query,answer); t in seconds."""
    with Path(path).open(newline="", encoding="utf-8-sig") as f:
        reader = csv.DictReader(f)
        missing = [c for c in ANSWER_COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise SagatError(f"{path}: the answers need the columns {','.join(ANSWER_COLUMNS)} "
                             f"(missing: {', '.join(missing)})")
        rows = []
        for number, row in enumerate(reader, 2):
            try:
                t = float(row["t"])
            except (TypeError, ValueError):
                raise SagatError(f"{path}:{number}: t must be a time in seconds, got {row['t']!r}") from None
            rows.append({"participant": (row["participant"] or "").strip(), "drive": (row["drive"] or "").strip(),
                         "t": _time_key(t), "query": normal_answer(row["query"]), "answer": normal_answer(row["answer"])})
    return rows


def answer_times(answers: list[dict]) -> dict[str, list[float]]:
    """The freeze times the answers need, per drive."""
    times: dict[str, set[float]] = defaultdict(set)
    for a in answers:
        times[a["drive"]].add(a["t"])
    return {d: sorted(ts) for d, ts in times.items()}


@dataclass
class Item:
    """One answer joined with situ's truth and prediction at its freeze."""
    participant: str
    drive: str
    t: float
    query: str
    level: int
    answer: str
    truth: str
    predicted: str
    scores: dict


def join(answers: list[dict], results: list[dict]) -> tuple[list[Item], list[dict]]:
    """The answers joined with the freezes of the drives (by drive, time and query); the answers
    that match no query of the assessment are returned apart (second value)."""
    probes: dict[tuple[str, float], dict] = {}
    for result in results:
        for freeze in result["freezes"]:
            probes.setdefault((result["drive"], freeze["at"]), freeze)
    items, unmatched = [], []
    for a in answers:
        freeze = probes.get((a["drive"], a["t"]))
        probe = None
        if freeze is not None:
            probe = next((p for p in freeze["sagat"] if normal_answer(p["query"]) == a["query"]), None)
        if probe is None:
            unmatched.append(a)
            continue
        items.append(Item(a["participant"], a["drive"], a["t"], a["query"], int(probe["level"]), a["answer"],
                          normal_answer(probe["truth"]), normal_answer(probe["predicted"]), freeze["scores"]))
    return items, unmatched


def kappa(pairs: list[tuple[str, str, str]], *, by_kind: bool = False) -> float | None:
    """Cohen's kappa of (kind, rater A, rater B) answers: the chance agreement from the two raters'
    answer frequencies over all pairs. With by_kind, the chance agreement is taken within each
    query kind instead (answers to different kinds of questions never agree by chance; with one
    kind the two are equal). None when undefined (chance agreement 1)."""
    n = len(pairs)
    if not n:
        return None
    observed = sum(a == b for _, a, b in pairs) / n
    by_kind_: dict[str, list[tuple[str, str]]] = defaultdict(list)
    for kind, a, b in pairs:
        by_kind_[kind if by_kind else ""].append((a, b))
    chance = 0.0
    for group in by_kind_.values():
        m = len(group)
        ca, cb = Counter(a for a, _ in group), Counter(b for _, b in group)
        chance += m / n * sum(ca[c] * cb[c] for c in ca) / (m * m)
    if chance >= 1.0 - 1e-12:
        return None
    return (observed - chance) / (1.0 - chance)


def _share(xs: list[bool]) -> float | None:
    return sum(xs) / len(xs) if xs else None


def metrics(items: list[Item]) -> dict:
    """n, sagat_score, agreement, kappa, error precision/recall and the knows-everything baseline."""
    n = len(items)
    truth_ok = [i.answer == i.truth for i in items]
    agree = [i.answer == i.predicted for i in items]
    err_actual = [i.answer != i.truth for i in items]
    err_pred = [i.predicted != i.truth for i in items]
    tp = sum(a and p for a, p in zip(err_actual, err_pred))
    predicted_errors, actual_errors = sum(err_pred), sum(err_actual)
    return {
        "n": n,
        "sagat_score": _share(truth_ok),
        "agreement": _share(agree),
        "kappa": kappa([(query_kind(i.query), i.predicted, i.answer) for i in items]),
        "kappa_by_query": kappa([(query_kind(i.query), i.predicted, i.answer) for i in items], by_kind=True),
        "error_precision": tp / predicted_errors if predicted_errors else None,
        "error_recall": tp / actual_errors if actual_errors else None,
        "baseline_agreement": _share(truth_ok),
        "baseline_kappa": kappa([(query_kind(i.query), i.truth, i.answer) for i in items]),
    }


def pearson(xs: list[float], ys: list[float]) -> float | None:
    pts = [(x, y) for x, y in zip(xs, ys) if x is not None and y is not None]
    if len(pts) < 3:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    syy = sum((y - my) ** 2 for _, y in pts)
    if sxx <= 0 or syy <= 0:
        return None
    return sum((x - mx) * (y - my) for x, y in pts) / math.sqrt(sxx * syy)


def freeze_rows(items: list[Item]) -> list[dict]:
    """Per participant, freeze and level: the participant's score there and situ's (l<level>)."""
    groups: dict[tuple[str, str, float, int], list[Item]] = defaultdict(list)
    for i in items:
        groups[(i.participant, i.drive, i.t, i.level)].append(i)
    rows = []
    for (participant, drive, t, level), group in sorted(groups.items()):
        rows.append({"participant": participant, "drive": drive, "t": t, "level": level, "n": len(group),
                     "sagat_score": _share([i.answer == i.truth for i in group]),
                     "agreement": _share([i.answer == i.predicted for i in group]),
                     "situ_score": group[0].scores.get(f"l{level}")})
    return rows


def summary_rows(items: list[Item]) -> list[dict]:
    """Per participant (and `all`) and level (and `all`): the metrics, the baseline and the
    correlation of situ's score of the level with the participant's score at the freezes."""
    freezes = freeze_rows(items)
    participants = sorted({i.participant for i in items})
    levels = sorted({i.level for i in items})
    rows = []
    for participant in participants + [ALL]:
        mine = [i for i in items if participant == ALL or i.participant == participant]
        for level in levels + [ALL]:
            chosen = [i for i in mine if level == ALL or i.level == level]
            if not chosen:
                continue
            row = {"participant": participant, "level": level, **metrics(chosen)}
            if level != ALL:
                points = [f for f in freezes if f["level"] == level
                          and (participant == ALL or f["participant"] == participant)]
                situ = [f["situ_score"] for f in points if f["situ_score"] is not None]
                row.update(freezes=len(points),
                           situ_score_mean=sum(situ) / len(situ) if situ else None,
                           situ_score_r=pearson([f["situ_score"] for f in points], [f["sagat_score"] for f in points]))
            rows.append(row)
    return rows


def score(inputs: Iterable[str | os.PathLike], answers_path: str | os.PathLike, out: str | os.PathLike, *,
          consts: dict[str, int] | None = None, freezes_out: str | os.PathLike | None = None,
          workers: int | None = None, scheduler: str | None = None, progress: bool = False) -> dict:
    """Score the answers against situ's assessment of the recordings; write the summary CSV."""
    answers = read_answers(answers_path)
    study, unknown_drives = _answered(inputs, answers)
    _one_setting(study, consts)
    times = answer_times(answers)
    found = run_freezes(study, None, [dict(consts or {})], times, defaults=False, workers=workers,
                        scheduler=scheduler, progress=progress)
    results = [found[(0, name)] for name in study.names]
    items, unmatched = join(answers, results)
    rows = summary_rows(items)
    write_csv(out, rows, SUMMARY_COLUMNS + EXTRA_COLUMNS)
    if freezes_out:
        write_csv(freezes_out, freeze_rows(items), FREEZE_COLUMNS)
    return {"rows": rows, "items": items, "unmatched": unmatched, "unknown_drives": unknown_drives,
            "errors": {r["drive"]: r["error"] for r in results if r["error"]},
            "provenance": provenance(found), "batch": study.batch}


# --------------------------------------------------------------------------- fitting the constants


def parse_grid(items: Iterable[str]) -> dict[str, list[int]]:
    """--grid NAME=V1,V2,... (repeatable) -> {NAME: [V1, V2, ...]} (batch.parse_value_lists)."""
    from .batch import parse_value_lists

    try:
        grid = parse_value_lists(items, "--grid", "NAME=INTEGER,INTEGER,...")
    except ValueError as err:
        raise SagatError(str(err)) from None
    if not grid:
        raise SagatError("fit needs at least one --grid NAME=V1,V2,...")
    return grid


def grid_points(grid: dict[str, list[int]], fixed: dict[str, int] | None = None) -> list[dict[str, int]]:
    """Every combination of the grid's values (the first name varies slowest, batch.sweep_settings),
    with the fixed consts."""
    from .batch import sweep_settings

    return [{**(fixed or {}), **point} for point in sweep_settings(grid)]


def _better(a: dict, b: dict | None) -> bool:
    """Is fit a better than b: more agreement, ties by kappa (an undefined kappa is the least)."""
    if b is None:
        return True
    ka = a["kappa"] if a["kappa"] is not None else -math.inf
    kb = b["kappa"] if b["kappa"] is not None else -math.inf
    return (a["agreement"] or 0.0, ka) > (b["agreement"] or 0.0, kb)


def fit_rows(grid: dict[str, list[int]], points: list[dict[str, int]], answers: list[dict],
             found: dict[tuple[int, str], dict], names: list[str]) -> list[dict]:
    """One row per participant (and `all`) and grid point: its agreement and kappa, and `best`."""
    rows = []
    per_point = []
    for k, point in enumerate(points):
        items, _ = join(answers, [found[(k, name)] for name in names])
        per_point.append(items)
    participants = sorted({a["participant"] for a in answers})
    for participant in participants + [ALL]:
        best_row = None
        mine = []
        for k, point in enumerate(points):
            chosen = [i for i in per_point[k] if participant == ALL or i.participant == participant]
            m = metrics(chosen)
            row = {"participant": participant, **{n: point[n] for n in grid}, "n": m["n"],
                   **{c: m[c] for c in FIT_METRICS}, "best": False}
            mine.append(row)
            if m["n"] and _better(row, best_row):
                best_row = row
        if best_row is not None:
            best_row["best"] = True
        for row in mine:   # the points as good as the best (it is the first of them in the grid's order)
            row["tied"] = best_row is not None and bool(row["n"]) and not _better(row, best_row) \
                and not _better(best_row, row)
        rows.extend(mine)
    return rows


def fit(inputs: Iterable[str | os.PathLike], answers_path: str | os.PathLike, grid: dict[str, list[int]], *,
        consts: dict[str, int] | None = None, out: str | os.PathLike | None = None,
        workers: int | None = None, scheduler: str | None = None, progress: bool = False) -> dict:
    """Grid search: assess the drives at every grid point (Dask, one task per point and drive) and
    find, per participant and for all, the constants whose prediction agrees most with the
    answers (ties by kappa). Writes every point's row (with `best`) to `out` if given."""
    from .config import Config
    from .kb import UnknownConstant, check_consts

    try:
        check_consts({name: values[0] for name, values in grid.items()})
    except UnknownConstant as err:      # named as given: --grid NAME=...
        raise SagatError(str(err).replace("-c ", "--grid ", 1)) from None
    answers = read_answers(answers_path)
    points = grid_points(grid, consts)
    for point in points:
        Config(consts=point)        # unknown names fail here, with the close names
    study, unknown_drives = _answered(inputs, answers)
    names = study.names
    found = run_freezes(study, None, points, answer_times(answers), defaults=False, workers=workers,
                        scheduler=scheduler, progress=progress)
    rows = fit_rows(grid, points, answers, found, names)
    unmatched, partly = unmatched_at_points(answers, found, names, len(points))
    if out:
        write_csv(out, rows, ["participant", *grid, "n", *FIT_METRICS, "best", "tied"])
    best = {r["participant"]: r for r in rows if r["best"]}
    ties = {p: [r for r in rows if r["participant"] == p and r["tied"]] for p in best}
    errors = {f"{name}@{k}": r["error"] for (k, name), r in found.items() if r["error"]}
    return {"rows": rows, "best": best, "ties": {p: t for p, t in ties.items() if len(t) > 1},
            "points": points, "errors": errors, "unknown_drives": unknown_drives,
            "unmatched": unmatched, "unmatched_somewhere": partly, "provenance": provenance(found),
            "batch": study.batch}


def unmatched_at_points(answers: list[dict], found: dict[tuple[int, str], dict], names: list[str],
                        n_points: int) -> tuple[list[dict], list[dict]]:
    """The answers that match no query of the assessment at any grid point (as score reports
    them), and those that match at some points only (the queries asked depend on the constants,
    e.g. where(X) on X being relevant), in the answers' order."""
    def key(a: dict) -> tuple:
        return a["participant"], a["drive"], a["t"], a["query"]

    missed = Counter()
    for k in range(n_points):
        _, unmatched = join(answers, [found[(k, name)] for name in names])
        missed.update({key(a) for a in unmatched})
    never = [a for a in answers if missed[key(a)] == n_points]
    partly = [a for a in answers if 0 < missed[key(a)] < n_points]
    return never, partly
