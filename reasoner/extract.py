"""From the solver's best model to a :class:`kb.model.Plan`: units, nodes, provenance, schedule.

Seed 000, 3.1.4: each unit's input and output object/hand nodes are read off the configuration
before and after its step; Fig. 11: an inserted unit records which input of which unit it
satisfies (the first later unit whose input node it made true).
"""

from __future__ import annotations

import bisect
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass

import clingo

from kb.model import (
    FunctionalUnit,
    HandNode,
    InsertedFor,
    MotionNode,
    ObjectNode,
    Plan,
    SourceSpan,
)
from reasoner.facts import camel, name_of
from reasoner.search import schedule
from reasoner.solve import Solution
from reasoner.symbols import Converted, parse, parts, read, text

__all__ = ["TextSource", "build_plan"]


@dataclass(frozen=True)
class TextSource:
    """What a text instruction contributes to its unit: parameters and where it came from."""

    params: tuple[tuple[str, str], ...]
    span: SourceSpan | None


_READ = {"holds": 2, "motion": 2, "acting": 2, "support": 2, "uses": 2, "pre": 2, "add": 2, "main_of": 2, "role": 3}
"""The atoms a plan is built from, by name and arity (the names are the planning encoding's)."""
_TIMING = (("occ", 2), ("used", 2), ("step_duration", 2), ("duration", 2))
"""The atoms :func:`reasoner.search.schedule` reads (it is given only those)."""
_ARITY = {**_READ, **dict(_TIMING)}


def _index(atoms: list[clingo.Symbol]) -> dict[tuple[str, int], list]:
    """The atoms a plan is built from and scheduled by, by signature, each atom read once (every
    read of a symbol crosses into clingo: :mod:`reasoner.symbols`).  A ``holds(F,T)`` atom -- most
    of a model -- is read to (F's text, T); the others stay symbols."""
    by: dict[tuple[str, int], list] = defaultdict(list)
    holds = by[("holds", 2)]
    for s in atoms:
        name, arguments = parts(s)
        if name == "holds":
            fluent, step = arguments
            holds.append((text(fluent), read(step).number))
        elif name in _ARITY:
            by[(name, _ARITY[name])].append(s)
    return by


class _Names:
    """:func:`reasoner.facts.name_of` and ``str`` of symbols, each symbol converted once (a plan
    names the same objects, hands and units in many atoms)."""

    def __init__(self) -> None:
        self.name = Converted(name_of).__getitem__
        self.label = text


class _World:
    """The configuration after every step, indexed for node construction."""

    def __init__(self, by: dict[tuple[str, int], list], hands: tuple[str, ...],
                 types: dict[str, str], names: _Names | None = None) -> None:
        """``by`` as :func:`_index` reads the atoms; ``names`` the converted names to share."""
        self.hands = hands
        self.types = types
        self.names = names or _Names()
        self.place: dict[tuple[str, int], str] = {}
        self.states: dict[tuple[str, int], set[str]] = defaultdict(set)
        self._held: dict[tuple[str, int], str] | None = None
        self.holds: set[tuple[str, int]] = set()  # (fluent's text, step)
        self._about: dict[str, str | None] = {}  # the object a fluent is about (its first argument)
        # a fluent holds at many steps, and a step has many fluents: each is read once
        seen: dict[str, tuple[str, str, str] | None] = {}
        for fluent, t in by[("holds", 2)]:
            self.holds.add((fluent, t))
            found = seen.get(fluent, False)
            if found is False:
                name, arguments = parts(parse(fluent))
                args = [self.names.name(a) for a in arguments]
                self._about[fluent] = args[0] if args else None
                found = seen[fluent] = (name, *args) if name in ("at", "state") else None
            if found is None:
                continue
            if found[0] == "at":
                self.place[(found[1], t)] = found[2]
            else:
                self.states[(found[1], t)].add(found[2])

        # the steps at which each object's fluents are recorded (a plan built stage by stage records
        # an object only at the steps of the stages that know it; in between it is as it was)
        self._recorded: dict[str, list[int]] = {}
        for obj, t in sorted(self.place):
            self._recorded.setdefault(obj, []).append(t)

    def _recorded_at(self, obj: str, t: int) -> int | None:
        """The last step at or before t at which obj's fluents are recorded (None: there is none)."""
        if (obj, t) in self.place:
            return t
        steps = self._recorded.get(obj, [])
        k = bisect.bisect_right(steps, t)
        return steps[k - 1] if k else None

    def _step(self, obj: str, t: int) -> int:
        step = self._recorded_at(obj, t)
        if step is None:
            raise RuntimeError(f"no configuration of {obj} at or before step {t}; this is a bug")
        return step

    def holds_at(self, fluent: clingo.Symbol, t: int) -> bool:
        """Whether a fluent holds after step t (about an object: as recorded last at or before t)."""
        text = self.names.label(fluent)
        obj = self._about.get(text, False)
        if obj is False:
            args = fluent.arguments
            obj = self._about[text] = self.names.name(args[0]) if args else None
        if obj in self._recorded:
            step = self._recorded_at(obj, t)
            if step is None:
                return False
            t = step
        return (text, t) in self.holds

    def where(self, obj: str, t: int) -> str:
        place = self.place[(obj, self._step(obj, t))]
        return f"{place}_hand" if place in self.hands else place

    def object_node(self, obj: str, t: int) -> ObjectNode:
        step = self._step(obj, t)
        return ObjectNode(obj, self.types[obj], self.where(obj, step), tuple(sorted(self.states[(obj, step)])))

    def hand_node(self, hand: str, t: int) -> HandNode:
        if self._held is None:
            self._held = {}
            for (o, tt), p in sorted(self.place.items()):
                if p in self.hands:
                    self._held.setdefault((p, tt), o)
        return HandNode(hand, self._held.get((hand, t)))


