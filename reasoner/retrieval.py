"""Task tree retrieval from a universal FOON (FOON, Paulius et al.; seed 000, 3.1 builds on it).

Given a goal object node and the objects a kitchen has, retrieve the functional units that make the
goal from what is available: FOON's task tree retrieval searches backwards from the goal, and a unit
is usable when every one of its inputs is available or can itself be made.

Here that search is one pass of Knuth's generalisation of Dijkstra's algorithm over the AND/OR graph
of objects (OR: any producing unit) and units (AND: all inputs): kitchen objects cost 0, a unit
costs its weight plus the cost of its inputs, an object costs its cheapest producing unit.  One pass
per kitchen settles every object it can make (cached, so many goals cost one search); following each
object's cheapest unit back from the goal gives a task tree in which every input is available or
made by an earlier unit (costs strictly decrease along the way, so the tree has no cycle).  Nodes
are indexed by key, never compared pairwise.
"""

from __future__ import annotations

import difflib
import heapq
import json
import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import networkx as nx

from kb.foon import FoonError, FoonGraph, FoonObject, FoonUnit, ObjectKey, object_from_json, read_foon

__all__ = [
    "RetrievalError",
    "UniversalFoon",
    "TaskTree",
    "retrieve_task_tree",
    "check_task_tree",
    "load_kitchen",
    "load_goals",
    "success_weight",
]


class RetrievalError(ValueError):
    """No task tree makes the goal from the kitchen (or the goal is not in the FOON); says why."""


def _describe(key: ObjectKey) -> str:
    label, states, ingredients, container = key
    parts = [label]
    if states:
        parts.append(f"({', '.join(states)})")
    if ingredients:
        parts.append("{" + ", ".join(ingredients) + "}")
    if container:
        parts.append(f"in [{container}]")
    return " ".join(parts)


class UniversalFoon:
    """Functional units merged into one network, with objects indexed by :attr:`FoonObject.key`.

    Duplicate units (equal inputs, motion and outputs) are merged, as FOON does when it builds a
    universal FOON from subgraphs.  ``nodes[i]`` is the first occurrence of object node ``i``;
    ``inputs[u]``/``outputs[u]`` are node ids of unit ``u``; ``producers``/``consumers`` map a node
    to the units it is an output/input of.
    """

    def __init__(self, units: Iterable[FoonUnit], sources: Sequence[str] = ()) -> None:
        self.sources = tuple(sources)
        self.units: list[FoonUnit] = []
        self.nodes: list[FoonObject] = []
        self.index: dict[ObjectKey, int] = {}
        self.inputs: list[tuple[int, ...]] = []
        self.outputs: list[tuple[int, ...]] = []
        self.producers: list[list[int]] = []
        self.consumers: list[list[int]] = []
        self.by_label: dict[str, list[int]] = {}
        self._settled: dict[tuple[frozenset[int], object], tuple[dict[int, float], dict[int, int]]] = {}
        seen: set[tuple[frozenset[ObjectKey], str, frozenset[ObjectKey]]] = set()
        for unit in units:
            if not unit.outputs or unit.key in seen:
                continue  # a unit that makes nothing cannot be part of a task tree
            seen.add(unit.key)
            u = len(self.units)
            self.units.append(unit)
            ins = tuple(dict.fromkeys(self._node(o) for o in unit.inputs))
            outs = tuple(dict.fromkeys(self._node(o) for o in unit.outputs))
            self.inputs.append(ins)
            self.outputs.append(outs)
            for n in ins:
                self.consumers[n].append(u)
            for n in outs:
                self.producers[n].append(u)

    def _node(self, obj: FoonObject) -> int:
        key = obj.key
        n = self.index.get(key)
        if n is None:
            n = self.index[key] = len(self.nodes)
            self.nodes.append(obj)
            self.producers.append([])
            self.consumers.append([])
            self.by_label.setdefault(obj.label, []).append(n)
        return n

    @staticmethod
    def from_graphs(graphs: Iterable[FoonGraph]) -> UniversalFoon:
        graphs = list(graphs)
        return UniversalFoon((u for g in graphs for u in g.units), [g.source for g in graphs])

    @staticmethod
    def load(paths: Iterable[str | Path], strict: bool = False) -> UniversalFoon:
        """Merge FOON files; ``strict=False`` skips (and the graphs record) malformed units."""
        return UniversalFoon.from_graphs(read_foon(p, strict=strict) for p in paths)

    def goal_nodes(self, goal: FoonObject | str) -> list[int]:
        """Node ids a goal names: the node with the goal's key, or for a bare label the final products
        with that label (dish-type marked nodes first, else nodes no unit consumes, else all)."""
        if isinstance(goal, FoonObject):
            n = self.index.get(goal.key)
            if n is None:
                raise RetrievalError(self._unknown(goal.label, f"no object node {_describe(goal.key)}"))
            return [n]
        candidates = self.by_label.get(goal)
        if not candidates:
            raise RetrievalError(self._unknown(goal, f"no object labelled {goal!r}"))
        for choose in (lambda n: self.nodes[n].dish_type is not None, lambda n: not self.consumers[n]):
            chosen = [n for n in candidates if choose(n)]
            if chosen:
                return chosen
        return list(candidates)

    def _unknown(self, label: str, what: str) -> str:
        near = difflib.get_close_matches(label, list(self.by_label), n=4, cutoff=0.6)
        same = [n for n in self.by_label.get(label, [])][:3]
        hint = ""
        if same:
            hint = "; nodes with that label: " + "; ".join(_describe(self.nodes[n].key) for n in same)
        elif near:
            hint = f"; nearest labels: {', '.join(near)}"
        return f"the FOON has {what}{hint}"

    def settle(self, start: Iterable[int], weight: Callable[[FoonUnit], float] | None = None,
               ) -> tuple[dict[int, float], dict[int, int]]:
        """Cost of every node the kitchen ``start`` can make, and its cheapest unit (one full pass).

        Cached per kitchen and weight, so retrieving many goals from one kitchen searches once.
        """
        key = (frozenset(start), weight)
        found = self._settled.get(key)
        if found is None:
            _, cost, via = _settle(self, set(), dict.fromkeys(key[0], 0.0), weight) or (0, {}, {})
            if len(self._settled) >= 4:
                self._settled.pop(next(iter(self._settled)))
            found = self._settled[key] = (cost, via)
        return found

    def clear_cache(self) -> None:
        """Forget the kitchens :meth:`settle` has searched."""
        self._settled.clear()

    def to_networkx(self) -> nx.DiGraph:
        """The network as a bipartite DiGraph: ``("o", i)`` object and ``("u", j)`` unit nodes."""
        g = nx.DiGraph()
        for n, obj in enumerate(self.nodes):
            g.add_node(("o", n), label=obj.label, key=obj.key)
        for u, unit in enumerate(self.units):
            g.add_node(("u", u), motion=unit.motion.label)
            g.add_edges_from((("o", n), ("u", u)) for n in self.inputs[u])
            g.add_edges_from((("u", u), ("o", n)) for n in self.outputs[u])
        return g


