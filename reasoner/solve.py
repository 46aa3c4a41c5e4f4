"""Complete a recipe's task graph and schedule it for the robot's hands: the search strategy.

Seed 000, 3.2.2 (graph connection, Fig. 9) and 3.3 (bimanual task planning), over one multi-shot
clingo ``Control`` with the clingo-dl theory (:class:`reasoner.search.Search`):

1. ``base``: roles and units grounded with the scene's objects; a first solve under assumptions
   checks that every role can be filled (the unsatisfiable core says which instruction lacks
   which object).  Lower bounds are read off the grounding (:mod:`reasoner.bounds`).
2. a first plan: the horizon grows step by step until a plan exists (the least number of
   units, when every shorter horizon was refuted); long recipes are built stage by stage
   instead (:mod:`reasoner.staged`, Fig. 9's loop over the main motions) and improved by a
   search over the stages' own units (either hand, any order; the rest of the program is left
   out, so a long plan grounds in a fraction of the time): units moved one at a time, earlier or
   to the other hand (:mod:`reasoner.reorder`), then window by window.
3. makespan: a bound ``makespan <= b`` is tightened until unsatisfiable; more steps are added
   while extra units could still pay off, so the optimum is proven over every plan -- or at
   once, when the makespan meets the lower bound.
4. at that makespan, the number of units and then the hand-choice costs (distance from each arm
   to what it works on, Fig. 13) are minimised.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import clingo

from kb.model import PlanningError
from reasoner.bounds import Landmarks, object_loads, temporal_lower_bound, unit_lower_bound, work_lower_bound
from reasoner.hand_bounds import hand_lower_bound
from reasoner.library import UnitLibrary
from reasoner.reorder import improve_by_moves, plan_in_order
from reasoner.search import GroundAtoms, Search, all_implied, implied_instructions, makespan_of, schedule, used_by_step

__all__ = ["SolveOptions", "Solution", "solve_plan", "timed"]


@dataclass(frozen=True)
class SolveOptions:
    """How hard to try.

    time_limit: seconds for the whole search; the best plan found by then is returned and
        marked not optimal, with the proven lower bound.
    max_steps: the largest number of units tried before giving up (default: from the problem).
    hands_free_at_end: the robot must end with both hands empty.
    """

    time_limit: float = 20.0
    max_steps: int | None = None
    hands_free_at_end: bool = True


@dataclass
class Solution:
    """A solved plan, still as symbols: the steps and every atom of the best model."""

    steps: list[clingo.Symbol]
    atoms: list[clingo.Symbol]
    horizon: int
    makespan: int
    optimal: bool
    lower_bound: int
    stats: dict[str, float | int | str] = field(default_factory=dict)


_IMPROVE_UP_TO = 80
"""The longest stage-by-stage plan (in units) that a search is asked to improve."""
_IMPROVE_AFTER = 1.0
"""The least time (s) left after the stages for a search to be asked to improve on them (grounding
a plan of 40 units over its own units takes about half a second)."""


def _first_plan(search: Search, max_steps: int, budget: float, fewest_possible: int,
                ) -> tuple[str, list[clingo.Symbol] | None, list, bool]:
    """The least horizon with a plan.  Horizons below the landmark count cannot have one; a horizon
    whose refutation takes too long is skipped (plans may end early, so a longer horizon still
    holds every shorter plan), and then the least number of units is unproven."""
    status, best, core = "unsat", None, []
    step_budget = max(0.5, budget / 20)
    deadline = time.monotonic() + budget
    units_proven = True
    # the horizons below the least possible in one ground call: steps ground faster together
    search.add_step(min(fewest_possible, max_steps) - 1 - search.horizon)
    while search.horizon < max_steps and search.remaining() > 0 and time.monotonic() < deadline:
        search.add_step()
        status, best, core = search.solve(search.assumptions("done"),
                                          budget=min(step_budget, deadline - time.monotonic(), search.remaining()))
        if status in ("sat", "optimal"):
            return status, best, core, units_proven
        best = None
        if status == "timeout":
            units_proven = False
            for _ in range(min(max(1, search.horizon // 4), max_steps - search.horizon - 1)):
                search.add_step()
    if status == "unsat" and search.horizon < max_steps:
        status = "timeout"
    return status, best, core, units_proven


_SECONDS_FOR_WIDER_STAGES = 0.15
"""Seconds of time limit per instruction from which stages take three instructions, not two
(measured: 20 generated main motions at a 4 s limit, 148-155 s makespans against 155-162 s)."""


def _from_stages(library: UnitLibrary, facts: list[str], implied: dict[clingo.Symbol, list[str]], instructions,
                 options: SolveOptions, explain, budget: float, full: GroundAtoms):
    """A plan built stage by stage (reasoner.staged), each stage over the objects the full
    problem's grounding (``full``) says it can use."""
    from reasoner.staged import Relevance, plan_by_stages

    # what an instruction asks (its facts, its implied units' given/3) comes in with its stage
    static = [f for f in facts if not f.startswith(("init(", "text(", "instruction(", "mention(", "mention_isa(",
                                                      "mention_object(", "same_object(", "param(", "given("))]
    # larger stages are less greedy and cost more each: three instructions a stage when the
    # time limit leaves enough per instruction, else two
    window = 3 if options.time_limit >= _SECONDS_FOR_WIDER_STAGES * len(instructions) else 2
    return plan_by_stages(library, static, stages_of(instructions, full, window), implied, Relevance.of(full),
                          time_limit=budget, hands_free_at_end=options.hands_free_at_end, explain=explain)


