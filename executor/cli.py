"""The ``sous`` command line: a thin shell over the Python API (DESIGN.md, "Contracts").

Each sub-command lives in its own module of :mod:`executor.commands` and exposes
``register(subparsers)``, which adds its parser and sets ``func`` to a function taking the parsed
arguments and returning the exit code.  Errors that users cause (bad text, files, scenes) are
reported as one clear message and exit code 2, never as a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

from executor import commands

__all__ = ["main", "build_parser", "UsageError"]


class UsageError(Exception):
    """A problem with what the user gave; printed without a traceback, exit code 2."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="sous",
        description="Recipes and demonstrations to two-hand robot plans, grounded in simulation.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        module = importlib.import_module(f"{commands.__name__}.{info.name}")
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("sous: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except Exception as exc:  # noqa: BLE001 - the CLI reports, the API raises
        from executor.errors import user_error_message

        message = user_error_message(exc)
        if message is None:
            raise
        print(f"sous: {message}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
