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
from dataclasses import dataclass, field

import clingo

from kb.model import PlanningError
from reasoner.facts import InstructionFacts, instruction_facts
from reasoner.library import UnitLibrary
from reasoner.search import GroundAtoms, Search, schedule, used_by_step
from reasoner.symbols import function, number, parse, parts, read, text

__all__ = ["Relevance", "Stages", "plan_by_stages", "canonical_order"]

_STAGE_STEPS = 12
"""The most units one instruction may need (its sub-units and implied main units included)."""


@dataclass
class Stages:
    """The units found stage by stage, in order, with what each step touches, the makespan, and
    the atoms of the whole plan (each stage's steps shifted after the earlier stages'; an object's
    fluents are there at the start and at the steps of the stages that know it)."""

    sequence: list[clingo.Symbol]
    used: list[frozenset[str]]
    makespan: int
    atoms: list[clingo.Symbol]


_STEPPED = {"occ", "used", "holds"}
_CARRIED = {"at", "state", "at_type", "accessible", "loose", "prepared"}
"""The fluents about an object that a stage which does not know the object keeps as they were."""
_STATIC = {"action", "motion", "acting", "support", "uses", "pre", "add", "del", "main_of", "role", "duration"}


def _read_stage(atoms: list[clingo.Symbol], offset: int, last: int, first_stage: bool,
                indices: set[clingo.Symbol]) -> tuple[list[clingo.Symbol], list[clingo.Symbol], list[str]]:
    """A stage's atoms as part of the whole plan (steps 1..last become offset+1..offset+last), the
    fluents that hold at its end (step ``last``), and the roles it chose for the instructions
    ``indices`` (as facts for the later stages) -- each atom read once (:mod:`reasoner.symbols`:
    the later stages' models hold the same atoms again)."""
    shifted: list[clingo.Symbol] = []
    final: list[clingo.Symbol] = []
    roles: list[str] = []
    for s in atoms:
        name, arguments = parts(s)
        if name in _STATIC:
            shifted.append(s)
            if name == "role" and arguments[0] in indices:
                roles.append(f"{text(s)}.")
        elif name in _STEPPED:
            x, t = arguments
            t = read(t).number
            if t <= last and (t > 0 or first_stage):
                shifted.append(function(name, (x, number(t + offset))))
            if t == last and name == "holds":
                final.append(x)
    return shifted, final, roles


def _stage_end(atoms: list[clingo.Symbol], ready: dict[str, int]) -> int:
    """When the stage's last unit ends (what its bound constrains), given what is busy before."""
    _, times = schedule(atoms, ready)
    return max((end for _, end in times.values()), default=0)


def _stage_floor(ctl: clingo.Control, group: Sequence[InstructionFacts], ready: dict[str, int]) -> int:
    """No stage ends before each of its text units could run once its objects are free."""
    indices = {clingo.Number(ins.index) for ins in group}
    objects: dict[clingo.Symbol, set[str]] = {}
    for a in ctl.symbolic_atoms.by_signature("role", 3):
        if a.is_fact:
            index, _, obj = read(a.symbol).arguments
            if index in indices:
                objects.setdefault(index, set()).add(text(obj))
    durations: dict[clingo.Symbol, int] = {}
    for a in ctl.symbolic_atoms.by_signature("duration", 2):
        index, seconds = read(a.symbol).arguments
        if index in indices and (value := read(seconds).number) is not None:
            durations[index] = value
    return max((max((ready.get(o, 0) for o in objects.get(i, ())), default=0) + durations.get(i, 0)
                for i in indices), default=0)


