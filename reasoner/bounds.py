"""Lower bounds on the makespan, computed from the grounded units before any search.

The temporal relaxation (h_max with durations): every input node becomes true at the earliest
time some unit can make it, ignoring that a hand does one thing at a time and that effects undo
one another.  No plan, of any number of units, can finish earlier -- so when the solver's best
makespan meets this bound, the optimum is proven without trying longer plans.  It is the
"lower bound computed at grounding time" that lets the solver prove optimality (issue 2).
"""

from __future__ import annotations

import functools
import weakref
from collections import defaultdict
from dataclasses import dataclass

import clingo

from reasoner.search import GroundAtoms
from reasoner.symbols import Converted, read, text

__all__ = ["Landmarks", "ObjectLoad", "object_loads", "problem_of", "temporal_lower_bound", "resource_lower_bound",
           "resource_lower_bounds", "work_lower_bound", "unit_lower_bound", "unreachable_inputs"]

_INF = float("inf")

Key = tuple[str, ...]
"""A fluent as plain strings: its name and its arguments (``("at", "knife", "right")``)."""


def _fluent_key(fluent: clingo.Symbol) -> tuple[str, Key]:
    parts = read(fluent)
    return text(fluent), (parts.name, *map(text, parts.arguments))


class _Problem:
    """The grounded problem's atoms that the bounds read, as plain Python values, each signature
    converted once per :class:`GroundAtoms` (every read of a clingo symbol crosses into clingo, and
    the landmarks, the temporal bound and the resource bound read the same atoms).  Units are
    named by their text (``main(3,left,none)``), fluents by their text and their :data:`Key`.
    """

    def __init__(self, ground: GroundAtoms) -> None:
        # weakly: the cache below maps each ground to its problem, which must not keep it alive
        self._ground_ref = weakref.ref(ground)
        self._fluents = Converted(_fluent_key)

    @property
    def _ground(self) -> GroundAtoms:
        ground = self._ground_ref()
        if ground is None:
            raise RuntimeError("the grounding of these bounds is gone; this is a bug")
        return ground

    def text(self, symbol: clingo.Symbol) -> str:
        """``str(symbol)``, once per symbol."""
        return text(symbol)

    def fluent(self, fluent: clingo.Symbol) -> tuple[str, Key]:
        """A fluent's text and key, once per fluent."""
        return self._fluents[fluent]

    @functools.cached_property
    def relaxed(self):
        """The relaxed problem's earliest times (:func:`relaxed_times`), computed once."""
        return _relaxed_times(self)

    @functools.cached_property
    def actions(self) -> dict[str, clingo.Symbol]:
        """Every grounded unit (action/1) by its text, in the grounding's order."""
        return {self.text(a): a for a in self._ground.first("action", 1)}

    @functools.cached_property
    def kind(self) -> dict[str, str]:
        """The name of each unit (``main``, ``grasp``, ``release``)."""
        return {label: a.name if a.type == clingo.SymbolType.Function else "" for label, a in self.actions.items()}

    @functools.cached_property
    def pre(self) -> list[tuple[str, clingo.Symbol, str, Key, bool]]:
        """pre/2: (unit, fluent, its text, its key, is a fact)."""
        return [(self.text(a), f, *self.fluent(f), fact) for (a, f), fact in self._ground("pre", 2)]

    @functools.cached_property
    def add(self) -> list[tuple[str, str, Key]]:
        """add/2: (unit, fluent's text, its key)."""
        return [(self.text(a), *self.fluent(f)) for (a, f), _ in self._ground("add", 2)]

    @functools.cached_property
    def duration(self) -> list[tuple[str, bool, int | None, clingo.Symbol]]:
        """duration/2: (unit or text instruction, whether it is a unit term, seconds or None, the seconds' term)."""
        return [(self.text(a), a.type == clingo.SymbolType.Function,
                 d.number if d.type == clingo.SymbolType.Number else None, d)
                for (a, d), _ in self._ground("duration", 2)]

    @functools.cached_property
    def main_of(self) -> list[tuple[str, clingo.Symbol, str]]:
        """main_of/2: (unit, text instruction, its text)."""
        return [(self.text(a), i, self.text(i)) for (a, i), _ in self._ground("main_of", 2)]

    @functools.cached_property
    def main_units(self) -> dict[str, clingo.Symbol]:
        """The units of main_of/2 by their text."""
        return {self.text(a): a for (a, _), _ in self._ground("main_of", 2)}

    @functools.cached_property
    def after(self) -> list[tuple[clingo.Symbol, str, clingo.Symbol, str]]:
        """after/2 facts: (earlier instruction, its text, later instruction, its text)."""
        return [(b, self.text(b), later, self.text(later)) for b, later in self._ground.facts("after", 2)]

    @functools.cached_property
    def place_type(self) -> dict[str, set[str]]:
        found: dict[str, set[str]] = {}
        for (place, kind), _ in self._ground("place_type", 2):
            found.setdefault(self.text(place), set()).add(self.text(kind))
        return found

    @functools.cached_property
    def objects(self) -> set[str]:
        return {self.text(o) for o in self._ground.first("object", 1)}

    @functools.cached_property
    def init(self) -> list[tuple[str, Key]]:
        return [self.fluent(f) for f in self._ground.first("init", 1)]

    @functools.cached_property
    def texts(self) -> list[clingo.Symbol]:
        return self._ground.first("text", 1)

    @functools.cached_property
    def hands(self) -> set[str]:
        return {self.text(h) for h in self._ground.first("hand", 1)}

    @functools.cached_property
    def roles(self) -> list[tuple[clingo.Symbol, str]]:
        """role/3 facts: (text instruction, object)."""
        return [(i, self.text(o)) for i, _, o in self._ground.facts("role", 3)]

    @functools.cached_property
    def acting(self) -> set[str]:
        """The units that have an acting hand (acting/2)."""
        return {self.text(a) for a, _ in (args for args, _ in self._ground("acting", 2))}

    @functools.cached_property
    def uses(self) -> list[tuple[str, str]]:
        """uses/2: (unit, object)."""
        return [(self.text(a), self.text(o)) for (a, o), _ in self._ground("uses", 2)]


