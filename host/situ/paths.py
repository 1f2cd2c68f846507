"""Where a command reads and writes: one rule for every path option of every command.

A command declares its path options (`declare(parser, out=FILE, out_bag=EITHER, answers=INPUT)`);
`situ.cli.main` checks them all before the command runs, so a path that cannot be used is one line
on standard error and exit status 2, before any work (docs/INTERFACES.md).

Outputs: situ creates no folder but the output itself (`situ batch --out DIR`, a ROS 2 bag
directory). The folder an output goes into must exist and be writable; a file output must not be
a directory, a folder output must not be a file. Inputs (INPUT): an existing file. (Recordings
have checks of their own: `situ.commands.run.recording_problem`.)
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

#: What an output path names: a file, a folder the command creates or fills, or either (a bag:
#: NAME.bag is a file, a ROS 2 bag is a folder).
FILE, DIRECTORY, EITHER = "file", "directory", "file or directory"
#: An input file that must exist.
INPUT = "input file"
KINDS = (FILE, DIRECTORY, EITHER, INPUT)


def declare(parser: argparse.ArgumentParser, **kinds: str) -> None:
    """Say which of `parser`'s options (by dest) are paths, and of which kind."""
    dests = {a.dest for a in parser._actions}
    for dest, kind in kinds.items():
        if kind not in KINDS:
            raise ValueError(f"unknown path kind {kind!r}")
        if dest not in dests:
            raise ValueError(f"{parser.prog} has no option {dest!r}")
    parser.set_defaults(paths={**parser._defaults.get("paths", {}), **kinds}, paths_prog=parser.prog,
                        paths_options={a.dest: (a.option_strings or [a.metavar or a.dest])[-1]
                                       for a in parser._actions})


def output_problem(path: str | os.PathLike, kind: str = FILE) -> str | None:
    """Why `path` cannot be written as an output of `kind` (its folder is missing, not a folder or
    not writable; it is a folder where a file is wanted, or the other way round), or None."""
    if str(path) == "-":
        return None               # standard output
    out = Path(path)
    parent = out.parent
    if kind == FILE and out.is_dir():
        return f"cannot write {path}: it is a directory"
    if kind == DIRECTORY and out.exists() and not out.is_dir():
        return f"cannot write {path}: it is a file, not a directory"
    if not parent.exists():
        return f"cannot write {path}: no such directory {parent}"
    if not parent.is_dir():
        return f"cannot write {path}: {parent} is not a directory"
    if not os.access(parent, os.W_OK | os.X_OK) and not (out.exists() and os.access(out, os.W_OK)):
        return f"cannot write {path}: no permission to write in {parent}"
    return None


def input_problem(path: str | os.PathLike) -> str | None:
    """Why `path` cannot be read as an input file, or None."""
    p = Path(path)
    if not p.exists():
        return f"{path}: no such file"
    if p.is_dir():
        return f"{path}: is a directory, not a file"
    if not os.access(p, os.R_OK):
        return f"{path}: no permission to read it"
    return None


def problem(args: argparse.Namespace) -> str | None:
    """The first declared path of the parsed `args` that cannot be used, as the command says it
    (`situ run: cannot write nodir/x.jsonl: no such directory nodir`, `situ sagat score: --answers
    nope.csv: no such file`), or None."""
    options = getattr(args, "paths_options", {})
    for dest, kind in (getattr(args, "paths", None) or {}).items():
        value = getattr(args, dest, None)
        if value is None or value == "":
            continue
        if kind == INPUT:
            why = input_problem(value)
            why = why and f"{options.get(dest, dest)} {why}"
        else:
            why = output_problem(value, kind)
        if why:
            return f"{args.paths_prog}: {why}"
    return None
