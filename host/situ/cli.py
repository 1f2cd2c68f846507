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


def main(argv: list[str] | None = None) -> int:
    from .isolated import KBError

    args = build_parser().parse_args(argv)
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
