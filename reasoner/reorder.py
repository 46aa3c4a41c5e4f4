"""Improving a plan by moving its units: earlier or later, to the other hand, a tool's stay in one
hand as a block, two stays of one tool made one, or a stay's last units handed to the other hand.

A plan built stage by stage (seed 000, Fig. 9's loop over the main motions) inserts each sub-unit
when its main unit's stage comes: the plate is brought out of storage when the text first puts
something on it, by the one hand that reaches it, however busy that hand is by then; the peeler
is put down to set the cucumber on the board, because the stage that peels the potato did not
know the cucumber would be peeled next.  Such moves change the order, the hand, or drop a
release and the grasp that follows it, so they are cheap to try:

- which units must keep their order, and whether the hands allow an order, is read off the
  units' input and output nodes (:mod:`reasoner.interference`);
- the schedule of every candidate order is estimated in Python (each unit keeps its seconds and
  what it touches, the other hand's name put in for the one it leaves); a compound move is
  compacted first (:func:`compacted`, a serial schedule generation);
- only the most promising candidates are checked by the planning program (every unit's input
  nodes, with all steps fixed), which has the last word.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

import clingo

from reasoner.interference import Interference, Precedence, compacted, tool_stays
from reasoner.search import Search, schedule, used_by_step
from reasoner.staged import Stages, canonical_order

__all__ = ["improve_by_moves", "plan_in_order"]

_CHECKED_PER_ROUND = 12
"""Candidates (best estimate first) the planning program checks before a round gives up."""


class _Estimate:
    """The makespan of the plan's units run in a given order, and the sum of their ends: of two
    orders that end together, the one whose units end sooner leaves more room to the moves after
    it (the tomato set on the board before the peeler is taken up ends no peel sooner, until the
    bowl is set out early too).  Each unit keeps its seconds and what it touches.

    The estimate runs for every candidate order of a round, and most of them begin as the plan's
    own order (``base``): the schedule of each of its beginnings is kept, and a candidate is
    estimated from where it leaves the plan's order.  Units are looked up by identity (the
    orders of a round are made of the same symbols) and what they touch is numbered."""

    def __init__(self, seconds: dict[clingo.Symbol, int], used: dict[clingo.Symbol, frozenset[str]],
                 base: Sequence[clingo.Symbol]) -> None:
        self._seconds = seconds
        self._used = used
        self._numbers: dict[str, int] = {}
        for touched in used.values():
            for r in touched:
                self._numbers.setdefault(r, len(self._numbers))
        self._rows: dict[int, tuple[clingo.Symbol, int, tuple[int, ...]]] = {}
        self._base = list(base)
        # the schedule before each position of the base order: (last end of each resource, makespan, sum of ends)
        self._before: list[tuple[list[int], int, int]] = []
        self._run(self._base, [0] * len(self._numbers), 0, 0, self._before)

    def _run(self, units: Sequence[clingo.Symbol], last_end: list[int], makespan: int, total: int,
             record: list[tuple[list[int], int, int]] | None = None) -> tuple[int, int]:
        """Schedule ``units`` after a beginning that left ``last_end``, ``makespan`` and ``total``
        (``last_end`` is changed); with ``record``, keep the schedule before each of them, and after
        the last.  This loop is most of a round's time: rows are looked up by identity."""
        rows = self._rows
        for unit in units:
            if record is not None:
                record.append((list(last_end), makespan, total))
            row = rows.get(id(unit))
            if row is None or row[0] is not unit:
                row = rows[id(unit)] = (unit, self._seconds[unit],
                                        tuple(self._numbers[r] for r in self._used[unit]))
            touched = row[2]
            end = max([last_end[r] for r in touched], default=0) + row[1]
            for r in touched:
                last_end[r] = end
            total += end
            if end > makespan:
                makespan = end
        if record is not None:
            record.append((last_end, makespan, total))
        return makespan, total

    def __call__(self, order: Sequence[clingo.Symbol]) -> tuple[int, int]:
        base = self._base
        shared = 0
        limit = min(len(order), len(base))
        while shared < limit and order[shared] is base[shared]:
            shared += 1
        last_end, makespan, total = self._before[shared]
        return self._run(order[shared:], list(last_end), makespan, total)


def _measure(plan: list[clingo.Symbol]) -> tuple[int, int]:
    """What :class:`_Estimate` measures, of a plan's own schedule."""
    _, times = schedule(plan)
    ends = [end for _, end in times.values()]
    return max(ends, default=0), sum(ends)