_PROBLEMS: weakref.WeakKeyDictionary[GroundAtoms, _Problem] = weakref.WeakKeyDictionary()


def problem_of(ground: GroundAtoms) -> _Problem:
    """The problem's atoms as Python values, converted once per ``ground``."""
    found = _PROBLEMS.get(ground)
    if found is None:
        found = _PROBLEMS[ground] = _Problem(ground)
    return found


def temporal_lower_bound(ground: GroundAtoms) -> int:
    """The earliest time every text instruction can be done in the relaxed problem (seconds).

    Preconditions of a main unit that depend on a role the solver still has to choose are
    dropped (their atoms are not facts), which keeps the bound admissible.
    """
    problem = problem_of(ground)
    earliest, _, texts = relaxed_times(ground)
    bound = max((earliest(("done", problem.text(i))) for i in texts), default=0)
    return 0 if bound == _INF else int(bound)


def unreachable_inputs(ground: GroundAtoms, index: clingo.Symbol) -> list[clingo.Symbol]:
    """Input nodes of a text instruction's unit that no sequence of units can ever make true
    (even ignoring hands and time): why the instruction cannot be carried out."""
    problem = problem_of(ground)
    earliest, pre, _ = relaxed_times(ground)
    missing: list[clingo.Symbol] = []
    for label, fluents in pre.items():
        action = problem.actions.get(label) or problem.main_units.get(label)
        if action.type == clingo.SymbolType.Function and action.name == "main" and action.arguments[0] == index:
            found = [fluent if isinstance(fluent, clingo.Symbol) else clingo.Function("done", [fluent[1]])
                     for fluent, key in fluents if earliest(key) == _INF]
            missing += [f for f in found if f not in missing]
    return missing


def relaxed_times(ground: GroundAtoms):
    """Earliest time of every fluent in the relaxed problem: (earliest(key), pre, text ids), with
    ``pre`` each unit's preconditions as (fluent, key) -- the fluent ``("done", instruction)`` for
    what an ``after/2`` adds.  Computed once per ``ground``."""
    return problem_of(ground).relaxed