def stages_of(instructions, full: GroundAtoms, window: int) -> list[list]:
    """The stages the instructions are planned in, ``window`` at most a stage (reasoner.staged).

    Their order is the text's, except that of the instructions that may come next, one whose
    instruments (the knife, the peeler, the board: planning.lp's instrument/2) are most like the
    last one's comes first -- a tool change less, as a cook peels everything before chopping; and a
    stage ends where the instruments change, so that no stage of two peels and a chop chops in
    between.  The text order binds only through objects (DESIGN.md): every order the planning
    program may require (the ``after/2`` atoms of the full problem, ``full``, also those that only
    some choice of roles makes true) is kept: a stage orders only its own instructions, and one
    taken too early could leave what a later one needs elsewhere."""
    by_index = {clingo.Number(ins.index): ins for ins in instructions}
    before: dict[clingo.Symbol, set[clingo.Symbol]] = {i: set() for i in by_index}
    for (first, later), _ in full("after", 2):
        if later in before and first in by_index:
            before[later].add(first)
    instrumental = {(i, r) for (i, r), fact in full("instrument", 2) if fact}
    means: dict[clingo.Symbol, set[clingo.Symbol]] = {i: set() for i in by_index}
    for (i, r, o), fact in full("role", 3):
        if fact and (i, r) in instrumental and i in means:
            means[i].add(o)
    order: list[clingo.Symbol] = []
    placed: set[clingo.Symbol] = set()
    left = [clingo.Number(ins.index) for ins in instructions]
    last: set[clingo.Symbol] = set()  # the instruments of the last instruction that had any
    while left:
        ready = [i for i in left if before[i] <= placed]
        pick = max(ready, key=lambda i: len(means[i] & last))  # the first of those sharing the most
        last = means[pick] or last
        order.append(pick)
        placed.add(pick)
        left.remove(pick)
    stages: list[list] = []
    for k, i in enumerate(order):
        previous = means[order[k - 1]] if k else set()
        if not stages or len(stages[-1]) >= window or (means[i] and previous and means[i] != previous):
            stages.append([])
        stages[-1].append(by_index[i])
    return stages


def _hands(facts: list[str]) -> frozenset[clingo.Symbol]:
    """The robot's hands (hand/1 of the facts)."""
    return frozenset(clingo.parse_term(f.rstrip(". ")).arguments[0] for f in facts if f.startswith("hand("))


def _shape(action: clingo.Symbol, hands: frozenset[clingo.Symbol]) -> tuple:
    """A unit with its hands left open: ``pick_and_place(tomato,cutting_board,_)``.  The units
    of one shape do the same thing to the same objects, with either hand."""
    if action.name == "main":  # which hand, and which supports it, are the search's to choose
        return ("main", action.arguments[0])
    return (action.name, *(None if x in hands else x for x in action.arguments))


def _neighbourhood_of(stages, actions: list[clingo.Symbol], hands: frozenset[clingo.Symbol]) -> list[clingo.Symbol]:
    """The units the improvement leaves out (excluded/1 of planning.lp): all but those of the
    shapes of the stages' units (:func:`_shape`) and the hand-overs of what a hand holds in
    them.  The improvement re-orders the stages' units and moves them between the hands; a
    unit the stages did not need is rarely what a shorter plan needs, and leaving the others
    out grounds the long plan in a fraction of the time the whole program takes."""
    kept = {_shape(a, hands) for a in stages.sequence}
    held = {a.arguments[0] for a in stages.sequence if a.name == "grasp"}
    return [a for a in actions
            if _shape(a, hands) not in kept and not (a.name == "hand_over" and a.arguments[0] in held)]


