"""Lower bounds on the makespan, computed from the grounded units before any search.

The temporal relaxation (h_max with durations): every input node becomes true at the earliest
time some unit can make it, ignoring that a hand does one thing at a time and that effects undo
one another.  No plan, of any number of units, can finish earlier -- so when the solver's best
makespan meets this bound, the optimum is proven without trying longer plans.  It is the
"lower bound computed at grounding time" that lets the solver prove optimality (issue 2).
"""

from __future__ import annotations

import functools
from collections import defaultdict

import clingo

from reasoner.search import GroundAtoms

__all__ = ["Landmarks", "temporal_lower_bound", "resource_lower_bound", "unit_lower_bound", "unreachable_inputs"]

_INF = float("inf")


def temporal_lower_bound(ground: GroundAtoms) -> int:
    """The earliest time every text instruction can be done in the relaxed problem (seconds).

    Preconditions of a main unit that depend on a role the solver still has to choose are
    dropped (their atoms are not facts), which keeps the bound admissible.
    """
    earliest, _, texts = relaxed_times(ground)
    bound = max((earliest(clingo.Function("done", [i])) for i in texts), default=0)
    return 0 if bound == _INF else int(bound)


def unreachable_inputs(ground: GroundAtoms, index: clingo.Symbol) -> list[clingo.Symbol]:
    """Input nodes of a text instruction's unit that no sequence of units can ever make true
    (even ignoring hands and time): why the instruction cannot be carried out."""
    earliest, pre, _ = relaxed_times(ground)
    missing = []
    for action, fluents in pre.items():
        if action.type == clingo.SymbolType.Function and action.name == "main" and action.arguments[0] == index:
            missing += [f for f in fluents if earliest(f) == _INF and f not in missing]
    return missing


def _key(fluent: clingo.Symbol) -> tuple[str, ...]:
    """A fluent as plain strings, so that the fixpoint below does not touch clingo symbols."""
    return (fluent.name, *(str(x) for x in fluent.arguments))


def relaxed_times(ground: GroundAtoms):
    """Earliest time of every fluent in the relaxed problem: (earliest(fluent), pre, text ids)."""
    pre: dict[clingo.Symbol, list[clingo.Symbol]] = defaultdict(list)
    add: dict[clingo.Symbol, list[tuple[str, ...]]] = defaultdict(list)
    duration: dict[clingo.Symbol, int] = {}
    for action in ground.first("action", 1):
        pre.setdefault(action, [])
    actions = set(pre)
    for (action, fluent), fact in ground("pre", 2):
        if action not in actions or (action.name == "main" and not fact):
            continue
        pre[action].append(fluent)
    for (action, fluent), _ in ground("add", 2):
        add[action].append(_key(fluent))
    for (action, d), _ in ground("duration", 2):
        if action.type == clingo.SymbolType.Function and d.type == clingo.SymbolType.Number:
            duration[action] = d.number
    main_of = {}
    units_of: dict[clingo.Symbol, list[clingo.Symbol]] = defaultdict(list)
    for (action, index), _ in ground("main_of", 2):
        main_of[action] = index
        units_of[index].append(action)
    for before, later in ground.facts("after", 2):
        for action in units_of.get(later, ()):
            pre[action].append(clingo.Function("done", [before]))
    place_type: dict[str, set[str]] = defaultdict(set)
    for (place, kind), _ in ground("place_type", 2):
        place_type[str(place)].add(str(kind))
    objects = {str(o) for o in ground.first("object", 1)}
    texts = ground.first("text", 1)
    needs = {action: [_key(f) for f in fluents] for action, fluents in pre.items()}
    effects = {action: add.get(action, []) + ([("done", str(main_of[action]))] if action in main_of else [])
               for action in actions}

    time: dict[tuple[str, ...], float] = {}
    at: dict[str, dict[str, float]] = defaultdict(dict)  # object -> where -> earliest

    def reach(key: tuple[str, ...], t: float) -> bool:
        if t >= time.get(key, _INF):
            return False
        time[key] = t
        if key[0] == "at":
            at[key[1]][key[2]] = t
        return True

    for fluent in ground.first("init", 1):
        reach(_key(fluent), 0)

    memo: dict[tuple[str, ...], float] = {}  # derived fluents of this pass of the fixpoint

    def derived(key: tuple[str, ...]) -> float:
        """Earliest time of a fluent, derived ones (accessible, at_type) through what the object
        lies in; a cycle of containers counts as unreachable.  Memoised within one pass."""
        name = key[0]
        if name in ("free", "loose"):
            return 0
        if name not in ("accessible", "at_type"):
            return time.get(key, _INF)
        if key in memo:
            return memo[key]
        memo[key] = _INF  # while it is being computed: a container cycle does not help
        best = _INF
        for where, t in at[key[1]].items():
            if name == "accessible":
                if where in place_type:
                    if "storage" not in place_type[where]:
                        best = min(best, t)
                elif where in objects:
                    best = min(best, max(t, derived(("accessible", where))))
                else:  # in a hand
                    best = min(best, t)
            elif key[2] in place_type.get(where, ()):
                best = min(best, t)
            elif where in objects:
                best = min(best, max(t, derived(("at_type", where, key[2]))))
        memo[key] = best
        return best

    changed = True
    while changed:
        changed = False
        memo.clear()
        for action, keys in needs.items():
            if action not in duration:
                continue
            start = max((derived(k) for k in keys), default=0)
            if start == _INF:
                continue
            end = start + duration[action]
            for key in effects[action]:
                changed |= reach(key, end)

    def earliest(fluent: clingo.Symbol) -> float:
        memo.clear()
        return derived(_key(fluent))

    return earliest, pre, texts