@dataclass(frozen=True)
class Relevance:
    """Which objects each stage has to know about, read off the full problem's grounding.

    objects: every object of the scene.
    of_instruction: the objects that can fill a role of an instruction (text or implied): its
        candidates, what the text gives it, what a pronoun refers to -- except for containers.
    containers: per instruction, each role with several candidates that must hold the objects
        of other roles before the unit (pour's source, mix's bowl: ``pre(I,on(object,target))``):
        its candidates and, per role it must hold, that role's candidates.
    initial: the fluents about each object before the first step (at, state and the derived ones).
    homes: where the scene put each object (``origin/2``), where a release puts it back.
    """

    objects: frozenset[clingo.Symbol]
    of_instruction: dict[clingo.Symbol, frozenset[clingo.Symbol]]
    initial: dict[clingo.Symbol, frozenset[clingo.Symbol]]
    containers: dict[clingo.Symbol, tuple[tuple[frozenset[clingo.Symbol], tuple[frozenset[clingo.Symbol], ...]],
                                          ...]] = field(default_factory=dict)
    homes: dict[clingo.Symbol, clingo.Symbol] = field(default_factory=dict)

    @staticmethod
    def of(ground: GroundAtoms) -> Relevance:
        objects = frozenset(ground.first("object", 1))
        candidates: dict[tuple[clingo.Symbol, clingo.Symbol], set[clingo.Symbol]] = {}
        for (index, role, obj), _ in ground("role", 3):
            candidates.setdefault((index, role), set()).add(obj)
        held_in: dict[tuple[clingo.Symbol, clingo.Symbol], set[clingo.Symbol]] = {}
        for (index, fluent), _ in ground("pre", 2):
            name, arguments = parts(fluent)
            if name == "on" and len(arguments) == 2:
                held_in.setdefault((index, arguments[1]), set()).add(arguments[0])
        # the objects an instruction's roles are bound to whatever the plan: no container can be one
        bound: dict[clingo.Symbol, set[clingo.Symbol]] = {}
        for (index, _), found in candidates.items():
            if len(found) == 1:
                bound.setdefault(index, set()).update(found)
        of_instruction: dict[clingo.Symbol, set[clingo.Symbol]] = {}
        containers: dict[clingo.Symbol, list] = {}
        for (index, role), found in candidates.items():
            contents = held_in.get((index, role))
            if contents and len(found) > 1:
                containers.setdefault(index, []).append(
                    (frozenset(found - bound.get(index, set())),
                     tuple(frozenset(candidates.get((index, r), ())) for r in sorted(contents, key=text))))
            else:
                of_instruction.setdefault(index, set()).update(found)
        initial: dict[clingo.Symbol, set[clingo.Symbol]] = {}
        for fluent, t in ground.facts("holds", 2):
            name, arguments = parts(fluent)
            if read(t).number == 0 and name in _CARRIED and arguments and arguments[0] in objects:
                initial.setdefault(arguments[0], set()).add(fluent)
        homes = {obj: home for (obj, home), _ in ground("origin", 2)}
        return Relevance(objects, {k: frozenset(v) for k, v in of_instruction.items()},
                         {k: frozenset(v) for k, v in initial.items()},
                         {k: tuple(v) for k, v in containers.items()}, homes)

    def touches(self, i: clingo.Symbol) -> set[clingo.Symbol]:
        """Every object instruction i can use."""
        found = set(self.of_instruction.get(i, frozenset()))
        for candidates, contents in self.containers.get(i, ()):
            found |= candidates
            found.update(*contents)
        return found

    def seed(self, ids: Sequence[clingo.Symbol], where: dict[clingo.Symbol, clingo.Symbol]) -> set[clingo.Symbol]:
        """The objects the instructions ``ids`` can use, given where each object is (``where``): their
        roles' candidates -- and of a container with several candidates, only those that already
        hold what it must hold, when there are such (pouring from where the oil is, mixing in the
        bowl that holds everything: filling another container first never helps), else all.  An
        earlier instruction of the stage that moves what a container must hold moves it into one
        of its own objects, which the stage knows too."""
        found: set[clingo.Symbol] = set().union(*(self.of_instruction.get(i, frozenset()) for i in ids))
        for i in ids:
            for candidates, contents in self.containers.get(i, ()):
                ready = {x for x in candidates if all(any(where.get(o) == x for o in role) for role in contents)}
                found |= ready or candidates
                found.update(*contents)
        return found


def _implied_within(facts: Sequence[str], keep: set[clingo.Symbol], where: dict[clingo.Symbol, clingo.Symbol],
                    ) -> tuple[list[str], list[clingo.Symbol]]:
    """The implied units (their facts and names) that a stage can use: those whose given objects
    it knows, except a unit that would put an object where it already is (``implied(pour,O,X)``
    with O in X; ``where`` is empty when an earlier instruction of the stage may move O)."""
    given: dict[clingo.Symbol, set[clingo.Symbol]] = {}
    parsed = [(f, read(parse(f))) for f in facts]
    for _, term in parsed:
        if term.name == "given":
            given.setdefault(term.arguments[0], set()).add(term.arguments[2])
    kept = set()
    for ins, objects in given.items():
        arguments = read(ins).arguments
        if objects <= keep and not (len(arguments) == 3 and where.get(arguments[1]) == arguments[2]):
            kept.add(ins)
    return [f for f, term in parsed if term.arguments[0] in kept], sorted(kept, key=text)


_NOT_OBJECTS = {"isa": (1,), "role": (1,), "given": (1,), "mention": (1, 2), "mention_object": (1,), "needs": (1, 2),
                "object_role": (0,)}