def _improve_stages(library: UnitLibrary, facts: list[str], stages, actions: list[clingo.Symbol],
                    options: SolveOptions, time_limit: float) -> Search | None:
    """Load a stage-by-stage plan into a search over its own units (:func:`_neighbourhood_of`),
    which it guides (hint/2 with the domain heuristic), so that the search can improve on it;
    None when it does not fit in the time.  The search is ``restricted``: that it finds no
    shorter plan proves nothing of the whole problem."""
    from reasoner.staged import canonical_order

    hands = _hands(facts)
    left_out = [f"excluded({a})." for a in _neighbourhood_of(stages, actions, hands)]
    # the search's keys order its units as the whole program's do (both sort them by name)
    sequence = canonical_order(stages, {str(a): k for k, a in enumerate(actions)})
    hints = [f"hint({a},{t})." for t, a in enumerate(sequence, start=1)]
    search = Search(library, facts + left_out + hints, time_limit=time_limit,
                    hands_free_at_end=options.hands_free_at_end, heuristic=True)
    search.restricted = bool(left_out)
    search.ground_base()
    search.settle("filled")
    search.add_step(len(sequence))  # one ground call: steps ground much faster together than one by one
    if search.remaining() <= 0:
        return None
    search.settle("done")
    fixed = [(clingo.Function("occ", [a, clingo.Number(t)]), True) for t, a in enumerate(sequence, start=1)]
    _, atoms, _ = search.solve(fixed, budget=max(search.remaining(), 1.0))
    if atoms is None:
        # a timeout, or a plan the full program's pruning rules refuse: the stages' plan stands
        return None
    search.incumbent = atoms
    return search


_WINDOW = 8
"""Steps a neighbourhood of the large-neighbourhood search re-plans at once."""


def _in_time_order(search: Search, plan: list[clingo.Symbol]) -> list[clingo.Symbol]:
    """The same plan with its steps in the order its units start: a plan built stage by stage
    lists a stage's units together, however far apart in time the schedule put them, and a window
    of consecutive steps is then no neighbourhood in time."""
    steps, times = schedule(plan)
    at = used_by_step(plan)
    used = {unit: at.get(t, frozenset()) for t, unit in zip(sorted(times), steps, strict=True)}
    order = [unit for _, unit in sorted(zip(sorted(times), steps, strict=True), key=lambda p: (times[p[0]][0], p[0]))]
    atoms = plan_in_order(search, order, used, min(search.remaining(), 0.5))
    return atoms if atoms is not None and makespan_of(atoms) <= makespan_of(plan) else plan


