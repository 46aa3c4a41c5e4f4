"""Flexible Programs in the PyBullet world (seed 002, VI.B): the table-setting program on each robot.

Compiles the table-setting macro operator (a two-hand demonstration) for each target robot and runs
it in the simulation with N seeds of the motion planner (seed 0 alone by default: the objects start
where the scene lays them, and seeds 0-2 gave the same runs to 0.1 s), in the table-setting scene
and in the same scene moved 0.5 m to the left along the table's edge (where one fixed arm reaches no
grasp of the plate, and the mobile robot must drive).  Prints, per robot and scene, how many runs
passed the final-state check, the program's time (its parallel schedule), the simulated seconds the
physics ran, the wall-clock seconds per run and why runs failed.
Usage: python bench/bench_program_sim.py [--seeds 1] [--robots dual-panda,panda,albert]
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

from executor.program_sim import run_in_simulation  # noqa: E402
from kb.demonstration import demonstrate_table_setting  # noqa: E402
from kb.scene import load_scene  # noqa: E402
from reasoner.program_compile import compile_program  # noqa: E402
from reasoner.segmentation import segment_trace  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--robots", default="dual-panda,panda,albert")
    args = ap.parse_args()
    trace, _ = demonstrate_table_setting(("plate", "saucer", "cup"), seed=1,
                                         hands={"plate": "left", "saucer": "right", "cup": "right"})
    macro = segment_trace(trace).macro
    base = load_scene("table-setting")
    scenes = {"table-setting": base, "moved 0.5 m left": base.moved(-0.5)}
    print(f"{'robot':<11} {'scene':<17} {'passed':>7} {'program s':>10} {'physics s':>10} {'wall s':>7}  failures")
    print("-" * 100)
    for robot in args.robots.split(","):
        program = compile_program(macro, robot)
        for label, scene in scenes.items():
            passed, times, physics, walls = 0, [], [], []
            failures: collections.Counter[str] = collections.Counter()
            for seed in range(args.seeds):
                t0 = time.perf_counter()
                run, _, sim = run_in_simulation(program, scene, seed=seed)
                walls.append(time.perf_counter() - t0)
                if run.success:
                    passed += 1
                    times.append(run.time)
                    physics.append(sim)
                else:
                    failures[run.message.split(":")[0][:40]] += 1
                print(f"  {robot} {label} seed {seed}: {run.status} in {run.time:.1f} s", file=sys.stderr)

            def med(values: list[float]) -> str:
                return f"{statistics.median(values):.1f}" if values else "-"

            why = ", ".join(f"{k} ({n})" for k, n in failures.most_common())
            print(f"{robot:<11} {label:<17} {passed:>3}/{args.seeds:<3} {med(times):>10} {med(physics):>10} "
                  f"{med(walls):>7}  {why}")


if __name__ == "__main__":
    main()
