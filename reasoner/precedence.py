"""Task precedence graphs learned from several demonstrations (seed 001, section V).

A precedence ``(a, b)`` — "b only after a", the paper's ``(b|a)`` — survives only if every
demonstration respects it (eq. 6 read as the intersection of the demonstrations' precedence sets).
For real data that needs a definition; this module uses:

- **nodes** are segment *types* (a segment list's label, a trace segment's label), or with
  ``occurrences="indexed"`` occurrence-indexed segments (``cut_tomato``, ``cut_tomato#2``, ...), or
  with ``granularity="pick_place"`` separate pick and place actions (``<label>/pick``,
  ``<label>/place``; section VI: serialising two-hand demonstrations);
- a demonstration **respects** ``(a, b)`` when it contains both and ``a`` is completed before
  ``b`` is: the last occurrence of ``a`` ends before the last occurrence of ``b`` starts
  (``rule="completion"``, the default).  People repeat and revisit steps (cut, place, cut, place;
  mix the dressing, add vinegar, mix again): what binds is that the final ``b`` comes after every
  ``a``.  Executed once per node in a graph-respecting order, this is exactly ``a`` before ``b``.
  The stricter ``rule="all"`` wants every occurrence of ``a`` to end before any occurrence of ``b``
  starts (last end of ``a`` against first start of ``b``), so interleaved repeats keep no precedence.
  Under both rules segments that overlap in time (two hands at once) are unordered;
- a demonstration that lacks ``a`` or ``b`` **does not vote** on ``(a, b)``; a precedence needs at
  least one demonstration with both;
- the graph's precedences are **transitively closed** and must stay respected: when missing
  segments make the kept pairs imply a pair some demonstration contradicts (or a cycle), pairs are
  re-admitted greedily by support (number of voting demonstrations), skipping any whose closure a
  demonstration contradicts.

A held-out demonstration is *allowed* by the graph (:meth:`PrecedenceGraph.allows`) when it
respects every precedence of the graph whose two nodes it contains.

Functions: :func:`learn_precedence_graph` (V.A), :func:`alternatives` (V.B, Table II),
:func:`choose_order` (V.B, solved with clingo), :func:`precedence_to_jobs` (for the two-hand
scheduler), :func:`draw_precedence_graph`, :func:`integrate` (V: merge a new MO into the library),
:func:`shared_segments` (VI: partial similarity from the segments' own conditions).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Literal

import networkx as nx
import numpy as np

from kb.macro import MacroOperator, ManipulationSegment, TaskGraph, TaskLibrary

__all__ = [
    "PrecedenceError",
    "Instance",
    "PrecedenceGraph",
    "Step",
    "ExecutionOrder",
    "Integration",
    "SharedSegments",
    "learn_precedence_graph",
    "alternatives",
    "choose_order",
    "precedence_to_jobs",
    "draw_precedence_graph",
    "integrate",
    "shared_segments",
]

Occurrences = Literal["type", "indexed"]
Granularity = Literal["segment", "pick_place"]
Criterion = Literal["alternatives", "time", "path"]
Rule = Literal["completion", "all"]


class PrecedenceError(ValueError):
    """Demonstrations cannot give a precedence graph (none given, or a granularity they lack)."""


@dataclass(frozen=True)
class Instance:
    """One demonstrated instance of a graph node (a row entry of Table II).

    node: the graph node it performs; demo: the demonstration's name; demo_index: its position
    (0-based) among the demonstrations learned from; start, end: seconds; path_length: metres;
    before: the nodes completed (every occurrence ended) before it started, the paper's ``x | (...)``.
    segment: the manipulation segment it comes from.
    """

    node: str
    demo: str
    demo_index: int
    start: float
    end: float
    path_length: float
    before: frozenset[str]
    segment: ManipulationSegment = field(compare=False, repr=False)

    @property
    def duration(self) -> float:
        return self.end - self.start


def _items(
    macro: MacroOperator, occurrences: Occurrences, granularity: Granularity
) -> list[tuple[str, float, float, ManipulationSegment]]:
    counts: dict[str, int] = {}
    items = []
    for seg in macro.segments:
        counts[seg.label] = counts.get(seg.label, 0) + 1
        name = (
            seg.label
            if occurrences == "type" or counts[seg.label] == 1
            else f"{seg.label}#{counts[seg.label]}"
        )
        if granularity == "segment":
            items.append((name, seg.start, seg.end, seg))
        else:
            if seg.pick is None or seg.place is None:
                raise PrecedenceError(
                    f"{macro.demo}: segment {seg.label!r} has no pick and place (a segment list "
                    "records none); use granularity='segment'"
                )
            items.append((f"{name}/pick", seg.start, seg.pick.end, seg))
            items.append((f"{name}/place", seg.place.start, seg.end, seg))
    return items


@dataclass(frozen=True)
class PrecedenceGraph:
    """A task precedence graph (seed 001, Fig. 4) and the instances it was learned from.

    task: the task's name.  nodes: sorted node names.  precedences: transitively closed pairs
    ``(before, after)``.  support: for each kept pair, how many demonstrations voted for it.
    instances: every demonstrated instance of every node.  demos: the demonstrations' names.
    occurrences, granularity: how nodes were formed (see the module docstring).
    """

    task: str
    nodes: tuple[str, ...]
    precedences: frozenset[tuple[str, str]]
    support: dict[tuple[str, str], int]
    instances: tuple[Instance, ...]
    demos: tuple[str, ...]
    occurrences: Occurrences = "type"
    granularity: Granularity = "segment"
    rule: Rule = "completion"

    def to_networkx(self, reduced: bool = True) -> nx.DiGraph:
        """The graph as a networkx DiGraph, transitively reduced unless ``reduced=False``."""
        g = nx.DiGraph()
        g.add_nodes_from(self.nodes)
        g.add_edges_from(self.precedences)
        return nx.transitive_reduction(g) if reduced else g

    @property
    def reduced(self) -> list[tuple[str, str]]:
        """The precedences of the transitive reduction, sorted (what the paper draws)."""
        return sorted(self.to_networkx(reduced=True).edges())

    def violations(self, macro: MacroOperator) -> list[tuple[str, str]]:
        """The graph's precedences a demonstration contradicts (both nodes present, order broken)."""
        first: dict[str, float] = {}
        last: dict[str, tuple[float, float]] = {}  # end and start of the last occurrence
        for name, start, end, _ in _items(macro, self.occurrences, self.granularity):
            first[name] = min(first.get(name, start), start)
            if end >= last.get(name, (-np.inf, 0.0))[0]:
                last[name] = (end, start)
        after = {n: (last[n][1] if self.rule == "completion" else first[n]) for n in first}
        return sorted(
            (a, b) for a, b in self.precedences if a in first and b in first and last[a][0] > after[b] + 1e-9
        )

    def allows(self, order: MacroOperator | Sequence[str]) -> bool:
        """True when a demonstration (or an order of node names) respects every precedence."""
        if isinstance(order, MacroOperator):
            return not self.violations(order)
        position = {n: i for i, n in enumerate(order)}
        return all(position[a] < position[b] for a, b in self.precedences if a in position and b in position)

    def durations(self) -> dict[str, float]:
        """Mean demonstrated duration of each node, in seconds."""
        sums: dict[str, list[float]] = {}
        for inst in self.instances:
            sums.setdefault(inst.node, []).append(inst.duration)
        return {n: float(np.mean(v)) for n, v in sums.items()}