@functools.lru_cache(maxsize=4096)
def _other_hand(action: clingo.Symbol, hands: tuple[clingo.Symbol, clingo.Symbol]) -> clingo.Symbol | None:
    """The same unit on the other hand (a main unit's acting and supporting hands swapped); the
    same symbol every time, so that the moves' caches by identity know it again."""
    left, right = hands
    swap = {left: right, right: left}
    if not any(x in swap for x in action.arguments):
        return None
    return clingo.Function(action.name, [swap.get(x, x) for x in action.arguments])


def _on_other_hand(unit: clingo.Symbol, hands: tuple[clingo.Symbol, clingo.Symbol],
                   seconds: dict[clingo.Symbol, int], used: dict[clingo.Symbol, frozenset[str]],
                   ) -> clingo.Symbol | None:
    """:func:`_other_hand` of the unit, given the unit's seconds and what it touches, the other
    hand's name put in for its own (in ``seconds`` and ``used``); None for a unit of no hand."""
    other = _other_hand(unit, hands)
    if other is not None and other not in used:
        names = {str(h) for h in hands}
        seconds[other] = seconds[unit]
        used[other] = frozenset((used[unit] - names) | {str(h) for h in other.arguments if h in hands})
    return other


def plan_in_order(search: Search, order: Sequence[clingo.Symbol], used: dict[clingo.Symbol, frozenset[str]],
                  budget: float) -> list[clingo.Symbol] | None:
    """The plan of these units in this order (put in the order the symmetry breaking of timing.lp
    wants first, with what each touches in ``used``), if the planning program accepts it; the
    search's steps after the last unit stay empty, and it grounds the steps a longer order needs."""
    key = {str(a): k for k, a in enumerate(search.actions)}
    steps = canonical_order(Stages(list(order), [used[a] for a in order], 0, []), key)
    if len(steps) > search.horizon:
        search.add_step(len(steps) - search.horizon)
    fixed = [(clingo.Function("occ", [a, clingo.Number(t)]), True) for t, a in enumerate(steps, start=1)]
    atoms = search.ctl.symbolic_atoms
    if any(atoms[occ] is None for occ, _ in fixed):  # a unit the search left out, or none at that step
        return None
    fixed += [(clingo.Function("busy", [clingo.Number(t)]), False) for t in range(len(steps) + 1, search.horizon + 1)]
    search.set_bound(None)
    status, atoms, _ = search.solve(fixed, budget=budget)
    return atoms if status == "sat" else None


def _segment_moves(order: Sequence[clingo.Symbol], members: list[int], used: dict[clingo.Symbol, frozenset[str]],
                   seconds: dict[clingo.Symbol, int], hands: tuple[clingo.Symbol, clingo.Symbol] | None,
                   known: set[clingo.Symbol], precede: list[set[int]]) -> list[list[clingo.Symbol]]:
    """A tool's stay in one hand moved as one block, on the same hand or the other, to every place
    where each of its units keeps its order with the units it must (the stirring spoon taken up by
    the idle hand while the other still cuts).  ``precede``: :class:`Precedence` of the order."""
    block = [order[p] for p in members]
    inside = set(members)
    rest = [a for p, a in enumerate(order) if p not in inside]
    # the block goes after every unit before one of its units that it must follow, and before
    # every unit after one of them that must follow it
    first, last = 0, len(rest)
    position = 0
    for p in range(len(order)):
        if p in inside:
            continue
        if any(p < m and p in precede[m] for m in members):
            first = max(first, position + 1)
        if any(p > m and m in precede[p] for m in members):
            last = min(last, position)
        position += 1
    if first > last:
        return []
    variants = [block]
    if hands:
        other = [_on_other_hand(a, hands, seconds, used) for a in block]
        if all(o is not None and o in known and o not in order for o in other):
            variants.append(other)
    found: list[list[clingo.Symbol]] = []
    in_place = members == list(range(members[0], members[0] + len(members)))  # a block already
    for units in variants:
        for q in range(first, last + 1):
            moved = rest[:q] + units + rest[q:]
            if not (units is block and in_place and q == members[0]):
                found.append(moved)
    return found


def _earlier_with_closure(chosen: set[int], before: int, precede: list[set[int]]) -> tuple[list[int], set[int]]:
    """The positions of an order with those ``chosen`` moved to just before position ``before``,
    together with every position between that one of them must follow (the others keep their
    order); and the positions moved."""
    group = set(chosen)
    for k in range(max(chosen), before - 1, -1):
        if k not in group and any(k in precede[g] for g in group if g > k):
            group.add(k)
    rest = [k for k in range(before, len(precede)) if k not in group]
    return list(range(before)) + sorted(group) + rest, group


def _later_with_closure(chosen: set[int], after: int, precede: list[set[int]]) -> tuple[list[int], set[int]]:
    """The positions of an order with those ``chosen`` moved to just after position ``after``,
    together with every position between that must follow one of them (the others keep their
    order); and the positions moved."""
    group = set(chosen)
    for k in range(min(chosen), after + 1):
        if k not in group and precede[k] & group:
            group.add(k)
    kept = [k for k in range(after + 1) if k not in group]
    return kept + sorted(group) + list(range(after + 1, len(precede))), group