def _relaxed_times(problem: _Problem):
    actions = problem.actions
    kind = problem.kind
    pre: dict[str, list[tuple[clingo.Symbol | tuple[str, clingo.Symbol], Key]]] = defaultdict(list)
    for label in actions:
        pre[label] = []
    for label, fluent, _, key, fact in problem.pre:
        if label not in actions or (kind[label] == "main" and not fact):
            continue
        pre[label].append((fluent, key))
    add: dict[str, list[Key]] = defaultdict(list)
    for label, _, key in problem.add:
        add[label].append(key)
    duration: dict[str, int] = {}
    for label, is_unit, seconds, _ in problem.duration:
        if is_unit and seconds is not None:
            duration[label] = seconds
    main_of: dict[str, str] = {}
    units_of: dict[str, list[str]] = defaultdict(list)
    for label, _, index in problem.main_of:
        main_of[label] = index
        units_of[index].append(label)
    for before, before_text, _, later in problem.after:
        for label in units_of.get(later, ()):
            pre[label].append((("done", before), ("done", before_text)))
    place_type = problem.place_type
    objects = problem.objects
    needs = {label: [key for _, key in fluents] for label, fluents in pre.items()}
    effects = {label: add.get(label, []) + ([("done", main_of[label])] if label in main_of else [])
               for label in actions}

    time: dict[Key, float] = {}
    at: dict[str, dict[str, float]] = defaultdict(dict)  # object -> where -> earliest

    def reach(key: Key, t: float) -> bool:
        if t >= time.get(key, _INF):
            return False
        time[key] = t
        if key[0] == "at":
            at[key[1]][key[2]] = t
        return True

    for _, key in problem.init:
        reach(key, 0)

    memo: dict[Key, float] = {}  # derived fluents of this pass of the fixpoint

    def derived(key: Key) -> float:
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
        for label, keys in needs.items():
            if label not in duration:
                continue
            start = max((derived(k) for k in keys), default=0)
            if start == _INF:
                continue
            end = start + duration[label]
            for key in effects[label]:
                changed |= reach(key, end)

    def earliest(key: Key) -> float:
        memo.clear()
        return derived(key)

    return earliest, pre, problem.texts


