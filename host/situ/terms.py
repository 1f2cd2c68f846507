"""Term texts: how the output writes a KB term that holds ids (a divergence's element, an event, a
fluent, a SAGAT query), and how such a text is read back (docs/FORMATS.md, "Elements and other term
texts").

The rule: a term is written as clingo writes it, except that a string (an id from the input) is
bare when it is a plain word (ASCII letters, digits, `_`), and a JSON string otherwise:
`gap(v1,v3)`, `gap("v2,v3",v4)`, `change_lane(-2,-1,behind("car 7"))`. A text that is only a string
(a vehicle element, a SAGAT answer) is the id itself, bare whatever it holds. So every term text
reads back (`parse`), whatever the ids are.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass

PLAIN_WORD = re.compile(r"[A-Za-z0-9_]+")


def id_text(value: str) -> str:
    """An id as it is written inside a term: bare if a plain word, else a JSON string."""
    return value if PLAIN_WORD.fullmatch(value) else json.dumps(value, ensure_ascii=False)


@dataclass(frozen=True)
class Term:
    """A function term read back: its name ("" for a tuple) and arguments (str, int or Term)."""
    name: str
    args: tuple

    def __str__(self) -> str:
        return write(self)


def write(value) -> str:
    """The text of a term read back by `parse` (or built from str / int / Term): the inverse of
    `parse` on canonical texts."""
    if isinstance(value, Term):
        if not value.args and value.name:
            return value.name
        inner = ",".join(write(a) for a in value.args)
        return f"{value.name}({inner})"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    return id_text(str(value))


class TermError(ValueError):
    """A text that is no term."""


_NAME = re.compile(r"[^\s(),\"]+")
_NUMBER = re.compile(r"-?[0-9]+")


def parse(text: str):
    """A term text back as a term: a JSON string or a bare word as str, an integer as int, a
    function as Term. Bare words may hold any character but white space, `(`, `)`, `,` and `"`
    (texts written before ids were quoted read back too). Raises TermError for anything else."""
    value, at = _parse(text, _skip(text, 0))
    at = _skip(text, at)
    if at != len(text):
        raise TermError(f"unexpected {text[at:at + 10]!r} at {at} in {text!r}")
    return value


def _skip(text: str, at: int) -> int:
    while at < len(text) and text[at].isspace():
        at += 1
    return at


def _parse(text: str, at: int):
    if at >= len(text):
        raise TermError(f"a term ends early: {text!r}")
    if text[at] == '"':
        try:
            value, end = json.JSONDecoder().raw_decode(text, at)
        except json.JSONDecodeError as err:
            raise TermError(f"a bad string at {at} in {text!r}: {err.msg}") from None
        return value, end
    number = _NUMBER.match(text, at)
    if number and not (_NAME.match(text, at).end() > number.end()):
        digits = number.group()
        # a number as clingo writes it; a plain word of digits that is not one ("007") is an id
        return (int(digits) if str(int(digits)) == digits else digits), number.end()
    name = _NAME.match(text, at)
    end = name.end() if name else at
    name = name.group() if name else ""
    after = _skip(text, end)
    if after < len(text) and text[after] == "(":
        args = []
        at = _skip(text, after + 1)
        if at < len(text) and text[at] == ")":
            return Term(name, ()), at + 1
        while True:
            arg, at = _parse(text, at)
            args.append(arg)
            at = _skip(text, at)
            if at < len(text) and text[at] == ",":
                at = _skip(text, at + 1)
                continue
            if at < len(text) and text[at] == ")":
                return Term(name, tuple(args)), at + 1
            raise TermError(f"expected ',' or ')' at {at} in {text!r}")
    if not name:
        raise TermError(f"no term at {at} in {text!r}")
    return name, end


def try_parse(text: str):
    """`parse`, or None when the text is no term."""
    try:
        return parse(text)
    except (TermError, RecursionError):
        return None
