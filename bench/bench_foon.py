"""FOON interoperability benchmark: load times, task tree retrieval on the course goals, ontology coverage.

Run: ``python bench/bench_foon.py`` (needs ``../shared/data/foon`` beside the repository).
Prints: load time of FOON-111 and of the course's universal FOON; for each of the 25 course goals
the retrieved task tree's units, assumptions and time (median of 5 runs); the median and maximum
time per goal; and the share of FOON-111 files whose every motion and object maps onto the ontology,
with the labels the ontology lacks most often.  ``--plan`` also completes and schedules every goal's
task tree for two hands (and one), as ``sous foon retrieve --plan`` does: main units, units inserted,
makespan, optimal or best within the limit, seconds per goal (``--time-limit S``, ``--jobs N``).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kb.foon import map_to_ontology, read_foon  # noqa: E402
from reasoner.retrieval import UniversalFoon, load_goals, load_kitchen, retrieve_task_tree  # noqa: E402

DATA = ROOT / "../shared/data/foon"


def _timed(fn, repeat: int = 1):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return result, statistics.median(times)


def plan_goal(index: int, time_limit: float) -> dict:
    """Retrieve course goal ``index`` and plan its task tree for two hands and for one."""
    from kb.model import PlanningError
    from reasoner.foon_plan import plan_task_tree
    from reasoner.solve import SolveOptions

    foon = UniversalFoon(read_foon(DATA / "course" / "FOON.txt").units)
    kitchen = load_kitchen(DATA / "course" / "kitchen.json")
    goal = load_goals(DATA / "course" / "goal_nodes.json")[index]
    tree = retrieve_task_tree(foon, goal, kitchen)
    row: dict = {"goal": goal.label, "tree": len(tree.units)}
    for hands in (2, 1):
        start = time.perf_counter()
        try:
            plan = plan_task_tree(tree, hands=hands, options=SolveOptions(time_limit=time_limit))
        except (PlanningError, ValueError, RuntimeError) as exc:  # RuntimeError: a planner bug, listed too
            row[f"error{hands}"] = f"{type(exc).__name__}: {exc}"
        else:
            row.update({f"makespan{hands}": plan.makespan, f"optimal{hands}": plan.optimal,
                        f"main{hands}": len(plan.main_units), f"inserted{hands}": len(plan.sub_units)})
        row[f"seconds{hands}"] = time.perf_counter() - start
    return row


def plan_goals(time_limit: float, jobs: int) -> None:
    """The course goals' task trees completed and scheduled (seed 000, 3.2-3.3)."""
    from concurrent.futures import ProcessPoolExecutor

    count = len(load_goals(DATA / "course" / "goal_nodes.json"))
    print(f"\n== course goals planned (task tree completed and scheduled; limit {time_limit:g} s)")
    print(f"{'goal':<26}{'tree':>5}{'main':>5}{'ins+':>5}{'2h s':>7}{'1h s':>7}{'opt':>5}{'time':>7}")
    rows = []
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        for row in pool.map(plan_goal, range(count), [time_limit] * count):
            rows.append(row)
            ok = "makespan2" in row
            print(f"{row['goal'][:25]:<26}{row['tree']:>5}{row.get('main2', '-'):>5}{row.get('inserted2', '-'):>5}"
                  f"{row.get('makespan2', '-'):>7}{row.get('makespan1', '-'):>7}"
                  f"{('yes' if row.get('optimal2') else 'best') if ok else 'FAIL':>5}{row['seconds2']:>7.2f}",
                  flush=True)
    planned = [r for r in rows if "makespan2" in r]
    for r in rows:
        if "makespan2" not in r:
            print(f"not planned for two hands: {r['goal']}: {r['error2']}")
    times = sorted(r["seconds2"] for r in rows)
    optimal = sum(bool(r["optimal2"]) for r in planned)
    print(f"planned for two hands: {len(planned)} of {len(rows)} (optimal {optimal}); "
          f"time per goal: median {statistics.median(times):.2f} s, max {times[-1]:.2f} s")
    if planned:
        both = [r for r in planned if "makespan1" in r]
        print(f"units inserted: median {statistics.median(r['inserted2'] for r in planned):g}, total "
              f"{sum(r['inserted2'] for r in planned)}; makespan two hands {sum(r['makespan2'] for r in both):g} s vs "
              f"one hand {sum(r['makespan1'] for r in both):g} s over {len(both)} goals planned for both")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plan", action="store_true", help="also plan every goal's task tree")
    parser.add_argument("--time-limit", type=float, default=10.0)
    parser.add_argument("--jobs", type=int, default=1)
    args = parser.parse_args(argv)
    if not DATA.exists():
        print(f"no FOON data under {DATA}")
        return 1
    files = sorted((DATA / "FOON-111").glob("*.txt"))
    graphs, t111 = _timed(lambda: [read_foon(p, strict=False) for p in files])
    units111 = sum(len(g.units) for g in graphs)
    course, tcourse = _timed(lambda: read_foon(DATA / "course" / "FOON.txt"))
    foon, tindex = _timed(lambda: UniversalFoon(course.units))
    kitchen = load_kitchen(DATA / "course" / "kitchen.json")
    goals = load_goals(DATA / "course" / "goal_nodes.json")

    print("== load")
    print(f"{'what':<34}{'files':>6}{'units':>8}{'ms':>10}")
    print(f"{'FOON-111 (read, lenient)':<34}{len(files):>6}{units111:>8}{t111 * 1000:>10.1f}")
    print(f"{'course FOON.txt (read)':<34}{1:>6}{len(course.units):>8}{tcourse * 1000:>10.1f}")
    print(f"{'course universal FOON (index)':<34}{'':>6}{len(foon.units):>8}{tindex * 1000:>10.1f}")
    skipped = [str(p) for g in graphs for p in g.problems]
    for p in skipped:
        print(f"  FOON-111 defect: {Path(p).name}")

    print(f"\n== task tree retrieval, course goals (kitchen: {len(kitchen)} objects, "
          f"{len(foon.nodes)} nodes)")
    print("cold: the kitchen's search cache cleared before each run (a full search per goal);")
    print("warm: the search of the kitchen reused (what retrieving many goals from one kitchen costs)")
    print(f"{'goal':<26}{'units':>6}{'assumed':>8}{'cold ms':>9}{'warm ms':>9}")
    times = []
    warm_times = []
    counts = []

    def cold(goal):
        foon.clear_cache()
        return retrieve_task_tree(foon, goal, kitchen)

    for goal in goals:
        tree, seconds = _timed(lambda g=goal: cold(g), repeat=5)
        _, warm = _timed(lambda g=goal: retrieve_task_tree(foon, g, kitchen), repeat=5)
        times.append(seconds)
        warm_times.append(warm)
        counts.append(len(tree.units))
        print(f"{goal.label:<26}{len(tree.units):>6}{len(tree.assumed):>8}{seconds * 1000:>9.2f}"
              f"{warm * 1000:>9.2f}")
    print(f"{'solved':<26}{len(times):>6} of {len(goals)}")
    print(f"{'time per goal, median':<26}{statistics.median(times) * 1000:>14.2f} ms cold"
          f"{statistics.median(warm_times) * 1000:>9.2f} ms warm")
    print(f"{'time per goal, max':<26}{max(times) * 1000:>14.2f} ms cold"
          f"{max(warm_times) * 1000:>9.2f} ms warm")
    print(f"{'units per goal, median':<26}{statistics.median(counts):>14.1f}")
    print(f"{'units per goal, max':<26}{max(counts):>14d}")

    mapping, tmap = _timed(lambda: map_to_ontology(graphs))
    full = 0
    motion_files: Counter[str] = Counter()
    object_files: Counter[str] = Counter()
    for g in graphs:
        motions = {u.motion.label for u in g.units} - set(mapping.motions)
        objects = {o.label for o in g.objects} - set(mapping.objects)
        full += not motions and not objects
        motion_files.update(motions)
        object_files.update(objects)
    print(f"\n== ontology coverage of FOON-111 (mapping {tmap * 1000:.0f} ms, ontology load included)")
    print(f"{'labels':<12}{'mapped':>8}{'added':>8}")
    tables = (("motions", mapping.motions), ("objects", mapping.objects), ("states", mapping.states))
    for kind, table in tables:
        print(f"{kind:<12}{len(table):>8}{len(mapping.unmapped(kind[:-1])):>8}")
    share = 100 * full / len(graphs)
    print(f"files whose every motion and object maps: {full} of {len(graphs)} ({share:.0f} %)")
    print(f"{'top unmapped motion':<28}{'files':>6}    {'top unmapped object':<28}{'files':>6}")
    for (m, mc), (o, oc) in zip(motion_files.most_common(10), object_files.most_common(10), strict=False):
        print(f"{m:<28}{mc:>6}    {o:<28}{oc:>6}")
    if args.plan:
        plan_goals(args.time_limit, args.jobs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