def describe_fluent(fluent: clingo.Symbol) -> str:
    """A fluent in words: ``knife in the right hand``, ``cutting_board at the work space``."""
    args = [name_of(a) for a in fluent.arguments]
    match fluent.name, args:
        case "at", [o, x]:
            return f"{o} in the {x} hand" if x in ("left", "right") else f"{o} on/in {x}"
        case "at_type", [o, pt]:
            return f"{o} at the {pt.replace('_', ' ')}"
        case "state", [o, s]:
            return f"{o} {s}"
        case "free", [h]:
            return f"the {h} hand free"
        case "accessible", [o]:
            return f"{o} out of storage"
        case "loose", [o]:
            return f"{o} not held"
    return str(fluent)


def _node_for(fluent: clingo.Symbol, world: _World, t: int) -> ObjectNode | HandNode:
    args = [world.names.name(a) for a in fluent.arguments]
    if fluent.name == "free":
        return world.hand_node(args[0], t)
    if fluent.name == "at" and args[1] in world.hands:
        return world.hand_node(args[1], t)
    return world.object_node(args[0], t)


_ROLE_ORDER = ("object", "tool", "source", "target", "heater")


def _ordered_objects(action: clingo.Symbol, uses: list[clingo.Symbol], roles: dict[str, dict[str, str]],
                     hands: tuple[str, ...], names: _Names | None = None) -> list[str]:
    """The unit's objects, what it acts on first: a main unit's roles in the order object(s), tool,
    source, target; a sub-unit's moved object first."""
    name = (names or _Names()).name
    objects = [n for n in map(name, uses) if n not in hands]
    if action.name == "main":
        bound = roles.get(str(action.arguments[0]), {})
        rank = {obj: (_ROLE_ORDER.index(role.rstrip("0123456789")) if role.rstrip("0123456789") in _ROLE_ORDER
                      else len(_ROLE_ORDER), role) for role, obj in bound.items()}
        return sorted(dict.fromkeys(objects), key=lambda o: rank.get(o, (99, o)))
    first = name(action.arguments[0]) if action.arguments else ""
    return sorted(dict.fromkeys(objects), key=lambda o: (o != first, objects.index(o)))


