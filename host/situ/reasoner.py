"""The reasoner (S3): one clingo-dl solve of kb/main.lp per frame.

Each frame gets a fresh clingo.Control (about 0.1 ms): the KB's statements
(parsed once per process, see kb.py) are added, the frame's facts go in through the
backend as symbols, the program is grounded and solved once. The KB is split along
the carried state (stages.py): a carry-only solve (carry_only=True) grounds the
carry stage alone, what the next frame needs; a frame's output stage may be given
as the statements that can fire (Staged.firing, decided from a carry stage's atoms). Statements
that need an input predicate the frame has no fact of are left out of its Control (stages.Inputs,
from the predicates facts.Facts records). A pipelined host
(Assessor.stream) loads the next frame's Control and frees the last one on another
thread while a frame grounds (`load`, `Model.release`). The domain
heuristic makes the first model hold every possible lane change (each has its
own difference-logic variable, so they are independent), so optimisation is
switched off here; the KB's #maximize serves the command line.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field
from typing import Sequence

import clingo
from clingodl import ClingoDLTheory

from clingo import ast

from .kb import HOST_SHOW, host_statements
from .stages import PROBE, Inputs, Staged

BASE_ARGS = ["--heuristic=Domain", "--opt-mode=ignore", "--warn=none", "--models=1"]


class Late(Exception):
    """The frame's solve did not finish within its time budget."""


TAGS = {clingo.Function(name): name for name, _ in HOST_SHOW}
TAGS[clingo.Function(PROBE)] = PROBE          # a carry-only solve's probes (stages.py)


@dataclass
class Model:
    """The shown atoms of the answer set, by predicate name, each as its argument list without the
    frame (see kb.HOST_SHOW), and the DL assignment."""
    atoms: dict[str, list[list[clingo.Symbol]]]
    assignment: dict[clingo.Symbol, int]
    timings: dict[str, float] = field(default_factory=dict)   # seconds per stage
    sizes: dict[str, int] = field(default_factory=dict)       # ground program size
    program: tuple | None = field(default=None, repr=False)   # the Control, kept by solve(keep=True)
    firing: list[int] | None = None   # a carry-only solve's output statements that can fire

    def get(self, name: str) -> list[list[clingo.Symbol]]:
        return self.atoms.get(name, [])

    def release(self) -> float:
        """Free the frame's program kept by solve(keep=True); the seconds it took."""
        t0 = time.perf_counter()
        self.program = None
        return time.perf_counter() - t0


class Loaded:
    """A fresh Control with the KB's statements added (Reasoner.load), ready for a frame's facts."""

    def __init__(self, args: Sequence[str], staged: Staged, carry_only: bool = False,
                 output: Sequence[int] | None = None):
        t0 = time.perf_counter()
        self.theory = ClingoDLTheory()
        self.control = clingo.Control(args)
        self.theory.register(self.control)
        self.carry_only = carry_only
        self.staged = staged
        with ast.ProgramBuilder(self.control) as builder:
            add = builder.add
            for statement in staged.carry:
                add(statement)
            if carry_only:
                for statement in staged.probes:
                    add(statement)
            if not carry_only:
                statements = staged.output
                for i in (range(len(statements)) if output is None else output):
                    add(statements[i])
        self.seconds = time.perf_counter() - t0


