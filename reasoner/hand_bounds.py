"""Lower bounds from what each hand must do: the work only one hand can do, and the hand-overs that
would let the other hand help (seed 000, 3.3: each unit is given to the hand that can reach what
it works on; E-1: a hand-over passes a tool between the hands).

Two facts of the domain make a tighter bound than the one-object bound of :mod:`reasoner.bounds`:

* **Some work falls to one hand.**  An arm does not take an object beyond its reach from where the
  scene has it, so a knife in the right storage is always grasped first by the right hand, the
  bowl beside it always set out by the right hand.  These are *action landmarks* (Hoffmann,
  Porteous and Sebastia 2004): sets of units of which every plan runs one, found by deleting the
  set from the relaxed problem and finding the text's instructions out of reach.
* **A hand-over keeps both hands busy.**  No unit runs without a hand, so while the hands pass a
  knife the cutting board waits.  Either a plan passes nothing between the hands -- and each hand
  does all the work only it can then do (the peels, if only the right hand can take the peeler),
  changing its tools while the board waits for what the other hand can bring it meanwhile
  (:func:`session_lower_bound`, ``encoding/hand_sessions.lp``) -- or it passes something, and the
  busiest object waits for the hand-over.  The bound is the lesser of the two cases.

Both cases read one relaxation (:class:`Relaxation`): units fire once their input nodes have held
at some time, effects never undo one another, a hand is always free.  The reach rule of
``planning.lp`` (``at_scene_pose`` and ``out_of_reach``) is kept in relaxed form: an object beyond
a hand's reach where the scene has it is taken by that hand only once it has been somewhere else.
"""

from __future__ import annotations

import functools
import time
from collections import defaultdict
from collections.abc import Collection, Iterable, Iterator
from importlib import resources

import clingo

from reasoner.bounds import Landmarks, ObjectLoad, problem_of, relaxed_times
from reasoner.search import GroundAtoms, free_on_reaper
from reasoner.symbols import text

__all__ = ["Relaxation", "hand_lower_bound"]

_INF = float("inf")

Key = tuple[str, ...]

_ALWAYS = frozenset({"free", "loose"})
"""Input nodes the relaxation takes as holding: a hand is free, an object loose, when a unit wants."""
_DERIVED = frozenset({"accessible", "at_type", "away", "away_loose"})
"""Input nodes derived from where objects are (planning.lp's derive(t))."""


