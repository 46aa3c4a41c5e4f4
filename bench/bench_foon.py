"""FOON interoperability benchmark: load times, task tree retrieval on the course goals, ontology coverage.

Run: ``python bench/bench_foon.py`` (needs ``../shared/data/foon`` beside the repository).
Prints: load time of FOON-111 and of the course's universal FOON; for each of the 25 course goals
the retrieved task tree's units, assumptions and time (median of 5 runs); the median and maximum
time per goal; and the share of FOON-111 files whose every motion and object maps onto the ontology,
with the labels the ontology lacks most often.
"""

from __future__ import annotations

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


def main() -> int:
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
    return 0


if __name__ == "__main__":
    sys.exit(main())
