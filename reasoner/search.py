"""One clingo ``Control`` with the clingo-dl theory, grounded step by step (multi-shot): the
search that :mod:`reasoner.solve` and :mod:`reasoner.staged` drive.

The planning encoding (``encoding/planning.lp``), the timing encoding (``encoding/timing.lp``),
the unit library and the problem's facts are grounded once (``base``); steps, bounds and goal
checks are added as program parts.  Clingo symbols stay inside the reasoner.
"""

from __future__ import annotations

import atexit
import dataclasses
import functools
import os
import queue
import re
import threading
import time
from collections.abc import Collection, Sequence
from importlib import resources

import clingo
import clingo.ast
from clingodl import ClingoDLTheory

from reasoner.library import UnitLibrary, head_name
from reasoner.liveness import Reach, defined_names, fact_names
from reasoner.symbols import arguments, parts, read, text

__all__ = ["GroundAtoms", "Search", "schedule", "earliest_times", "makespan_of", "used_by_step",
           "implied_instructions", "all_implied", "free_on_reaper"]


@functools.cache
def _encoding(name: str) -> str:
    return (resources.files("reasoner") / "encoding" / name).read_text(encoding="utf-8")


@functools.cache
def _timing_ast() -> tuple[clingo.ast.AST, ...]:
    statements: list[clingo.ast.AST] = []
    clingo.ast.parse_string(_encoding("timing.lp"), statements.append)
    return tuple(statements)


@functools.cache
def _timing_rewritten() -> dict[int, tuple[clingo.ast.AST, ...]]:
    """What clingo-dl rewrites each statement of timing.lp into (its theory atoms in clingo-dl's
    own terms), by the identity of the statement in :func:`_timing_ast` (a cached tuple: the
    statements live as long as the process).  The rewrite depends on the statement alone, so it
    is done once, not once for every stage's Control."""
    theory = ClingoDLTheory()
    rewritten: dict[int, tuple[clingo.ast.AST, ...]] = {}
    for stm in _timing_ast():
        found: list[clingo.ast.AST] = []
        theory.rewrite_ast(stm, found.append)
        rewritten[id(stm)] = tuple(found)
    return rewritten


@dataclasses.dataclass(frozen=True)
class _Guard:
    """The main motions a rule of a unit file can only apply to: its body holds ``instruction(I,m)``
    for a constant m, or ``instruction(I,M), table(M)`` for a table of motions given as facts in
    the program (``foon_process_motion(open).``); ``table`` names that predicate."""

    motions: frozenset[str]
    table: str | None = None


@functools.lru_cache(maxsize=8)
def _parsed(library: UnitLibrary) -> tuple[tuple[clingo.ast.AST, _Guard | None], ...]:
    """The planning encoding and the unit library, parsed once per library (a stage-by-stage plan
    builds a Control per stage; adding parsed statements is three times faster than parsing),
    each statement with the main motions that guard it (see :func:`_guard`)."""
    statements: list[clingo.ast.AST] = []
    clingo.ast.parse_string(_encoding("planning.lp"), statements.append)
    for _, unit_text in library.program():
        clingo.ast.parse_string(unit_text, statements.append)
    statements = [stm for stm in statements if stm.ast_type != clingo.ast.ASTType.Comment]
    # a guard is only sound while no rule derives instructions: then the facts name them all
    if any(head_name(stm) == "instruction" for stm in statements if stm.ast_type == clingo.ast.ASTType.Rule):
        return tuple((stm, None) for stm in statements)
    tables = _motion_tables(statements)
    return tuple((stm, _guard(stm, tables)) for stm in statements)


def _constant(term: clingo.ast.AST) -> str | None:
    if term.ast_type == clingo.ast.ASTType.SymbolicTerm:
        value = term.symbol
        if value.type == clingo.SymbolType.Function and not value.arguments:
            return value.name
    return None