"""Argument positions that hold a class or a role name, never an object (a class may be named
like an object: FOON's ``container`` beside a bowl that is a container)."""


def _mentions(symbol: clingo.Symbol) -> set[clingo.Symbol]:
    """The constants and strings a fact is made of where an object can stand (the object names
    among them)."""
    found = read(symbol)
    kind, name, arguments = found.type, found.name, found.arguments
    if kind == clingo.SymbolType.Function:
        if not arguments:
            return {symbol}
        skip = _NOT_OBJECTS.get(name, ())
        return set().union(*(_mentions(a) for k, a in enumerate(arguments) if k not in skip))
    return {symbol} if kind == clingo.SymbolType.String else set()


class _Facts:
    """Facts as text, each with the objects it names, so that a stage takes only those about its
    own objects.  ``named`` remembers what each fact names across stages (the roles and ready
    times of the earlier stages come back at every later one)."""

    def __init__(self, facts: Sequence[str], objects: frozenset[clingo.Symbol],
                 named: dict[str, frozenset[clingo.Symbol]] | None = None) -> None:
        named = {} if named is None else named
        self.items = []
        for f in facts:
            found = named.get(f)
            if found is None:
                found = named[f] = frozenset(_mentions(parse(f)) & objects)
            self.items.append((f, found))

    def about(self, keep: set[clingo.Symbol]) -> list[str]:
        return [f for f, named in self.items if named <= keep]


def _closure(seed: set[clingo.Symbol], fluents: dict[clingo.Symbol, set[clingo.Symbol]],
             hands: set[clingo.Symbol], homes: dict[clingo.Symbol, clingo.Symbol]) -> set[clingo.Symbol]:
    """The stage's objects: those its instructions can use, what lies on or in them and what they
    lie on or in (moving one moves or frees the other), whatever a hand holds, and the object each
    of them came from (``homes``: a released tool goes back where the scene had it, the box
    the foil came out of)."""
    on: dict[clingo.Symbol, clingo.Symbol] = {}
    for obj, found in fluents.items():
        for f in found:
            name, arguments = parts(f)
            if name == "at" and len(arguments) == 2:
                on[obj] = arguments[1]
    keep = set(seed) | {o for o, x in on.items() if x in hands}
    changed = True
    while changed:
        changed = False
        for obj in list(keep):
            home = homes.get(obj)
            if home is not None and home in fluents and home not in keep:
                keep.add(home)
                changed = True
        for obj, x in on.items():
            if obj in keep and x in fluents and x not in keep:
                keep.add(x)
                changed = True
            elif x in keep and obj not in keep:
                keep.add(obj)
                changed = True
    return keep


def _plans(library: UnitLibrary, facts: list[str], hands_free_at_end: bool, steps: int) -> bool:
    """Whether the instructions among ``facts`` have a plan of at most ``steps`` units (a diagnosis
    when a stage has none: the same stage from another configuration)."""
    search = Search(library, list(dict.fromkeys(facts)), time_limit=max(2.0, steps / 4),
                    hands_free_at_end=hands_free_at_end)
    search.ground_base()
    search.settle("filled")
    while search.horizon < steps and search.remaining() > 0:
        search.add_step()
        status, _, _ = search.solve(search.assumptions("done"))
        if status in ("sat", "optimal"):
            return True
    return False


def _changes(relevance: Relevance, fluents: dict[clingo.Symbol, set[clingo.Symbol]], keep: set[clingo.Symbol]) -> str:
    """What the earlier instructions changed about the stage's objects, in words."""
    from reasoner.extract import describe_fluent

    now: list[str] = []
    for obj in sorted(keep, key=str):
        before = {f for f in relevance.initial.get(obj, ()) if f.name in ("at", "state")}
        after = {f for f in fluents.get(obj, ()) if f.name in ("at", "state")}
        now += [describe_fluent(f) for f in sorted(after - before, key=str)]
        now += [f"no longer {describe_fluent(f)}" for f in sorted(before - after, key=str)]
    return "; ".join(now) or "nothing about its objects"


def _improvement_share(left: float, fixed: Sequence[float], later: int) -> float:
    """Seconds a stage may spend improving its first plan, with ``left`` seconds of the time limit
    left and ``later`` stages to go: an even share of what their own first plans will not need,
    each estimated as the mean of what the stages so far took beside improving (``fixed``, this
    stage's first plan last)."""
    spare = left - later * sum(fixed) / len(fixed)
    return max(0.0, spare / (later + 1))