def learn_precedence_graph(
    macros: Sequence[MacroOperator],
    *,
    task: str | None = None,
    occurrences: Occurrences = "type",
    granularity: Granularity = "segment",
    rule: Rule = "completion",
) -> PrecedenceGraph:
    """Learn the task precedence graph of several demonstrations (seed 001, V.A, eqs. 1-6).

    Returns the graph whose precedences every demonstration respects (module docstring for what
    that means with repeated and missing segments).  Raises PrecedenceError without demonstrations.

    >>> from kb.macro import MacroOperator, ManipulationSegment
    >>> def demo(name, *order):
    ...     segs = [ManipulationSegment(s, "place", s, None, "transport", i, i + 1)
    ...             for i, s in enumerate(order)]
    ...     return MacroOperator.from_segments("set table", name, segs)
    >>> demos = [demo("d1", "P", "S", "C"), demo("d2", "S", "P", "C"), demo("d3", "S", "C", "P")]
    >>> g = learn_precedence_graph(demos)
    >>> g.reduced
    [('S', 'C')]
    """
    if not macros:
        raise PrecedenceError("no demonstrations to learn a precedence graph from")
    per_demo = [_items(m, occurrences, granularity) for m in macros]
    nodes = sorted({name for items in per_demo for name, *_ in items})
    index = {n: i for i, n in enumerate(nodes)}
    n, m = len(nodes), len(macros)
    first = np.full((m, n), np.inf)  # start of the first occurrence
    last = np.full((m, n), -np.inf)  # end of the last occurrence
    last_start = np.full((m, n), -np.inf)  # start of the last occurrence
    for d, items in enumerate(per_demo):
        for name, start, end, _ in items:
            k = index[name]
            first[d, k] = min(first[d, k], start)
            if end >= last[d, k]:
                last[d, k], last_start[d, k] = end, start
    present = np.isfinite(first)
    both = present[:, :, None] & present[:, None, :]
    after = last_start if rule == "completion" else first
    before = last[:, :, None] <= after[:, None, :] + 1e-9
    votes = both.sum(axis=0)
    contradicted = (both & ~before).any(axis=0)
    kept = (votes > 0) & ~contradicted
    np.fill_diagonal(kept, False)
    closure = _closure(kept)
    if closure.diagonal().any() or (closure & contradicted).any():
        closure = _greedy(kept, votes, contradicted, nodes)
    pairs = frozenset((nodes[a], nodes[b]) for a, b in zip(*np.nonzero(closure), strict=True))
    instances = []
    for d, (macro, items) in enumerate(zip(macros, per_demo, strict=True)):
        for name, start, end, seg in items:
            done = frozenset(
                nodes[k] for k in np.flatnonzero(present[d] & (last[d] <= start + 1e-9)) if nodes[k] != name
            )
            length = seg.path_length if granularity == "segment" else seg.path_length / 2
            instances.append(Instance(name, macro.demo, d, start, end, length, done, seg))
    support = {(a, b): int(votes[index[a], index[b]]) for a, b in pairs}
    return PrecedenceGraph(
        task if task is not None else macros[0].task,
        tuple(nodes),
        pairs,
        support,
        tuple(instances),
        tuple(mo.demo for mo in macros),
        occurrences,
        granularity,
        rule,
    )


