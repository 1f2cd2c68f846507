"""Loading the knowledge base (kb/main.lp) for the host.

The KB is parsed once per process and rewritten for clingo-dl (its &diff
atoms become the theory's own), and kept as program text of the KB alone:
each frame's Control adds that text and then the frame's facts through the
backend, so no input ever becomes program text.
"""

from __future__ import annotations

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


@lru_cache(maxsize=8)
def rewritten_program(path: str | None = None) -> str:
    """The KB (main.lp and its includes, or any .lp file) rewritten for clingo-dl, as text."""
    theory = ClingoDLTheory()
    out: list[str] = []
    files = [str(path or main_file())]

    def keep(stm: ast.AST) -> None:
        if stm.ast_type != ast.ASTType.Comment:
            out.append(str(stm))

    ast.parse_files(files, lambda stm: theory.rewrite_ast(stm, keep))
    return "\n".join(out) + "\n"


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