def _joined_stays(order: Sequence[clingo.Symbol], used: dict[clingo.Symbol, frozenset[str]],
                  precede: list[set[int]]) -> list[list[clingo.Symbol]]:
    """Two stays of one tool in one hand made one (seed 000, 3.1.2: a cook does not put the
    knife down between two cuts to fetch the onion): the release that ends the first and the
    grasp that begins the second are dropped, and what the hand did between them is moved out of
    the way -- before the first stay, with whatever it must follow; or after the second, with
    whatever must follow it; or each part where it can go -- unless that would move a unit that
    works with the tool.  ``precede``: :class:`~reasoner.interference.Precedence` of the order."""
    found: list[list[clingo.Symbol]] = []
    stays = tool_stays(order, used)
    for p, unit in enumerate(order):
        if unit.name != "release":
            continue
        tool, hand = (str(x) for x in unit.arguments)
        grasps = [k for k in range(p) if order[k].name == "grasp" and order[k].arguments == unit.arguments]
        q = next((k for k in range(p + 1, len(order)) if order[k].name in ("grasp", "release", "hand_over")
                  and str(order[k].arguments[0]) == tool), None)
        if not grasps or q is None or order[q].name != "grasp" or order[q].arguments != unit.arguments:
            continue
        end = next((k for k in range(q + 1, len(order)) if order[k].name in ("release", "hand_over")
                    and str(order[k].arguments[0]) == tool), None)
        if end is None:
            continue
        first = grasps[-1]
        between = {k for k in range(p + 1, q) if hand in used[order[k]]}
        with_tool = {k for k in range(len(order)) if tool in used[order[k]]} - {p, q}

        def keep(positions: list[int], p: int = p, q: int = q) -> list[clingo.Symbol]:
            return [order[k] for k in positions if k not in (p, q)]

        if not between:
            found.append(keep(list(range(len(order)))))
            continue
        for positions, group in (_earlier_with_closure(between, first, precede),
                                 _later_with_closure(between, end, precede)):
            if not group & with_tool:
                found.append(keep(positions))
        # each part where it can go: before the first stay what can (the cucumber set on the board
        # before the peeler is taken up), after the second the rest (the cuts after the last peel);
        # another tool's stay in the hand goes one way as a whole
        stay_of = {k: set(members) for members in stays for k in members if between.issuperset(members)}
        early: set[int] = set()
        for k in sorted(between):
            group = _earlier_with_closure(stay_of.get(k, {k}), first, precede)[1]
            if not group & with_tool and all(stay_of.get(g, {g}) <= group for g in group & between):
                early |= group
        if not early or not between - early:
            continue
        late = _later_with_closure(between - early, end, precede)[1]
        if not late & (with_tool | early):
            middle = [k for k in range(first, end + 1) if k not in early and k not in late]
            found.append(keep(list(range(first)) + sorted(early) + middle + sorted(late)
                              + list(range(end + 1, len(order)))))
    return found


def _handed_stays(order: Sequence[clingo.Symbol], used: dict[clingo.Symbol, frozenset[str]],
                  seconds: dict[clingo.Symbol, int], hands: tuple[clingo.Symbol, clingo.Symbol],
                  known: set[clingo.Symbol], interference: Interference) -> list[list[clingo.Symbol]]:
    """A tool's stay in one hand with its last units handed to the other hand (seed 000, Table 2:
    the hand-over sub-motion): the hand that alone reaches the knife hands it over for the last
    cuts and stirs meanwhile; the other hand puts the tool back, or hands it back to be put back
    where only the first reaches.  Each split of the stay is tried; the units the hand-overs and
    the other hand's variants need (their seconds, what they touch) are added to ``seconds`` and
    ``used``."""
    found: list[list[clingo.Symbol]] = []
    for members in tool_stays(order, used):
        grasp, release = order[members[0]], order[members[-1]]
        if release.name != "release":
            continue
        tool, hand = grasp.arguments
        other = hands[1] if hand == hands[0] else hands[0]
        over = clingo.Function("hand_over", [tool, hand, other])
        back = clingo.Function("hand_over", [tool, other, hand])
        put_back = clingo.Function("release", [tool, other])
        if over not in known:
            continue
        for unit in (over, back, put_back):
            nodes = interference.nodes(unit)
            if unit in known and nodes.seconds is not None:
                seconds[unit] = nodes.seconds
                used[unit] = frozenset({str(tool)} | nodes.occupies)
        ending = [put_back] if put_back in known else [back, release] if back in known else None
        if ending is None:
            continue
        mains = members[1:-1]
        for split in range(len(mains)):
            moved = [_on_other_hand(order[k], hands, seconds, used) for k in mains[split:]]
            if any(m is None or m not in known for m in moved):
                continue
            swap = dict(zip(mains[split:], moved, strict=True))
            result: list[clingo.Symbol] = []
            for k, unit in enumerate(order):
                if k == mains[split]:
                    result.append(over)
                if k == members[-1]:
                    result.extend(ending)
                else:
                    result.append(swap.get(k, unit))
            found.append(result)
    return found