def build_plan(solution: Solution, *, hands: tuple[str, ...], types: dict[str, str],
               sources: dict[int, TextSource], main_motions: frozenset[str], recipe: str,
               scene: str, initial: tuple[ObjectNode, ...], motion_class: Callable[[str], str] = camel,
               ) -> Plan:
    """Turn the solution's atoms into the plan's functional units with nodes and provenance
    (seed 000, 3.1.4 and Fig. 11).  Each atom's name is read once, and each symbol (unit,
    object, hand) is converted to its name once."""
    by = _index(solution.atoms)
    names = _Names()
    name, label = names.name, names.label
    world = _World(by, hands, types, names)
    steps, times = schedule([s for key in _TIMING for s in by[key]])
    # one entry per step: the same unit (grasp the knife) may run at several steps
    action_at = dict(zip(sorted(times), steps, strict=True))
    step_list = [(label(a), t) for t, a in action_at.items()]
    occurring = {a for a, _ in step_list}

    facts_of: dict[str, dict[str, list[clingo.Symbol]]] = defaultdict(lambda: defaultdict(list))
    for key in ("motion", "acting", "support", "uses", "pre", "add", "main_of"):
        for s in by[(key, 2)]:
            unit, value = s.arguments
            action = label(unit)
            if action in occurring:
                facts_of[action][key].append(value)

    roles: dict[str, dict[str, str]] = defaultdict(dict)
    for r in by[("role", 3)]:
        index, role, obj = r.arguments
        roles[label(index)][name(role)] = name(obj)

    # which step first made each fluent true before a later step needed it (Fig. 11 provenance)
    def established_by(fluent: clingo.Symbol, before: int) -> int | None:
        t = before - 1
        if not world.holds_at(fluent, t):
            return None
        while t > 0 and world.holds_at(fluent, t - 1):
            t -= 1
        return t if t > 0 else None

    # a sub-unit is recorded for the first main unit it serves, else for the first unit it serves
    is_main = {t: bool(facts_of[a]["main_of"]) for a, t in step_list}
    needed_by: dict[int, tuple[int, clingo.Symbol]] = {}
    for action, t in step_list:
        for fluent in facts_of[action]["pre"]:
            origin = established_by(fluent, t)
            if origin is None:
                continue
            if origin not in needed_by or (is_main[t] and not is_main[needed_by[origin][0]]):
                needed_by[origin] = (t, fluent)

    # a sub-unit that establishes no input node may bring an object within the other arm's reach
    # (planning.lp: no hand takes what lies beyond its arm): the first later unit of another hand that
    # uses the object, or what lies on or in it (the plate the pork lies on, moved to the work space)
    def reached_for(action: str, t: int, hand: str | None) -> tuple[int, str, str, str] | None:
        moved = [name(f.arguments[0]) for f in facts_of[action]["add"]
                 if f.name == "at" and name(f.arguments[1]) not in hands]
        for later, _ in sorted(((u, a) for a, u in step_list if u > t)):
            other = facts_of[label(action_at[later])]
            by_hand = name(other["acting"][0]) if other["acting"] else None
            if by_hand is None or by_hand == hand:
                continue
            used = [name(o) for o in other["uses"]]
            for obj in moved:
                if obj in used:
                    return later, obj, obj, by_hand
                on = next((u for u in used if u not in hands and world.object_node(u, later - 1).place == obj), None)
                if on is not None:
                    return later, on, f"{on} on/in {obj}", by_hand
        return None

    horizon = max(times, default=0)
    ids = {t: f"u{i + 1}" for i, t in enumerate(sorted(times, key=lambda t: (times[t][0], t)))}
    units: list[FunctionalUnit] = []
    for action, t in step_list:
        facts = facts_of[action]
        motion = name(facts["motion"][0])
        acting = name(facts["acting"][0]) if facts["acting"] else None  # None: a unit that takes no hand
        unit_hands = (*(() if acting is None else (acting,)), *(name(h) for h in facts["support"]))
        objects = _ordered_objects(action_at[t], facts["uses"], roles, hands, names)
        inputs = tuple([world.object_node(o, t - 1) for o in objects]
                       + [world.hand_node(h, t - 1) for h in unit_hands])
        outputs = tuple([world.object_node(o, t) for o in objects]
                        + [world.hand_node(h, t) for h in unit_hands])
        text = [s.number for s in facts["main_of"] if s.type == clingo.SymbolType.Number]
        source = sources.get(text[0]) if text else None
        inserted_for = None
        if not text:
            if t in needed_by:
                later, fluent = needed_by[t]
                later_motion = name(facts_of[label(action_at[later])]["motion"][0])
                inserted_for = InsertedFor(ids[later], _node_for(fluent, world, later - 1),
                                           f"{motion_class(later_motion)} needs {describe_fluent(fluent)}")
            elif (reached := reached_for(action, t, acting)) is not None:
                later, obj, what, by_hand = reached
                later_motion = name(facts_of[label(action_at[later])]["motion"][0])
                inserted_for = InsertedFor(ids[later], world.object_node(obj, later - 1),
                                           f"{motion_class(later_motion)} by the {by_hand} hand reaches {what} there")
            else:
                hand_after = world.hand_node(acting, horizon)
                inserted_for = InsertedFor("end", hand_after, "the robot ends with empty hands")
        units.append(FunctionalUnit(
            id=ids[t],
            motion=MotionNode(motion_class(motion), tuple(sorted(source.params)) if source else ()),
            kind="main" if motion in main_motions else "sub",
            hand=acting,
            hands=unit_hands,
            start=float(times[t][0]),
            end=float(times[t][1]),
            inputs=inputs,
            outputs=outputs,
            inserted_for=inserted_for,
            source=source.span if source else None,
        ))
    units.sort(key=lambda u: (u.start, int(u.id[1:])))
    final = tuple(world.object_node(o.name, horizon) for o in initial)
    return Plan(
        units=tuple(units),
        hands=hands,
        makespan=float(solution.makespan),
        optimal=solution.optimal,
        lower_bound=float(solution.lower_bound),
        initial=initial,
        final=final,
        recipe=recipe,
        scene=scene,
        stats=dict(solution.stats),
    )
