"""The KB split along the carried state, and what of it a frame needs grounded (docs/KB.md, DESIGN).

What a frame hands the next (Assessor._carry reads holds_at/4, sense/2 and memory/3 of a model)
depends on part of the KB only: the rules that derive those predicates and, transitively, every
predicate their bodies mention. That is the **carry stage**; it is ground and solved for every
frame, in order. The other rules are the **output stage**: they read the frame's facts and the carry
stage's atoms, and no later frame reads what they derive, so output stages of different frames are
independent (they can run ahead, in other processes, or be left out when a frame is late).

The split is computed from the rules themselves (which predicates each derives and reads), so a
domain expert's new rule lands in the right stage with no host change.

What a frame needs grounded is decided by what its carry stage derives: for every distinct
positive body atom of the output stage over a predicate the carry stage completes (or an input),
the carry stage gets a probe rule `situ_fires(J) :- atom.` (gringo evaluates it). A statement of the
output stage can fire only if each of its positive body atoms has a probe that fired, or a
predicate that another statement that can fire derives; the others are left out, which leaves the
ground program as it is (gringo would ground nothing for them). E.g. before any lane-change task
(no holds_at(W,curr_task(change_lane),true,T)) the lane-change projection is not ground.

Before either stage, a frame's program leaves out what its input facts cannot make fire at all
(Inputs): the statements that need an input predicate the frame has no fact of, e.g. the gaze
stream's rules on a drive without one.
"""

from __future__ import annotations

from typing import Iterable, Sequence

import clingo
from clingo import ast

CARRIED = frozenset({("holds_at", 4), ("sense", 2), ("memory", 3)})   # what Assessor._carry reads
_DIRECTIVES = (ast.ASTType.Program, ast.ASTType.Definition, ast.ASTType.Defined, ast.ASTType.ShowSignature,
               ast.ASTType.TheoryDefinition, ast.ASTType.Comment, ast.ASTType.External, ast.ASTType.ProjectSignature)


def signatures(node) -> set[tuple[str, int]]:
    """The predicates of every atom under an AST node."""
    found: set[tuple[str, int]] = set()

    class Visit(ast.Transformer):
        def visit_SymbolicAtom(self, atom):
            term = atom.symbol
            if term.ast_type == ast.ASTType.Function and not term.external:
                found.add((term.name, len(term.arguments)))
            elif term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function:
                found.add((term.symbol.name, len(term.symbol.arguments)))
            return atom

    Visit()(node)
    return found


def head_and_body(statement) -> tuple[set, set]:
    """The predicates a statement derives, and those it reads (the conditions of a head included)."""
    if statement.ast_type == ast.ASTType.Rule:
        head = statement.head
        if head.ast_type == ast.ASTType.Literal:
            derives = signatures(head)
            reads = set()
        else:                           # a choice, disjunction or theory atom: conditions are read
            derives, reads = set(), set()
            for element in getattr(head, "elements", []):
                literal = getattr(element, "literal", None)
                if literal is not None:
                    derives |= signatures(literal)
                for condition in getattr(element, "condition", []):
                    reads |= signatures(condition)
            if head.ast_type == ast.ASTType.TheoryAtom:
                reads |= signatures(head)
        for literal in statement.body:
            reads |= signatures(literal)
        return derives, reads
    if statement.ast_type == ast.ASTType.Heuristic:
        return set(), signatures(statement.atom) | set().union(*(signatures(b) for b in statement.body))
    if statement.ast_type in (ast.ASTType.ShowTerm, ast.ASTType.Minimize):
        return set(), set().union(*(signatures(b) for b in statement.body))
    return set(), set()                 # #const, #defined, #theory, #program, #show p/n: in both stages


