"""Loading the knowledge base (kb/main.lp) for the host.

The KB is parsed once per process and rewritten for clingo-dl (its &diff
atoms become the theory's own); each frame's Control gets those statements
and then the frame's facts through the backend, so no input ever becomes
program text.
"""

from __future__ import annotations

import difflib
import itertools
import os
import re
from functools import lru_cache
from pathlib import Path

from clingo import ast
from clingodl import ClingoDLTheory


def kb_dir() -> Path:
    """The KB directory: $SITU_KB, or kb/ of this checkout."""
    env = os.environ.get("SITU_KB")
    return Path(env) if env else Path(__file__).resolve().parents[2] / "kb"


def main_file() -> Path:
    return kb_dir() / "main.lp"


# What the host drains from a model (main.lp's #show serves the command line): each atom is shown
# as a tuple (name, arguments without the frame), so the host reads the name by comparing one
# symbol instead of decoding it, and never unpacks an atom twice.
# These are the KB's output interface (documented in docs/KB.md): the contract's structure, not its
# vocabulary; the kinds, levels, fluents and events inside them are decoded generically.
HOST_SHOW = [("at", 7), ("rel_long", 4), ("rel_lane", 4), ("rel_order", 4), ("gap_size", 4), ("gap_lane", 4),
             ("holds_at", 4), ("occurs_at", 3), ("possible", 3), ("divergence", 4), ("score", 3),
             ("attention_target", 2), ("relevant", 2), ("vehicle_status", 3), ("ego_lane_change", 5),
             ("sense", 2), ("memory", 3), ("because", 4), ("detail", 6), ("sagat", 5), ("value_unit", 3),
             ("gaze_target", 2)]
_SHOWS = (ast.ASTType.ShowSignature, ast.ASTType.ShowTerm)

# Rule files of the KB that the host grounds only when a consumer asks for their output (main.lp
# includes them all, so `python -m clingodl kb/main.lp facts.lp` answers everything): the file,
# relative to the KB directory, and the HOST_SHOW predicates only it derives.
ON_REQUEST = {"sagat": ("tasks/sagat.lp", {("sagat", 5)})}


class _NameAnonymous(ast.Transformer):
    """Gives each anonymous variable `_` of a literal its own name (_Anon0, _Anon1, ...)."""

    def __init__(self) -> None:
        self.count = itertools.count()

    def visit_Variable(self, variable: ast.AST) -> ast.AST:
        if variable.name != "_":
            return variable
        return ast.Variable(variable.location, f"_Anon{next(self.count)}")


def name_anonymous_variables(statement: ast.AST) -> ast.AST:
    """The statement with the anonymous variables of its positive body atoms named.

    gringo projects an atom with an anonymous variable, e.g. next(W,E,_,T), into
    an auxiliary predicate it computes in full, for every such pattern in the
    program, even when the rest of the body matches nothing; a named variable
    is just bound. Same answer sets (a `_` in a positive atom is existentially
    quantified either way; those in negative literals and aggregates stay),
    13-19% less grounding on the benchmark's frames (see benchmarks/RESULTS.md)."""
    body = getattr(statement, "body", None)
    if not body or statement.ast_type not in _RULE_LIKE:
        return statement
    rename = _NameAnonymous()
    named = [rename(lit) if (lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.NoSign
                             and lit.atom.ast_type == ast.ASTType.SymbolicAtom) else lit
             for lit in body]
    return statement.update(body=named)


_RULE_LIKE = (ast.ASTType.Rule, ast.ASTType.ShowTerm, ast.ASTType.Heuristic, ast.ASTType.Minimize)


