"""Benchmark: learning task precedence graphs from demonstrations (seed 001, V).

Prints, per real task (50 Salads, each Breakfast task): demonstrations, segment types, precedences
kept (transitively closed, and after reduction) and leave-one-out acceptance (learn from all but one
demonstration, check the held-out one is allowed by the graph), for both respect rules; then the
time to learn from 50 synthetic demonstrations of 20 segments, to segment a recorded trace, and to
choose an execution order with clingo.

Run: python bench/bench_learning.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kb.demonstration import demonstrate_table_setting, segment_list_macro  # noqa: E402
from kb.macro import MacroOperator, ManipulationSegment  # noqa: E402
from reasoner.precedence import choose_order, learn_precedence_graph  # noqa: E402
from reasoner.segmentation import segment_trace  # noqa: E402

DATA = ROOT / "../shared/data"


def leave_one_out(macros: list[MacroOperator], rule: str) -> int:
    return sum(
        learn_precedence_graph(macros[:i] + macros[i + 1 :], rule=rule).allows(m)
        for i, m in enumerate(macros)
    )


def real_data() -> None:
    folders = [("50salads", DATA / "50salads")] + [
        (f"breakfast/{p.name}", p) for p in sorted((DATA / "breakfast").glob("*")) if p.is_dir()
    ]
    print("task                  demos  segs  kept  reduced  LOO(completion)   LOO(all)")
    total = {"completion": [0, 0], "all": [0, 0]}
    for name, folder in folders:
        files = sorted(folder.glob("*.tsv"))
        if not files:
            continue
        macros = [segment_list_macro(f, name) for f in files]
        graph = learn_precedence_graph(macros)
        row = [
            f"{name:21s}",
            f"{len(macros):6d}",
            f"{len(graph.nodes):5d}",
            f"{len(graph.precedences):5d}",
            f"{len(graph.reduced):8d}",
        ]
        for rule in ("completion", "all"):
            ok = leave_one_out(macros, rule)
            total[rule][0] += ok
            total[rule][1] += len(macros)
            row.append(f"  {ok:3d}/{len(macros):3d} {100 * ok / len(macros):5.1f}%")
        print(" ".join(row))
    print(
        "all tasks"
        + " " * 48
        + "".join(f"  {t[0]:3d}/{t[1]:3d} {100 * t[0] / t[1]:5.1f}%" for t in total.values())
    )


def synthetic(n_demos: int = 50, n_segments: int = 20, seed: int = 0) -> list[MacroOperator]:
    """Demonstrations of a task with a hidden chain-of-blocks partial order, shuffled within blocks."""
    rng = np.random.default_rng(seed)
    blocks = np.array_split(np.arange(n_segments), 5)
    macros = []
    for d in range(n_demos):
        order = [int(s) for b in blocks for s in rng.permutation(b)]
        segs = [
            ManipulationSegment(f"s{s}", "do", f"o{s}", None, "transport", 2.0 * k, 2.0 * k + 1.5)
            for k, s in enumerate(order)
        ]
        macros.append(MacroOperator.from_segments("synthetic", f"d{d}", segs))
    return macros


def timing() -> None:
    macros = synthetic()
    runs = []
    for _ in range(20):
        t0 = time.perf_counter()
        graph = learn_precedence_graph(macros)
        runs.append(time.perf_counter() - t0)
    print()
    print("operation                                        median ms    max ms")
    print(
        f"learn graph: 50 demos x 20 segments               {1000 * np.median(runs):8.2f}  "
        f"{1000 * max(runs):8.2f}"
        f"   ({len(graph.precedences)} precedences kept)"
    )
    trace, _ = demonstrate_table_setting(seed=0)
    runs = []
    for _ in range(5):
        t0 = time.perf_counter()
        segment_trace(trace)
        runs.append(time.perf_counter() - t0)
    print(
        f"segment a trace ({len(trace.times)} frames, 3 segments)       {1000 * np.median(runs):8.2f}  "
        f"{1000 * max(runs):8.2f}"
    )
    demos = [
        segment_trace(demonstrate_table_setting(o, seed=i)[0]).macro
        for i, o in enumerate(
            (("plate", "saucer", "cup"), ("saucer", "plate", "cup"), ("saucer", "cup", "plate"))
        )
    ]
    graph = learn_precedence_graph(demos)
    t0 = time.perf_counter()
    order = choose_order(graph)
    print(
        f"choose order, Fig. 4 (clingo, optimal={order.optimal})        "
        f"{1000 * (time.perf_counter() - t0):8.2f}"
    )
    coffee = DATA / "breakfast" / "coffee"
    if coffee.exists():
        graph = learn_precedence_graph(
            [segment_list_macro(f, "coffee") for f in sorted(coffee.glob("*.tsv"))]
        )
        t0 = time.perf_counter()
        order = choose_order(graph, time_limit=10)
        print(
            f"choose order, breakfast/coffee ({len(graph.instances)} instances, optimal={order.optimal})"
            f" {1000 * (time.perf_counter() - t0):8.2f}"
        )


if __name__ == "__main__":
    if DATA.exists():
        real_data()
    else:
        print(f"real data not found at {DATA}; skipping the per-task table")
    timing()