def needed(parts: Sequence[tuple[set, set]], need: Iterable[tuple[str, int]], chosen: Iterable[int] = ()) -> set[int]:
    """The statements (indices of `parts`, each head_and_body's pair) that the predicates `need` and
    the statements `chosen` rest on: `chosen`, every statement deriving a predicate needed, and so on
    through what those read."""
    need, chosen = set(need), set(chosen)
    for i in chosen:
        need |= parts[i][1]
    grown = True
    while grown:
        grown = False
        for i, (derives, reads) in enumerate(parts):
            if i not in chosen and derives & need:
                chosen.add(i)
                need |= reads
                grown = True
    return chosen


def split(statements: Sequence[ast.AST], carried: Iterable[tuple[str, int]] = CARRIED):
    """(carry stage, output stage, the predicates the carry stage derives); directives in both."""
    parts = [head_and_body(s) for s in statements]
    carry = needed(parts, carried)
    derived = set().union(*(parts[i][0] for i in carry))
    carry_stage, output_stage = [], []
    for i, s in enumerate(statements):
        derives, reads = parts[i]
        if i in carry:
            carry_stage.append(s)
        elif derives:
            output_stage.append(s)
        elif not reads:                 # a directive: both
            carry_stage.append(s)
            output_stage.append(s)
        elif reads <= derived and s.ast_type == ast.ASTType.ShowTerm:
            carry_stage.append(s)
        else:
            output_stage.append(s)
    return carry_stage, output_stage, derived


def positive_patterns(statement) -> list[tuple[tuple[str, int], tuple[tuple[int, clingo.Symbol], ...]]]:
    """Each plain positive body atom of a statement: its predicate and its ground arguments
    (position, value), e.g. holds_at(W,curr_task(change_lane),true,T) -> ((1, curr_task(change_lane)),
    (2, true)). A ground instance of the statement needs, for each, an atom with those arguments."""
    found = []
    for literal in getattr(statement, "body", ()):
        if not (literal.ast_type == ast.ASTType.Literal and literal.sign == ast.Sign.NoSign
                and literal.atom.ast_type == ast.ASTType.SymbolicAtom):
            continue
        term = literal.atom.symbol
        if term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function:
            sym = term.symbol
            found.append(((sym.name, len(sym.arguments)), tuple(enumerate(sym.arguments))))
        elif term.ast_type == ast.ASTType.Function and not term.external:
            ground = []
            for k, argument in enumerate(term.arguments):
                value = _ground_value(argument)
                if value is not None:
                    ground.append((k, value))
            found.append(((term.name, len(term.arguments)), tuple(ground)))
    return found


def _ground_value(term) -> clingo.Symbol | None:
    """The symbol of a ground term of the AST (a constant, a number, f(a,1)), or None."""
    if term.ast_type == ast.ASTType.SymbolicTerm:
        return term.symbol
    if term.ast_type == ast.ASTType.Function and not term.external:
        args = [_ground_value(a) for a in term.arguments]
        if all(a is not None for a in args):
            return clingo.Function(term.name, args)
    return None


class Inputs:
    """What of the KB a frame's input facts can make fire, decided by which input predicates they
    hold at all. An input predicate is one the KB reads and no statement derives (sensed/6,
    gaze_segment/4, ...). A statement with a plain positive body atom over an input predicate that
    has no fact in the frame, or over a predicate that only such statements derive, grounds to
    nothing: it is left out of the frame's program, which leaves the ground program as it is and
    saves gringo its fixed cost per statement (e.g. the gaze stream's rules on a drive without one).
    A frame without the host's record of its predicates (a plain list of facts) gets every statement."""

    def __init__(self, statements: Sequence[ast.AST]):
        parts = [head_and_body(s) for s in statements]
        derived = set().union(*(d for d, _ in parts))
        self.always: set = set()          # predicates a directive makes possible (#external)
        for s in statements:
            if s.ast_type == ast.ASTType.External:
                self.always |= signatures(s.atom)
        self.derives = [d for d, _ in parts]
        self.needs = [{sig for sig, _ in positive_patterns(s)} for s in statements]
        self.inputs = frozenset(set().union(*self.needs) - derived - self.always)
        self._kept: dict[frozenset, tuple[int, ...]] = {}

    def kept(self, present: Iterable[tuple[str, int]]) -> tuple[int, ...]:
        """The statements (indices) that can fire when the input predicates with facts are those
        of `present` (other predicates in it are ignored): a statement needs each predicate of
        its plain positive body atoms to have facts or to be derived by a statement that can fire."""
        key = frozenset(present) & self.inputs
        found = self._kept.get(key)
        if found is None:
            possible = set(key) | self.always
            chosen = [False] * len(self.needs)
            grown = True
            while grown:
                grown = False
                for i, needs in enumerate(self.needs):
                    if not chosen[i] and needs <= possible:
                        chosen[i] = True
                        new = self.derives[i] - possible
                        if new:
                            possible |= new
                            grown = True
            if len(self._kept) > 64:          # a drive has a handful of sets
                self._kept.clear()
            found = self._kept[key] = tuple(i for i, c in enumerate(chosen) if c)
        return found


