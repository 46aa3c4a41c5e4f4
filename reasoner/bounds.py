"""Lower bounds on the makespan, computed from the grounded units before any search.

The temporal relaxation (h_max with durations): every input node becomes true at the earliest
time some unit can make it, ignoring that a hand does one thing at a time and that effects undo
one another.  No plan, of any number of units, can finish earlier -- so when the solver's best
makespan meets this bound, the optimum is proven without trying longer plans.  It is the
"lower bound computed at grounding time" that lets the solver prove optimality (issue 2).
"""

from __future__ import annotations

from collections import defaultdict

import clingo

__all__ = ["temporal_lower_bound"]

_INF = float("inf")


def temporal_lower_bound(ctl: clingo.Control) -> int:
    """The earliest time every text instruction can be done in the relaxed problem (seconds).

    Preconditions of a main unit that depend on a role the solver still has to choose are
    dropped (their atoms are not facts), which keeps the bound admissible.
    """
    atoms = ctl.symbolic_atoms
    pre: dict[clingo.Symbol, list[clingo.Symbol]] = defaultdict(list)
    add: dict[clingo.Symbol, list[clingo.Symbol]] = defaultdict(list)
    duration: dict[clingo.Symbol, int] = {}
    for a in atoms.by_signature("action", 1):
        pre.setdefault(a.symbol.arguments[0], [])
    actions = set(pre)
    for a in atoms.by_signature("pre", 2):
        action, fluent = a.symbol.arguments
        if action not in actions or (action.name == "main" and not a.is_fact):
            continue
        pre[action].append(fluent)
    for a in atoms.by_signature("add", 2):
        add[a.symbol.arguments[0]].append(a.symbol.arguments[1])
    for a in atoms.by_signature("duration", 2):
        action, d = a.symbol.arguments
        if action.type == clingo.SymbolType.Function and d.type == clingo.SymbolType.Number:
            duration[action] = d.number
    main_of = {}
    for a in atoms.by_signature("main_of", 2):
        main_of[a.symbol.arguments[0]] = a.symbol.arguments[1]
    for a in atoms.by_signature("after", 2):
        if a.is_fact:
            before, later = a.symbol.arguments
            for action, index in main_of.items():
                if index == later:
                    pre[action].append(clingo.Function("done", [before]))
    place_type: dict[str, set[str]] = defaultdict(set)
    for a in atoms.by_signature("place_type", 2):
        place_type[str(a.symbol.arguments[0])].add(str(a.symbol.arguments[1]))
    objects = {str(a.symbol.arguments[0]) for a in atoms.by_signature("object", 1)}
    texts = [a.symbol.arguments[0] for a in atoms.by_signature("text", 1)]

    time: dict[str, float] = {}
    for a in atoms.by_signature("init", 1):
        time[str(a.symbol.arguments[0])] = 0

    def at_of(obj: str) -> list[tuple[str, float]]:
        return [(k[len(f"at({obj},"):-1], v) for k, v in time.items() if k.startswith(f"at({obj},")]

    def derived(fluent: clingo.Symbol, depth: int = 0) -> float:
        name, args = fluent.name, [str(x) for x in fluent.arguments]
        if name in ("free", "loose"):
            return 0
        if depth > len(objects):
            return _INF
        if name == "accessible":
            best = _INF
            for where, t in at_of(args[0]):
                if where in place_type:
                    if "storage" not in place_type[where]:
                        best = min(best, t)
                elif where in objects:
                    best = min(best, max(t, derived(clingo.Function("accessible", [clingo.Function(where)]),
                                                    depth + 1)))
                else:  # in a hand
                    best = min(best, t)
            return best
        if name == "at_type":
            best = _INF
            for where, t in at_of(args[0]):
                if args[1] in place_type.get(where, ()):
                    best = min(best, t)
                elif where in objects:
                    inner = clingo.Function("at_type", [clingo.Function(where), fluent.arguments[1]])
                    best = min(best, max(t, derived(inner, depth + 1)))
            return best
        return time.get(str(fluent), _INF)

    changed = True
    while changed:
        changed = False
        for action, fluents in pre.items():
            start = max((derived(f) for f in fluents), default=0)
            if start == _INF or action not in duration:
                continue
            end = start + duration[action]
            effects = list(add.get(action, ()))
            if action in main_of:
                effects.append(clingo.Function("done", [main_of[action]]))
            for fluent in effects:
                key = str(fluent)
                if end < time.get(key, _INF):
                    time[key] = end
                    changed = True
    bound = max((time.get(str(clingo.Function("done", [i])), _INF) for i in texts), default=0)
    return 0 if bound == _INF else int(bound)