class Landmarks:
    """What every plan must contain, read off the grounded program: the text's units, and for
    each input node of theirs that does not hold at first, the units that can make it true
    (seed 000, 3.2.2, Fig. 11: the sub-units inserted for a main unit's inputs).  Units are
    named by their text, fluents by theirs."""

    def __init__(self, ground: GroundAtoms) -> None:
        problem = problem_of(ground)
        actions = problem.actions
        self.duration: dict[str, int] = {}
        for label, _, seconds, term in problem.duration:
            if label in actions:
                self.duration[label] = seconds if seconds is not None else term.number
        self.uses: dict[str, set[str]] = defaultdict(set)
        for label, obj in problem.uses:
            if label in actions:
                self.uses[label].add(obj)
        self.adders: dict[str, set[str]] = defaultdict(set)
        for label, fluent, _ in problem.add:
            if label in actions:
                self.adders[fluent].add(label)
        self.initial = {fluent for fluent, _ in problem.init}
        self.place_type = problem.place_type
        hands = problem.hands
        # what lies on a place or in a hand at first changes place only when it is moved itself;
        # what starts in or on another object moves with it (planning.lp's lm_anchored/1)
        self.anchored = {key[1] for _, key in problem.init
                         if key[0] == "at" and len(key) == 3 and (key[2] in self.place_type or key[2] in hands)}
        self.texts = set(problem.texts)
        self.acting = problem.acting
        self.roles: dict[clingo.Symbol, set[str]] = defaultdict(set)
        for index, obj in problem.roles:
            self.roles[index].add(obj)
        self.after = {(before, later) for before, _, later, _ in problem.after}
        self.variants: dict[clingo.Symbol, list[str]] = defaultdict(list)
        for label, index, _ in problem.main_of:
            if index in self.texts:
                self.variants[index].append(label)
        self.pre_facts: dict[str, set[str]] = defaultdict(set)
        self.held: dict[str, set[str]] = defaultdict(set)
        for label, _, fluent, key, fact in problem.pre:
            if fact and label in actions:
                self.pre_facts[label].add(fluent)
                if key[0] == "at" and key[2] in hands:
                    self.held[label].add(key[1])
        self.text_units = {v for found in self.variants.values() for v in found}
        self.release = min((d for a, d in self.duration.items() if problem.kind[a] == "release"), default=0)
        self.text_duration = {i: min(self.duration.get(v, 0) for v in self.variants[i])
                              for i in self.texts if self.variants[i]}
        # at(obj,where) adders by obj (for adders_of), and what adders_of and needed found
        self._at_adders: dict[str, list[tuple[str, set[str]]]] = defaultdict(list)
        for fluent, acts in self.adders.items():
            if fluent.startswith("at(") and "," in fluent:
                obj, _, rest = fluent[len("at("):].partition(",")
                self._at_adders[obj].append((rest[:-1], acts))
        self._adders_of: dict[str, set[str]] = {}
        self._needed: dict[clingo.Symbol, dict[str, set[str]]] = {}
        self._every_plans: list[tuple[set[str], int]] | None = None
        self._later: dict[clingo.Symbol, frozenset[clingo.Symbol]] = {}

    @functools.cached_property
    def successors(self) -> dict[clingo.Symbol, set[clingo.Symbol]]:
        """The text instructions each must come before (after/2 facts)."""
        found: dict[clingo.Symbol, set[clingo.Symbol]] = defaultdict(set)
        for before, later in self.after:
            found[before].add(later)
        return found

    def later(self, i: clingo.Symbol) -> frozenset[clingo.Symbol]:
        """Every text instruction that must come after i: after/2, closed under transitivity."""
        found = self._later.get(i)
        if found is None:
            found = set()
            for j in self.successors.get(i, ()):
                found |= {j} | self.later(j)
            found = self._later[i] = frozenset(found)
        return found

    def adders_of(self, fluent: str) -> set[str]:
        """The units that can make a fluent true (an ``at_type`` or ``accessible`` fluent: those
        that put the object where it is so, or on or in another object, which may be there; none
        for an object that starts in or on another, which moving that one moves).  The set is
        shared: do not change it."""
        found = self._adders_of.get(fluent)
        if found is not None:
            return found
        found = set(self.adders.get(fluent, ()))
        if fluent.startswith("at_type(") or fluent.startswith("accessible("):
            inner = fluent[fluent.index("(") + 1:-1]
            obj = inner.split(",")[0]
            kind = inner.split(",")[1] if "," in inner else None
            if obj not in self.anchored:  # moving what holds it would do: no unit of its own is sure
                self._adders_of[fluent] = set()
                return self._adders_of[fluent]
            for where, acts in self._at_adders.get(obj, ()):
                # put on or in another object, it is wherever that object is: on the board at
                # the work space, it is out of storage too
                types = self.place_type.get(where)
                if (types is None or kind is None and "storage" not in types or
                        kind is not None and kind in types):
                    found |= acts
        self._adders_of[fluent] = found
        return found

    def needed(self, i: clingo.Symbol) -> dict[str, set[str]]:
        """Input nodes of text unit i (whichever hand does it) that do not hold at first, with the
        units that can make each true -- unless a text unit can: that one runs anyway, and its
        time is counted as the text's ("stir the butter in the skillet" after "pour the butter into
        the skillet" needs no unit more)."""
        if not self.variants[i]:
            return {}
        if i not in self._needed:
            common = set.intersection(*(self.pre_facts[v] for v in self.variants[i]))
            found = {f: self.adders_of(f) for f in common if f not in self.initial}
            self._needed[i] = {f: acts for f, acts in found.items() if not acts & self.text_units}
        return dict(self._needed[i])

    def every_plans(self) -> list[tuple[set[str], int]]:
        """The landmarks of the whole plan that need distinct units (:meth:`distinct` of the
        input nodes every text unit needs), with the least seconds of each."""
        if self._every_plans is None:
            needs: dict[str, set[str]] = {}
            for i in self.texts:
                needs.update(self.needed(i))
            self._every_plans = self.distinct(needs, self.duration)
        return self._every_plans

    @staticmethod
    def distinct(needs: dict[str, set[str]], duration) -> list[tuple[set[str], int]]:
        """Landmarks that need distinct units: no unit can make two of them true."""
        chosen: list[tuple[set[str], int]] = []
        for _fluent, acts in sorted(needs.items(), key=lambda p: -min((duration.get(a, 0) for a in p[1]),
                                                                     default=0)):
            if not acts or any(acts & other for other, _ in chosen):
                continue
            chosen.append((acts, min(duration.get(a, 0) for a in acts)))
        return chosen


