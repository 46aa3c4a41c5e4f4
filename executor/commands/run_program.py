"""``sous run-program PROGRAM --robot NAME``: run a compiled Flexible Program (seed 002, III.B, VI.B).

PROGRAM is a program JSON file that ``sous compile`` wrote.  It runs on the symbolic robot of the
target (depth first, left to right, candidates by preconditions then rating, parallel groups at
the same time) and the final state is checked against the program's effect.  ``--hide OBJ`` keeps
an object out of the camera's view, to see the exception handling.  Exit 0 when the run completed
with the expected final state, 1 otherwise.  (``sous run PROGRAM`` runs it in the PyBullet simulation.)
"""

from __future__ import annotations

import argparse
import json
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
    from executor.program_run import SymbolicRobot, run_program
    from kb.program import Program

    path = Path(args.program)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}:{exc.lineno}: not a program JSON file ({exc.msg})") from None
    program = Program.from_json(data)
    robot_name = args.robot or program.robot
    if robot_name != program.robot:
        raise ValueError(f"{path}: the program was compiled for {program.robot}, not {robot_name}; "
                         f"compile it again with --robot {robot_name}")
    run = run_program(program, SymbolicRobot(robot_name, program.pre, hidden=args.hide))
    if args.json:
        print(json.dumps(run.to_json(), indent=1))
    else:
        for s in run.steps:
            print(f"{s.start:7.2f}-{s.end:7.2f}  {s.command:<10} {s.name}")
        print(run.summary())
    return 0 if run.success else 1