class Reasoner:
    def __init__(self, clingo_args: Sequence[str] = (), statements: Sequence[ast.AST] | None = None,
                 statistics: bool = False, sagat: bool = False):
        self.args = BASE_ARGS + list(clingo_args)
        self.statements = statements if statements is not None else host_statements(sagat)
        self.staged = Staged(self.statements)     # every statement: facts without their predicates
        self.inputs = Inputs(self.statements)
        self._staged = {tuple(range(len(self.statements))): self.staged}
        # the KB's AST nodes are shared by every Control: clingo's are not safe to use from two
        # threads at once (a Control loaded ahead on one thread while a frame's own loads on another)
        self._ast = threading.Lock()
        self.statistics = statistics

    def staged_for(self, facts) -> Staged:
        """The program for a frame's facts: the statements that can fire on the input predicates
        they hold (facts.Facts.signatures; a plain list of facts: every statement), split in two
        stages. Made once per set of predicates."""
        present = getattr(facts, "signatures", None)
        if present is None:
            return self.staged
        kept = self.inputs.kept(present)
        staged = self._staged.get(kept)
        if staged is None:
            with self._ast:
                staged = Staged([self.statements[i] for i in kept], kept)
            if len(self._staged) > 64:        # a drive has a handful of sets; a long run no more
                self._staged.clear()
            self._staged[kept] = staged
        return staged

    def _loaded(self, staged: Staged, carry_only: bool, output: Sequence[int] | None) -> Loaded:
        with self._ast:
            return Loaded(self.args, staged, carry_only, output)

    def load(self, carry_only: bool = False, output: Sequence[int] | None = None, like=None) -> Loaded:
        """A Control with the KB, for one frame (solve(loaded=...)); thread-safe, so it can be
        made ahead, while another frame grounds. carry_only: the carry stage alone; output: the
        output stage's statements to ground (indices of Staged.output; None: all); like: facts
        whose input predicates decide which statements are left out (staged_for; None: none is).
        A frame whose facts hold a predicate that `like`'s do not gets a Control of its own."""
        return self._loaded(self.staged_for(like), carry_only, output)

    def solve(self, facts: Sequence[clingo.Symbol], budget_s: float | None = None,
              loaded: Loaded | None = None, keep: bool = False, carry_only: bool = False,
              want_firing: bool = False, output: Sequence[int] | None = None) -> Model:
        """Ground and solve one frame's facts, in `loaded` (else a Control loaded now). With keep,
        the model holds the Control until Model.release() (to free it on another thread).
        carry_only: the carry stage alone (its model holds what the next frame needs); with
        want_firing, the model's `firing` lists the output statements that can fire then. output:
        the output statements to ground (Staged.firing of the frame's carry stage; None: all)."""
        t0 = time.perf_counter()
        staged = self.staged_for(facts)
        if loaded is not None and loaded.carry_only and not carry_only:
            raise ValueError("a carry-only Control cannot ground the output stage")
        if loaded is not None and loaded.staged is not staged and not (
                output is None and not carry_only and staged.kept <= loaded.staged.kept):
            loaded = None         # loaded for other predicates (and not a whole program that covers these)
        if loaded is None:        # loaded now: its time counts against the budget
            loaded = self._loaded(staged, carry_only, output)
        staged = loaded.staged
        load_s = loaded.seconds
        theory, ctl = loaded.theory, loaded.control
        del loaded
        t_load = time.perf_counter()
        with ctl.backend() as backend:
            add_atom, add_rule = backend.add_atom, backend.add_rule
            for symbol in facts:
                add_rule([add_atom(symbol)])
        t1 = time.perf_counter()
        ctl.ground([("base", [])])
        theory.prepare(ctl)
        t2 = time.perf_counter()

        model, extract = _solve(ctl, theory, None if budget_s is None else budget_s - (time.perf_counter() - t0))
        t3 = time.perf_counter()
        if carry_only and want_firing:
            model.firing = staged.firing({j.number for (j,) in model.get(PROBE)})
        # "extract": copying the model's symbols out (inside the solve call, but host work)
        # "load": a fresh Control with the KB's statements (gringo's non-ground program);
        # "facts": the frame's facts through the backend
        if self.statistics:
            stats = ctl.statistics["problem"]["lp"]
            model.sizes = {"atoms": int(stats["atoms"]), "rules": int(stats["rules"])}
        t4 = time.perf_counter()
        if keep:
            model.program = (ctl, theory)
        del ctl, theory         # "free": clingo releases the frame's program (unless kept)
        t5 = time.perf_counter()
        model.timings = {"load": load_s, "facts": t1 - t_load, "ground": t2 - t1,
                         "solve": t3 - t2 - extract, "extract": extract, "free": t5 - t4}
        return model

    # -- live: the carry stage first, whatever the budget, then the output stage in the same Control

    def carry_stage(self, facts: Sequence[clingo.Symbol], loaded: Loaded) -> Model:
        """Ground and solve the carry stage of a frame in `loaded` (a carry-only Control, kept for
        output_stage): the model holds what the next frame needs, and `firing`."""
        t0 = time.perf_counter()
        theory, ctl = loaded.theory, loaded.control
        with ctl.backend() as backend:
            add_atom, add_rule = backend.add_atom, backend.add_rule
            for symbol in facts:
                add_rule([add_atom(symbol)])
        t1 = time.perf_counter()
        ctl.ground([("base", [])])
        theory.prepare(ctl)
        t2 = time.perf_counter()
        model, extract = _solve(ctl, theory, None)
        model.firing = loaded.staged.firing({j.number for (j,) in model.get(PROBE)})
        model.timings = {"load": loaded.seconds, "facts": t1 - t0, "ground": t2 - t1,
                         "solve": time.perf_counter() - t2 - extract, "extract": extract, "free": 0.0}
        return model

    def output_stage(self, loaded: Loaded, firing: Sequence[int], budget_s: float | None) -> Model:
        """After carry_stage in the same Control: ground the output statements that can fire (a
        second ground call, reading the carry stage's atoms) and solve the whole frame within
        `budget_s` (Late otherwise); the model of the whole KB."""
        t0 = time.perf_counter()
        theory, ctl = loaded.theory, loaded.control
        with self._ast, ast.ProgramBuilder(ctl) as builder:
            builder.add(_OUTPUT_PART)
            loaded.staged.add_output(builder.add, firing)
        ctl.ground([(_OUTPUT_PART.name, [])])
        theory.prepare(ctl)
        t1 = time.perf_counter()
        model, extract = _solve(ctl, theory, None if budget_s is None else budget_s - (t1 - t0))
        model.timings = {"load": 0.0, "facts": 0.0, "ground": t1 - t0,
                         "solve": time.perf_counter() - t1 - extract, "extract": extract, "free": 0.0}
        return model