def _closure(rel: np.ndarray) -> np.ndarray:
    """Transitive closure of a boolean relation matrix (repeated squaring)."""
    closure = rel.copy()
    while True:
        step = closure | ((closure.astype(np.int32) @ closure.astype(np.int32)) > 0)
        if (step == closure).all():
            return closure
        closure = step


def _greedy(kept: np.ndarray, votes: np.ndarray, contradicted: np.ndarray, nodes: list[str]) -> np.ndarray:
    """Re-admit kept pairs by support, keeping the closure acyclic and uncontradicted."""
    n = len(nodes)
    closure = np.zeros((n, n), dtype=bool)
    candidates = sorted(
        zip(*np.nonzero(kept), strict=True), key=lambda ab: (-votes[ab], nodes[ab[0]], nodes[ab[1]])
    )
    for a, b in candidates:
        if closure[a, b]:
            continue
        preds = closure[:, a].copy()
        preds[a] = True
        succs = closure[b].copy()
        succs[b] = True
        new = preds[:, None] & succs[None, :]
        if new.diagonal().any() or (new & contradicted).any():
            continue
        closure |= new
    return closure


# --- alternatives and execution (V.B, Table II) --------------------------------------------------


@dataclass(frozen=True)
class Step:
    """One step of an execution order: the node and the demonstrated instances that fit it
    (the same nodes done before it, Table II), and the instance chosen to imitate."""

    node: str
    alternatives: tuple[Instance, ...]
    chosen: Instance | None = None


