"""The per-frame pipeline (Algorithm 1): frame -> perception -> memory -> facts -> reasoner -> assessment.

`Assessor` keeps the state between frames: the fluent values of both views
(carried into the next frame's facts, so each solve covers one step), the
driver's memory (Kalman filters) and the perception's dwell times.
"""

from __future__ import annotations

import sys
import threading
import time
from collections import deque
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from dataclasses import dataclass, replace
from typing import Iterable, Iterator

import clingo

from .assessment import Assessment, drain
from .config import Config
from .facts import Symbols, frame_symbols
from .frame import (Frame, FrameError, Road, SkippedRecord, UnknownField, is_road_record, parse_frame, parse_road,
                    unknown_on_stderr)
from .kb import check_consts
from .memory import Memory
from .messages import Messages
from .perception import Perception
from .reasoner import Late, Model, Reasoner


@dataclass
class Pending:
    """A frame reasoned but not drained yet: its model and what draining it needs."""
    frame: Frame
    model: Model
    remembered: list
    host_before: float       # seconds: perception, memory, facts
    carry: float             # seconds: the state carried to the next frame


class Assessor:
    """Assess frames one at a time; see README.md (host API)."""

    def __init__(self, config: Config | None = None, source: str = "<input>", road: Road | None = None,
                 statistics: bool = False, on_unknown=unknown_on_stderr):
        self.config = config or Config()
        self.source = source
        self.road = road
        self.on_unknown = on_unknown      # keys the format does not name, once per field (situ.frame)
        self.unknown_fields: set[str] = set()
        check_consts(self.config.consts)
        self.reasoner = Reasoner(self.config.clingo_args(), statistics=statistics, sagat=self.config.sagat)
        self.perception = Perception(self.config.gaze_accuracy_deg)
        self.messages = Messages(self.config.language) if self.config.language else None
        self.memory = Memory(self.config.process_noise, self.config.measurement_noise)
        self.symbols = Symbols()
        self.carried: list[list[clingo.Symbol]] = []   # (view, fluent, value) of the previous frame
        self.previous_frame: int | None = None
        self.previous_t: float | None = None
        self.last: Assessment | None = None
        self.facts: list[clingo.Symbol] = []   # the input facts of the frame reasoned last
        self.frames_seen = 0          # frame records fed (numbering of the input)
        self.timings: dict[str, float] = {}
        self.sizes: dict[str, int] = {}
        self._ahead = None            # the worker processes of an offline stream (ahead.py)
        self._carrying = None         # live: (thread, result) of a late frame's carry stage still running
        self._live_pool = None        # live: the worker processes of the output stages (ahead.py)

    # -- records -----------------------------------------------------------

    def feed(self, record: dict, index: int | None = None) -> Assessment | None:
        """Take one record (a docs/FORMATS.md dict): a road line sets the road, a frame is assessed.

        A frame's number (the assessment's ``frame``) counts the frame records fed, bad ones
        included; ``index`` gives it instead, for a caller that did not feed every frame of the
        input (the ROS node drops a scene when a newer one waits): frames after the last one fed,
        ``frames_seen`` or more, and the frames not fed count as skipped."""
        frame = self._frame_of(record, index)
        return None if frame is None else self.step(frame)

    # -- frames ------------------------------------------------------------

    def step(self, frame: Frame) -> Assessment:
        """Assess one validated frame."""
        if self.config.budget_ms is not None:
            return self._live(frame)
        self._settle()
        pending = self._reason(frame)
        return self._late(frame) if pending is None else self._finish(pending)

    # -- live: a budget per frame ------------------------------------------------

    def _live(self, frame: Frame) -> Assessment:
        """A frame under the budget (Config.budget_ms): its carry stage runs whatever happens, on a
        thread (clingo lets go of Python's lock), so the driver model never loses a frame; if it
        is not done within the budget, the frame comes out stale at once and the next frame waits
        for it. Then the output stage, in the same Control, with what is left of the budget: late,
        the frame is stale (the previous assessment)."""
        self._settle()           # the carry stage of the frame before, still running: in order
        if self.previous_t is not None and frame.t <= self.previous_t:
            raise FrameError(self.source, frame.index, "t", f"timestamps must increase: {frame.t} after {self.previous_t}")
        t0 = time.perf_counter()
        deadline = t0 + self.config.budget_ms / 1000
        fixations = self.perception.fixations(frame)
        self.memory.predict(frame.t)
        remembered = self.memory.rows()
        facts = frame_symbols(frame, self.road, frame.index, self.previous_frame, remembered,
                              fixations, self.carried, self.symbols, self.previous_t)
        self.facts = facts
        before = (self.previous_frame, self.carried, self.previous_t)
        self.previous_frame, self.previous_t = frame.index, frame.t
        t1 = time.perf_counter()
        loaded = self.reasoner.load(carry_only=True, like=facts)
        box: dict = {}

        def carry() -> None:
            try:
                model = self.reasoner.carry_stage(facts, loaded)
                self._carry(model, frame)
                box["model"] = model
            except BaseException as err:   # noqa: BLE001 - raised again on the caller's thread
                box["error"] = err

        thread = threading.Thread(target=carry, name="situ-carry", daemon=True)
        thread.start()
        thread.join(max(0.0, deadline - time.perf_counter()))
        if thread.is_alive():              # the frame is late; its carry stage goes on
            self._carrying = (thread, box)
            return self._late(frame)
        if "error" in box:
            raise box["error"]
        carried = box["model"]
        t2 = time.perf_counter()
        workers = self._live_workers()
        if workers is not None:            # the output stage in a worker, waited for until the deadline
            from .ahead import Job
            job = Job(frame, self.road, before[0], remembered, fixations, before[1], before[2], carried.firing)
            done = workers.assess(job, deadline)
            if done is None:
                return self._late(frame)
            assessment, _ = done
            self.timings = {"host_before": t1 - t0, "load": 0.0, "ground": 0.0, "solve": 0.0, "free": 0.0,
                            "drain": time.perf_counter() - t2}
            self.last = assessment
            return assessment
        try:
            model = self.reasoner.output_stage(loaded, carried.firing, deadline - time.perf_counter())
        except Late:
            return self._late(frame)
        t3 = time.perf_counter()
        assessment = self.drain_model(model, frame, remembered)
        del loaded
        t4 = time.perf_counter()
        tc, to = carried.timings, model.timings
        self.timings = {"host_before": t1 - t0 + tc["facts"], "load": tc["load"],
                        "ground": tc["ground"] + to["ground"], "solve": tc["solve"] + to["solve"],
                        "free": 0.0, "drain": t4 - t3 + tc["extract"] + to["extract"]}
        self.last = assessment
        return assessment

    def _live_workers(self):
        """The worker processes of live output stages (ahead.LiveWorkers), or None: in this process."""
        from .ahead import LiveWorkers, cores, may_fork
        if self._live_pool is None:
            n = self.config.workers if self.config.workers is not None else cores()
            if n <= 1 or not may_fork():
                return None
            self._live_pool = LiveWorkers(self, n)
        return self._live_pool

    def _settle(self) -> None:
        """Wait for the carry stage of a late frame that is still running (live)."""
        if self._carrying is not None:
            thread, box = self._carrying
            thread.join()
            self._carrying = None
            if "error" in box:
                raise box["error"]

    def _reason(self, frame: Frame, loaded=None, before_ground=None) -> Pending | None:
        """Perception, memory, facts, grounding and solving of one frame, and the state carried to
        the next: everything the next frame needs. The assessment itself is drained by _finish
        (on another thread in stream()). None: the frame was late (see _late).
        `before_ground` is called once the facts are made, just before clingo grounds them."""
        if self.previous_t is not None and frame.t <= self.previous_t:
            raise FrameError(self.source, frame.index, "t", f"timestamps must increase: {frame.t} after {self.previous_t}")
        t0 = time.perf_counter()
        fixations = self.perception.fixations(frame)
        self.memory.predict(frame.t)
        remembered = self.memory.rows()
        facts = frame_symbols(frame, self.road, frame.index, self.previous_frame, remembered,
                              fixations, self.carried, self.symbols, self.previous_t)
        self.facts = facts
        t1 = time.perf_counter()
        if before_ground is not None:
            before_ground()
        budget = None if self.config.budget_ms is None else self.config.budget_ms / 1000 - (t1 - t0)
        try:
            model = self.reasoner.solve(facts, budget, loaded=loaded, keep=loaded is not None)
        except Late:
            return None
        t2 = time.perf_counter()
        self._carry(model, frame)
        self.previous_frame = frame.index
        self.previous_t = frame.t
        t3 = time.perf_counter()
        return Pending(frame, model, remembered, host_before=t1 - t0, carry=t3 - t2)

    def drain_model(self, model: Model, frame: Frame, remembered) -> Assessment:
        """The assessment of a frame from its model (and the memory rows fed to it)."""
        dimensions = {v.id: (v.dimension[0], v.dimension[1]) for v in frame.vehicles}
        dimensions[frame.ego.id] = (frame.ego.dimension[0], frame.ego.dimension[1])
        for row in remembered:
            dimensions.setdefault(row.id, (row.length, row.width))
        return drain(model, frame.index, frame.t, frame.ego.id, dimensions, self.messages, sagat=self.config.sagat)

    def _finish(self, pending: Pending) -> Assessment:
        """The assessment of a reasoned frame, drained from its model."""
        t0 = time.perf_counter()
        frame, model = pending.frame, pending.model
        assessment = self.drain_model(model, frame, pending.remembered)
        free = model.release()
        t1 = time.perf_counter()
        tm = model.timings
        # host_before: perception, memory, facts; load/ground/solve/free: clingo's work on the
        # frame's program; drain: copying the model out, the assessment, carrying the state
        self.timings = {"host_before": pending.host_before + tm["facts"], "load": tm["load"],
                        "ground": tm["ground"], "solve": tm["solve"], "free": tm["free"] + free,
                        "drain": t1 - t0 - free + tm["extract"] + pending.carry}
        self.sizes = model.sizes
        self.last = assessment
        return assessment

    def stream(self, records: Iterable[dict]) -> Iterator[tuple[dict, Assessment | None, str | None]]:
        """Assess records in order, pipelined: (record, assessment, its JSON) for each record, with
        None for a road line. While clingo grounds and solves frame t+1 (it lets go of Python's
        lock), a worker thread drains frame t, writes its JSON, frees its program and loads the
        Control for the next frame; the output is the same as feed() record by record. Frame t+1 is
        reasoned on a thread of its own, so frame t comes out as soon as it is drained, not when
        frame t+1 is done: a slow frame (a big scene) never holds back the frames before it.

        A bad record (or a record the source cannot read) raises its FrameError after the
        assessments of the records before it; a new stream() goes on from there (the state is
        the Assessor's).

        Offline (no budget, Config.workers not 0 or 1, more than one core), the carry stage runs
        here frame after frame and the output stages ahead in worker processes (ahead.py); the
        same output."""
        if self.config.budget_ms is not None:      # live: frame after frame, each under the budget
            yield from self._stream_live(records)
            return
        self._settle()
        if self._parallel():
            yield from self._stream_ahead(records)
            return
        with ThreadPoolExecutor(max_workers=1, thread_name_prefix="situ-drain") as worker, \
                ThreadPoolExecutor(max_workers=1, thread_name_prefix="situ-reason") as reasoner:
            loading = worker.submit(self.reasoner.load)
            queued = None        # (record, Pending): reasoned, not drained yet

            def finish(item):
                record, pending = item
                assessment = self._finish(pending)
                return record, assessment, assessment.to_json()

            def start_drain():   # the previous frame drains while this one grounds
                if queued is not None:
                    started.append(worker.submit(finish, queued))
                # for the predicates of this frame's facts: the next frame's are mostly the same
                started.append(worker.submit(self.reasoner.load, like=self.facts))

            records = iter(records)
            try:
                while True:
                    try:
                        record = next(records)
                        frame = self._frame_of(record)
                    except StopIteration:
                        break
                    except FrameError:
                        if queued is not None:       # the frames before it come out first
                            yield finish(queued)
                            queued = None
                        raise
                    if frame is None:                # the road line
                        yield record, None, None
                        continue
                    started: list = []
                    grounding: Future = Future()     # set once the previous frame's drain has started

                    def before_ground():
                        start_drain()
                        grounding.set_result(None)

                    loaded, loading = loading.result(), None
                    reasoning = reasoner.submit(self._reason, frame, loaded, before_ground)
                    del loaded
                    wait([grounding, reasoning], return_when=FIRST_COMPLETED)
                    if not grounding.done():         # it failed before grounding
                        start_drain()
                    loading = started[-1]
                    if queued is not None:           # what was computed comes out, error or not,
                        done = started[0].result()   # while this frame grounds and solves
                        queued = None
                        yield done
                    pending = reasoning.result()
                    if pending is None:              # late: the previous assessment, stale
                        stale = self._late(frame)
                        yield record, stale, stale.to_json()
                    else:
                        queued = (record, pending)
                if queued is not None:
                    yield finish(queued)
                    queued = None
            finally:
                if loading is not None:
                    loading.cancel()

    def _stream_live(self, records: Iterable[dict]) -> Iterator[tuple[dict, Assessment | None, str | None]]:
        """stream() under a budget: each frame assessed (or marked stale) and written before the
        next is read, so a slow frame never holds back the one before it."""
        for record in records:
            frame = self._frame_of(record)
            if frame is None:
                yield record, None, None
                continue
            assessment = self._live(frame)
            yield record, assessment, assessment.to_json()

    def _parallel(self) -> bool:
        from .ahead import cores, may_fork
        if self.config.budget_ms is not None:
            return False
        n = self.config.workers
        if n is None:
            n = cores()
        return n > 1 and may_fork()

    def _stream_ahead(self, records: Iterable[dict]) -> Iterator[tuple[dict, Assessment | None, str | None]]:
        """stream() with the output stages in worker processes (see ahead.py)."""
        from .ahead import Ahead, cores

        if self._ahead is None:
            self._ahead = Ahead(self, self.config.workers or cores())
        ahead = self._ahead
        window = ahead_window(ahead.n)    # frames assessed ahead of the one written next
        waiting: deque = deque()          # (record, job id or None for the road line), in order

        def due(block: bool):
            """Yield the results due in order: those ready (all of them when `block`)."""
            while waiting:
                record, k = waiting[0]
                if k is not None and not (block or ahead.has_next()):
                    return
                yield front()

        def front():
            record, k = waiting.popleft()
            if k is None:
                return record, None, None
            assessment, text = ahead.next()
            self.last = assessment
            return record, assessment, text

        try:
            for record in records:
                try:
                    frame = self._frame_of(record)
                    if frame is None:
                        waiting.append((record, None))
                    else:
                        waiting.append((record, ahead.submit(self._carry_step(frame))))
                except FrameError:
                    yield from due(True)       # the frames before it come out first
                    raise
                yield from due(False)
                while ahead.in_flight >= window:
                    yield front()
            yield from due(True)
        except FrameError:                     # everything before it came out: the workers stay
            raise
        except BaseException:
            self._ahead = None                 # results in flight are lost with the workers
            ahead.close()
            raise

    def _carry_step(self, frame: Frame):
        """Perception, memory, facts and the carry stage of one frame, here and in order; the job
        that assesses its output stage (ahead.Job)."""
        from .ahead import Job

        if self.previous_t is not None and frame.t <= self.previous_t:
            raise FrameError(self.source, frame.index, "t", f"timestamps must increase: {frame.t} after {self.previous_t}")
        fixations = self.perception.fixations(frame)
        self.memory.predict(frame.t)
        remembered = self.memory.rows()
        carried = self.carried
        facts = frame_symbols(frame, self.road, frame.index, self.previous_frame, remembered,
                              fixations, carried, self.symbols, self.previous_t)
        self.facts = facts
        model = self.reasoner.solve(facts, carry_only=True, want_firing=True)
        job = Job(frame, self.road, self.previous_frame, remembered, fixations, carried, self.previous_t,
                  model.firing)
        self._carry(model, frame)
        self.previous_frame = frame.index
        self.previous_t = frame.t
        return job

    def close(self) -> None:
        """End the worker processes of an offline stream (if any)."""
        if self._ahead is not None:
            self._ahead.close()
            self._ahead = None
        if self._live_pool is not None:
            self._live_pool.close()
            self._live_pool = None

    def _frame_of(self, record: dict, index: int | None = None) -> Frame | None:
        """The validated frame of a record, or None for the road line (which sets the road).
        `index`: the frame's number (see feed); by default the next one."""
        if isinstance(record, SkippedRecord):   # a bad gaze sample: no frame (situ.gaze)
            raise record.error
        if is_road_record(record):
            if self.frames_seen:
                raise FrameError(self.source, self.frames_seen, "road", "the road line must come before the frames")
            self.road = parse_road(record, source=self.source, on_unknown=self._unknown)
            return None
        if index is None:
            index = self.frames_seen
        elif isinstance(index, bool) or not isinstance(index, int) or index < self.frames_seen:
            raise ValueError(f"frame number {index!r}: the next frame is number {self.frames_seen} or later")
        self.frames_seen = index + 1
        return parse_frame(record, source=self.source, index=index, road=self.road, previous_t=self.previous_t,
                           on_unknown=self._unknown, max_vehicles=self.config.max_vehicles)

    def _unknown(self, unknown: UnknownField) -> None:
        """A key the format does not name: ignored, and reported the first time its field is seen."""
        if self.on_unknown is not None and unknown.pattern not in self.unknown_fields:
            self.unknown_fields.add(unknown.pattern)
            self.on_unknown(unknown)

    def _carry(self, model, frame: Frame) -> None:
        """Keep the fluents for the next frame and bring the memory in line with the KB: a filter
        is set to the sensed state at each sense(E) and lives while memory(E,L) holds."""
        self.carried = model.get("holds_at")
        vehicles = {v.id: v for v in frame.vehicles}
        for (e,) in model.get("sense"):
            v = vehicles[e.string]
            self.memory.update(v.id, (v.position[0], v.position[1]), (v.velocities[0], v.velocities[1]),
                               v.type, v.dimension[0], v.dimension[1], v.lane)
        kept: set[str] = set()
        for e, lane in model.get("memory"):
            kept.add(e.string)
            self.memory.believe_lane(e.string, lane.number)
        self.memory.retain(kept)

    # -- state between processes (see isolated.py) --------------------------

    def snapshot(self) -> dict:
        """The state carried between frames, as plain data (no clingo symbols)."""
        self._settle()
        m = self.memory
        return {
            "road": self.road, "carried": [[symbol_tree(x) for x in fluent] for fluent in self.carried],
            "previous_frame": self.previous_frame, "previous_t": self.previous_t,
            "frames_seen": self.frames_seen, "last": self.last, "unknown_fields": sorted(self.unknown_fields),
            "memory": (list(m.ids), [vars(x).copy() for x in m.meta], m.state.copy(), m.cov.copy(), m.time),
        }

    def restore(self, state: dict) -> None:
        from .memory import _Meta
        self.road = state["road"]
        self.carried = [[symbol_from_tree(x) for x in fluent] for fluent in state["carried"]]
        self.previous_frame, self.previous_t = state["previous_frame"], state["previous_t"]
        self.frames_seen, self.last = state["frames_seen"], state["last"]
        self.unknown_fields = set(state["unknown_fields"])
        ids, meta, st, cov, t = state["memory"]
        m = self.memory
        m.ids, m.meta, m.state, m.cov, m.time = ids, [_Meta(**x) for x in meta], st, cov, t
        m.index = {e: i for i, e in enumerate(ids)}

    def _late(self, frame: Frame) -> Assessment:
        """The solve missed its deadline: carry the previous assessment, marked stale."""
        self.previous_t = frame.t
        if self.last is None:
            from .assessment import Awareness, View
            stale = Assessment(frame.index, frame.t, View(), View(), Awareness(), stale=True, late=True,
                               sagat=[] if self.config.sagat else None)
        else:
            stale = replace(self.last, frame=frame.index, t=frame.t, stale=True, late=True)
        return stale


