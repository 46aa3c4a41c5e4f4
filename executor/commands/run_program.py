"""``sous run-program PROGRAM --robot NAME``: run a compiled Flexible Program (seed 002, III.B, VI.B).

PROGRAM is a program JSON file that ``sous compile`` wrote.  It runs on the symbolic robot of the
target (depth first, left to right, candidates by preconditions then rating, parallel groups at
the same time) and the final state is checked against the program's effect.  ``--hide OBJ`` keeps
an object out of the camera's view, to see the exception handling.  Exit 0 when the run completed
with the expected final state, 1 otherwise.  (``sous run PROGRAM`` runs it in the PyBullet simulation.)
"""

from __future__ import annotations

import argparse
from pathlib import Path

__all__ = ["register", "run_run_program"]


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("run-program", help="run a compiled Flexible Program on the symbolic robot")
    parser.add_argument("program", metavar="PROGRAM", help="program JSON file (from sous compile)")
    parser.add_argument("--robot", metavar="NAME", help="target robot (default: the one it was compiled for)")
    parser.add_argument("--hide", metavar="OBJ", action="append", default=[], help="an object the camera cannot see")
    parser.add_argument("--json", action="store_true", help="print the run as JSON")
    parser.set_defaults(func=lambda args: run_run_program(args))


def run_run_program(args: argparse.Namespace) -> int:
    from executor.commands.run import read_json, run_program_file

    path = Path(args.program)
    return run_program_file(path, read_json(path), robot=args.robot, symbolic=True, scene=None,
                            hidden=tuple(args.hide), as_json=args.json)