@lru_cache(maxsize=8)
def rewritten_statements(path: str | None = None, host_show: bool = False,
                         name_anonymous: bool = True) -> tuple[ast.AST, ...]:
    """The KB (main.lp and its includes, or any .lp file) parsed and rewritten for clingo-dl.

    Adding these statements to a Control with a ProgramBuilder costs a fifth
    of parsing the text again. With host_show, the KB's #show statements give
    way to HOST_SHOW. With name_anonymous (the default), the anonymous
    variables of positive body atoms are named (see name_anonymous_variables)."""
    theory = ClingoDLTheory()
    out: list[ast.AST] = []

    def keep(stm: ast.AST) -> None:
        if stm.ast_type == ast.ASTType.Comment:
            return
        if host_show and stm.ast_type in _SHOWS:
            return
        out.append(name_anonymous_variables(stm) if name_anonymous else stm)

    ast.parse_files([str(path or main_file())], lambda stm: theory.rewrite_ast(stm, keep))
    if host_show:
        shows = ["#show."]
        for name, arity in HOST_SHOW:
            args = [f"V{i}" for i in range(arity)]
            shows.append(f"#show ({name},{','.join(args[:-1])}) : {name}({','.join(args)}).")
        ast.parse_string("\n".join(shows), out.append)
    return tuple(out)


def host_statements(sagat: bool = False, path: str | None = None) -> tuple[ast.AST, ...]:
    """The statements the host grounds for a frame: the KB with the host's #show, less the rule
    files of ON_REQUEST that were not asked for (sagat: kb/tasks/sagat.lp and its shown atoms)."""
    return _host_statements(sagat, path)


@lru_cache(maxsize=8)
def _host_statements(sagat: bool, path: str | None) -> tuple[ast.AST, ...]:
    statements = rewritten_statements(path, host_show=True)
    asked = {"sagat": sagat}
    left_out: set[str] = set()
    hidden: set[tuple[str, int]] = set()
    base = Path(path).parent if path else kb_dir()
    for name, (file, shown) in ON_REQUEST.items():
        if not asked[name]:
            left_out.add(str((base / file).resolve()))
            hidden |= shown
    if not left_out:
        return statements

    def keep(statement: ast.AST) -> bool:
        where = statement.location.begin.filename
        if where not in ("<string>", "<unknown>") and str(Path(where).resolve()) in left_out:
            return statement.ast_type == ast.ASTType.Program     # a file's #program base. is harmless
        if statement.ast_type == ast.ASTType.ShowTerm and hidden:
            return not any((lit.atom.symbol.name, len(lit.atom.symbol.arguments)) in hidden
                           for lit in statement.body if lit.ast_type == ast.ASTType.Literal
                           and lit.atom.ast_type == ast.ASTType.SymbolicAtom
                           and lit.atom.symbol.ast_type == ast.ASTType.Function)
        return True

    return tuple(s for s in statements if keep(s))


def rewritten_program(path: str | None = None, host_show: bool = False, name_anonymous: bool = True) -> str:
    """The same as program text (for tests and the command line)."""
    return "\n".join(str(s) for s in rewritten_statements(path, host_show, name_anonymous)) + "\n"


_CONST = re.compile(r"^\s*#const\s+([a-z][A-Za-z0-9_]*)\s*=\s*(-?\d+)\s*\.", re.M)


def kb_constants() -> dict[str, int]:
    """The default value of every #const of the KB (its tuning knobs)."""
    consts: dict[str, int] = {}
    for file in sorted(kb_dir().rglob("*.lp")):
        if "tests" in file.relative_to(kb_dir()).parts:
            continue
        for name, value in _CONST.findall(file.read_text(encoding="utf-8")):
            consts[name] = int(value)
    return consts


class UnknownConstant(ValueError):
    """A -c NAME=VALUE names no #const of the KB."""


def check_consts(consts: dict[str, int]) -> None:
    """Every name must be a #const of the KB (clingo would silently ignore an unknown -c)."""
    known = kb_constants()
    for name in sorted(consts):
        if name not in known:
            close = difflib.get_close_matches(name, list(known), n=5, cutoff=0.6)
            hint = f"; did you mean {', '.join(close)}?" if close else f"; the KB's constants: {', '.join(sorted(known))}"
            raise UnknownConstant(f"-c {name}: the knowledge base has no #const {name}{hint}")