class Staged:
    """The host's program in two stages: the carry stage's statements (with the directives), the
    output stage's, and the probes that tell which output statements can fire on a frame.
    `kept`: which of the whole KB's statements these are (Inputs.kept; None: all of them)."""

    def __init__(self, statements: Sequence[ast.AST], kept: Iterable[int] | None = None):
        self.kept = frozenset(range(len(statements)) if kept is None else kept)
        carry, output, self.carry_derived = split(statements)
        self.carry = tuple(carry)
        self.output = tuple(s for s in output if s.ast_type not in _DIRECTIVES)
        heads_reads = [head_and_body(s) for s in self.output]
        self.derives = [d for d, _ in heads_reads]
        self.patterns = [positive_patterns(s) for s in self.output]
        self.output_derived = set().union(*self.derives) if self.derives else set()

        # the probes: one rule per distinct positive body atom of the output stage over a
        # predicate the carry stage completes (or an input), `situ_fires(J)` when some atom
        # matches its ground arguments; ground with the carry stage, evaluated by gringo
        keys: dict = {}
        self.needs: list[list[tuple]] = []
        for patterns in self.patterns:
            needs = []
            for sig, ground in patterns:
                if sig in self.output_derived:
                    needs.append((sig, None))
                else:
                    needs.append((sig, keys.setdefault((sig, ground), len(keys))))
            self.needs.append(needs)
        text = []
        for (sig, ground), j in keys.items():
            values = dict(ground)
            args = [str(values[k]) if k in values else f"X{k}" for k in range(sig[1])]
            atom = f"{sig[0]}({','.join(args)})" if sig[1] else sig[0]
            text.append(f"{PROBE}({j}) :- {atom}.")
        text.append(f"#show ({PROBE},J) : {PROBE}(J).")
        probes: list[ast.AST] = []
        ast.parse_string("\n".join(text), probes.append)
        self.probes = tuple(p for p in probes if p.ast_type != ast.ASTType.Program)

    def add_output(self, add, chosen: Sequence[int] | None = None) -> None:
        """Add the output stage's statements (all, or the indices `chosen`) to a ProgramBuilder."""
        for i in (range(len(self.output)) if chosen is None else chosen):
            add(self.output[i])

    def firing(self, fires) -> list[int]:
        """The output statements that can fire (indices of self.output), given the probes that
        fired (`fires`: the J of the carry stage's situ_fires(J)): a statement needs, for each of
        its positive body atoms, an atom with its ground arguments among the carry stage's
        (complete) atoms, or a predicate that an output statement which can fire derives."""
        possible: set = set()
        chosen = [False] * len(self.output)
        grown = True
        while grown:
            grown = False
            for i, needs in enumerate(self.needs):
                if chosen[i]:
                    continue
                if all((j in fires) if j is not None else (sig in possible) for sig, j in needs):
                    chosen[i] = True
                    new = self.derives[i] - possible
                    if new:
                        possible |= new
                        grown = True
        return [i for i, c in enumerate(chosen) if c]


PROBE = "situ_fires"


