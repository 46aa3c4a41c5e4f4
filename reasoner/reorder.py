"""Improving a plan by moving its units: earlier or later, to the other hand, a tool's stay in one
hand as a block, or two stays of one tool made one.

A plan built stage by stage (seed 000, Fig. 9's loop over the main motions) inserts each sub-unit
when its main unit's stage comes: the plate is brought out of storage when the text first puts
something on it, by the one hand that reaches it, however busy that hand is by then; the peeler
is put down to set the cucumber on the board, because the stage that peels the potato did not
know the cucumber would be peeled next.  Such moves change the order, the hand, or drop a
release and the grasp that follows it, so they are cheap to try:

- which units must keep their order is read off their input and output nodes
  (:class:`_Interference`: one changes what the other reads or changes, or the text orders them);
  whether the hands are free where a unit needs them and reach what it takes, by following the
  order (:meth:`_Interference.feasible`);
- the schedule of every candidate order is estimated in Python (each unit keeps its seconds and
  what it touches, the other hand's name put in for the one it leaves); a compound move is
  compacted first (:func:`_compacted`, a serial schedule generation);
- only the most promising candidates are checked by the planning program (every unit's input
  nodes, with all steps fixed), which has the last word.
"""

from __future__ import annotations

import functools
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field

import clingo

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
        last_end, makespan, total = [0] * len(self._numbers), 0, 0
        for unit in self._base:
            self._before.append((list(last_end), makespan, total))
            makespan, total = self._run(unit, last_end, makespan, total)
        self._before.append((last_end, makespan, total))

    def _row(self, unit: clingo.Symbol) -> tuple[int, tuple[int, ...]]:
        row = self._rows.get(id(unit))
        if row is None or row[0] is not unit:
            touched = tuple(self._numbers[r] for r in self._used[unit])
            row = self._rows[id(unit)] = (unit, self._seconds[unit], touched)
        return row[1], row[2]

    def _run(self, unit: clingo.Symbol, last_end: list[int], makespan: int, total: int) -> tuple[int, int]:
        seconds, touched = self._row(unit)
        end = max([last_end[r] for r in touched], default=0) + seconds
        for r in touched:
            last_end[r] = end
        return max(makespan, end), total + end

    def __call__(self, order: Sequence[clingo.Symbol]) -> tuple[int, int]:
        base = self._base
        shared = 0
        limit = min(len(order), len(base))
        while shared < limit and order[shared] is base[shared]:
            shared += 1
        last_end, makespan, total = self._before[shared]
        last_end = list(last_end)
        rows = self._rows
        for unit in order[shared:]:  # _run, inlined: this loop is most of a round's time
            row = rows.get(id(unit))
            if row is None or row[0] is not unit:
                self._row(unit)
                row = rows[id(unit)]
            touched = row[2]
            end = max([last_end[r] for r in touched], default=0) + row[1]
            for r in touched:
                last_end[r] = end
            total += end
            if end > makespan:
                makespan = end
        return makespan, total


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


def _tool_segments(order: Sequence[clingo.Symbol], used: dict[clingo.Symbol, frozenset[str]]) -> list[list[int]]:
    """Each stay of a tool in one hand (seed 000, 3.1.2: the spatula grasped, stirred with, put
    back): the positions of its grasp, of the units that use the tool meanwhile, and of its release."""
    segments: list[list[int]] = []
    for p, unit in enumerate(order):
        if unit.name != "grasp":
            continue
        tool = str(unit.arguments[0])
        members = [p]
        for r in range(p + 1, len(order)):
            later = order[r]
            if later.name in ("release", "hand_over") and str(later.arguments[0]) == tool:
                if later.name == "release":
                    segments.append(members + [r])
                break
            if tool in used[later]:
                members.append(r)
    return segments