def _motion_tables(statements: Sequence[clingo.ast.AST]) -> dict[str, frozenset[str]]:
    """Unary predicates that only facts of the program define, with their constants."""
    tables: dict[str, set[str]] = {}
    other: set[str] = set()
    for stm in statements:
        defined = defined_names(stm)
        if defined is None:  # a head that cannot be told could define any table
            return {}
        name = head_name(stm) if stm.ast_type == clingo.ast.ASTType.Rule else None
        if name is None:
            other |= defined
            continue
        term = stm.head.atom.symbol
        arguments = getattr(term, "arguments", [])
        value = _constant(arguments[0]) if len(arguments) == 1 else None
        if stm.body or value is None:
            other.add(name)
        else:
            tables.setdefault(name, set()).add(value)
    return {name: frozenset(found) for name, found in tables.items() if name not in other}


def _guard(stm: clingo.ast.AST, tables: dict[str, frozenset[str]]) -> _Guard | None:
    """The main motions a rule only applies to, when its body says so (``pre(I,held(tool)) :-
    instruction(I,cut).``, ``foon_process(I) :- instruction(I,M), foon_process_motion(M).``)."""
    if stm.ast_type != clingo.ast.ASTType.Rule:
        return None
    positive = [literal.atom.symbol for literal in stm.body
                if literal.ast_type == clingo.ast.ASTType.Literal and literal.sign == clingo.ast.Sign.NoSign
                and literal.atom.ast_type == clingo.ast.ASTType.SymbolicAtom
                and literal.atom.symbol.ast_type == clingo.ast.ASTType.Function]
    for term in positive:
        if term.name != "instruction" or len(term.arguments) != 2:
            continue
        motion = term.arguments[1]
        if (name := _constant(motion)) is not None:
            return _Guard(frozenset((name,)))
        if motion.ast_type == clingo.ast.ASTType.Variable:
            for other in positive:
                if (other.name in tables and len(other.arguments) == 1
                        and other.arguments[0].ast_type == clingo.ast.ASTType.Variable
                        and other.arguments[0].name == motion.name):
                    return _Guard(tables[other.name], other.name)
    return None


@functools.lru_cache(maxsize=8)
def _reach(library: UnitLibrary) -> Reach:
    """What every statement of the timing encoding, the planning encoding and the unit library
    needs and defines (:mod:`reasoner.liveness`), read once per library."""
    return Reach(_timing_ast() + tuple(stm for stm, _ in _parsed(library)))


_DRIVER_FACTS = frozenset({"key"})
"""Predicates whose facts the driver adds after the first grounding (:meth:`Search.ground_base`)."""


@functools.lru_cache(maxsize=256)
def _live(library: UnitLibrary, motions: frozenset[str], names: frozenset[str]) -> frozenset[int]:
    """The statements (by position in :func:`_reach`) that can apply to a problem whose instructions ask for ``motions``
    and whose facts define ``names``: a rule guarded by a main motion that none of them asks for
    is left out (a stage of a long recipe grounds a few of the library's units, not all of them),
    and so is every statement whose body needs a predicate that nothing defines."""
    guards = (None,) * len(_timing_ast()) + tuple(guard for _, guard in _parsed(library))

    def excluded(k: int) -> bool:
        # a table the problem's facts add to is not the program's alone: no guard then
        guard = guards[k]
        return guard is not None and not guard.motions & motions and guard.table not in names

    return _reach(library).live(names | _DRIVER_FACTS, excluded=excluded)


def _program_ast(library: UnitLibrary, facts: Sequence[str]) -> tuple[tuple[clingo.ast.AST, ...],
                                                                     tuple[clingo.ast.AST, ...]]:
    """The statements of the timing encoding and of the planning program (encoding and units)
    that a problem with these facts needs: the rules of motions it does not ask for, and every
    statement whose body needs a predicate nothing defines, are left out (:mod:`reasoner.liveness`)."""
    live = _live(library, motions_in(facts), fact_names(facts))
    statements = _reach(library).statements
    first = len(_timing_ast())
    return (tuple(statements[k] for k in range(first) if k in live),
            tuple(statements[k] for k in range(first, len(statements)) if k in live))


_MOTION = re.compile(r"^instruction\((?:.*),\s*([a-z][A-Za-z0-9_]*)\s*\)\s*\.\s*$")


def motions_in(facts: Sequence[str]) -> frozenset[str]:
    """The main motions that the instruction/2 facts among ``facts`` ask for."""
    return frozenset(m.group(1) for f in facts if f.startswith("instruction(") and (m := _MOTION.match(f)))


