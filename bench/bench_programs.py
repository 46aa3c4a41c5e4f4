"""Mapping macro operators to Flexible Programs: Table I of seed 002 reproduced in kind (VI.A).

For 20 generated macro operators of the paper's kinds and node counts, prints the macro-operator
nodes, the program nodes and the mapping time for each target robot beside the paper's columns
(Knoop, Pardowitz, Dillmann, "Automatic robot programming from learned abstract task knowledge",
IROS 2007, Table I: #nodes MO, #nodes FP, mapping time in seconds on their system), then the time
per node for laying the table with up to 10,000 macro-operator nodes (linear growth).
Times are the best of ``REPEAT`` runs: wall-clock ms and, beside it, the process's CPU ms (on a
loaded machine the wall clock counts other processes' time too); the load average is printed first.
For the 228-node operator a per-phase breakdown follows (``Program.stats["seconds"]``): the phases
of the fastest of ``PHASE_REPEAT`` runs (they add up to its total) and each phase's best over them.
Run: ``python bench/bench_programs.py``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import machine  # noqa: E402  (bench/machine.py)
import numpy as np  # noqa: E402

from reasoner.program_compile import compile_program, generated_macro  # noqa: E402

# Table I of seed 002: (MO name, #nodes MO, #nodes FP, MO mapping time / s)
TABLE_I = [
    ("approach", 4, 19, 0.36), ("transport", 5, 30, 0.48), ("approach", 6, 21, 0.45),
    ("retreat", 9, 26, 0.62), ("pick", 19, 39, 1.06), ("place", 21, 42, 1.07), ("place", 24, 45, 1.16),
    ("pick", 27, 47, 1.25), ("pick and place", 38, 106, 2.48), ("pick and place", 39, 117, 2.63),
    ("pick and place", 40, 118, 2.64), ("pick", 42, 62, 1.84), ("place", 54, 75, 2.25),
    ("pick and place", 56, 124, 2.96), ("pick and place", 57, 135, 3.16), ("pick and place", 58, 126, 3.01),
    ("lay table", 136, 389, 9.26), ("lay table", 139, 392, 8.95), ("lay table", 149, 402, 9.62),
    ("lay table", 228, 721, 19.52),
]
REPEAT = 10
TARGET_MS = 20.0  # the target for the 228-node operator (Table I's last row)
PHASE_REPEAT = 20
ROBOTS = ("albert", "dual-panda")
# Program.stats["seconds"] keys in pipeline order (seed 002, Fig. 2: IV.A, IV.B, IV.C, IV.D)
PHASES = (
    ("structure", "IV.A structure mapping"),
    ("eo_mapping", "IV.B EO mapping"),
    ("rules_load", "IV.C clingo control + rule program (cached AST)"),
    ("rules_facts", "IV.C preliminary program as compact facts"),
    ("rules_parse", "IV.C node facts read as terms, the rest parsed"),
    ("rules_ground", "IV.C clingo grounds (the answer set; no solver)"),
    ("rules_solve", "IV.C clingo solve (if grounding cannot decide)"),
    ("rules_read", "IV.C shown atoms read (printed at once, split)"),
    ("rules_free", "IV.C control freed on the reaper's thread"),
    ("rules_assemble", "IV.C insertions/removals made in the tree"),
    ("rules", "IV.C in all (the rules_ rows, checks, report)"),
    ("parallelisation", "IV.D parallelisation"),
    ("freeze", "tree to frozen Program nodes"),
    ("finish", "context, database, stats"),
)


def best(mo, robot: str, repeat: int = REPEAT) -> tuple[float, float, int]:
    """Best wall-clock and CPU seconds of ``repeat`` compilations, and the program's node count."""
    walls, cpus, size = [], [], 0
    for _ in range(repeat):
        c0, t0 = time.process_time(), time.perf_counter()
        program = compile_program(mo, robot)
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
        size = program.size
    return min(walls), min(cpus), size