class Relaxation:
    """The delete relaxation of the grounded problem, as reachability (no times): which units can
    ever run and whether every text instruction can be done, with some units left out.

    It never refutes what a real plan does: every precondition it checks holds in a real plan
    before the unit runs, so the units of a plan, in their order, fire here too.
    """

    def __init__(self, ground: GroundAtoms) -> None:
        problem = problem_of(ground)
        self.hands = frozenset(problem.hands)
        self.objects = problem.objects
        self.place_type = problem.place_type
        self.texts = [text(i) for i in problem.texts]
        unreachable = {text(a) for a, in ground.facts("unreachable", 1)}
        self.units = [label for label in problem.actions if label not in unreachable]
        self.origin: dict[str, str] = {text(o): text(x) for o, x in ground.facts("origin", 2)}
        self.out_of_reach = out_of_reach = {(text(h), text(o)) for h, o in ground.facts("out_of_reach", 2)}
        acting: dict[str, str] = {text(a): text(h) for (a, h), _ in ground("acting", 2)}
        self.acting = acting
        self.uses: dict[str, set[str]] = defaultdict(set)
        for label, obj in problem.uses:
            self.uses[label].add(obj)
        self.duration: dict[str, int] = {}
        for label, is_unit, seconds, _ in problem.duration:
            if is_unit and seconds is not None:
                self.duration[label] = seconds
        # the relaxed problem's input nodes (bounds.relaxed_times: a main unit's that depend on a
        # role the solver still chooses are dropped; the text's order as done/1 nodes)
        self.pre: dict[str, list[Key]] = defaultdict(list)
        for label, fluents in relaxed_times(ground)[1].items():
            self.pre[label] = [key for _, key in fluents]
        self.add: dict[str, list[Key]] = defaultdict(list)
        for label, _, key in problem.add:
            self.add[label].append(key)
        self.main_of: dict[str, str] = {}
        for label, _, index in problem.main_of:
            self.main_of[label] = index
            self.add[label].append(("done", index))
        # the reach rule: a hand takes an object beyond its reach from the scene only once the
        # object has been elsewhere -- and, if it takes it loose, somewhere that is not a hand
        for label in self.units:
            hand = acting.get(label)
            moved = {key[1] for key in self.add[label] if key[0] == "at"}
            for obj in moved:
                if (hand, obj) in out_of_reach:
                    loose = ("loose", obj) in self.pre[label]
                    self.pre[label].append(("away_loose" if loose else "away", obj))
        self.initial = [key for _, key in problem.init]
        # input nodes looked up as they are, and those derived from where objects are
        self.plain = {u: [k for k in self.pre[u] if k[0] not in _DERIVED and k[0] not in _ALWAYS] for u in self.units}
        self.derived = {u: [k for k in self.pre[u] if k[0] in _DERIVED] for u in self.units}
        texts = set(self.texts)
        self.text_units = frozenset(u for u in self.units if self.main_of.get(u) in texts)
        self._runs: dict[frozenset[str], tuple[frozenset[str], frozenset[Key], bool]] = {}

    def in_hand_at_first(self, objects: Collection[str]) -> bool:
        """Whether one of ``objects`` is in a hand at first."""
        return any(key[0] == "at" and key[1] in objects and key[2] in self.hands for key in self.initial)

    def possible(self, marks: Landmarks, index: clingo.Symbol, fired: Collection[str]) -> list[str]:
        """The variants of text instruction ``index`` (one per hand) among the units ``fired``."""
        return [v for v in marks.variants.get(index, ()) if v in fired]

    def moves(self, label: str) -> Iterable[tuple[str, str]]:
        """(object, where) of every position the unit gives an object."""
        return ((key[1], key[2]) for key in self.add[label] if key[0] == "at" and len(key) == 3)

    def run(self, without: frozenset[str]) -> tuple[frozenset[str], frozenset[Key], bool]:
        """The units that can run and the fluents that can hold without the units ``without``,
        and whether every text instruction can then be done (computed once for each ``without``)."""
        found = self._runs.get(without)
        if found is None:
            found = self._runs[without] = self._run(without)
        return found

    @functools.cached_property
    def _order(self) -> list[str]:
        """The units that can run at all, in the order they first could: leaving units out only
        removes some, and in this order most of the rest fire in the first pass."""
        order: list[str] = []
        self._run(frozenset(), order)
        return order

    def solvable(self, without: frozenset[str]) -> bool:
        """Whether every text instruction can be done without the units ``without``."""
        if without in self._runs:
            return self._runs[without][2]
        return self._run(without, until_done=True)[2]

    def can_run(self, units: Collection[str], without: frozenset[str]) -> set[str]:
        """Those of ``units`` that can run without the units ``without``."""
        if without in self._runs:
            return set(units) & self._runs[without][0]
        return set(units) & self._run(without, until_fired=frozenset(units))[0]

    def _run(self, without: frozenset[str], order: list[str] | None = None, until_done: bool = False,
             until_fired: frozenset[str] = frozenset()) -> tuple[frozenset[str], frozenset[Key], bool]:
        holds: set[Key] = set(self.initial)
        at: dict[str, set[str]] = defaultdict(set)
        for key in holds:
            if key[0] == "at" and len(key) == 3:
                at[key[1]].add(key[2])
        fired: set[str] = set()
        waiting = [u for u in (self.units if order is not None else self._order) if u not in without]
        goals = {("done", i) for i in self.texts}
        found: set[Key] = set()  # derived fluents found true: they stay true, as nothing is undone

        def within(obj: str) -> Iterator[str]:
            """Every object ``obj`` can be in, directly or inside others, ``obj`` first (breadth first
            over ``at``: a search, not every chain of containers, which grows exponentially)."""
            reached = [obj]
            seen = {obj}
            for current in reached:
                yield current
                for where in at[current]:
                    if where in self.objects and where not in seen:
                        seen.add(where)
                        reached.append(where)

        def derived(key: Key) -> bool:
            if key in found:
                return True
            name, obj = key[0], key[1]
            if name == "accessible":  # somewhere out of storage: a place that is not storage, or a hand
                true = any(("storage" not in self.place_type[where]) if where in self.place_type
                           else where not in self.objects
                           for current in within(obj) for where in at[current])
            elif name == "at_type":
                true = any(key[2] in self.place_type.get(where, ()) for current in within(obj) for where in at[current])
            else:  # away, away_loose: off its home, or its home is away (a chain of homes, each once)
                true, current, seen, what = False, obj, set(), name
                while current not in seen:
                    seen.add(current)
                    home = self.origin.get(current)
                    true = (home is None or
                            any(where != home and (what == "away" or where not in self.hands) for where in at[current]))
                    if true or home not in self.objects:
                        break
                    current, what = home, "away"
            if true:
                found.add(key)
            return true

        changed = True
        while changed and not (until_done and goals <= holds) and not (until_fired and until_fired <= fired):
            changed = False
            still: list[str] = []
            for label in waiting:
                if all(key in holds for key in self.plain[label]) and all(map(derived, self.derived[label])):
                    fired.add(label)
                    if order is not None:
                        order.append(label)
                    for key in self.add[label]:
                        if key not in holds:
                            holds.add(key)
                            changed = True
                            if key[0] == "at" and len(key) == 3:
                                at[key[1]].add(key[2])
                else:
                    still.append(label)
            waiting = still
        return frozenset(fired), frozenset(holds), goals <= holds