@dataclass(frozen=True)
class TaskTree:
    """A retrieved task tree: the units that make ``goal``, in an order that can be carried out.

    cost: the search's cost of the goal (the number of units when every unit weighs 1, counting a
    shared sub-tree once per use; each assumption adds ASSUMPTION_COST).  used: the kitchen objects
    the tree starts from.  assumed: objects the tree starts from that the kitchen lacks, which the
    FOON only makes from themselves (empty unless the kitchen alone cannot make the goal).
    """

    goal: FoonObject
    units: tuple[FoonUnit, ...]
    cost: float
    used: tuple[FoonObject, ...]
    assumed: tuple[FoonObject, ...] = ()

    def to_graph(self, source: str = "task tree") -> FoonGraph:
        return FoonGraph(self.units, source, (f" task tree for {_describe(self.goal.key)}",))

    def to_networkx(self) -> nx.DiGraph:
        """Units as nodes (``0..n-1`` in order), an edge where one unit makes another's input."""
        g = nx.DiGraph()
        made: dict[ObjectKey, int] = {}
        for i, unit in enumerate(self.units):
            g.add_node(i, motion=unit.motion.label)
            for o in unit.inputs:
                if o.key in made:
                    g.add_edge(made[o.key], i)
            for o in unit.outputs:
                made.setdefault(o.key, i)
        return g


def success_weight(rates: dict[str, float]) -> Callable[[FoonUnit], float]:
    """Unit weight 1 - ln(success rate of its motion): prefer few units, then reliable motions.

    The course data gives a success rate per FOON motion label (``motion.txt``); unknown motions
    count as certain.
    """
    def weight(unit: FoonUnit) -> float:
        p = rates.get(unit.motion.label.rstrip("*"), 1.0)
        return 1.0 - math.log(max(p, 1e-6))
    return weight