def unit_lower_bound(marks: Landmarks) -> int:
    """Fewer units than this cannot make a plan: one per text instruction, one per landmark."""
    return len(marks.texts) + len(marks.every_plans())


def work_lower_bound(marks: Landmarks, hands: int) -> int:
    """Work bound: every unit keeps a hand busy (its acting hand), and every plan runs each text
    instruction once and a distinct unit for each landmark (:meth:`Landmarks.distinct`: no unit
    makes two of them true, and none is a text unit) -- their least seconds, shared by the hands.
    For a one-armed robot it is the plan's whole work; for two arms it is half of it.  A unit of
    a library that has no acting hand keeps none busy: its seconds are not counted."""
    work = sum(min(marks.duration.get(v, 0) if v in marks.acting else 0 for v in marks.variants[i])
               for i in marks.text_duration)
    work += sum(d for acts, d in marks.every_plans() if acts <= marks.acting)
    return -(-work // max(hands, 1))


def resource_lower_bound(marks: Landmarks, hands_free_at_end: bool) -> int:
    """One-object bound: the largest of :func:`resource_lower_bounds`."""
    return max(resource_lower_bounds(marks, hands_free_at_end).values(), default=0)


def resource_lower_bounds(marks: Landmarks, hands_free_at_end: bool) -> dict[str, int]:
    """One-object bounds: each object's :class:`ObjectLoad`, its work and then its tail."""
    return {obj: load.work + load.tail for obj, load in object_loads(marks, hands_free_at_end).items()}


@dataclass(frozen=True)
class ObjectLoad:
    """What every plan must do on one object, one unit after another (the one-object bound).

    ``using``: the text's units that use it; ``landmarks``: for input nodes of theirs that do not
    hold at first and that only units using the object can make true, the units that can (one of
    them runs in every plan, seed 000's inserted sub-unit), their least seconds, and the text's
    units that need the node; ``work``: the seconds of all of them; ``tail``: the least time after
    the last of them before the plan can end (later text units, the release of its tool)."""

    using: frozenset[clingo.Symbol]
    landmarks: tuple[tuple[frozenset[str], int, frozenset[clingo.Symbol]], ...]
    work: int
    tail: int


def object_loads(marks: Landmarks, hands_free_at_end: bool) -> dict[str, ObjectLoad]:
    """Each object's :class:`ObjectLoad`, for the objects the text's units name."""
    successors = marks.successors

    @functools.cache
    def tail(i: clingo.Symbol) -> int:
        """Least time after text unit i ends before the plan can end: its text successors, and
        the release of the tool it holds when the robot must end with empty hands."""
        holds = marks.variants[i] and all(marks.held[v] for v in marks.variants[i])
        own = marks.release if hands_free_at_end and holds else 0
        return max([own] + [marks.text_duration.get(j, 0) + tail(j) for j in successors[i]])

    loads: dict[str, ObjectLoad] = {}
    for obj in {o for i in marks.texts for o in marks.roles[i]}:
        using = {i for i in marks.texts if obj in marks.roles[i] and marks.variants[i]}
        needs: dict[str, set[str]] = {}
        for i in using:
            needs.update({f: acts for f, acts in marks.needed(i).items()
                          if acts and all(obj in marks.uses[a] for a in acts)})
        chosen = marks.distinct(needs, marks.duration)
        landmarks = tuple((frozenset(acts), seconds,
                           frozenset(i for i in using if any(a == acts for a in marks.needed(i).values())))
                          for acts, seconds in chosen)
        work = sum(marks.text_duration[i] for i in using) + sum(d for _, d in chosen)
        # the last of them is one no other of them must follow; what must follow it still takes time
        last = [i for i in using if not (marks.later(i) & using)]
        loads[obj] = ObjectLoad(frozenset(using), landmarks, work, min((tail(i) for i in last), default=0))
    return loads
