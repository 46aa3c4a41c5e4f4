"""``sous run PLAN.json``: execute a plan in simulation and report (seed 000, 3.4 and 4.2)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

__all__ = ["register"]


def _run(args: argparse.Namespace) -> int:
    from executor.run import execute
    from kb.model import Plan
    from kb.scene import load_robot, load_scene

    path = Path(args.plan)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ValueError(
            f"{path}:{exc.lineno}: not valid JSON ({exc.msg}); give a plan written by `sous plan --json`"
        ) from None
    plan = Plan.from_json(data)
    scene = load_scene(args.scene or plan.scene or "kitchen")
    robot = load_robot(args.robot or scene.robot)
    report = execute(plan, scene, robot, seed=args.seed, video=args.video)
    if args.json:
        print(json.dumps(report.to_json(), indent=2))
    else:
        print(report.summary())
    return 0 if report.success else 1


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "run",
        help="execute a plan in the PyBullet simulation and check it",
        description="Ground a plan (JSON from `sous plan --json`) in simulation: "
        "ArUco perception, grasp poses by priority, IK, RRT-Connect.",
    )
    parser.add_argument("plan", help="plan JSON file")
    parser.add_argument("--scene", help="scene name or YAML file (default: the plan's scene)")
    parser.add_argument("--robot", help="robot name or YAML file (default: the scene's robot)")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.add_argument("--video", metavar="F.gif", help="write frames of a scene camera as a GIF")
    parser.add_argument("--seed", type=int, default=0, help="random seed for planning (default 0)")
    parser.set_defaults(func=_run)