@dataclass(frozen=True)
class ExecutionOrder:
    """An order of the graph's nodes that violates no precedence, with its alternatives per step."""

    steps: tuple[Step, ...]
    criterion: str
    optimal: bool
    cost: tuple[int, ...] = ()

    @property
    def order(self) -> tuple[str, ...]:
        return tuple(s.node for s in self.steps)


def alternatives(graph: PrecedenceGraph, order: Sequence[str]) -> tuple[Step, ...]:
    """For each step of an order, the demonstrated instances that fit it (seed 001, V.B, Table II).

    An instance of node x fits step k when the nodes completed before it in its demonstration are
    exactly the nodes before step k in the order (the paper's ``x | (...)`` rows).  Raises
    PrecedenceError when the order violates a precedence or is not a permutation of the nodes.
    """
    if sorted(order) != sorted(graph.nodes):
        raise PrecedenceError(
            f"order {list(order)} is not a permutation of the graph's nodes {list(graph.nodes)}"
        )
    if not graph.allows(order):
        broken = [(a, b) for a, b in sorted(graph.precedences) if list(order).index(a) > list(order).index(b)]
        raise PrecedenceError(f"order {list(order)} violates the precedences {broken}")
    by_node: dict[str, list[Instance]] = {}
    for inst in graph.instances:
        by_node.setdefault(inst.node, []).append(inst)
    steps = []
    for k, node in enumerate(order):
        done = frozenset(order[:k])
        fits = tuple(
            sorted((i for i in by_node.get(node, ()) if i.before == done), key=lambda i: i.demo_index)
        )
        steps.append(Step(node, fits))
    return tuple(steps)


def choose_order(
    graph: PrecedenceGraph, criterion: Criterion = "alternatives", *, time_limit: float = 10.0
) -> ExecutionOrder:
    """Choose an execution order and the instance to imitate at each step (seed 001, V.B), with clingo.

    criterion: ``alternatives`` maximises the number of fitting demonstrated instances over all
    steps (then prefers imitating fitting instances, then shorter ones); ``time`` minimises the summed
    duration of the imitated instances, ``path`` their summed hand path length (each after preferring
    fitting instances).  The encoding is ``reasoner/precedence_order.lp``.  ``optimal`` is False when
    ``time_limit`` seconds ran out before optimality was proved.
    """
    import clingo

    if criterion not in ("alternatives", "time", "path"):
        raise PrecedenceError(f"criterion {criterion!r} is not one of alternatives, time, path")
    names = {n: f"n{i}" for i, n in enumerate(graph.nodes)}
    back = {v: k for k, v in names.items()}
    facts = [f"node({names[n]})." for n in graph.nodes]
    facts += [f"prec({names[a]},{names[b]})." for a, b in graph.to_networkx(reduced=True).edges()]
    for i, inst in enumerate(graph.instances):
        cost = inst.duration if criterion != "path" else inst.path_length
        facts.append(
            f"instance(i{i},{names[inst.node]}). nbefore(i{i},{len(inst.before)}). "
            f"cost(i{i},{int(round(cost * 1000))})."
        )
        facts += [f"before(i{i},{names[b]})." for b in inst.before if b in names]
    ctl = clingo.Control([f"-c criterion={criterion}", "--opt-mode=opt", "--warn=none"])
    ctl.load(str(resources.files("reasoner").joinpath("precedence_order.lp")))
    ctl.add("base", [], "\n".join(facts))
    ctl.ground([("base", [])])
    best: list[tuple[list[tuple[str, int]], list[str], list[int]]] = []

    def on_model(model: clingo.Model) -> None:
        at, used = [], []
        for sym in model.symbols(shown=True):
            if sym.name == "at":
                at.append((back[str(sym.arguments[0])], sym.arguments[1].number))
            elif sym.name == "use":
                used.append(str(sym.arguments[0]))
        best.append((at, used, list(model.cost)))

    with ctl.solve(on_model=on_model, async_=True) as handle:
        finished = handle.wait(time_limit)
        if not finished:
            handle.cancel()
        result = handle.get()
    if not best:
        raise PrecedenceError(
            f"no execution order of task {graph.task!r} found"
            + ("" if finished else f" within {time_limit} s")
        )
    at, used, cost = best[-1]
    order = [n for n, _ in sorted(at, key=lambda x: x[1])]
    steps = alternatives(graph, order)
    chosen = {graph.instances[int(u[1:])].node: graph.instances[int(u[1:])] for u in used}
    steps = tuple(Step(s.node, s.alternatives, chosen.get(s.node)) for s in steps)
    return ExecutionOrder(steps, criterion, bool(finished and result.exhausted), tuple(cost))