def _neighbourhoods(search: Search, best: list[clingo.Symbol], lower_bound: int) -> list[clingo.Symbol]:
    """Large-neighbourhood search over a plan built stage by stage: every unit outside a window
    of consecutive steps stays as it is, the window is re-planned (other units, order, hands)
    for a shorter makespan; windows slide over the plan until a whole pass finds nothing better
    or the time is up.  Each solve is small, so the plan improves in steps where a search over
    the whole plan at once rarely finishes (the stages' greedy choices, seed 000 Fig. 9, are
    revised a few at a time)."""
    horizon = search.horizon
    window = min(_WINDOW, horizon)
    while search.remaining() > 0:
        improved = False
        best = _in_time_order(search, best)
        for first in range(1, horizon - window + 2, max(1, window // 2)):
            span = makespan_of(best)
            if span <= lower_bound or search.remaining() <= 0:
                return best
            occ = {s.arguments[1].number: s.arguments[0] for s in best if s.name == "occ"}
            fixed = [(clingo.Function("occ", [a, clingo.Number(t)]), True) for t, a in occ.items()
                     if not first <= t < first + window]
            search.set_bound(span - 1)
            _, atoms, _ = search.solve(fixed, budget=min(search.remaining(), 0.5))
            if atoms is not None and makespan_of(atoms) < span:
                best, improved = atoms, True
        if not improved:
            if window >= horizon:
                break
            window = min(horizon, window * 3 // 2)  # a local optimum of these windows: wider ones
    return best


def timed(ctl: clingo.Control, index: clingo.Symbol) -> bool:
    """Whether instruction ``index``'s unit does it (gives it a duration: planning.lp's timed/1)."""
    return clingo.Function("timed", [index]) in ctl.symbolic_atoms


def solve_plan(library: UnitLibrary, facts: list[str], *, instructions, hands: int,
               options: SolveOptions, explain) -> Solution:
    """Find the plan with the least makespan, then the fewest units, then the least hand cost.

    Small problems are searched directly; when no plan turns up within a quarter of the time
    limit, a plan is built stage by stage and the full search continues from it.
    ``explain(core_symbols, kind, control)`` turns an unsatisfiable core into a PlanningError
    message in domain words.  The searches' ground programs are freed on the reaper's thread
    (:meth:`reasoner.search.Search.release`) once the plan is read out of them.
    """
    searches: list[Search] = []
    try:
        return _solve_plan(library, facts, instructions=instructions, hands=hands, options=options,
                           explain=explain, searches=searches)
    finally:
        for search in searches:
            search.release()


def _solve_plan(library: UnitLibrary, facts: list[str], *, instructions, hands: int,
                options: SolveOptions, explain, searches: list[Search]) -> Solution:
    text_instructions = len(instructions)
    started = time.monotonic()
    implied = implied_instructions(library, facts)
    facts = facts + all_implied(implied)
    search = Search(library, facts, time_limit=options.time_limit - min(1.0, options.time_limit / 10),
                    hands_free_at_end=options.hands_free_at_end)
    searches.append(search)
    search.ground_base()
    # an instruction its unit gives no duration is one no unit does ("serve" with no dish named): the
    # grounding says so before any search, for all of them at once
    untimed = [clingo.Function("check", [clingo.Function("done", [clingo.Number(i.index)])]) for i in instructions
               if not timed(search.ctl, clingo.Number(i.index))]
    if untimed:
        raise PlanningError(explain(untimed, "done", search.ctl))
    status, _, core = search.solve(search.assumptions("filled"), minimise_core=True)
    if status == "unsat":
        raise PlanningError(explain(core, "filled", search.ctl))
    search.settle("filled")
    # the text's units run in every plan: their work is the least any plan shares between the hands
    ground = GroundAtoms(search.ctl)  # the bounds, the landmarks and the stages read the same atoms
    seconds: dict[clingo.Symbol, int] = {}
    for (index, duration), _ in ground("duration", 2):
        if duration.type == clingo.SymbolType.Number:
            seconds[index] = min(seconds.get(index, duration.number), duration.number)
    main_work = sum(seconds.get(clingo.Number(i.index), 0) for i in instructions)
    marks = Landmarks(ground)
    loads = object_loads(marks, options.hands_free_at_end)
    # no plan ends sooner than any of these (reasoner.bounds, reasoner.hand_bounds); the plan's
    # statistics keep each, so that a gap can be traced to the bound that leaves it
    bounds = {"temporal": temporal_lower_bound(ground),
              "object": max((load.work + load.tail for load in loads.values()), default=0),
              "work": work_lower_bound(marks, hands),
              "hand": hand_lower_bound(ground, marks, loads, options.hands_free_at_end)}
    relaxed_bound = max(bounds.values())
    min_duration = min(seconds.values(), default=1)
    n_objects = len(ground("object", 1))
    max_steps = options.max_steps or (4 * text_instructions + n_objects + 4)

    # 1. a first plan: directly, or stage by stage
    # (long recipes go straight to stages: a direct search for them rarely finds a first plan in time)
    direct = options.time_limit if text_instructions <= 3 else options.time_limit / 4
    if text_instructions > 8:
        status, best, core, units_proven = "timeout", None, [], False
    else:
        fewest_possible = max(unit_lower_bound(marks), text_instructions + search.least_sub_units())
        status, best, core, units_proven = _first_plan(search, max_steps, direct, fewest_possible)
    strategy = "direct"
    if best is None and status == "unsat":
        core = search.minimal_core(core)
        raise PlanningError(explain(core, "done", search.ctl) + f" (searched plans of up to {max_steps} units)")
    if best is None:
        # the stages run in half the time left when the full search can use the other half to
        # improve on them (see below), else in all of it but what reading the plan back takes;
        # a stage takes the time its first plan needs even past the limit, rather than fail
        left = options.time_limit - (time.monotonic() - started)
        reserve = min(1.0, options.time_limit / 10)
        budget = left * 0.5 if left * 0.5 - reserve > _IMPROVE_AFTER else left - reserve
        stages = _from_stages(library, facts, implied, instructions, options, explain, budget=max(budget, 0.0),
                              full=ground)
        units_proven, strategy = False, "stages"
        known = set(search.actions)
        # reading the plan back out of the full program takes time too: keep some for it
        left = options.time_limit - (time.monotonic() - started) - reserve
        improved = None
        # a very long plan grounds, even over its own units, in more time than the search can win back
        if (left > _IMPROVE_AFTER and len(stages.sequence) <= _IMPROVE_UP_TO
                and all(a in known for a in stages.sequence)):
            improved = _improve_stages(library, facts, stages, search.actions, options, left)
            if improved is not None:
                searches.append(improved)
        def staged_solution() -> Solution:
            span = stages.makespan
            return Solution(
                steps=stages.sequence, atoms=stages.atoms, horizon=len(stages.sequence), makespan=span,
                optimal=False, lower_bound=min(span, relaxed_bound),
                stats={"solves": search.solves, "min_units": None, "horizon": len(stages.sequence),
                       "strategy": "stages", "seconds": round(time.monotonic() - started, 3),
                       "actions": len(search.actions), "stages_makespan": span, "bounds": bounds})

        if improved is None:
            return staged_solution()
        pair = tuple(sorted(_hands(facts), key=str))
        best = improve_by_moves(improved, improved.incumbent, relaxed_bound, pair if len(pair) == 2 else None)
        search, best = improved, _neighbourhoods(improved, best, relaxed_bound)
        strategy = "stages+search"
    else:
        search.settle("done")
    min_units = search.horizon if units_proven else None
    best_span = makespan_of(best)
    best_horizon = search.horizon

    def work_bound(units: int) -> int:
        """No plan of ``units`` or more units ends before this: its work shared by the hands."""
        work = -(-(main_work + (units - text_instructions) * min_duration) // hands)
        return max(work, relaxed_bound)

    # 2. tighten the makespan; grow the horizon while extra units could still pay off
    proven, refuted_up_to = best_span <= relaxed_bound, None
    while not proven:
        search.set_bound(best_span - 1)
        status, atoms, _ = search.solve()
        if status == "timeout":
            break
        if status == "sat" and atoms is not None:
            best, best_span, best_horizon = atoms, makespan_of(atoms), search.horizon
            proven = best_span <= relaxed_bound
            continue
        if search.restricted:
            break  # none better of the stages' units: that says nothing of the others
        refuted_up_to = search.horizon  # no plan of <= horizon units beats best_span
        if work_bound(search.horizon + 1) >= best_span or search.horizon >= max_steps:
            proven = work_bound(search.horizon + 1) >= best_span
            break
        search.add_step()
    if proven:
        lower_bound = best_span
    elif refuted_up_to is not None:
        lower_bound = min(best_span, work_bound(refuted_up_to + 1))
    else:
        lower_bound = relaxed_bound

    # 3. fewest units and least hand cost at that makespan.  When the least number of units was
    #    proven in step 2 and the best plan has it, the plan is optimal whatever the hand costs;
    #    the costs are then only improved for as long as a quarter of the time limit allows;
    #    otherwise the optimisation is what can still prove the plan optimal, and it has all the time left.
    def units(atoms: list[clingo.Symbol]) -> int:
        return sum(1 for s in atoms if s.name == "occ")

    fewest = min_units is not None and units(best) == min_units
    if search.remaining() > 0:
        search.set_bound(best_span)
        budget = min(search.remaining(), options.time_limit / 4) if fewest or not proven else search.remaining()
        status, atoms, _ = search.solve(optimise=True, budget=budget)
        if atoms is not None and makespan_of(atoms) <= best_span and units(atoms) <= units(best):
            best = atoms
            best_horizon = search.horizon
        fewest = fewest or (status == "optimal" and not search.restricted)
    optimal = proven and fewest
    if strategy == "stages+search" and not optimal and makespan_of(best) > stages.makespan:
        return staged_solution()  # the full search did not get back to the stages' schedule in time
    steps, _ = schedule(best)
    return Solution(
        steps=steps,
        atoms=search.full_atoms(best),
        horizon=best_horizon,
        makespan=makespan_of(best),
        optimal=optimal,
        lower_bound=lower_bound,
        stats={"solves": search.solves, "min_units": min_units, "horizon": search.horizon, "strategy": strategy,
               "seconds": round(time.monotonic() - started, 3), "actions": len(search.actions), "bounds": bounds,
               **({"stages_makespan": stages.makespan} if strategy == "stages+search" else {})},
    )