_Settled = tuple[int | None, dict[int, float], dict[int, int]]


def _settle(foon: UniversalFoon, goals: set[int], start: dict[int, float],
            weight: Callable[[FoonUnit], float] | None) -> _Settled | None:
    """Knuth's algorithm from the ``start`` costs until a goal node settles (None: none can); with no
    goals, until every node that can be made has settled."""
    cost: dict[int, float] = {}
    tentative = dict(start)
    via: dict[int, int] = {}
    missing = [len(ins) for ins in foon.inputs]
    heap = [(c, n) for n, c in start.items()]
    heapq.heapify(heap)
    while heap:
        c, n = heapq.heappop(heap)
        if n in cost:
            continue
        cost[n] = c
        if n in goals:
            return n, cost, via
        for u in foon.consumers[n]:
            missing[u] -= 1
            if missing[u]:
                continue
            uc = (weight(foon.units[u]) if weight else 1.0) + sum(cost[i] for i in foon.inputs[u])
            for o in foon.outputs[u]:
                if o not in cost and uc < tentative.get(o, math.inf):
                    tentative[o] = uc
                    via[o] = u
                    heapq.heappush(heap, (uc, o))
    return None if goals else (None, cost, via)


def retrieve_task_tree(foon: UniversalFoon, goal: FoonObject | str, kitchen: Iterable[FoonObject],
                       weight: Callable[[FoonUnit], float] | None = None,
                       strict: bool = False) -> TaskTree:
    """Retrieve the cheapest task tree that makes ``goal`` from ``kitchen`` (FOON task tree retrieval).

    ``goal`` is an object node (matched by key) or a label (see :meth:`UniversalFoon.goal_nodes`).
    Every unit weighs 1 unless ``weight`` says otherwise (it must be positive).

    When the kitchen alone cannot make the goal and ``strict`` is False, the search falls back to
    FOON's reading of a cycle: an object that its own sub-tree needs again (a bottle of water that is
    opened and poured from, and is then again a bottle of water) existed before, so it is assumed,
    and the tree lists it in ``assumed`` - never silently.  Raises RetrievalError when the goal is
    not in the FOON or cannot be made, naming the missing starting objects.

    >>> from kb.foon import parse_foon
    >>> foon = UniversalFoon(parse_foon("O\\tonion\\nS\\twhole\\nM\\tchop\\nO\\tonion\\nS\\tchopped").units)
    >>> tree = retrieve_task_tree(foon, "onion", [FoonObject.make("onion", ["whole"])])
    >>> [u.motion.label for u in tree.units]
    ['chop']
    """
    goals = set(foon.goal_nodes(goal))
    have = {o.key for o in kitchen}
    start = {n: 0.0 for k in have if (n := foon.index.get(k)) is not None}
    if goals & start.keys():
        n = min(goals & start.keys())
        return TaskTree(foon.nodes[n], (), 0.0, (foon.nodes[n],))
    cost, via = foon.settle(start.keys(), weight)
    made = [n for n in goals if n in cost]
    if made:
        reached = min(made, key=lambda n: (cost[n], n))
        return _tree(foon, reached, via, start.keys(), set(), cost[reached])
    if not strict:
        for n in sorted(goals):
            cycle = _assume_cycles(foon, n, start.keys(), via)
            if cycle is not None:
                chosen, assumed = cycle
                return _tree(foon, n, chosen, start.keys(), assumed, math.nan)
    raise RetrievalError(_why_not(foon, goals, have, goal))


def _tree(foon: UniversalFoon, reached: int, via: dict[int, int], start: Iterable[int], assumed: set[int],
          cost: float) -> TaskTree:
    """Follow ``via`` back from ``reached``; post-order, so producers come before consumers."""
    start = set(start)
    order: list[int] = []
    taken: set[int] = set()
    leaves: dict[int, None] = {}
    stack: list[tuple[int, bool]] = [(reached, False)]
    while stack:
        n, expanded = stack.pop()
        u = None if n in assumed else via.get(n)
        if u is None:
            leaves.setdefault(n)
            continue
        if expanded:
            if u not in taken:
                taken.add(u)
                order.append(u)
            continue
        if u in taken:
            continue
        stack.append((n, True))
        stack.extend((i, False) for i in reversed(foon.inputs[u]))
    if math.isnan(cost):
        cost = float(len(order))
    return TaskTree(foon.nodes[reached], tuple(foon.units[u] for u in order), cost,
                    tuple(foon.nodes[n] for n in leaves if n in start),
                    tuple(foon.nodes[n] for n in leaves if n not in start))