def _segment_moves(order: Sequence[clingo.Symbol], members: list[int], used: dict[clingo.Symbol, frozenset[str]],
                   seconds: dict[clingo.Symbol, int], hands: tuple[clingo.Symbol, clingo.Symbol] | None,
                   known: set[clingo.Symbol], interference: _Interference) -> list[list[clingo.Symbol]]:
    """A tool's stay in one hand moved as one block, on the same hand or the other, to every place
    where each of its units keeps its order with the units it must (the stirring spoon taken up by
    the idle hand while the other still cuts)."""
    hand_names = {str(h) for h in hands} if hands else set()
    block = [order[p] for p in members]
    inside = set(members)
    rest = [a for p, a in enumerate(order) if p not in inside]
    # the block goes after every unit before one of its units that it must follow, and before
    # every unit after one of them that must follow it
    first, last = 0, len(rest)
    position = 0
    for p, unit in enumerate(order):
        if p in inside:
            continue
        if any(p < m and interference.ordered(unit, order[m], used) for m in members):
            first = max(first, position + 1)
        if any(p > m and interference.ordered(order[m], unit, used) for m in members):
            last = min(last, position)
        position += 1
    if first > last:
        return []
    variants = [block]
    if hands:
        other = [_other_hand(a, hands) for a in block]
        if all(o is not None and o in known and o not in order for o in other):
            for a, o in zip(block, other, strict=True):
                seconds[o] = seconds[a]
                used[o] = frozenset((used[a] - hand_names) | {str(h) for h in o.arguments if h in hands})
            variants.append(other)
    found: list[list[clingo.Symbol]] = []
    in_place = members == list(range(members[0], members[0] + len(members)))  # a block already
    for units in variants:
        for q in range(first, last + 1):
            moved = rest[:q] + units + rest[q:]
            if not (units is block and in_place and q == members[0]):
                found.append(moved)
    return found


@dataclass(frozen=True)
class _Nodes:
    """What the interference of units reads of one unit: the objects its input nodes name, those
    its output nodes change, those it uses, the hands it needs free, where it puts what it moves
    ((object, where) pairs), its acting hand and its text instruction (None for a sub-unit)."""

    reads: frozenset[str] = frozenset()
    changes: frozenset[str] = frozenset()
    uses: frozenset[str] = frozenset()
    needs_free: frozenset[str] = frozenset()
    takes: tuple[tuple[str, str], ...] = ()
    hand: str | None = None
    text: clingo.Symbol | None = None
    seconds: int | None = None
    occupies: frozenset[str] = frozenset()  # its acting and supporting hands


