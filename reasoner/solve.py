"""The multi-shot solver: complete a recipe's task graph and schedule it for the robot's hands.

Seed 000, 3.2.2 (graph connection, Fig. 9) and 3.3 (bimanual task planning).  One clingo
``Control`` (with the clingo-dl theory) is grounded step by step:

1. ``base``: roles, actions (the units of the library grounded with the scene's objects);
   a first solve checks that every role can be filled, under assumptions, so that the
   unsatisfiable core says which instruction lacks which object.
2. ``step(t)``: one more unit; the horizon grows until a plan exists -- that horizon is the least
   number of units any plan needs.
3. makespan: a bound ``makespan <= b`` is added and tightened until unsatisfiable; more steps are
   then added while the work of the extra units could still fit under the best makespan (the
   lower bound ``work / hands``), so the optimum is proven over every plan, not one horizon.
4. at the optimal makespan the number of units and the hand-choice costs (distance from each
   arm to the objects, Fig. 13) are minimised.

Clingo symbols stay inside this module and :mod:`reasoner.extract`.
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from importlib import resources

import clingo
import clingo.ast
from clingodl import ClingoDLTheory

from kb.model import PlanningError
from reasoner.bounds import resource_lower_bound, temporal_lower_bound, unit_lower_bound
from reasoner.library import UnitLibrary

__all__ = ["SolveOptions", "Solution", "solve_plan"]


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


def _encoding(name: str) -> str:
    return (resources.files("reasoner") / "encoding" / name).read_text(encoding="utf-8")


class _Search:
    def __init__(self, library: UnitLibrary, facts: list[str], options: SolveOptions) -> None:
        self.options = options
        args = ["--opt-mode=ignore", f"-c hands_free_at_end={int(options.hands_free_at_end)}"]
        self.ctl = clingo.Control(args, logger=lambda code, msg: None)
        self.theory = ClingoDLTheory()
        self.theory.register(self.ctl)
        with clingo.ast.ProgramBuilder(self.ctl) as builder:
            for text in [_encoding("planning.lp"), _encoding("timing.lp"),
                         *(t for _, t in library.program()), "\n".join(facts)]:
                clingo.ast.parse_string(text, lambda stm: self.theory.rewrite_ast(stm, builder.add))
        self.horizon = 0
        self.started = time.monotonic()
        self.solves = 0
        self.bounds: set[int] = set()
        self.trace = bool(os.environ.get("SOUS_TRACE_SOLVER"))

    # -- time ---------------------------------------------------------------------------
    def remaining(self) -> float:
        return self.options.time_limit - (time.monotonic() - self.started)

    # -- grounding ----------------------------------------------------------------------
    def ground_base(self) -> None:
        self.ctl.ground([("base", []), ("initial", []), ("derive", [clingo.Number(0)])])
        actions = sorted((a.symbol.arguments[0] for a in self.ctl.symbolic_atoms.by_signature("action", 1)),
                         key=str)
        self.actions = actions
        keys = "".join(f"key({a},{k})." for k, a in enumerate(actions))
        self.ctl.add("keys", [], keys)
        self.ctl.ground([("keys", [])])
        self.theory.prepare(self.ctl)

    def add_step(self) -> None:
        if self.horizon > 0:
            self.ctl.assign_external(clingo.Function("query", [clingo.Number(self.horizon)]), False)
        self.horizon += 1
        t = clingo.Number(self.horizon)
        self.ctl.ground([("step", [t]), ("derive", [t]), ("check", [t])])
        self.ctl.assign_external(clingo.Function("query", [t]), True)
        self.theory.prepare(self.ctl)

    def set_bound(self, bound: int | None) -> None:
        for b in self.bounds:
            self.ctl.assign_external(clingo.Function("bounded", [clingo.Number(b)]), b == bound)
        if bound is not None and bound not in self.bounds:
            self.ctl.ground([("bound", [clingo.Number(bound)])])
            self.theory.prepare(self.ctl)
            self.bounds.add(bound)
            self.ctl.assign_external(clingo.Function("bounded", [clingo.Number(bound)]), True)

    # -- solving ------------------------------------------------------------------------
    def assumptions(self, kind: str) -> list[tuple[clingo.Symbol, bool]]:
        """The check/1 externals of one kind, left free so that assuming them can yield a core."""
        found = [a.symbol for a in self.ctl.symbolic_atoms.by_signature("check", 1)
                 if a.symbol.arguments[0].name == kind]
        for symbol in found:
            self.ctl.assign_external(symbol, None)
        return [(symbol, True) for symbol in found]

    def settle(self, kind: str) -> None:
        """From now on require the check/1 externals of one kind (they were assumptions so far)."""
        for symbol, _ in self.assumptions(kind):
            self.ctl.assign_external(symbol, True)

    def minimal_core(self, core: list[clingo.Symbol]) -> list[clingo.Symbol]:
        """Drop assumptions from an unsatisfiable core while it stays unsatisfiable (a minimal core:
        the explanation names only what really cannot be had)."""
        needed = [c for c in core if c.name == "check"]
        for candidate in list(needed):
            trial = [c for c in needed if c != candidate]
            status, _, _ = self.solve([(c, True) for c in trial], minimise_core=False)
            if status == "unsat":
                needed = trial
        return needed

    def solve(self, assumptions: Sequence[tuple[clingo.Symbol, bool]] = (), optimise: bool = False,
              minimise_core: bool = False, budget: float | None = None) -> tuple[str, list[clingo.Symbol] | None, list[clingo.Symbol]]:
        """Return (status, atoms of the last model, core); status is sat, unsat, optimal or timeout."""
        self.ctl.configuration.solve.opt_mode = "opt" if optimise else "ignore"
        last: list[list[clingo.Symbol]] = []
        core: list[int] = []

        def on_model(model: clingo.Model) -> None:
            last.append(list(model.symbols(atoms=True)))

        self.solves += 1
        t0 = time.monotonic()
        budget = max(min(self.remaining(), budget or self.remaining()), 0.05)
        with self.ctl.solve(assumptions=list(assumptions), on_model=on_model, async_=True) as handle:
            finished = handle.wait(budget)
            if not finished:
                handle.cancel()
            result = handle.get()
            if result.unsatisfiable and assumptions:
                core.extend(handle.core())
        if self.trace:
            print(f"  solve h={self.horizon} bounds={sorted(self.bounds)} opt={optimise} "
                  f"-> {result} in {time.monotonic() - t0:.3f}s")
        atoms = last[-1] if last else None
        core_symbols = [a.symbol for a in self.ctl.symbolic_atoms if a.literal in set(core)] if core else []
        if core_symbols and minimise_core:
            core_symbols = self.minimal_core(core_symbols)
        if not finished and not result.exhausted:
            return ("timeout", atoms if not optimise else atoms, core_symbols)
        if result.satisfiable:
            return ("optimal" if optimise and result.exhausted else "sat", atoms, core_symbols)
        return ("unsat", None, core_symbols)


def implied_instructions(library: UnitLibrary, facts: list[str]) -> list[str]:
    """Facts for the main units the text implies (seed 000, 4.2: heating oil in a pan also pours
    the oil in and turns the stove on): for every input node of a text unit that some motion
    ``establishes``, an instruction ``implied(M, ...)`` of that motion with its roles given.

    Found in a first grounding of the text's own units, so that the planning program gets them
    as facts (implied units answer only the text's needs; they do not chain).
    """
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], _encoding("planning.lp"))
    for _, text in library.program():
        ctl.add("base", [], text)
    ctl.add("base", [], "\n".join(facts))
    ctl.ground([("base", [])])
    establishes = [a.symbol.arguments for a in ctl.symbolic_atoms.by_signature("establishes", 2)]
    objects = {a.symbol.arguments[0] for a in ctl.symbolic_atoms.by_signature("object", 1)}
    wanted = [a.symbol.arguments[0] for a in ctl.symbolic_atoms.by_signature("wanted_by_text", 1)]
    implied: list[str] = []
    for motion, effect in establishes:
        for fluent in wanted:
            if effect.name == "state" and fluent.name == "state" and effect.arguments[1] == fluent.arguments[1]:
                obj = fluent.arguments[0]
                ins = clingo.Function("implied", [motion, obj])
                implied += [f"instruction({ins},{motion}).", f"given({ins},{effect.arguments[0]},{obj})."]
            elif effect.name == "on" and fluent.name == "at" and fluent.arguments[1] in objects:
                first, second = fluent.arguments
                ins = clingo.Function("implied", [motion, first, second])
                implied += [f"instruction({ins},{motion}).", f"given({ins},{effect.arguments[0]},{first}).",
                            f"given({ins},{effect.arguments[1]},{second})."]
    return sorted(set(implied))


def _durations(atoms: list[clingo.Symbol]) -> dict[str, int]:
    return {str(s.arguments[0]): s.arguments[1].number for s in atoms
            if s.name == "duration" and len(s.arguments) == 2
            and s.arguments[0].type == clingo.SymbolType.Function
            and s.arguments[1].type == clingo.SymbolType.Number}


def schedule(atoms: list[clingo.Symbol]) -> tuple[list[clingo.Symbol], dict[int, tuple[int, int]]]:
    """Earliest start and end of every step: a unit starts when every earlier unit that shares an
    object or a hand with it has ended (the difference constraints of timing.lp, solved exactly)."""
    occ = sorted(((s.arguments[1].number, s.arguments[0]) for s in atoms if s.name == "occ"),
                 key=lambda p: p[0])
    used: dict[int, set[str]] = {}
    for s in atoms:
        if s.name == "used" and len(s.arguments) == 2:
            used.setdefault(s.arguments[1].number, set()).add(str(s.arguments[0]))
    durations = _durations(atoms)
    last_end: dict[str, int] = {}
    times: dict[int, tuple[int, int]] = {}
    for t, action in occ:
        resources_ = used.get(t, set())
        start = max((last_end.get(r, 0) for r in resources_), default=0)
        end = start + durations[str(action)]
        for r in resources_:
            last_end[r] = end
        times[t] = (start, end)
    return [a for _, a in occ], times


def _makespan(atoms: list[clingo.Symbol]) -> int:
    _, times = schedule(atoms)
    return max((e for _, e in times.values()), default=0)


def solve_plan(library: UnitLibrary, facts: list[str], *, text_instructions: int, main_work: int,
               hands: int, options: SolveOptions, explain) -> Solution:
    """Find the plan with the least makespan, then the fewest units, then the least hand cost.

    ``explain(core_symbols, kind, atoms_of_base)`` turns an unsatisfiable core into a
    PlanningError message in domain words.
    """
    search = _Search(library, facts + implied_instructions(library, facts), options)
    search.ground_base()
    status, _, core = search.solve(search.assumptions("filled"), minimise_core=True)
    if status == "unsat":
        raise PlanningError(explain(core, "filled", search.ctl))
    search.settle("filled")
    relaxed_bound = max(temporal_lower_bound(search.ctl),
                        resource_lower_bound(search.ctl, options.hands_free_at_end))

    min_duration = min((s.symbol.arguments[1].number for s in search.ctl.symbolic_atoms.by_signature("duration", 2)
                        if s.symbol.arguments[1].type == clingo.SymbolType.Number), default=1)
    n_objects = sum(1 for _ in search.ctl.symbolic_atoms.by_signature("object", 1))
    max_steps = options.max_steps or (4 * text_instructions + n_objects + 4)

    # 1. the least horizon with a plan.  Horizons below the landmark count cannot have one; a
    #    horizon whose refutation takes too long is skipped (plans may end early, so a longer
    #    horizon still holds every shorter plan), and then the least number of units is unproven.
    best: list[clingo.Symbol] | None = None
    status = "unsat"
    step_budget = max(0.5, options.time_limit / 20)
    units_proven = True
    while search.horizon < min(unit_lower_bound(search.ctl), max_steps) - 1:
        search.add_step()
    while search.horizon < max_steps and search.remaining() > 0:
        search.add_step()
        status, best, core = search.solve(search.assumptions("done"), budget=step_budget)
        if status in ("sat", "optimal"):
            break
        if status == "timeout":
            units_proven = False
            for _ in range(min(max(1, search.horizon // 4), max_steps - search.horizon - 1)):
                search.add_step()
    if best is None:
        if search.remaining() <= 0 or status == "timeout":
            raise PlanningError(f"no plan found within the time limit of {options.time_limit:.0f} s "
                                f"({search.horizon} units tried); raise --time-limit")
        core = search.minimal_core(core)
        raise PlanningError(explain(core, "done", search.ctl) + f" (searched plans of up to {max_steps} units)")
    min_units = search.horizon if units_proven else None
    search.settle("done")
    best_span = _makespan(best)
    best_horizon = search.horizon
    proven = False

    def work_bound(units: int) -> int:
        """No plan of ``units`` or more units ends before this: its work shared by the hands."""
        work = -(-(main_work + (units - text_instructions) * min_duration) // hands)
        return max(work, relaxed_bound)

    # 2. tighten the makespan; grow the horizon while extra units could still pay off
    timed_out = False
    while True:
        search.set_bound(best_span - 1)
        status, atoms, _ = search.solve()
        if status == "timeout":
            timed_out = True
            break
        if status == "sat" and atoms is not None:
            best, best_span, best_horizon = atoms, _makespan(atoms), search.horizon
            continue
        # unsat: no plan of <= horizon units beats best_span
        if work_bound(search.horizon + 1) >= best_span or search.horizon >= max_steps:
            proven = work_bound(search.horizon + 1) >= best_span
            break
        search.add_step()
    lower_bound = best_span if proven else min(best_span, work_bound(search.horizon + 1))

    # 3. fewest units and least hand cost at that makespan
    optimal = proven
    if not timed_out and search.remaining() > 0:
        search.set_bound(best_span)
        status, atoms, _ = search.solve(optimise=True)
        if atoms is not None and _makespan(atoms) <= best_span:
            best = atoms
            best_horizon = search.horizon
        optimal = proven and status == "optimal"
    steps, _ = schedule(best)
    return Solution(
        steps=steps,
        atoms=best,
        horizon=best_horizon,
        makespan=_makespan(best),
        optimal=optimal,
        lower_bound=lower_bound,
        stats={"solves": search.solves, "min_units": min_units, "horizon": search.horizon,
               "seconds": round(time.monotonic() - search.started, 3), "actions": len(search.actions)},
    )