def _assume_cycles(foon: UniversalFoon, goal: int, start: Iterable[int],
                   strict_via: dict[int, int]) -> tuple[dict[int, int], set[int]] | None:
    """Backward search from ``goal`` in which an object needed again on its own path is assumed.

    Objects the kitchen can make keep their cheapest units (``strict_via``); elsewhere a producer
    with the most makeable inputs is tried first, the next one if a sub-tree needs a starting
    object that is neither in the kitchen nor on a cycle.  Returns (unit per object, assumed).
    """
    start = set(start)
    made = set(start) | set(strict_via)
    via: dict[int, int] = {}
    assumed: set[int] = set()
    failed: set[int] = set()
    path: set[int] = set()

    def need(n: int) -> bool:
        if n in made or n in via or n in assumed:
            return True
        if n in path:
            assumed.add(n)  # needed again by its own sub-tree: it was there before
            return True
        if n in failed or not foon.producers[n]:
            return False
        path.add(n)
        for u in sorted(foon.producers[n], key=lambda u: sum(i not in made for i in foon.inputs[u])):
            mark = (set(via), set(assumed))
            if all(need(i) for i in foon.inputs[u]):
                via[n] = u
                path.discard(n)
                return True
            for k in set(via) - mark[0]:
                del via[k]
            assumed.intersection_update(mark[1])
        path.discard(n)
        failed.add(n)
        return False

    import sys
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(limit, 4 * len(foon.nodes) + 100))
    try:
        if not need(goal):
            return None
    finally:
        sys.setrecursionlimit(limit)
    return {**strict_via, **via}, assumed


def _why_not(foon: UniversalFoon, goals: set[int], have: set[ObjectKey], goal: FoonObject | str) -> str:
    """Name the starting objects the goal's sub-network needs that the kitchen lacks."""
    leaves: dict[int, None] = {}
    seen = set(goals)
    frontier = list(goals)
    while frontier:
        n = frontier.pop()
        if foon.nodes[n].key in have:
            continue
        if not foon.producers[n]:
            leaves.setdefault(n)
        for u in foon.producers[n]:
            for i in foon.inputs[u]:
                if i not in seen:
                    seen.add(i)
                    frontier.append(i)
    name = goal if isinstance(goal, str) else _describe(goal.key)
    shown = [_describe(foon.nodes[n].key) for n in list(leaves)[:5]]
    more = f" and {len(leaves) - 5} more" if len(leaves) > 5 else ""
    return (f"no task tree makes {name} from the kitchen: it lacks every way to some input; "
            f"missing starting objects: {'; '.join(shown)}{more}")


def check_task_tree(tree: TaskTree, kitchen: Iterable[FoonObject]) -> list[str]:
    """Why ``tree`` is not a valid task tree (empty list: it is valid).

    Valid: every input of every unit is in the kitchen (or among the tree's declared ``assumed``
    objects) or made by an earlier unit of the tree, and the goal is made (or in the kitchen).
    """
    have = {o.key for o in kitchen} | {o.key for o in tree.assumed}
    problems = []
    for i, unit in enumerate(tree.units):
        for o in unit.inputs:
            if o.key not in have:
                problems.append(f"unit {i} ({unit.motion.label}) needs {_describe(o.key)}, "
                                "neither in the kitchen nor made before")
        have.update(o.key for o in unit.outputs)
    if tree.goal.key not in have:
        problems.append(f"the goal {_describe(tree.goal.key)} is never made")
    return problems


def _read_json_list(path: str | Path, what: str) -> list:
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise FoonError(str(path), 0, f"cannot read ({exc.strerror or exc})") from None
    except json.JSONDecodeError as exc:
        raise FoonError(str(path), exc.lineno, f"not valid JSON ({exc.msg})") from None
    if not isinstance(data, list):
        raise FoonError(str(path), 1, f"expected a JSON list of {what}")
    return data


def load_kitchen(path: str | Path) -> list[FoonObject]:
    """The objects a kitchen has, from the course's ``kitchen.json`` form."""
    return [object_from_json(item, f"{path}[{i}]") for i, item in enumerate(_read_json_list(path, "objects"))]


def load_goals(path: str | Path) -> list[FoonObject]:
    """Goal nodes from the course's ``goal_nodes.json`` form."""
    return [object_from_json(item, f"{path}[{i}]") for i, item in enumerate(_read_json_list(path, "goals"))]