class _Interference:
    """Which units of a plan must keep their order, read off their input and output nodes (seed
    000, 3.2.2: a unit's inputs are the configuration it needs, its outputs what it changes).
    Two units keep their order when one changes an object the other reads or changes, or when
    the text orders them (after/2) -- the deordering of a plan (Baeckstroem 1998): any order that
    keeps these pairs gives every unit the inputs it had.  The hands are left out here (a hand is
    read by every unit on it); :meth:`feasible` checks them over the whole order instead.
    What a unit carries along (the tomato in the bowl it moves) is taken from the plan's steps."""

    def __init__(self, search: Search, hands: set[str]) -> None:
        atoms = search.ctl.symbolic_atoms
        self.hands = hands
        reads: dict[clingo.Symbol, set[str]] = defaultdict(set)
        changes: dict[clingo.Symbol, set[str]] = defaultdict(set)
        uses: dict[clingo.Symbol, set[str]] = defaultdict(set)
        needs_free: dict[clingo.Symbol, set[str]] = defaultdict(set)
        takes: dict[clingo.Symbol, list[tuple[str, str]]] = defaultdict(list)
        for atom in atoms.by_signature("pre", 2):
            unit, fluent = atom.symbol.arguments
            names = [str(x) for x in fluent.arguments]
            if fluent.name == "free":
                needs_free[unit].update(names)
            else:
                reads[unit].update(n for n in names if n not in hands)
        for name in ("add", "del"):
            for atom in atoms.by_signature(name, 2):
                unit, fluent = atom.symbol.arguments
                if fluent.arguments:
                    changes[unit].add(str(fluent.arguments[0]))
                if name == "add" and fluent.name == "at":
                    takes[unit].append((str(fluent.arguments[0]), str(fluent.arguments[1])))
        for atom in atoms.by_signature("uses", 2):
            unit, obj = atom.symbol.arguments
            uses[unit].add(str(obj))
        text_of = {atom.symbol.arguments[0]: atom.symbol.arguments[1] for atom in atoms.by_signature("main_of", 2)}
        acting = {atom.symbol.arguments[0]: str(atom.symbol.arguments[1]) for atom in atoms.by_signature("acting", 2)}
        occupies: dict[clingo.Symbol, set[str]] = defaultdict(set)
        for name in ("acting", "support"):
            for atom in atoms.by_signature(name, 2):
                occupies[atom.symbol.arguments[0]].add(str(atom.symbol.arguments[1]))
        seconds = {unit: d.number for unit, d in (atom.symbol.arguments for atom in atoms.by_signature("duration", 2))
                   if d.type == clingo.SymbolType.Number}
        self._nodes = {unit: _Nodes(frozenset(reads[unit]), frozenset(changes[unit]), frozenset(uses[unit]),
                                    frozenset(needs_free[unit]), tuple(takes[unit]), acting.get(unit),
                                    text_of.get(unit), seconds.get(unit), frozenset(occupies[unit]))
                       for unit in set(reads) | set(changes) | set(uses) | set(needs_free) | set(acting)}
        self._by_id: dict[int, tuple[clingo.Symbol, _Nodes]] = {}
        # the text's order: after/2 holds for every choice of roles that makes the two instructions
        # share an object; where that is not a fact, the plan's own choice says whether they do
        self._after: dict[tuple[clingo.Symbol, clingo.Symbol], bool] = {}
        for atom in atoms.by_signature("after", 2):
            first, later = atom.symbol.arguments
            self._after[(first, later)] = atom.is_fact
        self._origin = {str(o): str(x) for o, x in (atom.symbol.arguments for atom in atoms.by_signature("origin", 2))}
        self._out_of_reach = {(str(h), str(o)) for h, o in (atom.symbol.arguments
                                                             for atom in atoms.by_signature("out_of_reach", 2))}

    def nodes(self, unit: clingo.Symbol) -> _Nodes:
        """The unit's :class:`_Nodes` (looked up by identity first: the orders of a round are made
        of the same symbols, and a symbol's hash is a call into clingo)."""
        found = self._by_id.get(id(unit))
        if found is None or found[0] is not unit:
            found = self._by_id[id(unit)] = (unit, self._nodes.get(unit, _Nodes()))
        return found[1]

    def changed(self, unit: clingo.Symbol, used: frozenset[str]) -> frozenset[str]:
        """What a unit changes: what it moves or changes the state of, and what lies in or on what
        it moves (in ``used`` and not among its own objects)."""
        nodes = self.nodes(unit)
        if nodes.takes:
            return (nodes.changes & used) | (used - nodes.uses - self.hands)
        return nodes.changes & used

    def ordered(self, a: clingo.Symbol, b: clingo.Symbol, used: dict[clingo.Symbol, frozenset[str]]) -> bool:
        """Whether units a and b must keep their order.  A main unit's input and output nodes are
        ground for every object that can fill its roles; ``used`` (what each step of the plan
        touches) says which fill them in this plan."""
        used_a, used_b = used[a], used[b]
        ca, cb = self.changed(a, used_a), self.changed(b, used_b)
        if ca & ((self.nodes(b).reads & used_b) | cb) or cb & self.nodes(a).reads & used_a:
            return True
        i, j = self.nodes(a).text, self.nodes(b).text
        if i is None or j is None:
            return False
        fact = self._after.get((i, j), self._after.get((j, i)))
        return fact is not None and (fact or bool((used_a & used_b) - self.hands))

    def feasible(self, order: Sequence[clingo.Symbol]) -> bool:
        """Whether every unit that needs a hand free finds it holding nothing, given what the units
        before it put into the hands and took out of them, and no hand takes an object from where
        the scene has it beyond its arm's reach (planning.lp's reach rule, seed 000 Fig. 13)."""
        hands = _HandState()
        return all(self.take_turn(unit, hands) for unit in order)

    def can_run(self, unit: clingo.Symbol, hands: _HandState) -> bool:
        """Whether the unit may run now, after the units that brought the hands into ``hands``."""
        nodes = self.nodes(unit)
        if nodes.needs_free and any(h in nodes.needs_free for h in hands.held.values()):
            return False
        return not any(obj not in hands.away and (nodes.hand, obj) in self._out_of_reach for obj, _ in nodes.takes)

    def take_turn(self, unit: clingo.Symbol, hands: _HandState) -> bool:
        """Run the unit on ``hands`` if it may run now (:meth:`can_run`); whether it did."""
        if not self.can_run(unit, hands):
            return False
        for obj, where in self.nodes(unit).takes:
            if where in self.hands:
                hands.held[obj] = where
            else:
                hands.held.pop(obj, None)
            if where == self._origin.get(obj):
                hands.away.discard(obj)
            else:
                hands.away.add(obj)
        return True