def _landmark_sets(relax: Relaxation, without: frozenset[str], fired: frozenset[str],
                   must_be_put_down: bool) -> list[set[str]]:
    """Action landmarks among the units that are not the text's, grouped by object and hand: the
    units of a hand that take an object into a hand (``Get``), those of a hand that set it on a
    place or in another object (``Move``) -- each a landmark when leaving it out of the relaxed
    problem leaves a text instruction undone -- and, when no hand may hold anything at the end,
    the units that set down an object every plan takes into a hand (``Put``)."""
    get: dict[tuple[str, str], set[str]] = defaultdict(set)
    move: dict[tuple[str, str], set[str]] = defaultdict(set)
    into_hand: dict[str, set[str]] = defaultdict(set)
    put: dict[str, set[str]] = defaultdict(set)
    by_text: set[str] = set()  # a text unit may take it or set it down: no landmark of its own
    for label in fired:
        text_unit = label in relax.text_units
        for obj, where in relax.moves(label):
            if text_unit:
                by_text.add(obj)
            elif where in relax.hands:
                into_hand[obj].add(label)
            else:
                put[obj].add(label)
            if text_unit:
                continue
            for hand in relax.hands & relax.uses[label]:
                (get if where in relax.hands else move)[(obj, hand)].add(label)
    found: list[set[str]] = []
    for units in list(get.values()) + list(move.values()):
        if not relax.solvable(without | units):
            found.append(units)
    if must_be_put_down:
        for obj, takers in into_hand.items():
            if not put.get(obj) or obj in by_text:
                continue
            if relax.in_hand_at_first({obj}) or not relax.solvable(without | takers):
                found.append(put[obj])
    return found


def forced_work(relax: Relaxation, marks: Landmarks, without: frozenset[str], hands_free_at_end: bool
                ) -> dict[str, float]:
    """The seconds each hand works in every plan that runs none of the units ``without``: the text's
    instructions every possible variant of which uses the hand, and one unit of each landmark set
    (:func:`_landmark_sets`) all of whose units use it; sets that share a unit count once.
    Infinite when no such plan exists."""
    fired, _, done = relax.run(without)
    if not done:
        return {hand: _INF for hand in relax.hands}
    work = dict.fromkeys(relax.hands, 0.0)
    for index in marks.texts:
        variants = relax.possible(marks, index, fired)
        if not variants:
            continue
        least = min(marks.duration.get(v, 0) for v in variants)
        for hand in relax.hands:
            if all(hand in relax.uses[v] for v in variants):
                work[hand] += least
    chosen: list[set[str]] = []
    sets = _landmark_sets(relax, without, fired, hands_free_at_end)
    for units in sorted(sets, key=lambda s: (-min(relax.duration.get(u, 0) for u in s), sorted(s))):
        if any(units & other for other in chosen):
            continue
        chosen.append(units)
        least = min(relax.duration.get(u, 0) for u in units)
        for hand in relax.hands:
            if all(hand in relax.uses[u] for u in units):
                work[hand] += least
    return work