class GroundAtoms:
    """The atoms of a grounded ``Control``, each signature read once: every atom read crosses into
    clingo several times (its symbol, its arguments, whether it is a fact), and the bounds, the
    landmarks and the stages' relevance all read the same full problem."""

    def __init__(self, ctl: clingo.Control) -> None:
        self._ctl = ctl
        self._read: dict[tuple[str, int], list[tuple[tuple[clingo.Symbol, ...], bool]]] = {}

    def __call__(self, name: str, arity: int) -> list[tuple[tuple[clingo.Symbol, ...], bool]]:
        """(arguments, is_fact) of every atom of ``name/arity``."""
        key = (name, arity)
        if key not in self._read:
            self._read[key] = [(arguments(a.symbol), a.is_fact)
                               for a in self._ctl.symbolic_atoms.by_signature(name, arity)]
        return self._read[key]

    def facts(self, name: str, arity: int) -> list[tuple[clingo.Symbol, ...]]:
        """The arguments of the atoms of ``name/arity`` that are facts."""
        return [args for args, fact in self(name, arity) if fact]

    def first(self, name: str, arity: int) -> list[clingo.Symbol]:
        """The first argument of every atom of ``name/arity``."""
        return [args[0] for args, _ in self(name, arity)]


class _Reaper:
    """Frees ground programs on a thread of their own.

    Freeing a ground program takes clingo 2-10 ms, and clingo does it with the GIL released.  A
    stage's search is done before the next stage's is grounded, so it can be freed on the other
    core meanwhile.  The reaper drops the references it is given in order (a Control before its
    theory, as Python frees a Search's attributes); when it held the last one, clingo frees the
    program there.  At exit the interpreter waits for what is queued, so that no free is still
    running when clingo's library is unloaded.
    """

    def __init__(self) -> None:
        self._queue: queue.SimpleQueue[tuple[object, ...] | None] = queue.SimpleQueue()
        self._thread: threading.Thread | None = None
        self._lock = threading.Lock()
        os.register_at_fork(after_in_child=self._forked)

    def _forked(self) -> None:
        """A forked process (a benchmark's worker) has no reaper thread: it starts its own."""
        self._queue = queue.SimpleQueue()
        self._thread = None
        self._lock = threading.Lock()

    def free(self, *held: object) -> None:
        with self._lock:
            if self._thread is None:
                self._thread = threading.Thread(target=self._run, args=(self._queue,), name="sous-clingo-reaper",
                                                daemon=True)
                self._thread.start()
                atexit.register(self._drain, self._queue, self._thread)
        self._queue.put(held)

    @staticmethod
    def _run(pending: queue.SimpleQueue[tuple[object, ...] | None]) -> None:
        while (item := pending.get()) is not None:
            held = list(item)
            del item
            while held:
                del held[0]

    @staticmethod
    def _drain(pending: queue.SimpleQueue[tuple[object, ...] | None], thread: threading.Thread) -> None:
        pending.put(None)
        thread.join()


_REAPER = _Reaper()


def free_on_reaper(*held: object) -> None:
    """Drop the last references to ``held`` (a Control, ...) on the reaper's thread, so that clingo frees
    the ground program on the other core while the caller goes on (:class:`_Reaper`)."""
    _REAPER.free(*held)