def _neighbours(order: list[clingo.Symbol], seconds: dict[clingo.Symbol, int],
                used: dict[clingo.Symbol, frozenset[str]], hands: tuple[clingo.Symbol, clingo.Symbol] | None,
                known: set[clingo.Symbol],
                interference: Interference) -> list[list[clingo.Symbol]]:
    """Every order one move away from ``order``: a unit earlier or later (past the units it need
    not keep its order with) or on the other hand; a tool's stay as a block (:func:`_segment_moves`),
    two stays joined (:func:`_joined_stays`), a stay's last units handed over (:func:`_handed_stays`).
    The units a move brings in get their seconds and what they touch in ``seconds`` and ``used``."""
    precede_of = Precedence(interference, used)
    precede = precede_of(order)
    orders: list[list[clingo.Symbol]] = []
    swaps: list[list[clingo.Symbol]] = []  # one unit on the other hand
    for p, unit in enumerate(order):
        rest = order[:p] + order[p + 1:]
        for q in range(p - 1, -1, -1):
            if q in precede[p]:
                break
            orders.append(rest[:q] + [unit] + rest[q:])
        for q in range(p + 1, len(order)):
            if p in precede[q]:
                break
            orders.append(rest[:q] + [unit] + rest[q:])
        other = _on_other_hand(unit, hands, seconds, used) if hands else None
        if other is not None and other in known and other not in order:
            swaps.append(order[:p] + [other] + order[p + 1:])
    for members in tool_stays(order, used):
        orders.extend(_segment_moves(order, members, used, seconds, hands, known, precede))
    handed = _handed_stays(order, used, seconds, hands, known, interference) if hands else []
    # a compound move leaves units waiting that could go earlier now, and a unit on the other hand
    # often has to wait for that hand somewhere else (the onion put in the pot by the hand that
    # first puts the knife down): each is tried as it is and compacted, and so is the plan's own order
    for moved in _joined_stays(order, used, precede) + handed + swaps + [order]:
        orders.append(moved)
        compact = compacted(moved, seconds, used, precede_of(moved), interference)
        if compact is not None:
            orders.append(compact)
    return orders


def improve_by_moves(search: Search, plan: list[clingo.Symbol], lower_bound: int,
                     hands: tuple[clingo.Symbol, clingo.Symbol] | None) -> list[clingo.Symbol]:
    """Make the best of the moves (:func:`_neighbours`), again and again, while one shortens the
    makespan, or ends the units sooner (:class:`_Estimate`), and the search has time; the plan is
    returned as the search's model of it.  Each round estimates every move in Python and has the
    planning program check the best few (:func:`plan_in_order`)."""
    # the units the search may choose (not left out, nor beyond reach wherever they run; the
    # grounder leaves out of the first steps a unit whose input nodes cannot hold that early)
    atoms = search.ctl.symbolic_atoms
    last = clingo.Number(search.horizon)
    known = {a for a in search.actions if atoms[clingo.Function("occ", [a, last])] is not None}
    interference = Interference(search, {str(h) for h in hands} if hands else set())
    measure = _measure(plan)
    while measure[0] > lower_bound and search.remaining() > 0:
        order, times = schedule(plan)
        used_at = used_by_step(plan)
        seconds = {a: times[t][1] - times[t][0] for t, a in zip(sorted(times), order, strict=True)}
        used = {a: used_at.get(t, frozenset()) for t, a in zip(sorted(times), order, strict=True)}
        orders = _neighbours(order, seconds, used, hands, known, interference)
        estimate_of = _Estimate(seconds, used, order)
        candidates: list[tuple[tuple[int, int], list[clingo.Symbol]]] = []
        for moved in orders:
            estimate = estimate_of(moved)
            if estimate < measure and interference.feasible(moved):
                candidates.append((estimate, moved))
        candidates.sort(key=lambda c: c[0])
        better = None
        for _, moved in candidates[:_CHECKED_PER_ROUND]:
            if search.remaining() <= 0:
                break
            atoms = plan_in_order(search, moved, used, min(search.remaining(), 0.3))
            if atoms is not None and _measure(atoms) < measure:
                better = atoms
                break
        if better is None:
            break
        plan, measure = better, _measure(better)
    return plan