def _tool_units(relax: Relaxation, marks: Landmarks, fired: Collection[str], hand: str
                ) -> dict[clingo.Symbol, tuple[str, int, list[str]]]:
    """The text's units only ``hand`` can do (every variant that can run uses it) with one tool in
    it: each with the tool, its least seconds and those variants."""
    found: dict[clingo.Symbol, tuple[str, int, list[str]]] = {}
    for index in marks.texts:
        variants = relax.possible(marks, index, fired)
        if not variants or not all(hand in relax.uses[v] for v in variants):
            continue
        held = set.intersection(*({k[1] for k in relax.pre[v] if k[0] == "at" and len(k) == 3 and k[2] == hand}
                                  for v in variants))
        if len(held) == 1:
            found[index] = (held.pop(), min(marks.duration.get(v, 0) for v in variants), variants)
    return found


def _tool_hands(relax: Relaxation, marks: Landmarks, fired: Collection[str]):
    """For each hand with text units only it can do with a tool (:func:`_tool_units`) and known
    tool changes (:func:`_changes`): (hand, units, tools, take, let_go)."""
    for hand in sorted(relax.hands):
        units = _tool_units(relax, marks, fired, hand)
        tools = {tool for tool, _, _ in units.values()}
        changes = _changes(relax, fired, hand, tools) if tools else None
        if changes is not None:
            yield hand, units, tools, *changes


def _changes(relax: Relaxation, fired: Collection[str], hand: str, tools: Collection[str]
             ) -> tuple[dict[str, int], dict[str, int]] | None:
    """The least seconds for ``hand`` to take up and to let go of each tool; None when one cannot be
    done, or when a text unit moves a tool (its unit might be the grasp or the release)."""
    moving = [u for u in fired if any(o in tools for o, _ in relax.moves(u))]
    if any(u in relax.text_units for u in moving):
        return None
    take = {t: min((relax.duration.get(u, 0) for u in moving
                    if any(o == t and w == hand for o, w in relax.moves(u))), default=None) for t in tools}
    let_go = {t: min((relax.duration.get(u, 0) for u in moving if hand in relax.uses[u]
                      and any(o == t and w != hand for o, w in relax.moves(u))), default=None) for t in tools}
    if None in take.values() or None in let_go.values():
        return None
    return take, let_go


def tool_sequence(relax: Relaxation, marks: Landmarks, earliest_start, without: frozenset[str],
                  hands_free_at_end: bool) -> dict[str, float]:
    """Each hand's work once it starts its first tool, in every plan that runs none of ``without``.

    A hand holds one object at a time (every unit that puts an object in a hand needs it free).  So
    once it starts the first of the text units only it can do with a tool in the hand, it still
    has to do all of them, to take up each other tool, and to let go of each tool but the last (of
    each, when no hand may hold anything at the end): "peel the potato, then chop it" grasps the
    knife after the peel, whatever the plan.  ``earliest_start(unit)`` is the relaxed problem's.
    """
    fired, _, done = relax.run(without)
    found = dict.fromkeys(relax.hands, 0.0)
    if not done or not _one_hand_at_a_time(relax, fired):
        return found  # a hand might hold two things: the argument does not hold
    for hand, units, tools, take, let_go in _tool_hands(relax, marks, fired):
        work = sum(seconds for _, seconds, _ in units.values())
        start = min(earliest_start(v) for _, _, variants in units.values() for v in variants)
        switches = len(tools) - 1
        found[hand] = (start + work + switches * min(take.values())
                       + (switches + hands_free_at_end) * min(let_go.values()))
    return found


def _one_hand_at_a_time(relax: Relaxation, fired: Collection[str]) -> bool:
    """Whether a hand holds one object at a time: every unit that puts one in a hand needs it free."""
    return all(("free", where) in relax.pre[label]
               for label in fired for _, where in relax.moves(label) if where in relax.hands)


