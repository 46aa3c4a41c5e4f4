"""``sous run PLAN.json``: execute a plan in simulation and report (seed 000, 3.4 and 4.2)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from executor.commands.plan import SCENE_FILE

__all__ = ["register", "load_plan_file", "execute_and_print", "scene_beside"]


def load_plan_file(path: Path) -> Any:
    """A plan from a JSON file (as ``Plan.to_json`` writes it); bad files raise ValueError."""
    from kb.model import Plan

    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ValueError(f"{path}: cannot read the plan file ({exc.strerror or exc})") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(
            f"{path}:{exc.lineno}: not valid JSON ({exc.msg}); give a plan written by `sous plan --json`"
        ) from None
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
    path = Path(args.plan)
    plan = load_plan_file(path)
    if args.scene is None and (beside := scene_beside(path, plan)) is not None:
        args.scene = str(beside)
    return execute_and_print(plan, args)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "run",
        help="execute a plan in the PyBullet simulation and check it",
        description="Ground a plan (JSON from `sous plan --json`) in simulation: "
        "ArUco perception, grasp poses by priority, IK, RRT-Connect.",
    )
    parser.add_argument("plan", help="plan JSON file")
    add_execution_options(parser, scene_default="the plan's scene")
    parser.set_defaults(func=_run)


def add_execution_options(parser: argparse.ArgumentParser, scene_default: str) -> None:
    """The options every command that runs a plan in simulation takes (``sous run``, ``sous cook``)."""
    parser.add_argument("--scene", help=f"scene name or YAML file (default: {scene_default})")
    parser.add_argument("--robot", help="robot name or YAML file (default: the scene's robot)")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.add_argument("--video", metavar="F.gif", help="write frames of a scene camera as a GIF")
    parser.add_argument("--seed", type=int, default=0, help="random seed for execution (default 0)")
