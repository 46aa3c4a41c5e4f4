"""Benchmark: whole recipes from the web planned in part, in a kitchen stocked with what they name.

Each recipe of ``recipe_scrapers_dev.jsonl`` (recipe-scrapers' test pages: real sites, real steps) is
read whole and planned with ``sous plan --partial --stock`` (:func:`reasoner.partial.plan_text`): the
instructions that can be planned, in the shipped kitchen with one object of each class the recipe
names put into storage.  Prints how many recipes plan, how many of the reader's instructions each
plan does, why the others are left out (by kind of reason, and the motions most often without a
functional unit), the time per recipe (median, 90th percentile, max) and the makespans.

    python bench/bench_web_recipes.py [--jobs 2] [--time-limit 5] [--every 1]

``--every K`` plans every K-th recipe only (a quick look).  Strict planning (the whole text or nothing,
``sous plan`` without ``--partial``) is counted beside it.
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import sys
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import machine  # noqa: E402  (bench/machine.py)

DATA = ROOT / ".." / "shared" / "data" / "recipes" / "recipe_scrapers_dev.jsonl"

KINDS = (
    ("the reader cannot read it", "a word the reader cannot read"),
    ("no functional unit does", "a motion no functional unit does"),
    ("is of no class", "an object of no class of the ontology"),
    ("the scene has no", "an object the stocked scene lacks"),
    ("is what a left-out step made", "what a left-out step made"),
    ("the planner cannot do it", "the planner's explanation names it"),
)


def plan_one(job: tuple[int, str, float]) -> dict:
    """Plan one recipe strictly and in part; what came of it (run in a worker process)."""
    from kb.model import PlanningError
    from kb.recipe import RecipeError
    from reasoner import SolveOptions
    from reasoner.partial import plan_text

    index, text, limit = job
    options = SolveOptions(time_limit=limit)
    out: dict = {"index": index}
    try:
        plan_text(text, "kitchen", options=options)
        out["strict"] = True
    except (PlanningError, RecipeError):
        out["strict"] = False
    except Exception as exc:  # a defect, not bad input: counted and named, the run goes on
        out["strict"] = False
        out["crash"] = f"strict: {type(exc).__name__}: {exc}"[:200]
    start = time.perf_counter()
    try:
        plan, _ = plan_text(text, "kitchen", options=options, partial=True, stock=True)
    except (PlanningError, RecipeError) as exc:
        out.update(planned=False, error=str(exc)[:200], seconds=time.perf_counter() - start)
        return out
    except Exception as exc:  # a defect: counted and named
        out.update(planned=False, error=f"{type(exc).__name__}: {exc}"[:200], crash=True,
                   seconds=time.perf_counter() - start)
        return out
    skipped = plan.stats["skipped"]
    out.update(
        planned=True,
        seconds=time.perf_counter() - start,
        read=plan.stats["instructions_read"],
        left=[s["reason"] for s in skipped if s["instruction"] is not None],
        unread_elsewhere=sum(1 for s in skipped if s["instruction"] is None),
        main=sum(1 for u in plan.main_units if u.source is not None),
        units=len(plan.units),
        makespan=plan.makespan,
        optimal=plan.optimal,
    )
    return out


def kind_of(reason: str) -> str:
    return next((what for prefix, what in KINDS if prefix in reason), "other")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--time-limit", type=float, default=5.0, help="solver seconds per recipe (default 5)")
    parser.add_argument("--every", type=int, default=1, help="plan every K-th recipe only (default 1: all)")
    args = parser.parse_args()
    if not DATA.is_file():
        print(f"recipe data not found: {DATA}", file=sys.stderr)
        return 2
    lines = DATA.read_text(encoding="utf-8").splitlines()
    jobs = [(k, " ".join(json.loads(line)["steps"]), args.time_limit) for k, line in enumerate(lines)][::args.every]
    print(machine.describe())
    results = []
    started = time.perf_counter()
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        for done, result in enumerate(pool.map(plan_one, jobs), 1):
            results.append(result)
            if done % 10 == 0 or done == len(jobs):
                print(f"  {done}/{len(jobs)} recipes, {time.perf_counter() - started:.0f} s", file=sys.stderr)
    planned = [r for r in results if r["planned"]]
    read = sum(r["read"] for r in planned)
    main_units = sum(r["main"] for r in planned)
    left = Counter(kind_of(reason) for r in planned for reason in r["left"])
    no_unit = Counter(m.group(1) for r in planned for reason in r["left"]
                      if (m := re.match(r"no functional unit does (\w+)", reason)))
    seconds = sorted(r["seconds"] for r in results)
    shares = [r["main"] / r["read"] for r in planned if r["read"]]
    print(f"\nWeb recipes ({DATA.name}), sous plan --partial --stock, {args.time_limit:g} s solver limit")
    rows = [
        ("recipes", f"{len(results)}"),
        ("planned whole (strict, the shipped kitchen)", f"{sum(r['strict'] for r in results)}"),
        ("planned in part (--partial --stock)", f"{len(planned)}"),
        ("instructions the reader found", f"{read}"),
        ("instructions planned (main units from the text)", f"{main_units} ({main_units / max(read, 1):.0%})"),
        ("share planned per recipe: median", f"{statistics.median(shares):.0%}" if shares else "-"),
        ("units per plan: median (inserted included)",
         f"{statistics.median(r['units'] for r in planned):g}" if planned else "-"),
        ("makespan: median / max (s)", f"{statistics.median(r['makespan'] for r in planned):g} / "
                                       f"{max(r['makespan'] for r in planned):g}" if planned else "-"),
        ("optimal (proven)", f"{sum(r['optimal'] for r in planned)}"),
        ("time per recipe: median / 90th pct / max (s)",
         f"{statistics.median(seconds):.2f} / {seconds[int(0.9 * (len(seconds) - 1))]:.2f} / {seconds[-1]:.2f}"),
    ]
    width = max(len(name) for name, _ in rows)
    for name, value in rows:
        print(f"{name:<{width}}  {value:>14}")
    print("\ninstructions left out, by reason")
    for what, count in left.most_common():
        print(f"  {what:<{width - 2}}  {count:>14}")
    print("  (besides, pieces of text with no instruction the reader could read: "
          f"{sum(r['unread_elsewhere'] for r in planned)})")
    print("\nmotions most often without a functional unit: "
          + ", ".join(f"{m} {c}" for m, c in no_unit.most_common(12)))
    for r in results:
        if not r["planned"]:
            print(f"not planned: recipe {r['index']}: {r['error']}")
        elif r.get("crash"):
            print(f"defect: recipe {r['index']}: {r['crash']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