def phase_table(mo) -> None:
    """Per-phase ms of compiling ``mo``: the fastest run's phases and each phase's best, per robot."""
    print(f"\nPhases of the {mo.size}-node operator (ms; fastest of {PHASE_REPEAT} runs | each phase's best)")
    runs: dict[str, list[dict[str, float]]] = {}
    for r in ROBOTS:
        runs[r] = [compile_program(mo, r).stats["seconds"] for _ in range(PHASE_REPEAT)]
    head = f"{'phase':<16}{'':<50}" + "".join(f"{r:>12}{'best':>8}" for r in ROBOTS)
    print(head)
    print("-" * len(head))
    fastest = {r: min(runs[r], key=lambda s: s["total"]) for r in ROBOTS}
    for key, what in (*PHASES, ("total", "")):
        row = f"{key:<16}{what:<50}"
        for r in ROBOTS:
            row += f"{fastest[r].get(key, 0.0) * 1000:>12.2f}{min(s.get(key, 0.0) for s in runs[r]) * 1000:>8.2f}"
        print(row)


def main() -> None:
    compile_program(generated_macro("approach", 5), "albert")  # warm up imports and caches
    print(machine.describe())
    print(f"Table I (seed 002) in kind: paper's columns | ours per robot (nodes, best-of-{REPEAT} ms: wall, cpu)")
    head = f"{'MO name':<16}{'MO':>5}{'FP':>6}{'t/s':>7} |{'MO':>5}"
    for r in ROBOTS:
        head += f"{r + ' FP':>16}{'ms':>8}{'cpu':>7}"
    print(head)
    print("-" * len(head))
    largest: dict[str, float] = {}
    for name, mo_nodes, fp_nodes, seconds in TABLE_I:
        objects = 6 if name == "lay table" and mo_nodes > 200 else 3 if name == "lay table" else None
        mo = generated_macro(name, mo_nodes, objects=objects)
        row = f"{name:<16}{mo_nodes:>5}{fp_nodes:>6}{seconds:>7.2f} |{mo.size:>5}"
        for r in ROBOTS:
            t, c, size = best(mo, r)
            row += f"{size:>16}{t * 1000:>8.1f}{c * 1000:>7.1f}"
            largest[r] = t
        print(row)
    print(f"target: the {TABLE_I[-1][1]}-node operator under {TARGET_MS:g} ms (paper: {TABLE_I[-1][3]:g} s): "
          + ", ".join(f"{r} {t * 1000:.1f} ms {'met' if t * 1000 < TARGET_MS else 'MISSED'}"
                      for r, t in largest.items()))
    phase_table(generated_macro("lay table", 228, objects=6))
    print("\nLinear growth: laying the table with N macro-operator nodes (dual-panda)")
    print(f"{'MO nodes':>9}{'objects':>9}{'FP nodes':>10}{'ms':>10}{'cpu ms':>10}{'us/MO node':>12}{'cpu us/node':>13}")
    sizes, cpu_times = [], []
    for nodes in (228, 500, 1000, 2500, 5000, 10000):
        objects = max(6, nodes // 38)
        mo = generated_macro("lay table", nodes, objects=objects)
        t, c, size = best(mo, "dual-panda", repeat=REPEAT if nodes <= 1000 else 3)
        print(f"{mo.size:>9}{objects:>9}{size:>10}{t * 1000:>10.1f}{c * 1000:>10.1f}{t / mo.size * 1e6:>12.1f}"
              f"{c / mo.size * 1e6:>13.1f}")
        if nodes >= 500:  # past the fixed cost of a compile (the clingo program's rules, ~3 ms)
            sizes.append(mo.size)
            cpu_times.append(c)
    slope = float(np.polyfit(np.log(sizes), np.log(cpu_times), 1)[0])
    print(f"growth: CPU time ~ nodes^{slope:.2f} from {sizes[0]} to {sizes[-1]} nodes (least squares on log-log; "
          f"1 is linear): {'linear' if slope < 1.15 else 'NOT linear'}")


if __name__ == "__main__":
    main()