def session_lower_bound(relax: Relaxation, marks: Landmarks, loads: dict[str, ObjectLoad], without: frozenset[str],
                        hands_free_at_end: bool, enough: float = _INF, objects: int = 2,
                        time_limit: float = 0.5) -> int:
    """The least makespan of a plan that runs none of ``without``, from one hand's tool sessions
    around one of the busiest objects (``reasoner/encoding/hand_sessions.lp``).

    A hand that alone can hold the tools of some text units does them in sessions of one tool; the
    object waits while the hand lets go of one tool, works elsewhere and takes up the next, unless
    the other hand brings something to it meanwhile -- and what it brings must come before the
    units that need it.  Each session beyond one per tool is a change of tools more for the hand.
    "Peel the potato. Chop the potato. Peel the garlic.": the garlic is set on the board before the
    first peel, and the board waits while the peeler is changed for the knife; or it is set there
    meanwhile, and the hand changes back to the peeler.  No makespan from ``enough`` on is tried
    (a bound that high is of no use).  Zero when nothing applies, or when clingo refutes no makespan
    within ``time_limit`` seconds in all."""
    deadline = time.monotonic() + time_limit
    fired, _, done = relax.run(without)
    if not done or not _one_hand_at_a_time(relax, fired):
        return 0
    hand_work = forced_work(relax, marks, without, hands_free_at_end)
    best = 0
    busiest = sorted(loads, key=lambda o: -(loads[o].work + loads[o].tail))[:objects]
    for hand, units, tools, take, let_go in _tool_hands(relax, marks, fired):
        names = {index: f"u{k}" for k, index in enumerate(units)}
        common = [f"sessions({len(units)}).", *(["hands_free."] if hands_free_at_end else [])]
        for index, (tool, seconds, _) in units.items():
            common.append(f"unit({names[index]},{_term(tool)},{seconds},B) :- b({names[index]},B).")
        common += [f"before({names[a]},{names[b]})." for a in names for b in marks.later(a) if b in names]
        common += [f"take({_term(t)},{take[t]}). let_go({_term(t)},{let_go[t]})." for t in tools]
        if hands_free_at_end and not relax.in_hand_at_first(tools):
            # every plan takes up and lets go of each tool once (forced_work counts that much)
            change = min(take.values()) + min(let_go.values())
            common += [f"change({change}).", f"hand_base({int(hand_work[hand]) - len(tools) * change})."]
        for obj in busiest:
            load = loads[obj]
            if not load.using & units.keys():
                continue
            facts = [*common, f"work({load.work}).", f"text_tail({load.tail})."]
            facts += [f"b({names[index]},{int(index in load.using)})." for index in units]
            late = 0  # the object's work that may come after the hand's last unit there, by the hand
            for k, (acts, seconds, needed_by) in enumerate(load.landmarks):
                # what the other hand brings first, before this hand brought it: its unit runs
                # without this hand's units of the landmark
                others = {a for a in acts if a in fired and hand not in relax.uses[a]}
                alone = relax.can_run(others, without | {a for a in acts if hand in relax.uses[a]}) if others else ()
                other = [relax.duration.get(a, 0) for a in alone]
                if other:
                    facts.append(f"filler(l{k},{min(other)}).")
                    facts += [f"needs(l{k},{names[i]})." for i in needed_by if i in names]
                elif not needed_by & units.keys():
                    late += seconds
            for k, index in enumerate(load.using - units.keys()):
                variants = relax.possible(marks, index, fired)
                other = [marks.duration.get(v, 0) for v in variants if hand not in relax.uses[v]]
                if other:
                    facts.append(f"filler(t{k},{min(other)}).")
                elif variants:
                    late += min(marks.duration.get(v, 0) for v in variants)
            facts.append(f"late({late}).")
            start = int(max(load.work + load.tail, hand_work[hand], best))
            stop = int(min(start + 40, enough - 1))
            left = deadline - time.monotonic()
            if start <= stop and left > 0:
                best = max(best, _least_makespan(facts, start, stop, left))
    return best


def _term(name: str) -> str:
    """An object's name as a clingo term."""
    return str(clingo.String(name)) if not name.isidentifier() or not name[0].islower() else name


def _least_makespan(facts: list[str], start: int, stop: int, time_limit: float) -> int:
    """The least makespan from ``start`` to ``stop`` that hand_sessions.lp over ``facts`` does not
    refute (``stop + 1`` when it refutes them all): each refuted one is proven so, and the search
    stops, with what it proved, when ``time_limit`` seconds are spent."""
    ctl = clingo.Control(["--warn=none"])
    try:
        return _first_not_refuted(ctl, facts, start, stop, time_limit)
    finally:
        free_on_reaper(ctl)  # the ground program is freed on the reaper's thread, as every other


