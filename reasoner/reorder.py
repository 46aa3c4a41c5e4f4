"""Improving a plan by moving its units: each unit tried earlier in the plan, or on the other hand.

A plan built stage by stage (seed 000, Fig. 9's loop over the main motions) inserts each sub-unit
when its main unit's stage comes: the plate is brought out of storage when the text first puts
something on it, by the one hand that reaches it, however busy that hand is by then.  Brought out
at the start, while that hand waits for the cutting board anyway, it costs nothing.  Such a move
changes no unit, only the order (or the hand), so it is cheap to try: the schedule of every
candidate order is estimated in Python (each unit keeps its seconds and what it touches, the
other hand's name put in for the one it leaves), and only the most promising candidates are
checked by the planning program (every unit's input nodes, with all steps fixed).
"""

from __future__ import annotations

from collections.abc import Sequence

import clingo

from reasoner.search import Search, earliest_times, makespan_of, schedule, used_by_step
from reasoner.staged import Stages, canonical_order

__all__ = ["improve_by_moves", "plan_in_order"]

_CHECKED_PER_ROUND = 12
"""Candidates (best estimate first) the planning program checks before a round gives up."""


def _estimate(sequence: Sequence[tuple[int, frozenset[str]]]) -> int:
    """The makespan of units run in this order, given as (seconds, what each touches)."""
    return max((end for _, end in earliest_times(sequence)), default=0)


_NEEDS_FREE_HAND = frozenset({"pick_and_place", "grasp"})


def _hands_free(order: Sequence[clingo.Symbol], position: int, hands: set[str]) -> bool:
    """Whether the hand of a pick-and-place or a grasp at ``position`` holds nothing there: what
    the grasps, releases and hand-overs before it leave in the hands."""
    unit = order[position]
    if unit.name not in _NEEDS_FREE_HAND:
        return True
    holding: dict[str, int] = {}
    for earlier in order[:position]:
        names = [str(x) for x in earlier.arguments]
        if earlier.name == "grasp":
            holding[names[-1]] = holding.get(names[-1], 0) + 1
        elif earlier.name == "release":
            holding[names[-1]] = holding.get(names[-1], 0) - 1
        elif earlier.name == "hand_over":
            holding[names[1]] = holding.get(names[1], 0) - 1
            holding[names[2]] = holding.get(names[2], 0) + 1
    hand = next((str(x) for x in unit.arguments if str(x) in hands), None)
    return hand is None or holding.get(hand, 0) <= 0


def _other_hand(action: clingo.Symbol, hands: tuple[clingo.Symbol, clingo.Symbol]) -> clingo.Symbol | None:
    """The same unit on the other hand (a main unit's acting and supporting hands swapped)."""
    left, right = hands
    swap = {left: right, right: left}
    if not any(x in swap for x in action.arguments):
        return None
    return clingo.Function(action.name, [swap.get(x, x) for x in action.arguments])


def plan_in_order(search: Search, order: Sequence[clingo.Symbol], used: dict[clingo.Symbol, frozenset[str]],
                  budget: float) -> list[clingo.Symbol] | None:
    """The plan of these units in this order (put in the order the symmetry breaking of timing.lp
    wants first, with what each touches in ``used``), if the planning program accepts it; the
    search's steps after the last unit stay empty."""
    key = {str(a): k for k, a in enumerate(search.actions)}
    steps = canonical_order(Stages(list(order), [used[a] for a in order], 0, []), key)
    fixed = [(clingo.Function("occ", [a, clingo.Number(t)]), True) for t, a in enumerate(steps, start=1)]
    atoms = search.ctl.symbolic_atoms
    if any(atoms[occ] is None for occ, _ in fixed):  # a unit the search left out, or none at that step
        return None
    fixed += [(clingo.Function("busy", [clingo.Number(t)]), False) for t in range(len(steps) + 1, search.horizon + 1)]
    search.set_bound(None)
    status, atoms, _ = search.solve(fixed, budget=budget)
    return atoms if status == "sat" else None


def improve_by_moves(search: Search, plan: list[clingo.Symbol], lower_bound: int,
                     hands: tuple[clingo.Symbol, clingo.Symbol] | None) -> list[clingo.Symbol]:
    """Move one unit at a time, earlier in the plan or to the other hand, while a move shortens the
    makespan and the search has time; the plan is returned as the search's model of it."""
    known = set(search.actions)
    hand_names = {str(h) for h in hands} if hands else set()
    span = makespan_of(plan)
    while span > lower_bound and search.remaining() > 0:
        order, times = schedule(plan)
        used_at = used_by_step(plan)
        seconds = {a: times[t][1] - times[t][0] for t, a in zip(sorted(times), order, strict=True)}
        used = {a: used_at.get(t, frozenset()) for t, a in zip(sorted(times), order, strict=True)}
        candidates: list[tuple[int, list[clingo.Symbol]]] = []
        for p, unit in enumerate(order):
            rest = order[:p] + order[p + 1:]
            objects = used[unit] - hand_names
            for q in range(p - 1, -1, -1):
                # a unit passes only units on other objects (what it works on keeps its order), and
                # sub-units that need a free hand only to where that hand holds nothing
                if used[order[q]] & objects:
                    break
                moved = rest[:q] + [unit] + rest[q:]
                if not _hands_free(moved, q, hand_names):
                    continue
                estimate = _estimate([(seconds[a], used[a]) for a in moved])
                if estimate < span:
                    candidates.append((estimate, moved))
            other = _other_hand(unit, hands) if hands else None
            if other is not None and other in known and other not in used:
                seconds[other] = seconds[unit]
                used[other] = frozenset((used[unit] - hand_names) | {str(h) for h in other.arguments if h in hands})
                swapped = order[:p] + [other] + order[p + 1:]
                estimate = _estimate([(seconds[a], used[a]) for a in swapped])
                if estimate < span:
                    candidates.append((estimate, swapped))
        candidates.sort(key=lambda c: c[0])
        better = None
        for _, moved in candidates[:_CHECKED_PER_ROUND]:
            if search.remaining() <= 0:
                break
            atoms = plan_in_order(search, moved, used, min(search.remaining(), 0.3))
            if atoms is not None and makespan_of(atoms) < span:
                better = atoms
                break
        if better is None:
            break
        plan, span = better, makespan_of(better)
    return plan
