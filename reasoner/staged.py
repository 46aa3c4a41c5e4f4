"""A plan built one instruction at a time: seed 000's connection loop (Fig. 9) as answer-set stages.

For main motion i = 1..N (Fig. 9: "after the above process is performed for the main motion (i)"),
the planning encoding completes just that instruction from the configuration the earlier ones left
(its missing sub-units, its hand), and schedules it against the times the earlier units keep each
hand and object busy (``ready/2`` of timing.lp).  Every stage is a small problem, so long recipes
get a good plan quickly; the full search then starts from it (:mod:`reasoner.solve`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import clingo

from kb.model import PlanningError
from reasoner.facts import InstructionFacts, instruction_facts
from reasoner.library import UnitLibrary
from reasoner.search import Search, implied_instructions, makespan_of, schedule, used_by_step

__all__ = ["Stages", "plan_by_stages"]


@dataclass
class Stages:
    """The units found stage by stage, in order, with what each step touches and its makespan."""

    sequence: list[clingo.Symbol]
    used: list[frozenset[str]]
    makespan: int


def _state_facts(atoms: list[clingo.Symbol], horizon: int) -> list[str]:
    return [f"init({s.arguments[0]})." for s in atoms
            if s.name == "holds" and len(s.arguments) == 2 and s.arguments[1].number == horizon
            and s.arguments[0].name in ("at", "state", "done")]


def plan_by_stages(library: UnitLibrary, static: list[str], initial: list[str],
                   instructions: Sequence[InstructionFacts], *, time_limit: float, hands_free_at_end: bool,
                   explain: Callable[[list[clingo.Symbol], str, clingo.Control], str]) -> Stages:
    """Plan the instructions in text order, each completed and scheduled given the earlier ones.

    Raises PlanningError (with the program's explanation) when a stage has no plan.
    """
    started = time.monotonic()
    state = list(initial)
    roles: list[str] = []
    ready: dict[str, int] = {}
    sequence: list[clingo.Symbol] = []
    used: list[frozenset[str]] = []
    for position, ins in enumerate(instructions):
        last = position == len(instructions) - 1
        left = time_limit - (time.monotonic() - started)
        budget = max(0.3, left / (len(instructions) - position))
        facts = (static + state + roles + instruction_facts([ins])
                 + [f"ready({r},{v})." for r, v in sorted(ready.items())])
        search = Search(library, facts + implied_instructions(library, facts), time_limit=budget,
                        hands_free_at_end=last and hands_free_at_end)
        search.ground_base()
        status, _, core = search.solve(search.assumptions("filled"), minimise_core=True)
        if status == "unsat":
            raise PlanningError(explain(core, "filled", search.ctl))
        search.settle("filled")
        atoms = None
        while search.horizon < 12 and search.remaining() > 0:
            search.add_step()
            status, atoms, core = search.solve(search.assumptions("done"))
            if status in ("sat", "optimal"):
                break
            atoms = None
        if atoms is None:
            if status == "unsat":
                raise PlanningError(explain(search.minimal_core(core), "done", search.ctl))
            raise PlanningError(f"no plan found for instruction {ins.index + 1} ({ins.motion}) within "
                                f"{budget:.1f} s; raise --time-limit")
        search.settle("done")
        # tighten this stage's end, then prefer fewer units and the nearer hand
        span = makespan_of(atoms, ready)
        while search.remaining() > 0:
            search.set_bound(span - 1)
            status, better, _ = search.solve()
            if status != "sat" or better is None:
                break
            atoms, span = better, makespan_of(better, ready)
        if search.remaining() > 0:
            search.set_bound(span)
            _, better, _ = search.solve(optimise=True)
            if better is not None and makespan_of(better, ready) <= span:
                atoms = better
        steps, times = schedule(atoms, ready)
        step_used = used_by_step(atoms)
        for t, action in zip(sorted(times), steps, strict=True):
            sequence.append(action)
            used.append(step_used.get(t, frozenset()))
            for r in step_used.get(t, ()):
                ready[r] = max(ready.get(r, 0), times[t][1])
        horizon = max(times, default=0)
        state = _state_facts(atoms, horizon) if horizon else state
        roles += [f"{s}." for s in atoms if s.name == "role" and s.arguments[0] == clingo.Number(ins.index)]
    return Stages(sequence, used, max(ready.values(), default=0))


def canonical_order(stages: Stages, key: dict[str, int]) -> list[clingo.Symbol]:
    """The same plan with neighbouring steps that touch nothing in common in key order, as the
    symmetry breaking of timing.lp requires (swapping them changes neither state nor schedule)."""
    steps = list(zip(stages.sequence, stages.used, strict=True))
    changed = True
    while changed:
        changed = False
        for i in range(len(steps) - 1):
            (a, ua), (b, ub) = steps[i], steps[i + 1]
            if not (ua & ub) and key[str(a)] > key[str(b)]:
                steps[i], steps[i + 1] = steps[i + 1], steps[i]
                changed = True
    return [a for a, _ in steps]