class Search:
    def __init__(self, library: UnitLibrary, facts: list[str], *, time_limit: float, hands_free_at_end: bool = True,
                 heuristic: bool = False) -> None:
        self.time_limit = time_limit
        args = ["--opt-mode=ignore", f"-c hands_free_at_end={int(hands_free_at_end)}"]
        if heuristic:
            args.append("--heuristic=Domain")
        self.ctl = clingo.Control(args, logger=lambda code, msg: None)
        self.theory = ClingoDLTheory()
        self.theory.register(self.ctl)
        # only timing.lp has theory atoms that clingo-dl rewrites (once: _timing_rewritten); the
        # rest is added as parsed
        timing, program = _program_ast(library, facts)
        rewritten = _timing_rewritten()
        with clingo.ast.ProgramBuilder(self.ctl) as builder:
            for stm in timing:
                for part in rewritten[id(stm)]:
                    builder.add(part)
            for stm in program:
                builder.add(stm)
        self.ctl.add("base", [], "\n".join(facts))
        self.horizon = 0
        self.started = time.monotonic()
        self.solves = 0
        self.bounds: set[int] = set()
        self._check_symbols: dict[str, list[clingo.Symbol]] = {}
        self._free: set[str] = set()  # the kinds of check/1 externals left free (assumed, not required)
        self._pending: list[tuple[str, list[clingo.Symbol]]] = []  # parts to ground with the next steps
        self.costed = 0  # the steps whose costs (weak constraints, planning.lp's cost(t)) are grounded
        self.trace = bool(os.environ.get("SOUS_TRACE_SOLVER"))
        self.restricted = False
        """Some units are left out (excluded/1): a refutation proves nothing of the whole problem."""

    def release(self) -> None:
        """Done with this search: its ground program is freed on the reaper's thread (:class:`_Reaper`)
        while the caller goes on.  The search cannot be used after this."""
        _REAPER.free(self.ctl, self.theory)
        del self.ctl, self.theory

    # -- time ---------------------------------------------------------------------------
    def remaining(self) -> float:
        return self.time_limit - (time.monotonic() - self.started)

    # -- grounding ----------------------------------------------------------------------
    def ground_base(self) -> None:
        self.ctl.ground([("base", []), ("initial", []), ("derive", [clingo.Number(0)]), ("landmarks", [])])
        actions = sorted((arguments(a.symbol)[0] for a in self.ctl.symbolic_atoms.by_signature("action", 1)),
                         key=text)
        self.actions = actions
        keys = "".join(f"key({text(a)},{k})." for k, a in enumerate(actions))
        self.ctl.add("keys", [], keys)
        # only steps read the keys: they are grounded with the first steps (a ground call less)
        self._pending = [("keys", [])]
        self.theory.prepare(self.ctl)

    def least_sub_units(self) -> int:
        """No plan has fewer units than the text's instructions and this many (planning.lp's
        landmarks: objects that only a unit the text does not ask for, one each, can bring where a
        text unit needs them)."""
        return min((a.symbol.arguments[0].number for a in self.ctl.symbolic_atoms.by_signature("least_sub_units", 1)),
                   default=0)

    def add_step(self, count: int = 1) -> None:
        """Ground ``count`` more steps in one call (two steps of a stage ground in about half the
        time together as one after the other), and query the plan at the new horizon."""
        if count < 1:
            return
        if self.horizon > 0:
            self.ctl.assign_external(clingo.Function("query", [clingo.Number(self.horizon)]), False)
        parts, self._pending = self._pending, []
        for _ in range(count):
            self.horizon += 1
            t = clingo.Number(self.horizon)
            parts += [("step", [t]), ("derive", [t]), ("check", [t])]
        self.ctl.ground(parts)
        self.ctl.assign_external(clingo.Function("query", [clingo.Number(self.horizon)]), True)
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
    def _checks(self, kind: str) -> list[clingo.Symbol]:
        """The check/1 externals of one kind (all of them are declared in ``base``)."""
        if kind not in self._check_symbols:
            kinds = {"filled": ("filled", "distinct")}.get(kind, (kind,))
            self._check_symbols[kind] = [a.symbol for a in self.ctl.symbolic_atoms.by_signature("check", 1)
                                         if read(arguments(a.symbol)[0]).name in kinds]
        return self._check_symbols[kind]

    def assumptions(self, kind: str) -> list[tuple[clingo.Symbol, bool]]:
        """The check/1 externals of one kind, left free so that assuming them can yield a core."""
        found = self._checks(kind)
        if kind not in self._free:
            for symbol in found:
                self.ctl.assign_external(symbol, None)
            self._free.add(kind)
        return [(symbol, True) for symbol in found]

    def full_atoms(self, shown: list[clingo.Symbol]) -> list[clingo.Symbol]:
        """Every atom of the plan the shown atoms describe (its steps fixed), for building the plan."""
        occ = {read(read(s).arguments[1]).number: read(s).arguments[0] for s in shown if read(s).name == "occ"}
        fixed = [(clingo.Function("occ", [a, clingo.Number(t)]), True) for t, a in occ.items()]
        fixed += [(s, True) for s in shown if read(s).name == "role"]  # the objects the units worked on
        fixed += [(clingo.Function("busy", [clingo.Number(t)]), False)
                  for t in range(1, self.horizon + 1) if t not in occ]
        self.ctl.configuration.solve.opt_mode = "ignore"
        self.set_bound(None)
        found: list[list[clingo.Symbol]] = []
        shown_now = [clingo.Function("show_plan")] + [clingo.Function("picked", [a]) for a in set(occ.values())]
        for symbol in shown_now:
            self.ctl.assign_external(symbol, True)
        try:
            result = self.ctl.solve(assumptions=fixed, on_model=lambda model: found.append(model.symbols(shown=True)))
        finally:
            for symbol in shown_now:
                self.ctl.assign_external(symbol, False)
        if not found:
            raise RuntimeError(f"the plan found before does not hold again ({result}); this is a bug")
        return found[0]

    def settle(self, kind: str) -> None:
        """From now on require the check/1 externals of one kind (they were assumptions so far)."""
        for symbol in self._checks(kind):
            self.ctl.assign_external(symbol, True)
        self._free.discard(kind)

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
              minimise_core: bool = False, budget: float | None = None,
              ) -> tuple[str, list[clingo.Symbol] | None, list[clingo.Symbol]]:
        """Return (status, atoms of the last model, core); status is sat, unsat, optimal or timeout."""
        if optimise and self.costed < self.horizon:
            self.ctl.ground([("cost", [clingo.Number(t)]) for t in range(self.costed + 1, self.horizon + 1)])
            self.theory.prepare(self.ctl)
            self.costed = self.horizon
        self.ctl.configuration.solve.opt_mode = "opt" if optimise else "ignore"
        last: list[list[clingo.Symbol]] = []
        core: list[int] = []

        def on_model(model: clingo.Model) -> None:
            last.append(list(model.symbols(shown=True)))

        self.solves += 1
        t0 = time.monotonic()
        # an explicit budget is the caller's to choose; otherwise the search's own time is left
        budget = max(budget if budget is not None else self.remaining(), 0.05)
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
        if core:
            by_literal = {self.ctl.symbolic_atoms[symbol].literal: symbol for symbol, _ in assumptions}
            core_symbols = [by_literal[lit] for lit in core if lit in by_literal]
        else:
            core_symbols = []
        if core_symbols and minimise_core:
            core_symbols = self.minimal_core(core_symbols)
        if not finished and not result.exhausted:
            return ("timeout", atoms if not optimise else atoms, core_symbols)
        if result.satisfiable:
            return ("optimal" if optimise and result.exhausted else "sat", atoms, core_symbols)
        return ("unsat", None, core_symbols)