class Landmarks:
    """What every plan must contain, read off the grounded program: the text's units, and for
    each input node of theirs that does not hold at first, the units that can make it true."""

    def __init__(self, ground: GroundAtoms) -> None:
        actions = set(ground.first("action", 1))
        self.duration: dict[clingo.Symbol, int] = {}
        for (action, seconds), _ in ground("duration", 2):
            if action in actions:
                self.duration[action] = seconds.number
        self.uses: dict[clingo.Symbol, set[str]] = defaultdict(set)
        for (action, obj), _ in ground("uses", 2):
            if action in actions:
                self.uses[action].add(str(obj))
        self.adders: dict[str, set[clingo.Symbol]] = defaultdict(set)
        for (action, fluent), _ in ground("add", 2):
            if action in actions:
                self.adders[str(fluent)].add(action)
        self.initial = {str(f) for f in ground.first("init", 1)}
        self.place_type: dict[str, set[str]] = defaultdict(set)
        for (place, kind), _ in ground("place_type", 2):
            self.place_type[str(place)].add(str(kind))
        hands = {str(h) for h in ground.first("hand", 1)}
        self.texts = set(ground.first("text", 1))
        self.roles: dict[clingo.Symbol, set[str]] = defaultdict(set)
        for index, _, obj in ground.facts("role", 3):
            self.roles[index].add(str(obj))
        self.after = set(ground.facts("after", 2))
        self.variants: dict[clingo.Symbol, list[clingo.Symbol]] = defaultdict(list)
        for (action, index), _ in ground("main_of", 2):
            if index in self.texts:
                self.variants[index].append(action)
        self.pre_facts: dict[clingo.Symbol, set[str]] = defaultdict(set)
        self.held: dict[clingo.Symbol, set[str]] = defaultdict(set)
        for action, fluent in ground.facts("pre", 2):
            if action in actions:
                self.pre_facts[action].add(str(fluent))
                if fluent.name == "at":
                    obj, where = fluent.arguments
                    if str(where) in hands:
                        self.held[action].add(str(obj))
        self.text_units = {v for found in self.variants.values() for v in found}
        self.release = min((d for a, d in self.duration.items() if a.name == "release"), default=0)
        self.text_duration = {i: min(self.duration.get(v, 0) for v in self.variants[i])
                              for i in self.texts if self.variants[i]}

    def adders_of(self, fluent: str) -> set[clingo.Symbol]:
        found = set(self.adders.get(fluent, ()))
        if fluent.startswith("at_type(") or fluent.startswith("accessible("):
            inner = fluent[fluent.index("(") + 1:-1]
            obj = inner.split(",")[0]
            kind = inner.split(",")[1] if "," in inner else None
            for key, acts in self.adders.items():
                if key.startswith(f"at({obj},"):
                    where = key[len(f"at({obj},"):-1]
                    if (kind is None and "storage" not in self.place_type.get(where, {"storage"}) or
                            kind is not None and kind in self.place_type.get(where, ())):
                        found |= acts
        return found

    def needed(self, i: clingo.Symbol) -> dict[str, set[clingo.Symbol]]:
        """Input nodes of text unit i (whichever hand does it) that do not hold at first, with the
        units that can make each true -- unless a text unit can: that one runs anyway, and its
        time is counted as the text's ("stir the butter in the skillet" after "pour the butter into
        the skillet" needs no unit more)."""
        if not self.variants[i]:
            return {}
        common = set.intersection(*(self.pre_facts[v] for v in self.variants[i]))
        found = {f: self.adders_of(f) for f in common if f not in self.initial}
        return {f: acts for f, acts in found.items() if not acts & self.text_units}

    @staticmethod
    def distinct(needs: dict[str, set[clingo.Symbol]], duration) -> list[tuple[set[clingo.Symbol], int]]:
        """Landmarks that need distinct units: no unit can make two of them true."""
        chosen: list[tuple[set[clingo.Symbol], int]] = []
        for _fluent, acts in sorted(needs.items(), key=lambda p: -min((duration.get(a, 0) for a in p[1]),
                                                                     default=0)):
            if not acts or any(acts & other for other, _ in chosen):
                continue
            chosen.append((acts, min(duration.get(a, 0) for a in acts)))
        return chosen