def _time_to_improve(until: float, search: Search) -> float:
    """Seconds a stage has left to improve its plan: until its share of the time limit ends."""
    return min(until - time.monotonic(), search.remaining())


def plan_by_stages(library: UnitLibrary, static: list[str], stages: Sequence[Sequence[InstructionFacts]],
                   implied: dict[clingo.Symbol, list[str]], relevance: Relevance, *,
                   time_limit: float, hands_free_at_end: bool,
                   explain: Callable[[list[clingo.Symbol], str, clingo.Control], str]) -> Stages:
    """Plan the instructions stage by stage (``stages``: the instructions of each, in order), each
    stage completed and scheduled given the earlier ones; a stage that finds no first plan in time
    is planned again as one stage an instruction.  A stage is grounded over its own objects only
    (:func:`_closure`); the others keep their place and state, and are written into the plan's atoms
    as such.  Each stage
    tightens and optimises its first plan within its share of ``time_limit``, so that a long recipe
    past its limit still ends soon after it, with every stage's first plan.

    Raises PlanningError (with the program's explanation) when a stage has no plan.
    """
    started = time.monotonic()
    hands = {read(parse(f)).arguments[0] for f in static if f.startswith("hand(")}
    named: dict[str, frozenset[clingo.Symbol]] = {}
    static_facts = _Facts(static, relevance.objects, named)
    fluents: dict[clingo.Symbol, set[clingo.Symbol]] = {o: set(f) for o, f in relevance.initial.items()}
    done: list[str] = []
    roles: list[str] = []
    ready: dict[str, int] = {}
    sequence: list[clingo.Symbol] = []
    used: list[frozenset[str]] = []
    whole: set[clingo.Symbol] = set()
    groups = [list(stage) for stage in stages]
    fixed: list[float] = []  # seconds each stage took beside improving its first plan
    position = -1
    while position + 1 < len(groups):
        position += 1
        group = groups[position]
        last = position == len(groups) - 1
        stage_started = time.monotonic()
        # a stage finds its first plan whatever the time (it must not fail for want of a second),
        # and improves on it only within its share of the time the later stages' own first plans
        # leave (:func:`_improvement_share`)
        budget = max(1.0, (time_limit - (stage_started - started)) / (len(groups) - position))
        # the objects of the text's instructions first; then the implied units over those objects
        # (one that puts an object where it lies is left out, unless an earlier instruction of the
        # stage may move that object: its instructions stay open)
        ids = [clingo.Number(ins.index) for ins in group]
        touched: set[clingo.Symbol] = set()
        open_ids: set[clingo.Symbol] = set()
        for i in ids:
            objects = relevance.touches(i)
            if objects & touched:
                open_ids.add(i)
            touched |= objects
        where = {o: read(f).arguments[1] for o, found in fluents.items() for f in found if read(f).name == "at"}
        keep = _closure(relevance.seed(ids, where), fluents, hands, relevance.homes)
        implied_facts, implied_ids = [], []
        for i in ids:
            facts_i, ids_i = _implied_within(implied.get(i, []), keep, {} if i in open_ids else where)
            implied_facts += facts_i
            implied_ids += ids_i
        ids += implied_ids
        keep = _closure(relevance.seed(ids, where), fluents, hands, relevance.homes)
        # prepared(O) too: the dominance rule of planning.lp holds across stages as in the full program
        state = [f"init({text(f)})." for o in sorted(keep, key=text) for f in sorted(fluents.get(o, ()), key=text)
                 if read(f).name in ("at", "state", "prepared")]
        dynamic = _Facts(roles + [f"ready({r},{v})." for r, v in sorted(ready.items())], relevance.objects, named)
        facts = (static_facts.about(keep) + state + done + dynamic.about(keep) + instruction_facts(group)
                 + implied_facts)
        search = Search(library, list(dict.fromkeys(facts)), time_limit=budget,
                        hands_free_at_end=last and hands_free_at_end)
        search.ground_base()
        # the full problem's roles could all be filled (solve.py checked), and a stage keeps a
        # candidate of every role (Relevance.seed): the check is made again only when it has no plan
        search.settle("filled")
        least = search.least_sub_units()
        atoms = None
        extended = False
        while search.horizon < _STAGE_STEPS * len(group):
            if search.remaining() <= 0:
                if extended:
                    break
                # a stage must not fail for want of a second: give it once more time than planned
                search.time_limit += max(5.0, budget)
                extended = True
            # a unit for each of the text's instructions and for each of its landmarks at least: the
            # shorter horizons are not tried
            search.add_step(max(1, len(group) + least - search.horizon))
            status, atoms, core = search.solve(search.assumptions("done"))
            if status in ("sat", "optimal"):
                break
            atoms = None
        if atoms is None:
            if status == "unsat" and search.horizon >= _STAGE_STEPS * len(group):
                unfilled, _, core_filled = search.solve(search.assumptions("filled"), minimise_core=True)
                if unfilled == "unsat":
                    raise PlanningError(explain(core_filled, "filled", search.ctl))
                search.settle("filled")
                core = search.minimal_core(core)
                if not any(c.name == "check" for c in core):  # no instruction to blame: the stage's own
                    core = [clingo.Function("check", [clingo.Function("done", [i])]) for i in ids[:len(group)]]
                why = explain(core, "done", search.ctl)
                steps = _STAGE_STEPS * len(group)
                if last and hands_free_at_end and _plans(library, facts, False, steps):
                    why += "; it could be done if the robot did not have to end with both hands empty"
                elif position > 0:
                    initially = [f"init({f})." for o in sorted(keep, key=str)
                                 for f in sorted(relevance.initial.get(o, ()), key=str) if f.name in ("at", "state")]
                    others = [f for f in facts if not f.startswith("init(")]
                    if _plans(library, others + initially, last and hands_free_at_end, steps):
                        failing = {c.arguments[0].arguments[0] for c in core if c.name == "check"}
                        own = set().union(*(relevance.of_instruction.get(i, frozenset()) for i in failing))
                        why += ("; it could be done in the scene as it was at first, not after the earlier "
                                "instructions, which left " + _changes(relevance, fluents, own & keep))
                raise PlanningError(why)
            if len(group) > 1:  # out of time: the same instructions one stage each are smaller problems
                groups[position:position + 1] = [[ins] for ins in group]
                position -= 1
                continue
            raise PlanningError(f"no plan found for instruction {group[0].index + 1} within "
                                f"{search.time_limit:.1f} s; raise --time-limit", (group[0].index,))
        search.settle("done")
        first_plan = time.monotonic()
        improve_until = first_plan + _improvement_share(
            time_limit - (first_plan - started), fixed + [first_plan - stage_started], len(groups) - position - 1)
        # tighten this stage's end (bisection on the bound), then prefer fewer units and the nearer hand
        # the first plan is often the best: one refutation just below it settles the stage
        low, span = _stage_floor(search.ctl, group, ready), _stage_end(atoms, ready)
        probe = True
        while low < span and _time_to_improve(improve_until, search) > 0:
            middle = span - 1 if probe else (low + span) // 2
            probe = False
            search.set_bound(middle)
            status, better, _ = search.solve(budget=_time_to_improve(improve_until, search))
            if status == "sat" and better is not None:
                atoms, span = better, _stage_end(better, ready)
            elif status == "unsat":
                low = middle + 1
            else:
                break
        if _time_to_improve(improve_until, search) > 0:
            search.set_bound(span)
            _, better, _ = search.solve(optimise=True, budget=_time_to_improve(improve_until, search))
            if better is not None and _stage_end(better, ready) <= span:
                atoms = better
        improving = time.monotonic() - first_plan
        steps, times = schedule(atoms, ready)
        step_used = used_by_step(atoms)
        offset = len(sequence)
        for t, action in zip(sorted(times), steps, strict=True):
            sequence.append(action)
            used.append(step_used.get(t, frozenset()))
            for r in step_used.get(t, ()):
                ready[r] = max(ready.get(r, 0), times[t][1])
        horizon = max(times, default=0)
        full = search.full_atoms(atoms)
        search.release()  # freed on the other core while the next stage grounds
        indices = {clingo.Number(ins.index) for ins in group}
        shifted, final, chosen = _read_stage(full, offset, horizon, position == 0, indices)
        whole.update(shifted)
        roles += chosen
        # the objects the stage did not know about stay where and as they were: the plan records
        # an object's fluents at the steps of the stages that know it (and every object's at the
        # start), and between them it is as it was (extract._World)
        if position == 0:
            whole.update(clingo.Function("holds", [f, clingo.Number(0)])
                         for obj, found in fluents.items() if obj not in keep for f in found)
        if horizon:
            for obj in keep:
                fluents[obj] = set()
            done = []
            for fluent in final:
                name, arguments = parts(fluent)
                if name == "done":
                    done.append(f"init({text(fluent)}).")
                elif name in _CARRIED and arguments[0] in keep:
                    fluents[arguments[0]].add(fluent)
        fixed.append(time.monotonic() - stage_started - improving)
    return Stages(sequence, used, max(ready.values(), default=0), list(whole))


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