def ahead_window(workers: int) -> int:
    """How many frames an offline stream assesses ahead of the one it writes next."""
    return 2 * workers + 1


def symbol_tree(symbol: clingo.Symbol):
    """A clingo symbol as nested plain data (to carry it to another process)."""
    kind = symbol.type
    if kind == clingo.SymbolType.Number:
        return symbol.number
    if kind == clingo.SymbolType.String:
        return ("s", symbol.string)
    return ("f", symbol.name, tuple(symbol_tree(a) for a in symbol.arguments))


def symbol_from_tree(tree) -> clingo.Symbol:
    if isinstance(tree, int):
        return clingo.Number(tree)
    if tree[0] == "s":
        return clingo.String(tree[1])
    return clingo.Function(tree[1], [symbol_from_tree(a) for a in tree[2]])


def assess_records(records: Iterable[dict], *, source: str = "<input>", config: Config | None = None,
                   skip_bad: bool = False, on_skip=None, recycle_every: int | None = None,
                   max_rss_mb: float | None = 1024.0) -> Iterator[Assessment]:
    """Assess a stream of records. With skip_bad, bad frames are reported to on_skip(error) and skipped.

    With recycle_every, the assessor runs in a child process that is replaced (its state handed
    over) every that many frames: clingo never frees a symbol, so a long run in one process grows
    by the symbols of every frame (see isolated.py). The child is also replaced as soon as its
    resident memory passes max_rss_mb. The frames are assessed pipelined (Assessor.stream)."""
    for _, assessment, _ in assessed_records(records, source=source, config=config, skip_bad=skip_bad,
                                             on_skip=on_skip, recycle_every=recycle_every, max_rss_mb=max_rss_mb):
        yield assessment


def assessed_records(records: Iterable[dict], *, source: str = "<input>", config: Config | None = None,
                     skip_bad: bool = False, on_skip=None, recycle_every: int | None = None,
                     max_rss_mb: float | None = 1024.0) -> Iterator[tuple[dict, Assessment, str]]:
    """Like assess_records, each frame as (its record, its assessment, the assessment's JSON line)."""
    if recycle_every:
        from .isolated import IsolatedAssessor
        assessor = IsolatedAssessor(config=config, source=source, recycle_every=recycle_every, max_rss_mb=max_rss_mb)
    else:
        assessor = Assessor(config=config, source=source)
    from .sources import unreadable_as_records   # an unreadable line keeps its frame number

    records = iter(unreadable_as_records(records))
    try:
        while True:
            try:
                for record, assessment, text in assessor.stream(records):
                    if assessment is not None:
                        yield record, assessment, text
                return
            except FrameError as err:
                if not skip_bad:
                    raise
                (on_skip or _warn)(err)
    finally:
        assessor.close()      # the child process, or the worker processes of an offline stream


def _warn(err: Exception) -> None:
    print(f"situ: skipped: {err}", file=sys.stderr)