_NOWHERE = ast.Location(ast.Position("<situ>", 1, 1), ast.Position("<situ>", 1, 1))
_OUTPUT_PART = ast.Program(_NOWHERE, "situ_output_stage", [])


def _solve(ctl: clingo.Control, theory, budget_s: float | None) -> tuple[Model, float]:
    """Solve a ground Control: its (last) model, and the seconds spent copying it out. With a
    budget (seconds, None: none), Late when it is used up."""
    found: list[Model] = []
    extract = [0.0]

    def on_model(m: clingo.Model) -> None:
        e0 = time.perf_counter()
        theory.on_model(m)
        atoms: dict[str, list[list[clingo.Symbol]]] = {}
        for s in m.symbols(shown=True):
            args = s.arguments
            atoms.setdefault(TAGS[args[0]], []).append(args[1:])
        assignment = dict(theory.assignment(m.thread_id))
        found.append(Model(atoms, assignment))
        extract[0] += time.perf_counter() - e0

    if budget_s is None:
        result = ctl.solve(on_model=on_model)
    else:
        if budget_s <= 0:       # grounding alone used up the budget
            raise Late()
        with ctl.solve(on_model=on_model, async_=True) as handle:
            if not handle.wait(max(0.0, budget_s)):
                handle.cancel()
                raise Late()
            result = handle.get()
    if not result.satisfiable or not found:
        raise RuntimeError("the knowledge base has no answer set for this frame (an inconsistent rule?)")
    return found[-1], extract[0]
