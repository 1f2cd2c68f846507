"""Offline runs on every core: the carry stage in order here, the output stages ahead in workers.

The KB splits along the carried state (stages.py): what a frame hands the next (the fluents, what
was sensed, the memory) is the carry stage, a fraction of the KB; the rest (the relations,
divergences, causes, scores: the output stage) depends on the frame and the carried state only.
So `Assessor.stream` on a recording (no budget) runs, for every frame in order, perception, memory,
the facts and a carry-only solve in this process, and hands each frame's inputs (the frame, the
memory rows, the fixations, the fluents carried into it, and the output statements that can fire
on what its carry stage derived) to worker processes, forked from this one, that hold the loaded
KB. A worker makes the same facts, grounds the carry stage and the output statements that can fire
in one Control, solves, drains the assessment and writes its JSON. Results come back in order: the
same bytes as one process assessing frame after frame.

Workers are forked (os.fork) from a process that runs no other clingo thread (the parallel stream
starts none), so no lock of clingo's is copied held; they leave with os._exit. Each worker is replaced after JOBS_PER_WORKER frames (clingo
never frees a symbol: see isolated.py). A worker that fails reports the traceback; one that dies
is an AssessorDied.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import queue
import threading
import traceback
from collections import deque

from .facts import Symbols, frame_symbols

JOBS_PER_WORKER = 400       # a worker is replaced after this many frames (its symbols go with it)


def cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


FORK_HERE = False     # set in an IsolatedAssessor's child: a daemonic process of situ's own, no other thread


def may_fork() -> bool:
    """Whether this process may fork worker processes: not in a daemonic process of someone else's
    pool (a Dask or multiprocessing worker, which runs threads of its own)."""
    return hasattr(os, "fork") and (FORK_HERE or not mp.current_process().daemon)


class Job:
    """What a worker needs to assess one frame's output (plain data and the frame)."""
    __slots__ = ("frame", "road", "previous_frame", "remembered", "fixations", "carried", "previous_t",
                 "firing")

    def __init__(self, frame, road, previous_frame, remembered, fixations, carried, previous_t, firing):
        self.frame, self.road, self.previous_frame = frame, road, previous_frame
        self.remembered, self.fixations, self.carried = remembered, fixations, carried
        self.previous_t, self.firing = previous_t, firing

    def __getstate__(self):
        # clingo symbols do not pickle: the carried fluents go as plain trees (pipeline.symbol_tree),
        # memoised per symbol (the fluents of one frame are mostly those of the frame before)
        return (self.frame, self.road, self.previous_frame, self.remembered, self.fixations,
                [tuple(_tree(x) for x in fluent) for fluent in self.carried], self.previous_t, self.firing)

    def __setstate__(self, state):
        (self.frame, self.road, self.previous_frame, self.remembered, self.fixations, carried,
         self.previous_t, self.firing) = state
        self.carried = [[_symbol(x) for x in fluent] for fluent in carried]


_TREES: dict = {}
_SYMBOLS: dict = {}


def _tree(symbol):
    tree = _TREES.get(symbol)
    if tree is None:
        from .pipeline import symbol_tree
        if len(_TREES) > 200_000:
            _TREES.clear()
        tree = _TREES[symbol] = symbol_tree(symbol)
    return tree


def _symbol(tree):
    symbol = _SYMBOLS.get(tree)
    if symbol is None:
        from .pipeline import symbol_from_tree
        if len(_SYMBOLS) > 200_000:
            _SYMBOLS.clear()
        symbol = _SYMBOLS[tree] = symbol_from_tree(tree)
    return symbol


def assess_output(assessor, job: Job, symbols: Symbols):
    """A frame's assessment and its JSON line, from its job (in a worker)."""
    frame = job.frame
    facts = frame_symbols(frame, job.road, frame.index, job.previous_frame, job.remembered, job.fixations,
                          job.carried, symbols, job.previous_t)
    model = assessor.reasoner.solve(facts, output=job.firing)
    assessment = assessor.drain_model(model, frame, job.remembered)
    return assessment, assessment.to_json()


def _work(assessor, jobs, results, parents_ends, parent: int) -> None:
    """A worker: jobs in, (status, value) out, in order; a thread sends, so the parent's sending a
    job never waits on this worker's sending a result. It ends when told, or when its parent is
    gone."""
    from .isolated import ignore_sigint

    ignore_sigint()
    for end in parents_ends:
        end.close()
    outbox: queue.Queue = queue.Queue()

    def send():
        while True:
            item = outbox.get()
            if item is None:
                return
            try:
                results.send(item)
            except (OSError, EOFError):
                return

    sender = threading.Thread(target=send, daemon=True)
    sender.start()
    symbols = Symbols()
    try:
        while True:
            try:
                while not jobs.poll(1.0):
                    if os.getppid() != parent:
                        raise EOFError
                job = jobs.recv()
            except (EOFError, OSError):
                break
            if job is None:
                break
            try:
                outbox.put(("ok", assess_output(assessor, job, symbols)))
            except Exception:  # noqa: BLE001 - told to the parent, which raises it
                outbox.put(("error", traceback.format_exc()))
    finally:
        outbox.put(None)
        sender.join()