@dataclass
class _HandState:
    """What each hand holds (object -> hand) and which objects are no longer where the scene has them."""

    held: dict[str, str] = field(default_factory=dict)
    away: set[str] = field(default_factory=set)


class _Precedence:
    """For an order of a plan's units, the earlier positions each unit must follow.  Whether two
    units must keep their order (:meth:`_Interference.ordered`, which is symmetric) is asked once
    for each pair of the units the round's orders are made of: each unit, when first seen, is
    compared with those seen before.  Units are told apart by identity (a symbol's hash is a call
    into clingo) and kept alive, so that no other symbol takes their identity."""

    def __init__(self, interference: _Interference, used: dict[clingo.Symbol, frozenset[str]]) -> None:
        self._interference = interference
        self._used = used
        self._units: list[clingo.Symbol] = []
        self._index: dict[int, int] = {}
        self._conflicts: list[set[int]] = []

    def _intern(self, unit: clingo.Symbol) -> int:
        i = self._index.get(id(unit))
        if i is not None and self._units[i] is unit:
            return i
        i = len(self._units)
        mine = {k for k, other in enumerate(self._units) if self._interference.ordered(other, unit, self._used)}
        for k in mine:
            self._conflicts[k].add(i)
        self._units.append(unit)
        self._index[id(unit)] = i
        self._conflicts.append(mine)
        return i

    def __call__(self, order: Sequence[clingo.Symbol]) -> list[set[int]]:
        indices = [self._intern(unit) for unit in order]
        position = {i: j for j, i in enumerate(indices)}
        found: list[set[int]] = []
        for j, i in enumerate(indices):
            found.append({p for c in self._conflicts[i] if (p := position.get(c, j)) < j})
        return found


