"""Benchmark: recipe text -> optimal two-hand plan (issue 2; seed 000 sections 3.2-3.3).

Prints, for the paper's two recipes and for generated recipes of 5, 10, 20 and 40 main motions
over the 30-object kitchen: parse+plan time (in-process median), makespan, whether optimal, the
gap to the proven lower bound, units, and the one-hand makespan (the two-hand speed-up).

    python bench/bench_plan.py [--repeat 5] [--sizes 5 10 20 40] [--seeds 3]

A generated size is planned for ``--seeds`` interleavings of its pipelines (random seeds 0, 1, ...): one
seed is a noisy headline, as equal-cost choices of early stages move the makespan by several
seconds either way.
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import machine  # noqa: E402  (bench/machine.py)

from kb.recipe import read_recipe  # noqa: E402
from ontology.vocabulary import Vocabulary  # noqa: E402
from reasoner import SolveOptions, plan_recipe  # noqa: E402

PAPER = [
    ("paper potato", "Cut a potato into half, and pour it into a bowl.", "paper-potato"),
    ("paper fry", "Heat oil in a frying pan over high heat, and fry pork.", "paper-fry"),
]
VEGETABLES = ["potato", "carrot", "onion", "tomato", "garlic", "cucumber", "zucchini"]
PEELED = {"potato", "carrot", "onion", "garlic", "cucumber"}
CUTS = ["Cut the {v} into slices.", "Chop the {v}.", "Dice the {v}.", "Cut the {v} into half."]
CONTAINERS = ["pot", "bowl", "mixing bowl", "plate"]
LIMITS = {5: 10.0, 10: 10.0, 20: 4.0, 40: 25.0}
"""Solver time limits (s) per size, set so that parse+plan stays inside the issue's targets."""


def generated_recipe(size: int, seed: int = 0) -> str:
    """A recipe of ``size`` main motions: each vegetable is peeled, cut, put into a container,
    seasoned and stirred, the pipelines interleaved at random (steps of different vegetables
    share no object, so the planner may reorder them)."""
    rng = random.Random(seed)
    pipelines = []
    for veg in VEGETABLES:
        steps = []
        if veg in PEELED:
            steps.append(f"Peel the {veg}.")
        steps.append(rng.choice(CUTS).format(v=veg))
        container = rng.choice(CONTAINERS)
        steps.append(f"Put the {veg} in the {container}.")
        steps.append(f"Season the {veg} with {rng.choice(['salt', 'pepper'])}.")
        steps.append(f"Stir the {veg} in the {container}.")
        pipelines.append(steps)
    recipe: list[str] = []
    while len(recipe) < size and any(pipelines):
        steps = rng.choice([p for p in pipelines if p])
        recipe.append(steps.pop(0))
    extras = ["Turn on the stove.", "Pour the water into the pot.", "Heat the frying pan over medium heat.",
              "Pour the oil into the frying pan."]
    while len(recipe) < size and extras:
        recipe.insert(rng.randrange(len(recipe) + 1), extras.pop(0))
    return " ".join(recipe[:size])


def measure(text: str, scene: str, limit: float, repeat: int) -> dict:
    times = []
    plan = None
    for _ in range(repeat):
        start = time.perf_counter()
        plan = plan_recipe(text, scene, options=SolveOptions(time_limit=limit))
        times.append(time.perf_counter() - start)
    one = plan_recipe(text, scene, hands=1, options=SolveOptions(time_limit=limit))
    gap = (plan.makespan - plan.lower_bound) / plan.lower_bound if plan.lower_bound else 0.0
    return {"time": statistics.median(times), "plan": plan, "one": one, "gap": gap}


def _bound_by(plan) -> str:
    """Which of the relaxed bounds (reasoner.solve's ``bounds`` statistic) gives the plan's lower
    bound: ``search`` when the search proved more than any of them."""
    bounds = plan.stats.get("bounds") or {}
    best = max(bounds.values(), default=0)
    if plan.lower_bound > best:
        return "search"
    return next((name for name, value in bounds.items() if value == best), "-")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--sizes", type=int, nargs="*", default=[5, 10, 20, 40])
    parser.add_argument("--seeds", type=int, default=3, help="recipes per generated size (default 3)")
    args = parser.parse_args()

    vocabulary = Vocabulary.default()  # built once, as in a long-running process
    read_recipe("Cut a potato.", vocabulary)
    rows = []
    for name, text, scene in PAPER:
        rows.append((name, 2, measure(text, scene, 20.0, args.repeat), 0.3))
    for size in args.sizes:
        for seed in range(args.seeds):
            text = generated_recipe(size, seed)
            mains = len(read_recipe(text, vocabulary).instructions)
            name = f"generated {size}" + (f"/{seed}" if args.seeds > 1 else "")
            rows.append((name, mains, measure(text, "kitchen", LIMITS.get(size, 30.0), 1), LIMITS.get(size, 30.0)))

    header = (f"{'recipe':<16} {'main':>4} {'units':>5} {'time s':>7} {'limit':>6} {'makespan':>8} "
              f"{'optimal':>7} {'bound':>6} {'by':>8} {'gap':>6} {'1-hand':>7} {'1h gap':>6} {'speed-up':>8}")
    print(machine.describe())
    print(header)
    print("-" * len(header))
    for name, mains, r, limit in rows:
        p, one = r["plan"], r["one"]
        one_gap = (one.makespan - one.lower_bound) / one.lower_bound if one.lower_bound else 0.0
        print(f"{name:<16} {mains:>4} {len(p.units):>5} {r['time']:>7.3f} {limit:>6g} {p.makespan:>8g} "
              f"{str(p.optimal):>7} {p.lower_bound:>6g} {_bound_by(p):>8} {r['gap']:>6.1%} "
              f"{one.makespan:>7g} {one_gap:>6.1%} "
              f"{one.makespan / p.makespan:>7.2f}x")
    if args.seeds > 1:
        print(f"\ngenerated recipes over {args.seeds} seeds (size: median gap, worst gap, slowest s)")
        for size in args.sizes:
            own = [r for name, _, r, _ in rows if name.startswith(f"generated {size}/")]
            gaps = sorted(r["gap"] for r in own)
            print(f"  {size:>3}: {statistics.median(gaps):.1%}, {gaps[-1]:.1%}, {max(r['time'] for r in own):.2f}")
    print("\nseed 000 reports 1-2 minutes per recipe for its whole pipeline (section 4.2).")
    print("targets: paper recipes < 0.3 s and optimal; 20 main motions < 5 s, optimal or within 5% of the bound;"
          " 40 main motions a valid plan < 30 s.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
