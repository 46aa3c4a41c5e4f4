"""``sous run FILE``: execute a plan in simulation and report (seed 000, 3.4 and 4.2), or run a
compiled Flexible Program there (seed 002, VI.B).

FILE is a plan (``sous plan --json``, schema ``sous.plan/1``) or a program (``sous compile``, schema
``sous.program/1``).  A program runs on its target's arms in a PyBullet world of ``--scene``
(default ``table-setting``), depth first, left to right, its parallel groups at the same time, and
its effect is checked against what geometry and contact say; ``--symbolic`` runs it on the
target's symbolic robot instead (as ``sous run-program``).  Exit 0 when the run completed with the
expected final state, 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from executor.commands.plan import SCENE_FILE

__all__ = ["register", "read_json", "load_plan_file", "run_program_file", "execute_and_print", "scene_beside"]


PROGRAM_SCENE = "table-setting"
"""The scene a program runs in when ``--scene`` names none (the scene of the table-setting demonstrations)."""


def read_json(path: Path) -> Any:
    """A JSON file's content; an unreadable or malformed file raises ValueError naming it."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ValueError(f"{path}: cannot read the file ({exc.strerror or exc})") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(
            f"{path}:{exc.lineno}: not valid JSON ({exc.msg}); give a plan written by `sous plan --json` "
            "or a program written by `sous compile`"
        ) from None


def load_plan_file(path: Path, data: Any = None) -> Any:
    """A plan from a JSON file (as ``Plan.to_json`` writes it; ``data``: the file already read);
    bad files raise ValueError."""
    from kb.model import Plan

    if data is None:
        data = read_json(path)
    try:
        return Plan.from_json(data)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
    except (KeyError, TypeError, AttributeError, IndexError) as exc:
        raise ValueError(
            f"{path}: not a sous plan ({type(exc).__name__}: {exc}); expected the JSON of kb.model.Plan"
        ) from None


def execute_and_print(plan: Any, args: argparse.Namespace, extra: dict[str, Any] | None = None) -> int:
    """Run a plan in the scene and robot of ``args`` (or the plan's), print the report, exit code."""
    from executor.run import execute
    from kb.scene import load_robot, load_scene

    scene = load_scene(args.scene or plan.scene or "kitchen")
    robot = load_robot(getattr(args, "robot", None) or scene.robot)
    report = execute(plan, scene, robot, seed=args.seed, video=args.video)
    if args.json:
        data = report.to_json()
        if extra:
            data = {**extra, **data}
        print(json.dumps(data, indent=2))
    else:
        print(report.summary())
    return 0 if report.success else 1


def scene_beside(path: Path, plan: Any) -> Path | None:
    """The scene file saved beside a plan file for it (``sous plan --foon --out`` writes the scene
    it generated), when there is one of the plan's scene name."""
    from kb.scene import load_scene

    beside = path.parent / SCENE_FILE
    return beside if beside.is_file() and load_scene(beside).name == plan.scene else None


def _run(args: argparse.Namespace) -> int:
    from kb.program import PROGRAM_SCHEMA

    path = Path(args.plan)
    data = read_json(path)
    if isinstance(data, dict) and data.get("schema") == PROGRAM_SCHEMA:
        if args.video and args.symbolic:
            raise ValueError("--video records the simulation; the symbolic robot has none (leave out --symbolic)")
        return run_program_file(path, data, robot=args.robot, symbolic=args.symbolic, scene=args.scene,
                                seed=args.seed, as_json=args.json, video=args.video)
    if args.symbolic:
        raise ValueError(f"{path}: --symbolic runs a program (from `sous compile`), and this is a plan")
    plan = load_plan_file(path, data)
    if args.scene is None and (beside := scene_beside(path, plan)) is not None:
        args.scene = str(beside)
    return execute_and_print(plan, args)


def run_program_file(path: Path, data: dict[str, Any], *, robot: str | None, symbolic: bool, scene: str | None,
                     seed: int = 0, hidden: tuple[str, ...] = (), as_json: bool = False,
                     video: str | None = None) -> int:
    """Run a compiled program (seed 002, VI.B) in the simulation, or on the symbolic robot
    (``symbolic``; ``hidden``: objects its camera cannot see); print its leaves as they ran, where
    the objects ended and the check (``sous run`` and ``sous run-program``)."""
    from executor.program_run import SymbolicRobot, run_program
    from kb.program import Program, ProgramError

    try:
        program = Program.from_json(data)
    except (ProgramError, KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: not a sous program ({exc}); expected the JSON `sous compile` writes") from None
    if robot is not None and robot != program.robot:
        raise ValueError(f"{path}: the program was compiled for {program.robot}, not {robot}; "
                         f"compile it again with --robot {robot}")
    places: dict[str, str] = {}
    if symbolic:
        run = run_program(program, SymbolicRobot(program.robot, program.pre, hidden=hidden))
    else:
        from executor.program_sim import run_in_simulation

        run, places, _ = run_in_simulation(program, scene or PROGRAM_SCENE, seed=seed, video=video)
    if as_json:
        print(json.dumps({**run.to_json(), "places": places, **({"video": video} if video else {})}, indent=1))
    else:
        for step in run.steps:
            print(f"{step.start:7.2f}-{step.end:7.2f}  {step.command:<10} {step.name}")
        if places:
            print("objects: " + ", ".join(f"{o} at {p}" for o, p in sorted(places.items())))
        print(run.summary())
        if video is not None:
            print(f"wrote {video}")
    return 0 if run.success else 1


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "run",
        help="execute a plan or a compiled program in the PyBullet simulation and check it",
        description="Ground a plan (JSON from `sous plan --json`) in simulation: "
        "ArUco perception, grasp poses by priority, IK, RRT-Connect; or run a Flexible Program "
        "(JSON from `sous compile`) on its robot there.",
    )
    parser.add_argument("plan", metavar="FILE", help="plan JSON file, or program JSON file (from sous compile)")
    add_execution_options(parser, scene_default=f"the plan's scene; {PROGRAM_SCENE} for a program")
    parser.add_argument("--symbolic", action="store_true",
                        help="run a program on its target's symbolic robot, not in the simulation")
    parser.set_defaults(func=_run)


def add_execution_options(parser: argparse.ArgumentParser, scene_default: str) -> None:
    """The options every command that runs a plan in simulation takes (``sous run``, ``sous cook``)."""
    parser.add_argument("--scene", help=f"scene name or YAML file (default: {scene_default})")
    parser.add_argument("--robot", help="robot name or YAML file (default: the scene's robot)")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.add_argument("--video", metavar="F.gif", help="write frames of a scene camera as a GIF")
    parser.add_argument("--seed", type=int, default=0, help="random seed for execution (default 0)")
