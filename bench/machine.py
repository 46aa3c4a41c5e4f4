"""What the machine was like during a benchmark: its load and its speed right now.

The same virtual machine runs a fixed workload up to twice as fast at one hour as at another (other
guests on the host; the load average inside does not show it), so each benchmark prints this line
first: figures taken at different times compare through the reference time.
"""

from __future__ import annotations

import os
import time

import clingo


def reference_ms() -> float:
    """Best of five: ground and solve a fixed clingo program (a fixed grid) -- the kind of work
    the planner and the compiler do."""
    program = "#const n=40. q(1..n,1..n). { at(X,Y) : q(X,Y) } 1 :- q(X,_). :- at(X,Y), at(X2,Y), X < X2."
    best = float("inf")
    for _ in range(5):
        start = time.perf_counter()
        ctl = clingo.Control(["--warn=none"])
        ctl.add("base", [], program)
        ctl.ground([("base", [])])
        ctl.solve()
        best = min(best, time.perf_counter() - start)
    return best * 1000


def describe() -> str:
    load = ", ".join(f"{v:.2f}" for v in os.getloadavg())
    return (f"machine: load average {load} on {os.cpu_count()} cpus; reference workload {reference_ms():.0f} ms "
            "(lower is a faster moment; compare runs through it)")


if __name__ == "__main__":
    print(describe())