def _first_not_refuted(ctl: clingo.Control, facts: list[str], start: int, stop: int, time_limit: float) -> int:
    ctl.add("base", [], _sessions_program() + "\n".join(facts) + f"\nlimit({start}..{stop}).")
    ctl.ground([("base", [])])
    deadline = time.monotonic() + time_limit
    for limit in range(start, stop + 1):
        left = deadline - time.monotonic()
        if left <= 0:
            return limit
        at_most = clingo.Function("at_most", [clingo.Number(limit)])
        ctl.assign_external(at_most, True)
        with ctl.solve(async_=True) as handle:
            if not handle.wait(left):
                handle.cancel()
                return limit
            if handle.get().satisfiable:
                return limit
        ctl.assign_external(at_most, False)
    return stop + 1


@functools.cache
def _sessions_program() -> str:
    return (resources.files("reasoner") / "encoding" / "hand_sessions.lp").read_text(encoding="utf-8")


def _two_hand_units(relax: Relaxation, fired: Collection[str]) -> set[str]:
    """Units the text does not ask for that keep every hand busy (a hand-over)."""
    return {u for u in fired if u not in relax.text_units and relax.hands <= relax.uses[u]}


def _comes_in_pairs(relax: Relaxation, unit: str, both: frozenset[str], fired: frozenset[str],
                    reached_alone: frozenset[Key], hands_free_at_end: bool) -> bool:
    """Whether every plan that runs this two-hand unit runs another: what it gives a hand, that hand
    can set down only by a two-hand unit (and must, at the end), or what it takes from a hand, that
    hand could hold only by one."""
    for obj, hand in relax.moves(unit):
        if hand not in relax.hands:
            continue
        if not (hands_free_at_end or (hand, obj) in relax.out_of_reach):
            continue
        leaving = [v for v in fired if v != unit and any(o == obj and w != hand for o, w in relax.moves(v))
                   and ("loose", obj) not in relax.pre[v]
                   and not any(k[0] == "at" and k[1] == obj and k[2] != hand for k in relax.pre[v])]
        if all(v in both for v in leaving):
            return True
    return any(key[0] == "at" and key[2] in relax.hands and key not in reached_alone for key in relax.pre[unit])


def hand_lower_bound(ground: GroundAtoms, marks: Landmarks, loads: dict[str, ObjectLoad],
                     hands_free_at_end: bool) -> int:
    """The hand bound of two arms (module docstring): the larger of the work one hand does in every
    plan, and the lesser of (a) when no two-hand unit runs, the busiest hand and the busiest
    object's waits while a hand changes tools, and (b) the busiest object's bound (``loads``,
    :func:`reasoner.bounds.object_loads`) plus the two-hand units any plan that runs one must run.
    Zero for other robots."""
    relax = Relaxation(ground)
    if len(relax.hands) != 2:
        return 0
    fired, _, done = relax.run(frozenset())
    if not done:
        return 0
    every_plan = max(forced_work(relax, marks, frozenset(), hands_free_at_end).values())
    both = frozenset(_two_hand_units(relax, fired))
    passing = _INF
    if both:
        # (b): the object waits while both hands pass something, if every unit needs a hand
        if any(u not in relax.acting for u in fired):
            return int(every_plan)
        _, reached_alone, _ = relax.run(both)
        least = min(relax.duration.get(u, 0) for u in both)
        pairs = all(_comes_in_pairs(relax, u, both, fired, reached_alone, hands_free_at_end) for u in both)
        waits = least * (2 if pairs else 1)
        used_by_both = {o for u in both for o in relax.uses[u]}  # a hand-over of the knife keeps the knife busy
        passing = max((load.work + load.tail for obj, load in loads.items() if obj not in used_by_both),
                      default=0) + waits
    # (a): no two-hand unit runs
    earliest, pre, _ = relaxed_times(ground)

    def earliest_start(unit: str) -> float:
        return max((earliest(key) for _, key in pre.get(unit, ())), default=0)

    alone = max(max(forced_work(relax, marks, both, hands_free_at_end).values()),
                max(tool_sequence(relax, marks, earliest_start, both, hands_free_at_end).values()))
    if alone < passing:
        alone = max(alone, session_lower_bound(relax, marks, loads, both, hands_free_at_end, enough=passing))
    return int(max(every_plan, min(alone, passing)))
