"""Plan every FOON-111 subgraph for two hands (and one), as ``sous plan --foon`` does (seed 000, 3.2-3.3).

Run: ``python bench/bench_foon_plan.py [--time-limit S] [--jobs N] [--two-hands-only] [FILE...]``
(needs ``../shared/data/foon``).
Prints one row per file (instructions, FOON units dropped, units inserted, two-hand and one-hand
makespan, optimal or best within the limit, seconds), the failures with the planner's reason in
domain words, and the summary: share planned, time per recipe (median, 90th percentile, max), and
FOON's own greedy retrieval figures beside ours.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

DATA = ROOT / "../shared/data/foon"
TIME_LIMIT = 0.8
"""The search's limit by default: the target is each recipe under 1 s in all (median), and reading
the FOON file, building the facts and reading the plan back take 0.1-0.2 s beyond the search."""


def plan_file(path: str, time_limit: float, hand_counts: tuple[int, ...] = (2, 1)) -> dict:
    """Plan one file for two hands and for one (or the hand counts given); the figures of each."""
    from kb.foon import read_foon, translate
    from kb.model import PlanningError
    from reasoner.foon_plan import plan_foon
    from reasoner.solve import SolveOptions

    row: dict = {"file": Path(path).name}
    graph = read_foon(path, strict=False)
    translation = translate(graph)
    row.update(foon_units=len(graph.units), instructions=len(translation.instructions),
               dropped=len(translation.dropped), notes=len(translation.notes))
    for hands in hand_counts:
        start = time.perf_counter()
        try:
            plan = plan_foon(graph, hands=hands, options=SolveOptions(time_limit=time_limit))
        except (PlanningError, ValueError, RuntimeError) as exc:  # RuntimeError: a planner bug, listed too
            row[f"error{hands}"] = f"{type(exc).__name__}: {exc}"
            row[f"seconds{hands}"] = time.perf_counter() - start
            continue
        row[f"seconds{hands}"] = time.perf_counter() - start
        row[f"makespan{hands}"] = plan.makespan
        row[f"optimal{hands}"] = plan.optimal
        row[f"main{hands}"] = len(plan.main_units)
        row[f"inserted{hands}"] = len(plan.sub_units)
        if hands == 2:
            row["both_hands"] = len({u.hand for u in plan.units}) == 2
    return row


def _pct(values: list[float], q: float) -> float:
    values = sorted(values)
    k = max(0, min(len(values) - 1, round(q * (len(values) - 1))))
    return values[k]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*")
    parser.add_argument("--time-limit", type=float, default=TIME_LIMIT,
                        help=f"the search's limit per recipe and hand count (default {TIME_LIMIT:g} s)")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--two-hands-only", action="store_true",
                        help="plan for two hands only (no one-hand makespan to compare; half the time)")
    parser.add_argument("--json", type=Path, help="also write every row (with the errors) to this file")
    args = parser.parse_args(argv)
    files = [Path(f) for f in args.files] or sorted((DATA / "FOON-111").glob("*.txt"))
    if not files:
        print(f"no FOON data under {DATA}")
        return 1
    from machine import describe

    print(describe())
    rows = []
    print(f"{'file':<44}{'ins':>4}{'drop':>5}{'ins+':>5}{'2h s':>7}{'1h s':>7}{'opt':>5}{'time':>7}")
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        counts = (2,) if args.two_hands_only else (2, 1)
        for row in pool.map(plan_file, [str(f) for f in files], [args.time_limit] * len(files),
                            [counts] * len(files)):
            rows.append(row)
            ok = "makespan2" in row
            print(f"{row['file'][:43]:<44}{row['instructions']:>4}{row['dropped']:>5}"
                  f"{row.get('inserted2', '-'):>5}{row.get('makespan2', '-'):>7}{row.get('makespan1', '-'):>7}"
                  f"{('yes' if row.get('optimal2') else 'best') if ok else 'FAIL':>5}"
                  f"{row['seconds2']:>7.2f}", flush=True)
    if args.json:
        import json

        args.json.write_text(json.dumps(rows, indent=1))
    planned = [r for r in rows if "makespan2" in r]
    print("\n== files that do not plan for two hands")
    for r in rows:
        if "makespan2" not in r:
            print(f"{r['file']}: {r['error2']}")
    times = [r["seconds2"] for r in rows]
    n = len(rows)
    print("\n== summary (two hands)")
    print(f"planned: {len(planned)} of {n} ({100 * len(planned) / n:.1f} %); "
          f"optimal {sum(bool(r.get('optimal2')) for r in planned)}, best within {args.time_limit:g} s "
          f"{sum(not r.get('optimal2') for r in planned)}; both hands used in "
          f"{sum(bool(r.get('both_hands')) for r in planned)}")
    print(f"time per recipe: median {statistics.median(times):.2f} s, 90th percentile {_pct(times, 0.9):.2f} s, "
          f"max {max(times):.2f} s")
    if planned:
        print(f"instructions per recipe: median {statistics.median(r['instructions'] for r in planned):g}; "
              f"units inserted: median {statistics.median(r['inserted2'] for r in planned):g}, "
              f"total {sum(r['inserted2'] for r in planned)}")
        both = [r for r in planned if "makespan1" in r]
        if both:
            ratio = [r["makespan2"] / r["makespan1"] for r in both if r["makespan1"]]
            print(f"makespan two hands / one hand: median {statistics.median(ratio):.2f} "
                  f"(over {len(ratio)} recipes planned for both; sum {sum(r['makespan2'] for r in both):g} s "
                  f"vs {sum(r['makespan1'] for r in both):g} s)")
    print(f"FOON units dropped (no instruction): {sum(r['dropped'] for r in rows)} of "
          f"{sum(r['foon_units'] for r in rows)} (pick-and-place and motions without an effect the "
          "planner models; see kb.foon.translate)")
    print("\n== beside FOON's own reference code (greedy retrieval)")
    print(f"{'':<28}{'FOON reference':>18}{'sous':>18}")
    print(f"{'FOON-111 dishes done':<28}{'5 of 111':>18}{f'{len(planned)} of {n} planned':>18}")
    print(f"{'load FOON-111':<28}{'minutes':>18}{'see bench_foon.py':>18}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