def implied_instructions(library: UnitLibrary, facts: list[str]) -> dict[clingo.Symbol, list[str]]:
    """Facts for the main units the text implies (seed 000, 4.2: heating oil in a pan also pours
    the oil in and turns the stove on): for every input node of a text unit that some motion
    ``establishes``, an instruction ``implied(M, ...)`` of that motion with its roles given --
    by the text instruction that needs it.

    Found in a first grounding of the text's own units, so that the planning program gets them
    as facts (implied units answer only the text's needs; they do not chain), each with
    ``implied_for(K, J)``: J is the first text instruction that needs K.
    """
    ctl = clingo.Control(["--warn=none"])
    with clingo.ast.ProgramBuilder(ctl) as builder:
        for stm in _program_ast(library, facts)[1]:
            builder.add(stm)
    ctl.add("base", [], "\n".join(facts))
    ctl.ground([("base", [])])
    atoms = ctl.symbolic_atoms
    establishes = [a.symbol.arguments for a in atoms.by_signature("establishes", 2)]
    objects = {a.symbol.arguments[0] for a in atoms.by_signature("object", 1)}
    wanted = [a.symbol.arguments for a in atoms.by_signature("wanted_by_text", 2)]
    del atoms
    _REAPER.free(ctl)  # read out: freed on the other core (see _Reaper)
    del ctl
    implied: dict[clingo.Symbol, set[str]] = {}
    first_for: dict[clingo.Symbol, clingo.Symbol] = {}  # each implied unit: the first instruction needing it

    def need(index: clingo.Symbol, ins: clingo.Symbol, facts: list[str]) -> None:
        implied.setdefault(index, set()).update(facts)
        if ins not in first_for or index < first_for[ins]:
            first_for[ins] = index

    for motion, effect in establishes:
        for index, fluent in wanted:
            if effect.name == "state" and fluent.name == "state" and effect.arguments[1] == fluent.arguments[1]:
                obj = fluent.arguments[0]
                ins = clingo.Function("implied", [motion, obj])
                need(index, ins, [f"instruction({ins},{motion}).", f"given({ins},{effect.arguments[0]},{obj})."])
            elif effect.name == "on" and fluent.name == "at" and fluent.arguments[1] in objects:
                first, second = fluent.arguments
                ins = clingo.Function("implied", [motion, first, second])
                need(index, ins, [f"instruction({ins},{motion}).", f"given({ins},{effect.arguments[0]},{first}).",
                                  f"given({ins},{effect.arguments[1]},{second})."])
    for index, found in implied.items():  # each implied unit is part of the first instruction that needs it
        found.update(f"implied_for({ins},{index})." for ins, first in first_for.items() if first == index)
    return {index: sorted(found) for index, found in implied.items()}