class Worker:
    """A worker process forked from this one (os.fork: a daemonic process may fork too); it ends
    when told, when its jobs pipe closes, or when this process is gone."""

    def __init__(self, assessor):
        child_jobs, self.jobs = mp.Pipe(duplex=False)            # (receiving end, sending end)
        self.results, child_results = mp.Pipe(duplex=False)
        parent = os.getpid()
        pid = os.fork()
        if pid == 0:                                             # the worker
            try:
                _work(assessor, child_jobs, child_results, (self.jobs, self.results), parent)
            finally:
                os._exit(0)
        self.pid = pid
        child_jobs.close()
        child_results.close()
        self.in_flight: deque[int] = deque()
        self.done = 0

    def exitcode(self):
        try:
            pid, status = os.waitpid(self.pid, os.WNOHANG)
        except ChildProcessError:
            return None
        return os.waitstatus_to_exitcode(status) if pid else None

    def stop(self, wait: float = 5.0) -> None:
        import signal
        import time

        try:
            self.jobs.send(None)
        except (OSError, EOFError):
            pass
        self.jobs.close()
        if self.in_flight:          # results nobody will read: end it at once
            wait = 0.0
        end = time.monotonic() + wait
        while True:
            try:
                pid, _ = os.waitpid(self.pid, os.WNOHANG)
            except ChildProcessError:
                break
            if pid:
                break
            if time.monotonic() >= end:
                try:
                    os.kill(self.pid, signal.SIGKILL)
                    os.waitpid(self.pid, 0)
                except (ProcessLookupError, ChildProcessError):
                    pass
                break
            time.sleep(0.01)
        self.results.close()


class Ahead:
    """Output stages assessed ahead in `n` forked workers, results in the order of submission."""

    def __init__(self, assessor, n: int):
        self.assessor = assessor
        self.n = n
        self.workers = [Worker(assessor) for _ in range(n)]
        self.next_id = 0            # the id of the next job submitted
        self.next_out = 0           # the id of the next result due
        self.owner: dict[int, int] = {}   # job id -> worker index
        self.ready: dict[int, tuple] = {}

    @property
    def in_flight(self) -> int:
        return self.next_id - self.next_out

    def submit(self, job: Job) -> int:
        k = self.next_id
        w = k % self.n
        worker = self.workers[w]
        if worker.done >= JOBS_PER_WORKER:     # replace it: its results first
            while worker.in_flight:
                self._read(w)
            worker.stop()
            worker = self.workers[w] = Worker(self.assessor)
        try:
            worker.jobs.send(job)
        except (OSError, EOFError) as err:
            self._died(worker, err)
        worker.in_flight.append(k)
        worker.done += 1
        self.owner[k] = w
        self.next_id += 1
        return k

    def _read(self, w: int) -> None:
        worker = self.workers[w]
        try:
            status, value = worker.results.recv()
        except (OSError, EOFError) as err:
            self._died(worker, err)
        k = worker.in_flight.popleft()
        self.ready[k] = (status, value)

    def _died(self, worker, err):
        _died(worker, err)

    def has_next(self) -> bool:
        """Whether the next result is there (without waiting)."""
        k = self.next_out
        if k >= self.next_id:
            return False
        if k in self.ready:
            return True
        worker = self.workers[self.owner[k]]
        return worker.results.poll()

    def next(self):
        """The next result in order, (assessment, JSON); waits for it."""
        k = self.next_out
        while k not in self.ready:
            self._read(self.owner[k])
        status, value = self.ready.pop(k)
        del self.owner[k]
        self.next_out += 1
        if status == "error":
            raise RuntimeError(f"an output worker failed:\n{value}")
        return value

    def close(self) -> None:
        for worker in self.workers:
            worker.stop(wait=0.0 if worker.in_flight else 5.0)
        self.workers = []


class LiveWorkers:
    """Live (a budget per frame): a frame's output stage goes to an idle worker and is waited for
    until the frame's deadline; a result that comes later is dropped (the frame came out stale),
    and the worker takes a new frame once it is done. No idle worker: the frame is late at once."""

    def __init__(self, assessor, n: int):
        self.assessor = assessor
        self.workers = [Worker(assessor) for _ in range(n)]

    def _reap(self) -> None:
        """Read (and drop) the results of frames that came out stale meanwhile."""
        for worker in self.workers:
            while worker.in_flight and worker.results.poll():
                try:
                    worker.results.recv()
                except (OSError, EOFError) as err:
                    _died(worker, err)
                worker.in_flight.popleft()

    def assess(self, job: Job, deadline: float):
        """(assessment, JSON) of the job's frame if a worker has it by `deadline` (perf_counter
        seconds), else None."""
        import time

        self._reap()
        idle = [w for w, worker in enumerate(self.workers) if not worker.in_flight]
        if not idle:
            return None
        w = idle[0]
        worker = self.workers[w]
        if worker.done >= JOBS_PER_WORKER:
            worker.stop()
            worker = self.workers[w] = Worker(self.assessor)
        try:
            worker.jobs.send(job)
        except (OSError, EOFError) as err:
            _died(worker, err)
        worker.in_flight.append(0)
        worker.done += 1
        if not worker.results.poll(max(0.0, deadline - time.perf_counter())):
            return None
        try:
            status, value = worker.results.recv()
        except (OSError, EOFError) as err:
            _died(worker, err)
        worker.in_flight.popleft()
        if status == "error":
            raise RuntimeError(f"an output worker failed:\n{value}")
        return value

    def close(self) -> None:
        for worker in self.workers:
            worker.stop(wait=0.0 if worker.in_flight else 5.0)
        self.workers = []


def _died(worker, err):
    from .isolated import AssessorDied
    raise AssessorDied(f"an output worker ended unexpectedly (exit code {worker.exitcode()})") from err