def unit_lower_bound(marks: Landmarks) -> int:
    """Fewer units than this cannot make a plan: one per text instruction, one per landmark."""
    needs: dict[str, set[clingo.Symbol]] = {}
    for i in marks.texts:
        needs.update(marks.needed(i))
    return len(marks.texts) + len(marks.distinct(needs, marks.duration))


def resource_lower_bound(marks: Landmarks, hands_free_at_end: bool) -> int:
    """One-object bound: the units every plan must run on one object are done one after another.

    For each object, the text's units that use it and, for each input node of those units that
    does not hold at first and that only units using the object can make true, the shortest such
    unit (a landmark, seed 000's inserted sub-unit in every plan), add up; the last of them is
    followed by what must come after it (later text units, the release of its tool).
    """
    successors: dict[clingo.Symbol, set[clingo.Symbol]] = defaultdict(set)
    for before, later in marks.after:
        successors[before].add(later)

    @functools.cache
    def reachable(i: clingo.Symbol) -> frozenset[clingo.Symbol]:
        found: set[clingo.Symbol] = set()
        for j in successors[i]:
            found |= {j} | reachable(j)
        return frozenset(found)

    @functools.cache
    def tail(i: clingo.Symbol) -> int:
        """Least time after text unit i ends before the plan can end: its text successors, and
        the release of the tool it holds when the robot must end with empty hands."""
        holds = marks.variants[i] and all(marks.held[v] for v in marks.variants[i])
        own = marks.release if hands_free_at_end and holds else 0
        return max([own] + [marks.text_duration.get(j, 0) + tail(j) for j in successors[i]])

    best = 0
    for obj in {o for i in marks.texts for o in marks.roles[i]}:
        using = {i for i in marks.texts if obj in marks.roles[i] and marks.variants[i]}
        needs: dict[str, set[clingo.Symbol]] = {}
        for i in using:
            needs.update({f: acts for f, acts in marks.needed(i).items()
                          if acts and all(obj in marks.uses[a] for a in acts)})
        total = sum(marks.text_duration[i] for i in using)
        total += sum(d for _, d in marks.distinct(needs, marks.duration))
        # the last of them is one no other of them must follow; what must follow it still takes time
        last = [i for i in using if not (reachable(i) & using)]
        best = max(best, total + min((tail(i) for i in last), default=0))
    return best