def precedence_to_jobs(graph: PrecedenceGraph) -> list[tuple[str, float, tuple[str, ...]]]:
    """The graph as jobs for the two-hand scheduler: ``(segment, duration, predecessors)``.

    duration: the node's mean demonstrated duration in seconds; predecessors: its direct
    predecessors in the transitively reduced graph.  Listed in a topological order (ties by name).
    """
    reduced = graph.to_networkx(reduced=True)
    durations = graph.durations()
    return [
        (n, durations.get(n, 0.0), tuple(sorted(reduced.predecessors(n))))
        for n in nx.lexicographical_topological_sort(reduced)
    ]


def draw_precedence_graph(graph: PrecedenceGraph, path: Path | str) -> Path:
    """Draw the reduced graph with start S and goal G (as Fig. 4) to a PNG or SVG file.

    Layout: layered by topological generations (networkx), left to right.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    g = graph.to_networkx(reduced=True)
    start, goal = "\x00start", "\x00goal"  # cannot clash with a segment's name
    g.add_node(start)
    g.add_node(goal)
    for n in graph.nodes:
        if g.in_degree(n) == 0:
            g.add_edge(start, n)
        if g.out_degree(n) == 0:
            g.add_edge(n, goal)
    if not graph.nodes:
        g.add_edge(start, goal)
    generations = [sorted(names) for names in nx.topological_generations(g)]
    for layer, names in enumerate(generations):
        for name in names:
            g.nodes[name]["layer"] = layer
    pos = nx.multipartite_layout(g, subset_key="layer")
    fig, ax = plt.subplots(
        figsize=(max(6.0, 1.8 * len(generations)), max(3.0, 0.9 * max(map(len, generations))))
    )
    nx.draw_networkx_edges(g, pos, ax=ax, arrows=True, arrowsize=14, node_size=1800)
    colors = ["#d9d9d9" if n in (start, goal) else "#cfe2f3" for n in g.nodes]
    nx.draw_networkx_nodes(g, pos, ax=ax, node_color=colors, node_size=1800, edgecolors="#333333")
    labels = {n: n.replace("_", "\n") for n in g.nodes}
    labels[start], labels[goal] = "S", "G"
    nx.draw_networkx_labels(g, pos, ax=ax, labels=labels, font_size=7)
    ax.set_title(f"precedence graph: {graph.task} ({len(graph.demos)} demonstrations)")
    ax.margins(0.12, 0.25)  # room for the node circles at the edges
    ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, format=path.suffix.lstrip(".") or "png")
    plt.close(fig)
    return path


# --- knowledge base integration (V) and partial similarity (VI) ------------------------------------


@dataclass(frozen=True)
class Integration:
    """What :func:`integrate` did with a new macro operator.

    kind: ``alternative`` (same conditions, same segments: merged into a graph), ``new_graph`` (same
    conditions, different segments: a second graph of the task), ``new_task``.
    task: the task's name; graph: index of the graph in the task (0-based).
    """

    kind: Literal["alternative", "new_graph", "new_task"]
    task: str
    graph: int


def _relearn(task_graph: TaskGraph, name: str) -> None:
    learned = learn_precedence_graph(task_graph.macros, task=name)
    task_graph.precedences = sorted(learned.precedences)


def integrate(library: TaskLibrary, macro: MacroOperator, task: str | None = None) -> Integration:
    """Integrate a new macro operator into the task library (seed 001, V and VI).

    Its generalised context and effect are compared with every stored graph (only the graphs of
    ``task`` when that task exists): same conditions and the same set of segments (in any order) ->
    merged into that graph as an alternative; same conditions, different segments -> a further
    graph of that task; otherwise a new task, named ``task`` (or the MO's task), with `` (2)``,
    `` (3)``, ... appended if that name is taken by a task of other conditions.
    """
    tasks = (
        [library.tasks[task]] if task is not None and task in library.tasks else list(library.tasks.values())
    )
    for stored in tasks:
        for gi, tg in enumerate(stored.graphs):
            if tg.pre == macro.context and tg.post == macro.effect:
                if tg.labels == macro.labels:
                    tg.macros.append(macro)
                    _relearn(tg, stored.name)
                    return Integration("alternative", stored.name, gi)
        for tg in stored.graphs:
            if tg.pre == macro.context and tg.post == macro.effect:
                new = TaskGraph(macro.context, macro.effect, [macro])
                _relearn(new, stored.name)
                stored.graphs.append(new)
                return Integration("new_graph", stored.name, len(stored.graphs) - 1)
    base = task or macro.task or "task"
    name, k = base, 1
    while name in library.tasks and library.tasks[name].graphs:
        k += 1
        name = f"{base} ({k})"
    new = TaskGraph(macro.context, macro.effect, [macro])
    _relearn(new, name)
    library.task(name).graphs.append(new)
    return Integration("new_task", name, 0)


@dataclass(frozen=True)
class SharedSegments:
    """Segments of a new MO that a stored task also has, found by equal segment conditions (VI).

    task, graph: where; pairs: (label in the new MO, label in the stored task) for each shared
    segment; fraction: shared segments / segments of the new MO.
    """

    task: str
    graph: int
    pairs: tuple[tuple[str, str], ...]
    fraction: float


def _signature(seg: ManipulationSegment, types: dict[str, str]) -> tuple[frozenset, frozenset]:
    return (
        frozenset(c.generalised(types) for c in seg.pre),
        frozenset(c.generalised(types) for c in seg.post),
    )


def shared_segments(library: TaskLibrary, macro: MacroOperator) -> list[SharedSegments]:
    """Partial similarity between tasks (seed 001, VI): which stored tasks share segments with an MO.

    Two segments are the same when their own generalised pre- and post-conditions are equal, so
    laying the table with a coffee pot shares the plate, saucer and cup segments with laying it
    without.  Returns the matches with at least one shared segment, best first.
    """
    mine: dict[tuple[frozenset, frozenset], str] = {}
    types = macro.types
    for seg in macro.segments:
        mine.setdefault(_signature(seg, types), seg.label)
    found = []
    for stored in library.tasks.values():
        for gi, tg in enumerate(stored.graphs):
            theirs: dict[tuple[frozenset, frozenset], str] = {}
            for mo in tg.macros:
                for seg in mo.segments:
                    theirs.setdefault(_signature(seg, mo.types), seg.label)
            pairs = tuple(sorted((label, theirs[sig]) for sig, label in mine.items() if sig in theirs))
            if pairs:
                found.append(SharedSegments(stored.name, gi, pairs, len(pairs) / max(1, len(mine))))
    return sorted(found, key=lambda s: (-s.fraction, s.task, s.graph))
