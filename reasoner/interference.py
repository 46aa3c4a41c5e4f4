"""Which units of a plan must keep their order, and whether the hands allow an order: what the
moves of :mod:`reasoner.reorder` may do to a plan without the planning program, which has the
last word on every plan they keep.

A unit's input nodes are the configuration it needs and its output nodes what it changes (seed
000, 3.2.2).  Two units keep their order when one changes an object the other reads or changes,
or the text orders them (after/2): the deordering of a plan (Baeckstroem 1998), any order that keeps
these pairs gives every unit the inputs it had.  The hands are read by every unit on them, so
they are followed through the order instead: a hand that holds a tool is not free to set out a
bowl, and an arm does not take an object from where the scene has it beyond its reach (Fig. 13).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field

import clingo

from reasoner.search import GroundAtoms, Search
from reasoner.symbols import parts, read, text

__all__ = ["Interference", "UnitNodes", "HandState", "Precedence", "tool_stays", "compacted"]


def tool_stays(order: Sequence[clingo.Symbol], used: dict[clingo.Symbol, frozenset[str]]) -> list[list[int]]:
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


@dataclass(frozen=True)
class UnitNodes:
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


class Interference:
    """Which units of a plan must keep their order, read off their input and output nodes (seed
    000, 3.2.2: a unit's inputs are the configuration it needs, its outputs what it changes).
    Two units keep their order when one changes an object the other reads or changes, or when
    the text orders them (after/2) -- the deordering of a plan (Baeckstroem 1998): any order that
    keeps these pairs gives every unit the inputs it had.  The hands are left out here (a hand is
    read by every unit on it); :meth:`feasible` checks them over the whole order instead.
    What a unit carries along (the tomato in the bowl it moves) is taken from the plan's steps."""

    def __init__(self, search: Search, hands: set[str]) -> None:
        ground = GroundAtoms(search.ctl)
        self.hands = hands
        reads: dict[clingo.Symbol, set[str]] = defaultdict(set)
        changes: dict[clingo.Symbol, set[str]] = defaultdict(set)
        uses: dict[clingo.Symbol, set[str]] = defaultdict(set)
        needs_free: dict[clingo.Symbol, set[str]] = defaultdict(set)
        takes: dict[clingo.Symbol, list[tuple[str, str]]] = defaultdict(list)
        for (unit, fluent), _ in ground("pre", 2):
            name, args = parts(fluent)
            names = [text(x) for x in args]
            if name == "free":
                needs_free[unit].update(names)
            else:
                reads[unit].update(n for n in names if n not in hands)
        for signature in ("add", "del"):
            for (unit, fluent), _ in ground(signature, 2):
                name, args = parts(fluent)
                if args:
                    changes[unit].add(text(args[0]))
                if signature == "add" and name == "at":
                    takes[unit].append((text(args[0]), text(args[1])))
        for (unit, obj), _ in ground("uses", 2):
            uses[unit].add(text(obj))
        text_of = {unit: index for (unit, index), _ in ground("main_of", 2)}
        acting = {unit: text(hand) for (unit, hand), _ in ground("acting", 2)}
        occupies: dict[clingo.Symbol, set[str]] = defaultdict(set)
        for signature in ("acting", "support"):
            for (unit, hand), _ in ground(signature, 2):
                occupies[unit].add(text(hand))
        seconds = {unit: read(d).number for (unit, d), _ in ground("duration", 2)
                   if read(d).type == clingo.SymbolType.Number}
        self._nodes = {unit: UnitNodes(frozenset(reads[unit]), frozenset(changes[unit]), frozenset(uses[unit]),
                                       frozenset(needs_free[unit]), tuple(takes[unit]), acting.get(unit),
                                       text_of.get(unit), seconds.get(unit), frozenset(occupies[unit]))
                       for unit in set(reads) | set(changes) | set(uses) | set(needs_free) | set(acting)}
        self._by_id: dict[int, tuple[clingo.Symbol, UnitNodes]] = {}
        # the text's order: after/2 holds for every choice of roles that makes the two instructions
        # share an object; where that is not a fact, the plan's own choice says whether they do
        self._after = {(first, later): fact for (first, later), fact in ground("after", 2)}
        self._origin = {text(o): text(x) for (o, x), _ in ground("origin", 2)}
        self._out_of_reach = {(text(h), text(o)) for (h, o), _ in ground("out_of_reach", 2)}

    def nodes(self, unit: clingo.Symbol) -> UnitNodes:
        """The unit's :class:`UnitNodes` (looked up by identity first: the orders of a round are made
        of the same symbols, and a symbol's hash is a call into clingo)."""
        found = self._by_id.get(id(unit))
        if found is None or found[0] is not unit:
            found = self._by_id[id(unit)] = (unit, self._nodes.get(unit, UnitNodes()))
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
        hands = HandState()
        return all(self.take_turn(unit, hands) for unit in order)

    def can_run(self, unit: clingo.Symbol, hands: HandState) -> bool:
        """Whether the unit may run now, after the units that brought the hands into ``hands``."""
        nodes = self.nodes(unit)
        if nodes.needs_free and any(h in nodes.needs_free for h in hands.held.values()):
            return False
        return not any(obj not in hands.away and (nodes.hand, obj) in self._out_of_reach for obj, _ in nodes.takes)

    def take_turn(self, unit: clingo.Symbol, hands: HandState) -> bool:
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
class HandState:
    """What each hand holds (object -> hand) and which objects are no longer where the scene has them."""

    held: dict[str, str] = field(default_factory=dict)
    away: set[str] = field(default_factory=set)


class Precedence:
    """For an order of a plan's units, the earlier positions each unit must follow.  Whether two
    units must keep their order (:meth:`Interference.ordered`, which is symmetric) is asked once
    for each pair of the units the round's orders are made of: each unit, when first seen, is
    compared with those seen before.  Units are told apart by identity (a symbol's hash is a call
    into clingo) and kept alive, so that no other symbol takes their identity."""

    def __init__(self, interference: Interference, used: dict[clingo.Symbol, frozenset[str]]) -> None:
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


def compacted(order: Sequence[clingo.Symbol], seconds: dict[clingo.Symbol, int],
               used: dict[clingo.Symbol, frozenset[str]], precede: list[set[int]],
               interference: Interference) -> list[clingo.Symbol] | None:
    """The order a serial schedule generation (Kolisch 1996) makes of it: again and again, of the
    units whose predecessors have run and that may run now, the one that can start first (the
    earlier in ``order`` on a tie).  A grasp waits for what its hand must do before the units of
    its stay (else the hand would hold the tool where it must be free).  None at a dead end."""
    n = len(order)
    waits = [set(p) for p in precede]
    for members in tool_stays(order, used):
        hand = used[order[members[0]]] & interference.hands
        before_stay = set().union(*(precede[m] for m in members[1:])) - set(members)
        waits[members[0]] |= {k for k in before_stay if used[order[k]] & hand}
    touched = [used[unit] for unit in order]
    waiting = [len(w) for w in waits]  # predecessors not yet run
    followers: list[list[int]] = [[] for _ in range(n)]
    for j, w in enumerate(waits):
        for k in w:
            followers[k].append(j)
    ready = [j for j in range(n) if not waiting[j]]
    hands = HandState()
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
