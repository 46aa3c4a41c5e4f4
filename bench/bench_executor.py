"""Benchmark of the executor (seed 000, 3.4 and 4.2): the paper recipes, "Fry the pork, then flip
it.", and the motions that work food with a tool's end or the fingertips (executor/working.py:
spread, mash, roll, knead, pat dry, scoop, press), over perturbed seeds.

Plans each recipe with the real planner (``reasoner.plan.plan_recipe``), then runs the plan over N
seeds with the objects' start poses perturbed (+-3 cm, +-15 degrees).  Prints, per recipe, the success
rate and failure reasons, the reasoner's planning time, the motion planning time per run (IK, grasp
choice and RRT-Connect; median and p90) and the RRT-Connect time per query (median and p90, queries
that needed the planner; straight-line joint moves are not counted).
Usage: python bench/bench_executor.py [--seeds 20] [--recipes potato,fry,fry-flip,spread] [--robot albert]
"""

from __future__ import annotations

import argparse
import collections
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from dataclasses import replace  # noqa: E402

from executor.run import execute  # noqa: E402
from kb.scene import Scene, SceneObject, load_robot, load_scene  # noqa: E402

RECIPES = {
    "potato": ("Cut a potato into half, and pour it into a bowl.", "paper-potato"),
    "fry": ("Heat oil in a frying pan over high heat, and fry pork.", "paper-fry"),
    # the plate with the pork carried to the work space, the left arm waiting for the right one at the
    # stove, a dry pan, and the spatula turning the pork over
    "fry-flip": ("Fry the pork, then flip it.", "paper-fry"),
    "spread": ("Spread the butter on the bread.", "paper-potato"),
    "mash": ("Mash the potato with the spatula.", "paper-potato"),
    "roll": ("Roll the dough.", "paper-potato"),
    "knead": ("Knead the dough.", "paper-potato"),
    "dry": ("Pat the potato dry.", "paper-potato"),
    "scoop": ("Scoop the potato into the bowl.", "paper-potato"),
    "press": ("Press the potato into the bowl.", "paper-potato"),
}
# what a recipe's scene lacks: objects put where others lay (those taken out), which both hands reach
BREAD = SceneObject("bread", "Bread", "left_storage", (), (-0.52, 0.50))
BUTTER = SceneObject("butter", "Butter", "left_storage", (), (-0.38, 0.52))
DOUGH = SceneObject("dough", "Dough", "left_storage", (), (-0.45, 0.52))
CHANGES: dict[str, tuple[tuple[SceneObject, ...], tuple[str, ...]]] = {
    "spread": ((BREAD, BUTTER), ("potato",)),
    "mash": ((SceneObject("spatula", "Spatula", "right_storage", ("clean",), (0.42, 0.30)),), ("knife",)),
    "roll": ((DOUGH,), ("potato",)),
    "knead": ((DOUGH,), ("potato",)),
    "scoop": ((SceneObject("spoon", "Spoon", "right_storage", ("clean",), (0.42, 0.30)),), ("knife",)),
}


def _scene(name: str, scene_name: str) -> Scene:
    scene = load_scene(scene_name)
    add, drop = CHANGES.get(name, ((), ()))
    return replace(scene, objects=(*(o for o in scene.objects if o.name not in drop), *add))


def _q(values: list[float], q: float) -> float:
    if not values:
        return float("nan")
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def _s(seconds: float, width: int) -> str:
    """Seconds to 3 places, or "-" where there were none (no RRT-Connect query: straight moves only)."""
    return f"{'-':>{width}} " if seconds != seconds else f"{seconds:>{width}.3f}s"


def main() -> None:
    from reasoner.plan import plan_recipe

    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--recipes", default=",".join(RECIPES))
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--robot", default="dual-panda", help="the robot planned for and run (kb/robots)")
    args = ap.parse_args()
    robot = load_robot(args.robot)
    rows = []
    for name in args.recipes.split(","):
        text, scene_name = RECIPES[name]
        scene = _scene(name, scene_name)
        t0 = time.perf_counter()
        plan = plan_recipe(text, scene, robot)
        t_plan = time.perf_counter() - t0
        ok, totals, walls, queries, reasons = 0, [], [], [], collections.Counter()
        for seed in range(args.first_seed, args.first_seed + args.seeds):
            rep = execute(plan, scene, robot, seed=seed, perturb=(0.03, 15.0), time_limit=1.0)
            ok += rep.success
            totals.append(rep.planning_time)
            walls.append(rep.wall_time)
            queries += [q for q in rep.rrt_queries if q > 0]
            if not rep.success:
                failure = rep.failure
                why = (
                    f"{failure['type']}:{failure['unit']}" if failure else "mismatch:" + ",".join(
                        f"{m['object']}.{m['field']}" for m in rep.mismatches
                    )
                )
                reasons[why] += 1
                msg = failure["message"] if failure else ""
                print(f"  {name} seed {seed}: {why} {msg}", flush=True)
        rows.append((name, len(plan.units), t_plan, ok, args.seeds, totals, walls, queries, reasons))
    print(
        f"{'recipe':<9} {'units':>5} {'reasoner':>9} {'ok':>6} {'rate':>5} {'motion med':>10} "
        f"{'motion p90':>10} {'rrt med':>8} {'rrt p90':>8} {'rrt n':>6} {'wall med':>8}  failures"
    )
    for name, n_units, t_plan, ok, n, totals, walls, queries, reasons in rows:
        print(
            f"{name:<9} {n_units:>5} {t_plan:>8.2f}s {ok:>3}/{n:<2} {ok / n:>5.0%} "
            f"{statistics.median(totals):>9.2f}s {_q(totals, 0.9):>9.2f}s "
            f"{_s(_q(queries, 0.5), 7)} {_s(_q(queries, 0.9), 7)} {len(queries):>6} "
            f"{statistics.median(walls):>7.1f}s  {dict(reasons) or '-'}"
        )


if __name__ == "__main__":
    main()
