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
from reasoner.search import Search, schedule, used_by_step

__all__ = ["Stages", "plan_by_stages", "canonical_order"]

_STAGE_STEPS = 12
"""The most units one instruction may need (its sub-units and implied main units included)."""


@dataclass
class Stages:
    """The units found stage by stage, in order, with what each step touches, the makespan, and
    the atoms of the whole plan (each stage's steps shifted after the earlier stages')."""

    sequence: list[clingo.Symbol]
    used: list[frozenset[str]]
    makespan: int
    atoms: list[clingo.Symbol]


_STEPPED = {"occ", "used", "holds"}
_STATIC = {"action", "motion", "acting", "support", "uses", "pre", "add", "del", "main_of", "role", "duration"}


def _shifted(atoms: list[clingo.Symbol], offset: int, last: int, first_stage: bool) -> list[clingo.Symbol]:
    """A stage's atoms as part of the whole plan: steps 1..last become offset+1..offset+last."""
    out = []
    for s in atoms:
        if s.type != clingo.SymbolType.Function:
            continue
        if s.name in _STATIC:
            out.append(s)
            continue
        if s.name not in _STEPPED or len(s.arguments) != 2:
            continue
        t = s.arguments[1].number
        if t > last or (t == 0 and not first_stage):
            continue
        out.append(clingo.Function(s.name, [s.arguments[0], clingo.Number(t + offset)]))
    return out


def _stage_end(atoms: list[clingo.Symbol], ready: dict[str, int]) -> int:
    """When the stage's last unit ends (what its bound constrains), given what is busy before."""
    _, times = schedule(atoms, ready)
    return max((end for _, end in times.values()), default=0)


def _stage_floor(ctl: clingo.Control, group: Sequence[InstructionFacts], ready: dict[str, int]) -> int:
    """No stage ends before each of its text units could run once its objects are free."""
    indices = {clingo.Number(ins.index) for ins in group}
    objects: dict[clingo.Symbol, set[str]] = {}
    for a in ctl.symbolic_atoms.by_signature("role", 3):
        if a.is_fact and a.symbol.arguments[0] in indices:
            objects.setdefault(a.symbol.arguments[0], set()).add(str(a.symbol.arguments[2]))
    durations: dict[clingo.Symbol, int] = {}
    for a in ctl.symbolic_atoms.by_signature("duration", 2):
        index, seconds = a.symbol.arguments
        if index in indices and seconds.type == clingo.SymbolType.Number:
            durations[index] = seconds.number
    return max((max((ready.get(o, 0) for o in objects.get(i, ())), default=0) + durations.get(i, 0)
                for i in indices), default=0)


def _state_facts(atoms: list[clingo.Symbol], horizon: int) -> list[str]:
    return [f"init({s.arguments[0]})." for s in atoms
            if s.name == "holds" and len(s.arguments) == 2 and s.arguments[1].number == horizon
            and s.arguments[0].name in ("at", "state", "done")]


def plan_by_stages(library: UnitLibrary, static: list[str], initial: list[str],
                   instructions: Sequence[InstructionFacts], implied: dict[clingo.Symbol, list[str]], *,
                   time_limit: float, hands_free_at_end: bool,
                   explain: Callable[[list[clingo.Symbol], str, clingo.Control], str], window: int = 2) -> Stages:
    """Plan the instructions in text order, ``window`` at a time, each stage completed and scheduled
    given the earlier ones.

    Raises PlanningError (with the program's explanation) when a stage has no plan.
    """
    started = time.monotonic()
    state = list(initial)
    roles: list[str] = []
    ready: dict[str, int] = {}
    sequence: list[clingo.Symbol] = []
    used: list[frozenset[str]] = []
    whole: dict[str, clingo.Symbol] = {}
    groups = [list(instructions[k:k + window]) for k in range(0, len(instructions), window)]
    for position, group in enumerate(groups):
        last = position == len(groups) - 1
        left = time_limit - (time.monotonic() - started)
        budget = max(1.0, left / (len(groups) - position))
        facts = (static + state + roles + instruction_facts(group)
                 + [f"ready({r},{v})." for r, v in sorted(ready.items())]
                 + [f for ins in group for f in implied.get(clingo.Number(ins.index), [])])
        search = Search(library, sorted(set(facts), key=facts.index), time_limit=budget,
                        hands_free_at_end=last and hands_free_at_end)
        search.ground_base()
        status, _, core = search.solve(search.assumptions("filled"), minimise_core=True)
        if status == "unsat":
            raise PlanningError(explain(core, "filled", search.ctl))
        search.settle("filled")
        atoms = None
        extended = False
        while search.horizon < _STAGE_STEPS * len(group):
            if search.remaining() <= 0:
                if extended:
                    break
                # a stage must not fail for want of a second: give it once more time than planned
                search.time_limit += max(5.0, budget)
                extended = True
            search.add_step()
            status, atoms, core = search.solve(search.assumptions("done"))
            if status in ("sat", "optimal"):
                break
            atoms = None
        if atoms is None:
            if status == "unsat" and search.horizon >= _STAGE_STEPS * len(group):
                raise PlanningError(explain(search.minimal_core(core), "done", search.ctl))
            raise PlanningError(f"no plan found for instructions {group[0].index + 1}-{group[-1].index + 1} "
                                f"within {budget:.1f} s; raise --time-limit")
        search.settle("done")
        # tighten this stage's end (bisection on the bound), then prefer fewer units and the nearer hand
        low, span = _stage_floor(search.ctl, group, ready), _stage_end(atoms, ready)
        while low < span and search.remaining() > 0:
            middle = (low + span) // 2
            search.set_bound(middle)
            status, better, _ = search.solve()
            if status == "sat" and better is not None:
                atoms, span = better, _stage_end(better, ready)
            elif status == "unsat":
                low = middle + 1
            else:
                break
        if search.remaining() > 0:
            search.set_bound(span)
            _, better, _ = search.solve(optimise=True)
            if better is not None and _stage_end(better, ready) <= span:
                atoms = better
        steps, times = schedule(atoms, ready)
        step_used = used_by_step(atoms)
        for t, action in zip(sorted(times), steps, strict=True):
            sequence.append(action)
            used.append(step_used.get(t, frozenset()))
            for r in step_used.get(t, ()):
                ready[r] = max(ready.get(r, 0), times[t][1])
        horizon = max(times, default=0)
        full = search.full_atoms(atoms)
        for symbol in _shifted(full, len(sequence) - len(steps), horizon, position == 0):
            whole.setdefault(str(symbol), symbol)
        state = _state_facts(full, horizon) if horizon else state
        indices = {clingo.Number(ins.index) for ins in group}
        roles += [f"{s}." for s in full if s.name == "role" and s.arguments[0] in indices]
    return Stages(sequence, used, max(ready.values(), default=0), list(whole.values()))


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
