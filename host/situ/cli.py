"""The `situ` command line: one subcommand per module in situ.commands."""

from __future__ import annotations

import argparse
import importlib
import sys

# Each name is a module situ.commands.<name> with register(subparsers).
COMMANDS = ["run", "facts", "explain", "bench", "simulate", "ros", "batch", "report", "sagat"]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="situ",
        description="Assess a driver's situation awareness (L1-L3) frame by frame.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMANDS:
        try:
            module = importlib.import_module(f"situ.commands.{name}")
        except ModuleNotFoundError as err:
            if err.name == f"situ.commands.{name}":
                continue  # that command is not part of this installation
            raise
        module.register(sub)
    return parser


def innermost_parser(parser: argparse.ArgumentParser, args: argparse.Namespace) -> argparse.ArgumentParser:
    """The parser of the (sub)subcommand that `args` were parsed for (`situ sagat plan`: plan's)."""
    while True:
        action = next((a for a in parser._actions if isinstance(a, argparse._SubParsersAction)), None)
        name = getattr(args, action.dest, None) if action is not None else None
        if name not in (action.choices if action is not None else {}):
            return parser
        parser = action.choices[name]


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    """The parsed command line; an option the subcommand does not know is reported with the
    subcommand's usage (`usage: situ run ...`), not the top-level one (exit status 2)."""
    parser = build_parser()
    args, extras = parser.parse_known_args(argv)
    if extras:
        innermost_parser(parser, args).error(f"unrecognized arguments: {' '.join(extras)}")
    return args


def main(argv: list[str] | None = None) -> int:
    from .isolated import KBError

    from .paths import problem as path_problem

    args = parse_args(argv)
    problem = path_problem(args)   # every command's path options (outputs, --answers): one rule, before any work
    if problem:
        print(problem, file=sys.stderr)
        return 2
    try:
        return int(args.func(args) or 0)
    except BrokenPipeError:  # e.g. `situ run ... | head`
        sys.stderr.close()
        return 0
    except KBError as err:   # the knowledge base does not load: clingo's messages, nothing else
        print(str(err), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("situ: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