def all_implied(implied: dict[clingo.Symbol, list[str]]) -> list[str]:
    return sorted({f for found in implied.values() for f in found})


def _read_steps(atoms: list[clingo.Symbol]) -> tuple[list[tuple[int, clingo.Symbol]], dict[int, set[str]],
                                                   dict[int, int]]:
    """The steps of a model in one pass: (step, unit) in step order, what each step uses, and the
    seconds of each step's unit (from the shown step_duration/2, or from duration/2 of a full model)."""
    occ: list[tuple[int, clingo.Symbol]] = []
    used: dict[int, set[str]] = {}
    shown: dict[int, int] = {}
    of_action: dict[str, int] = {}
    for s in atoms:
        name, arguments = parts(s)
        if name == "occ":
            a, t = arguments
            occ.append((read(t).number, a))
        elif name == "used":
            r, t = arguments
            used.setdefault(read(t).number, set()).add(text(r))
        elif name == "step_duration":
            t, d = arguments
            shown[read(t).number] = read(d).number
        elif name == "duration":
            a, d = arguments
            if (seconds := read(d).number) is not None:
                of_action[text(a)] = seconds
    occ.sort(key=lambda p: p[0])
    durations = shown or {t: of_action[text(a)] for t, a in occ}
    return occ, used, durations


def schedule(atoms: list[clingo.Symbol], ready: dict[str, int] | None = None,
             ) -> tuple[list[clingo.Symbol], dict[int, tuple[int, int]]]:
    """Earliest start and end of every step: a unit starts when every earlier unit that shares an
    object or a hand with it has ended (the difference constraints of timing.lp, solved exactly),
    and not before a resource's ``ready`` time."""
    occ, used, durations = _read_steps(atoms)
    spans = earliest_times([(durations[t], used.get(t, ())) for t, _ in occ], ready)
    return [a for _, a in occ], {t: span for (t, _), span in zip(occ, spans, strict=True)}


def earliest_times(units: Sequence[tuple[int, Collection[str]]], ready: dict[str, int] | None = None,
                   ) -> list[tuple[int, int]]:
    """Start and end of units run in this order, given as (seconds, what each touches): each starts
    when every earlier one it shares an object or a hand with has ended, and not before a
    resource's ``ready`` time."""
    last_end: dict[str, int] = dict(ready or {})
    times: list[tuple[int, int]] = []
    for seconds, resources_ in units:
        start = max((last_end.get(r, 0) for r in resources_), default=0)
        end = start + seconds
        for r in resources_:
            last_end[r] = end
        times.append((start, end))
    return times


def makespan_of(atoms: list[clingo.Symbol], ready: dict[str, int] | None = None) -> int:
    _, times = schedule(atoms, ready)
    return max([e for _, e in times.values()] + list((ready or {}).values()) + [0])


def used_by_step(atoms: list[clingo.Symbol]) -> dict[int, frozenset[str]]:
    """What each step touches (objects, hands, and what lies on or in what it moves)."""
    _, used, _ = _read_steps(atoms)
    return {t: frozenset(r) for t, r in used.items()}
