"""``sous cook TEXT --scene S``: plan a recipe and execute the plan in simulation (seed 000, 3-4).

The whole pipeline of seed 000: the recipe is read and planned into a task graph with its two-hand
schedule (``reasoner.plan.plan_recipe``), then every functional unit is grounded and run in PyBullet
and the final state is checked against the plan.  The same report as ``sous run``; exit 0 when the run
succeeded, 1 when planning broke down or the run failed, 2 for input the planner cannot use.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from executor.commands.run import add_execution_options

__all__ = ["register"]


def _cook(args: argparse.Namespace) -> int:
    from executor.commands.run import execute_and_print
    from kb.model import PlanningError
    from reasoner.plan import plan_recipe

    scene = args.scene or "kitchen"
    t0 = time.perf_counter()
    try:
        plan = plan_recipe(args.text, scene, args.robot)  # for the robot that will run it
    except (PlanningError, ValueError, OSError):
        raise  # the user's to fix: the CLI prints `sous: message`, exit 2
    except Exception as exc:  # noqa: BLE001 - a planner bug still ends in a report, not a traceback
        failure = {"stage": "planning", "type": type(exc).__name__, "message": f"internal error: {exc}"}
        if args.json:
            print(json.dumps({"success": False, "failure": failure}, indent=2))
        else:
            print(f"cooking {args.text!r} in {scene}: FAILED\n  stopped while planning: {failure['message']}")
        print(f"sous: planning stopped: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 1
    t_plan = time.perf_counter() - t0
    if not args.json:
        print(
            f"planned {len(plan.units)} units in {t_plan:.2f} s (makespan {plan.makespan:g}, "
            f"{'optimal' if plan.optimal else 'not proven optimal'})"
        )
    args.scene = args.scene or plan.scene
    extra = {"recipe": args.text, "reasoner_time": round(t_plan, 3), "plan": plan.to_json()}
    return execute_and_print(plan, args, extra)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "cook",
        help="plan a recipe and execute it in the PyBullet simulation",
        description="Read and plan a recipe (two-hand schedule), then ground and run the plan in "
        "simulation: ArUco perception, grasp poses by priority, IK, RRT-Connect; check the final state.",
    )
    parser.add_argument("text", help='the recipe, e.g. "Cut a potato into half, and pour it into a bowl."')
    add_execution_options(parser, scene_default="kitchen")
    parser.set_defaults(func=_cook)