def _compacted(order: Sequence[clingo.Symbol], seconds: dict[clingo.Symbol, int],
               used: dict[clingo.Symbol, frozenset[str]], precede: list[set[int]], interference: _Interference,
               hand_names: set[str]) -> list[clingo.Symbol] | None:
    """The order a serial schedule generation (Kolisch 1996) makes of it: again and again, of the
    units whose predecessors have run and that may run now, the one that can start first (the
    earlier in ``order`` on a tie).  A grasp waits for what its hand must do before the units of
    its stay (else the hand would hold the tool where it must be free).  None at a dead end."""
    n = len(order)
    waits = [set(p) for p in precede]
    for members in _tool_segments(order, used):
        hand = used[order[members[0]]] & hand_names
        before_stay = set().union(*(precede[m] for m in members[1:])) - set(members)
        waits[members[0]] |= {k for k in before_stay if used[order[k]] & hand}
    touched = [used[unit] for unit in order]
    waiting = [len(w) for w in waits]  # predecessors not yet run
    followers: list[list[int]] = [[] for _ in range(n)]
    for j, w in enumerate(waits):
        for k in w:
            followers[k].append(j)
    ready = [j for j in range(n) if not waiting[j]]
    hands = _HandState()
    last_end: dict[str, int] = {}
    result: list[clingo.Symbol] = []
    while ready:
        best: tuple[int, int] | None = None
        for j in ready:
            start = max([last_end.get(r, 0) for r in touched[j]], default=0)
            if (best is None or (start, j) < best) and interference.can_run(order[j], hands):
                best = (start, j)
        if best is None:
            return None
        start, j = best
        unit = order[j]
        interference.take_turn(unit, hands)
        end = start + seconds[unit]
        for r in touched[j]:
            last_end[r] = end
        result.append(unit)
        ready.remove(j)
        for k in followers[j]:
            waiting[k] -= 1
            if not waiting[k]:
                ready.append(k)
    return result if len(result) == n else None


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
    works with the tool.  ``precede``: :func:`_must_precede` of the order."""
    found: list[list[clingo.Symbol]] = []
    stays = _tool_segments(order, used)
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
                  known: set[clingo.Symbol], interference: _Interference) -> list[list[clingo.Symbol]]:
    """A tool's stay in one hand with its last units handed to the other hand (seed 000, Table 2:
    the hand-over sub-motion): the hand that alone reaches the knife hands it over for the last
    cuts and stirs meanwhile; the other hand puts the tool back, or hands it back to be put back
    where only the first reaches.  Each split of the stay is tried; the units the hand-overs and
    the other hand's variants need (their seconds, what they touch) are added to ``seconds`` and
    ``used``."""
    found: list[list[clingo.Symbol]] = []
    names = {str(h) for h in hands}
    for members in _tool_segments(order, used):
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
            moved = [_other_hand(order[k], hands) for k in mains[split:]]
            if any(m is None or m not in known for m in moved):
                continue
            for k, m in zip(mains[split:], moved, strict=True):
                seconds[m] = seconds[order[k]]
                used[m] = frozenset((used[order[k]] - names) | {str(h) for h in m.arguments if h in hands})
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


def improve_by_moves(search: Search, plan: list[clingo.Symbol], lower_bound: int,
                     hands: tuple[clingo.Symbol, clingo.Symbol] | None) -> list[clingo.Symbol]:
    """Move one unit at a time, earlier or later in the plan or to the other hand, or a tool's
    stay in one hand as a block, or drop a tool put down and taken up again, while a move shortens
    the makespan and the search has time; the plan is returned as the search's model of it.  A
    unit passes only units it need not keep its order with (:class:`_Interference`)."""
    # the units the search may choose (not left out, nor beyond reach wherever they run; the
    # grounder leaves out of the first steps a unit whose input nodes cannot hold that early)
    atoms = search.ctl.symbolic_atoms
    last = clingo.Number(search.horizon)
    known = {a for a in search.actions if atoms[clingo.Function("occ", [a, last])] is not None}
    hand_names = {str(h) for h in hands} if hands else set()
    interference = _Interference(search, hand_names)
    measure = _measure(plan)
    while measure[0] > lower_bound and search.remaining() > 0:
        order, times = schedule(plan)
        used_at = used_by_step(plan)
        seconds = {a: times[t][1] - times[t][0] for t, a in zip(sorted(times), order, strict=True)}
        used = {a: used_at.get(t, frozenset()) for t, a in zip(sorted(times), order, strict=True)}
        orders: list[list[clingo.Symbol]] = []
        precede_of = _Precedence(interference, used)
        precede = precede_of(order)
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
            other = _other_hand(unit, hands) if hands else None
            if other is not None and other in known and other not in used:
                seconds[other] = seconds[unit]
                used[other] = frozenset((used[unit] - hand_names) | {str(h) for h in other.arguments if h in hands})
                swaps.append(order[:p] + [other] + order[p + 1:])
        for members in _tool_segments(order, used):
            orders.extend(_segment_moves(order, members, used, seconds, hands, known, interference))

        # a compound move leaves units waiting that could go earlier now: compact the order it
        # makes, and the plan's own
        handed = _handed_stays(order, used, seconds, hands, known, interference) if hands else []
        # (a unit on the other hand often has to wait for it somewhere else: the onion put in the
        # pot by the hand that first puts the knife down)
        for moved in _joined_stays(order, used, precede) + handed + swaps + [order]:
            orders.append(moved)
            compact = _compacted(moved, seconds, used, precede_of(moved), interference, hand_names)
            if compact is not None:
                orders.append(compact)
        candidates: list[tuple[tuple[int, int], list[clingo.Symbol]]] = []
        estimate_of = _Estimate(seconds, used, order)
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
