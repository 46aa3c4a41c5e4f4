"""Benchmark of the executor (seed 000, 3.4 and 4.2): both paper recipes over perturbed seeds.

Prints, per recipe, the success rate and failure reasons over N seeds with the objects' start poses
perturbed (+-3 cm, +-15 degrees), the motion planning time per recipe and the RRT-Connect time per
query (median and p90).  Usage: python bench/bench_executor.py [--seeds 20]
"""

from __future__ import annotations

import argparse
import collections
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "executor"))

from paper_plans import fry_plan, potato_plan  # noqa: E402

from executor.run import execute  # noqa: E402
from kb.scene import load_robot, load_scene  # noqa: E402


def _plan(name: str):
    try:
        import reasoner

        scene = load_scene(f"paper-{name}")
        text = {"potato": "Cut a potato into half, and pour it into a bowl",
                "fry": "Heat oil in a frying pan over high heat, and fry pork"}[name]
        return reasoner.plan_recipe(text, scene, load_robot("dual-panda")), "reasoner"
    except (ImportError, AttributeError):
        return (potato_plan() if name == "potato" else fry_plan()), "hand-written"


def _q(values: list[float], q: float) -> float:
    if not values:
        return float("nan")
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--recipes", default="potato,fry")
    args = ap.parse_args()
    robot = load_robot("dual-panda")
    print(f"{'recipe':<8} {'plan':<12} {'ok':>5} {'rate':>6} {'plan med':>9} {'plan p90':>9} "
          f"{'rrt med':>8} {'rrt p90':>8}  failures")
    for name in args.recipes.split(","):
        plan, source = _plan(name)
        scene = load_scene(f"paper-{name}")
        ok, totals, queries, reasons = 0, [], [], collections.Counter()
        for seed in range(args.seeds):
            rep = execute(plan, scene, robot, seed=seed, perturb=(0.03, 15.0), time_limit=1.0)
            ok += rep.success
            totals.append(rep.planning_time)
            queries += [q for q in rep.rrt_queries if q > 0]
            if not rep.success:
                failure = rep.failure
                why = f"{failure['type']}:{failure['unit']}" if failure else "final-state mismatch"
                reasons[why] += 1
        print(f"{name:<8} {source:<12} {ok:>2}/{args.seeds:<2} {ok / args.seeds:>6.0%} "
              f"{statistics.median(totals):>8.2f}s {_q(totals, 0.9):>8.2f}s "
              f"{_q(queries, 0.5):>7.3f}s {_q(queries, 0.9):>7.3f}s  {dict(reasons) or '-'}")


if __name__ == "__main__":
    main()
