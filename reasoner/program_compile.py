"""Compiling a macro operator into a Flexible Program for one target robot (seed 002, IV).

The compilation of Fig. 2, in four steps, each a function here:

1. :func:`map_structure` (IV.A): the macro operator's hierarchy to a preliminary program, recursively,
   depth first, left to right.  Fully ordered successors become a sequence of seats; partially
   ordered ones become candidates that keep the precedences (Fig. 3); explicit parallel operations
   become parallel groups.
2. :func:`map_elementary` (IV.B): every elementary operator to a leaf or a subtree of the target's
   mapping table, with its parameters transformed (hands to the robot's manipulators, positions
   into the robot's frame, grasps by the grasp table, goals and database slots from the context).
3. :func:`apply_rules` (IV.C): the target's rule set (answer-set rules in ``kb/program_rules``,
   run by the engine ``reasoner/encoding/tree_rules.lp``; one clingo Control, one model: the
   stratified program's unique answer set).  Every added node records the rule that added it.
4. :func:`parallelise` (IV.D): sibling nodes run in parallel when their exclusive resources are
   disjoint, no kept precedence binds them and a declared parallelism of the target allows it;
   explicit parallel groups whose resources collide (one arm) are serialised.

:func:`compile_program` runs all four.  :func:`generated_macro` builds the macro operators of the
paper's Table I (approach, transport, pick, place, pick and place, laying the table) with a given
number of nodes.
"""

from __future__ import annotations

import gc
import heapq
import re
import time
from collections import Counter
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any

from kb.macro import Condition, ElementaryOperator, MacroOperator, ManipulationSegment, Pick, Place
from kb.program import (
    Action,
    OperatorNode,
    Precondition,
    Program,
    ProgramNode,
    Rating,
    Seat,
    operator_tree,
)
from kb.targets import Manipulator, MappingEntry, Target, load_target
from reasoner.clingo_messages import located
from reasoner.search import free_on_reaper

__all__ = [
    "CompileError",
    "RuleError",
    "RuleReport",
    "compile_program",
    "map_structure",
    "map_elementary",
    "apply_rules",
    "parallelise",
    "precedence_tree",
    "generated_macro",
    "TABLE_I_KINDS",
]


class CompileError(ValueError):
    """A macro operator cannot be compiled for the target (an EO without mapping, an unknown command)."""


class RuleError(ValueError):
    """A tree-manipulation rule file is wrong; the message gives the file and line."""


# --- the mutable tree the steps work on ----------------------------------------------------------


_NO_PRE = Precondition()
_NO_RATING = Rating()


@dataclass(slots=True, init=False)
class _Node:
    id: str
    name: str
    kind: str
    command: str | None = None
    params: dict[str, str] = field(default_factory=dict)
    seats: list[list[_Node]] = field(default_factory=list)
    groups: list[int] = field(default_factory=list)
    pre: Precondition = Precondition()
    rating: Rating = Rating()
    reads: list[tuple[str, str]] = field(default_factory=list)
    writes: list[tuple[str, str]] = field(default_factory=list)
    resources: tuple[str, ...] = ()
    effects: tuple[Condition, ...] = ()
    origin: str = "structure"
    source: str | None = None
    follows: list[str] = field(default_factory=list)
    wraps: str | None = None
    manipulator: str | None = None
    topic: str | None = None
    length: float | None = None
    op: OperatorNode | None = None  # the operator node an EO placeholder maps
    context: dict[str, str] = field(default_factory=dict)
    before: list[tuple[int, _Node]] = field(default_factory=list)
    after: list[tuple[int, _Node]] = field(default_factory=list)
    alternatives: list[_Node] = field(default_factory=list)

    def __init__(self, id: str, name: str, kind: str, command: str | None = None,  # noqa: A002
                 params: dict[str, str] | None = None, seats: list[list[_Node]] | None = None,
                 groups: list[int] | None = None, pre: Precondition = _NO_PRE, rating: Rating = _NO_RATING,
                 reads: list[tuple[str, str]] | None = None, writes: list[tuple[str, str]] | None = None,
                 resources: tuple[str, ...] = (), effects: tuple[Condition, ...] = (), origin: str = "structure",
                 source: str | None = None, follows: list[str] | None = None, wraps: str | None = None,
                 manipulator: str | None = None, topic: str | None = None, length: float | None = None,
                 op: OperatorNode | None = None, context: dict[str, str] | None = None) -> None:
        # the dataclass's generated __init__, written out: compiling makes thousands of nodes (VI.A)
        self.id, self.name, self.kind, self.command = id, name, kind, command
        self.params = {} if params is None else params
        self.seats = [] if seats is None else seats
        self.groups = [] if groups is None else groups
        self.pre, self.rating = pre, rating
        self.reads = [] if reads is None else reads
        self.writes = [] if writes is None else writes
        self.resources, self.effects, self.origin, self.source = resources, effects, origin, source
        self.follows = [] if follows is None else follows
        self.wraps, self.manipulator, self.topic, self.length, self.op = wraps, manipulator, topic, length, op
        self.context = {} if context is None else context
        self.before, self.after, self.alternatives = [], [], []

    @property
    def leaf(self) -> bool:
        return self.command is not None

    def add_seat(self, candidates: list[_Node], group: int | None = None) -> None:
        self.seats.append(candidates)
        self.groups.append(len(self.groups) if group is None else group)

    def walk(self) -> Iterable[_Node]:
        stack = [self]
        while stack:
            n = stack.pop()
            yield n
            for seat in reversed(n.seats):
                stack.extend(reversed(seat))

    def freeze(self) -> ProgramNode:
        return self.frozen()[0]

    def frozen(self) -> tuple[ProgramNode, int]:
        """The tree as a frozen ProgramNode, and its number of nodes (every candidate counted, as
        ``sum(1 for _ in node.walk())``)."""
        # children before parents: the reversed pre-order (iterative: no recursion limit on deep programs)
        order: list[_Node] = []
        stack: list[_Node] = [self]
        pop, push, extend = stack.pop, order.append, stack.extend
        while stack:
            node = pop()
            push(node)
            for seat in node.seats:
                extend(seat)
        done: dict[int, ProgramNode] = {}
        make, make_seat, make_action = ProgramNode.make, Seat.make, Action.make
        for node in reversed(order):
            command = node.command
            seats = tuple([make_seat(tuple([done[id(c)] for c in seat]), group)
                           for seat, group in zip(node.seats, node.groups, strict=True)]) if node.seats else ()
            action = None
            if command is not None:
                params = node.params
                action = make_action(command, tuple(sorted(params.items())),
                                     params.get("program") if command == "call" else None)
            done[id(node)] = make({
                "id": node.id, "name": node.name, "kind": node.kind, "action": action, "seats": seats,
                "pre": node.pre, "rating": node.rating, "reads": tuple(node.reads), "writes": tuple(node.writes),
                "resources": node.resources, "effects": node.effects, "origin": node.origin,
                "source": node.source, "follows": tuple(node.follows), "wraps": node.wraps,
            })
        return done[id(self)], len(order)


def _next_id(root: _Node) -> int:
    """One more than the largest number of a ``p<number>`` id in the tree (0 for none)."""
    top = -1
    stack = [root]
    pop, extend = stack.pop, stack.extend
    while stack:
        n = pop()
        digits = n.id[1:]
        if digits.isdigit():
            k = int(digits)
            if k > top:
                top = k
        for seat in n.seats:
            extend(seat)
    return top + 1


class _Ids:
    def __init__(self) -> None:
        self.n = 0

    def __call__(self) -> str:
        self.n += 1
        return f"p{self.n - 1}"


# --- IV.A structure mapping -----------------------------------------------------------------------


@dataclass(frozen=True)
class _Single:
    child: int


@dataclass(frozen=True)
class _Alternatives:
    candidates: tuple[tuple[int, tuple[Any, ...], frozenset[int]], ...]  # (first, sequence, done before)


def _closure(pairs: Iterable[tuple[int, int]], items: Iterable[int]) -> set[tuple[int, int]]:
    succ: dict[int, set[int]] = {i: set() for i in items}
    for a, b in pairs:
        succ.setdefault(a, set()).add(b)
        succ.setdefault(b, set())
    closed: set[tuple[int, int]] = set()
    for a in succ:
        stack, seen = list(succ[a]), set()
        while stack:
            b = stack.pop()
            if b in seen:
                continue
            seen.add(b)
            closed.add((a, b))
            stack.extend(succ[b])
    return closed


def _orderings(items: frozenset[int], prec: set[tuple[int, int]], done: frozenset[int], budget: list[int]
               ) -> tuple[Any, ...]:
    """The seat structure that keeps precedences ``prec`` over ``items`` (seed 002, Fig. 3).

    A unique first (last) element preceding (following) all others is factored out as a seat of its
    own; otherwise each possible first element starts one candidate ordering of the rest.
    """
    if len(items) == 1:
        return (_Single(next(iter(items))),)
    budget[0] -= 1
    if budget[0] < 0:
        raise _TooManyOrderings
    mins = sorted(x for x in items if not any((y, x) in prec for y in items))
    maxs = sorted(x for x in items if not any((x, y) in prec for y in items))
    if len(mins) == 1 and all((mins[0], y) in prec for y in items if y != mins[0]):
        first = mins[0]
        return (_Single(first), *_orderings(items - {first}, prec, done | {first}, budget))
    if len(maxs) == 1 and all((y, maxs[0]) in prec for y in items if y != maxs[0]):
        last = maxs[0]
        return (*_orderings(items - {last}, prec, done, budget), _Single(last))
    cands = tuple(
        (x, (_Single(x), *_orderings(items - {x}, prec, done | {x}, budget)), done) for x in mins
    )
    return (_Alternatives(cands),)


class _TooManyOrderings(Exception):
    pass


def _covers(spec: Any) -> set[int]:
    if isinstance(spec, _Single):
        return {spec.child}
    out: set[int] = set()
    for _, seq, _ in spec.candidates:
        for s in seq:
            out |= _covers(s)
    return out


class _Structure:
    """Structure mapping state: fresh ids, and the support function rating ordering candidates."""

    def __init__(self, support: Callable[[OperatorNode, frozenset[int], int], float] | None,
                 max_orderings: int) -> None:
        self.ids = _Ids()
        self.support = support
        self.max_orderings = max_orderings

    def node(self, op: OperatorNode, context: dict[str, str]) -> _Node:
        ctx = dict(context)
        if op.object:
            ctx["object"] = op.object
        if op.target:
            ctx["target"] = op.target
        if op.hand:
            ctx["hand"] = op.hand
        ctx["parent_kind"] = context.get("kind", "")
        ctx["kind"] = op.kind
        node = _Node(self.ids(), op.label, op.kind, source=op.id, op=op, context=ctx,
                     pre=Precondition(op.pre) if op.pre else _NO_PRE)
        if not op.children:
            return node  # an EO (or a segment without EOs): mapped in IV.B
        if op.precedences is None:
            self._sequence(node, op, ctx)
        else:
            self._partial(node, op, ctx)
        return node

    def _sequence(self, node: _Node, op: OperatorNode, ctx: dict[str, str]) -> None:
        group_of = {i: g for g, members in enumerate(op.parallel) for i in members}
        previous: list[_Node] = []
        group_id = -1
        last_group: object = object()
        for i, child in enumerate(op.children):
            mapped = self.node(child, ctx)
            g = group_of.get(i)
            if g is None or g != last_group:
                group_id += 1
                earlier = list(previous)
                previous = []
            mapped.follows = [n.id for n in earlier]
            previous.append(mapped)
            last_group = g if g is not None else object()
            node.add_seat([mapped], group_id)

    def _partial(self, node: _Node, op: OperatorNode, ctx: dict[str, str]) -> None:
        items = frozenset(range(len(op.children)))
        prec = _closure(op.precedences or (), items)
        try:
            seq = _orderings(items, prec, frozenset(), [self.max_orderings])
        except _TooManyOrderings:
            # too many orderings to enumerate: keep one topological order (the demonstrated one first)
            order: list[int] = []
            left = set(items)
            while left:
                x = min(i for i in left if not any((j, i) in prec for j in left))
                order.append(x)
                left.discard(x)
            seq = tuple(_Single(i) for i in order)
        self._emit(node, op, seq, prec, ctx)

    def _emit(self, node: _Node, op: OperatorNode, seq: Sequence[Any], prec: set[tuple[int, int]],
              ctx: dict[str, str]) -> None:
        covers = [_covers(s) for s in seq]
        emitted: list[list[_Node]] = []
        for k, spec in enumerate(seq):
            if isinstance(spec, _Single):
                cands = [self.node(op.children[spec.child], ctx)]
            else:
                cands = []
                for first, sub, done in spec.candidates:
                    v = _Node(self.ids(), f"order from {op.children[first].label}", "ordering",
                              origin="structure", source=None)
                    rating = self.support(op, done, first) if self.support else 1.0
                    v.rating = Rating("constant", float(rating))
                    self._emit(v, op, sub, prec, ctx)
                    cands.append(v)
            bound = [emitted[j] for j in range(k) if any((a, b) in prec for a in covers[j] for b in covers[k])]
            for c in cands:
                c.follows = [n.id for seat in bound for n in seat]
            emitted.append(cands)
            node.add_seat(cands)


def map_structure(
    tree: OperatorNode,
    *,
    support: Callable[[OperatorNode, frozenset[int], int], float] | None = None,
    max_orderings: int = 256,
    name: str | None = None,
) -> _Node:
    """Structure mapping (seed 002, IV.A): the preliminary program of an operator tree.

    The program root holds the macro operator's root as its only seat.  ``support(op, done, first)``
    rates the ordering candidate of ``op`` that starts with child ``first`` after the children
    ``done`` (e.g. how many demonstrations did so; seed 001, V.B); default 1.  When a partial order
    has more than ``max_orderings`` inner ordering nodes, one topological order is kept instead.
    Returns the internal mutable tree (see :func:`compile_program` for a Program).
    """
    return _map_structure(tree, support, max_orderings, name)[0]


def _map_structure(tree: OperatorNode, support: Callable[[OperatorNode, frozenset[int], int], float] | None,
                   max_orderings: int, name: str | None) -> tuple[_Node, int]:
    """:func:`map_structure` and the number of the next fresh id (ids ``p0, p1, ...``)."""
    state = _Structure(support, max_orderings)
    root = _Node(state.ids(), name or tree.label, "program", source=None)
    root.add_seat([state.node(tree, {})])
    return root, state.ids.n


# --- IV.B EO mapping ------------------------------------------------------------------------------

_IDENT = re.compile(r"^[a-z][A-Za-z0-9_]*$")


def _rename_hands(conds: Iterable[Condition], target: Target) -> tuple[Condition, ...]:
    out = []
    for c in conds:
        if c.predicate == "holding" and c.args:
            man = target.manipulator_for(c.args[0])
            c = replace(c, args=(man.name, *c.args[1:]))
        out.append(c)
    return tuple(sorted(set(out)))


def _substitute(value: str, ctx: dict[str, str], man: Manipulator) -> str:
    if not value.startswith("$"):
        return value
    key = value[1:]
    if key == "hand":
        return man.name
    return ctx.get(key, "")


def _goal(op: OperatorNode, ctx: dict[str, str], index: int, count: int, params: dict[str, str]) -> str | None:
    """The symbolic location an arm move ends at, from where it sits in the operator hierarchy
    (``params``: the operator's parameters as a dict)."""
    phase, owner = ctx.get("parent_kind", ""), ctx.get("grand_kind", "")
    obj, target = ctx.get("object"), ctx.get("target")
    last = index == count - 1
    if "goal" in params:
        return params["goal"]
    if phase == "approach" and owner == "pick" and obj:
        return obj if last else f"above:{obj}"
    if phase == "disapproach" and owner == "pick" and obj:
        return f"above:{obj}"
    if phase == "transport" and target:
        return f"above:{target}"
    if phase == "approach" and owner == "place" and target:
        return target if last else f"above:{target}"
    if phase == "disapproach" and owner == "place" and target:
        return f"above:{target}"
    return f"waypoint:{op.id}"


def _leaf_from_entry(entry: MappingEntry, op: OperatorNode, ctx: dict[str, str], man: Manipulator,
                     target: Target, ids: _Ids, node_id: str | None, source: str | None,
                     into: _Node | None = None) -> _Node:
    """The leaf of a mapping-table row (IV.B); ``into``: fill that placeholder's action instead of a new
    node (its command, parameters, reads, resources and name; the caller sets the rest)."""
    command = entry.command
    assert command is not None
    params = {k: (v if v[:1] != "$" else _substitute(v, ctx, man)) for k, v in entry.params}
    params.setdefault("hand", man.name)
    if into is None:
        kind = entry.kind or (op.kind if node_id is not None else command)
        leaf = _Node(node_id or ids(), command, kind, command=command, params=params, origin="eo_mapping",
                     source=source, manipulator=man.name)
    else:
        leaf = into
        leaf.command, leaf.params, leaf.reads = command, params, []
    if command == "move_arm":
        goal = params.get("goal")
        if goal is None:
            goal = params["goal"] = ctx.get("goal") or f"waypoint:{op.id}"
        if goal and ":" not in goal and goal != "safe":
            leaf.reads.append(("target", f"pose_{goal}"))
    elif command in ("close_hand", "open_hand"):
        obj = ctx.get("object")
        if obj:
            params.setdefault("object", obj)
    elif command == "drive" and params.get("to"):
        leaf.reads.append(("to", f"pose_{params['to']}"))
    leaf.resources = target.resources_of(command, man)
    leaf.name = _leaf_name(leaf)
    return leaf


def _leaf_name(leaf: _Node) -> str:
    p = leaf.params
    c = leaf.command or leaf.kind
    if c == "move_arm":
        return f"move {p.get('hand', '')} arm to {p.get('goal', '?')}"
    if c in ("open_hand", "close_hand"):
        what = f" on {p['object']}" if c == "close_hand" and p.get("object") else ""
        return f"{c.split('_')[0]} {p.get('hand', '')} hand{what}"
    if c == "drive":
        return f"drive to {p.get('to', '?')}"
    if c == "localise":
        return f"localise {p.get('object', '?')}"
    if c in ("say", "display"):
        return f"{c} '{p.get('text', '')}'"
    if c in ("allocate", "release"):
        return f"{c} {p.get('resource', '')}"
    if c == "locking":
        return "automatic resource locking off"
    if c == "stop":
        return "safe termination"
    return c.replace("_", " ")


def map_elementary(root: _Node, target: Target, *, first_id: int | None = None) -> _Node:
    """EO mapping (seed 002, IV.B): replace every elementary operator by its leaf or subtree.

    The mapping table is the target's ``mapping.elementary`` (by EO kind); a segment without EOs
    (a segment list's) uses ``mapping.segment``; ``mapping.operators`` adds leading leaves to
    operator kinds (``approach@pick``: a mobile robot drives first).  Parameters are transformed:
    the demonstrating hand to the robot's manipulator, ``position`` into the robot's frame, the grasp
    type through ``mapping.grasps``, the goal of each move from its place in the hierarchy, and moves
    to an object read its pose from the database slot ``pose_<object>``.
    ``first_id``: the number of the first fresh id (default: one above the tree's largest).
    Raises CompileError for an EO kind the table does not map.
    """
    ids = _Ids()
    ids.n = _next_id(root) if first_id is None else first_id
    stack: list[tuple[_Node, dict[str, str]]] = [(root, {})]
    while stack:
        node, parent_ctx = stack.pop()
        op = node.op
        ctx = node.context  # the node's own (structure mapping made it): completed in place, not copied
        if parent_ctx:
            ctx["grand_kind"] = parent_ctx.get("parent_kind", "")
        if op is not None:
            man = target.manipulator_for(ctx.get("hand"))
            node.manipulator = man.name
            if node.pre.conditions:
                node.pre = Precondition(_rename_hands(node.pre.conditions, target), node.pre.inverse)
            prefix = target.operators.get(f"{op.kind}@{ctx.get('parent_kind', '')}") or target.operators.get(
                op.kind
            )
            if prefix and node.seats:
                leaves = [_leaf_from_entry(e, op, ctx, man, target, ids, None, op.id) for e in prefix]
                for leaf in leaves:
                    leaf.origin = "eo_mapping"
                first_group = min(node.groups) - len(leaves)
                node.seats[:0] = [[leaf] for leaf in leaves]
                node.groups[:0] = [first_group + i for i in range(len(leaves))]
                if len(node.seats) > len(leaves):
                    node.seats[len(leaves)][0].follows.append(leaves[-1].id)
            if not node.seats:
                _map_leaf(node, op, ctx, man, target, ids)
        for seat in node.seats:
            for c in seat:
                if c.origin == "structure":
                    stack.append((c, ctx if op is not None else parent_ctx))
    return root


def _map_leaf(node: _Node, op: OperatorNode, ctx: dict[str, str], man: Manipulator, target: Target,
              ids: _Ids) -> None:
    if op.kind in ("segment", "task", "branch", "pick", "place", "approach", "disapproach", "transport"):
        entry = target.segment if op.kind == "segment" else None
        if entry is None:
            raise CompileError(
                f"{target.source}: mapping: the {op.kind} {op.label!r} has no elementary operators and "
                f"the target maps none for it (add mapping.segment)"
            )
    else:
        entry = target.elementary.get(f"{op.kind}@{ctx.get('parent_kind', '')}") or target.elementary.get(op.kind)
        if entry is None:
            raise CompileError(
                f"{target.source}: mapping.elementary: no entry for the elementary operator {op.kind!r} "
                f"(known: {', '.join(sorted(target.elementary))})"
            )
    params = dict(op.params)
    siblings = ctx.get("siblings", "1"), ctx.get("index", "0")
    goal = _goal(op, ctx, int(siblings[1]), int(siblings[0]), params)
    leaf_ctx = dict(ctx)
    if goal:
        leaf_ctx["goal"] = goal
    effects = tuple(
        c for c in _rename_hands(op.post, target) if c.predicate not in ("holding", "at", "on")
    ) if op.kind in ("pour", "tool_use", "device") else ()
    if entry.subtree:
        node.origin = "eo_mapping"
        group: _Node | None = None
        for k, sub in enumerate(entry.subtree):
            sub_ctx = dict(leaf_ctx)
            if sub.command == "move_arm" and op.kind == "segment":
                sub_ctx["goal"] = ""
            leaf = _leaf_from_entry(sub, op, sub_ctx, man, target, ids, None, op.id)
            if sub.kind:
                leaf.kind = sub.kind
            if k == len(entry.subtree) - 1:
                leaf.effects = effects
            if sub.kind in ("approach", "transport"):
                # consecutive approach (transport) leaves form one approach (transport) node
                if group is None or group.kind != sub.kind:
                    group = _Node(ids(), f"{sub.kind} {ctx.get('object', '')}".strip(), sub.kind,
                                  origin="eo_mapping", source=op.id, manipulator=man.name)
                    if node.seats:
                        group.follows = [node.seats[-1][0].id]
                    node.add_seat([group])
                elif group.seats:
                    leaf.follows = [group.seats[-1][0].id]
                group.add_seat([leaf])
                continue
            group = None
            if node.seats:
                leaf.follows = [node.seats[-1][0].id]
            node.add_seat([leaf])
        return
    _leaf_from_entry(entry, op, leaf_ctx, man, target, ids, node.id, op.id, into=node)
    node.origin = "eo_mapping"
    node.kind = entry.kind or op.kind
    node.effects = effects
    for key in ("length", "radius"):
        if key in params:
            node.params[key] = params[key]
    if "length" in params:
        try:
            node.length = float(params["length"])
        except ValueError:
            node.length = None
    if "position" in params:
        xyz = tuple(float(v) for v in params["position"].replace(",", " ").split())
        if len(xyz) == 3:
            x, y, z = target.to_frame(xyz)  # type: ignore[arg-type]
            node.params["position"] = f"{x:.4f} {y:.4f} {z:.4f}"
    if op.kind in ("grasp",):
        node.params["grasp"] = target.grasps.get(params.get("grasp", "default"), target.grasps.get("default",
                                                                                                     "default"))


def _annotate_positions(root: _Node) -> None:
    """Give each operator placeholder its index among its siblings (for move goals)."""
    numbers = [str(i) for i in range(16)]
    stack = [root]
    pop, extend = stack.pop, stack.extend
    while stack:
        node = pop()
        seats = node.seats
        if not seats:
            continue
        for seat in seats:
            extend(seat)
        if node.op is None:
            continue
        children = [seat[0] for seat in seats if seat and seat[0].op is not None]
        count = str(len(children))
        while len(numbers) < len(children):
            numbers.append(str(len(numbers)))
        for i, c in enumerate(children):
            context = c.context
            context["index"] = numbers[i]
            context["siblings"] = count


# --- IV.C rule-based tree manipulation --------------------------------------------------------------


@dataclass(frozen=True)
class RuleReport:
    """What the rule engine did: rules loaded and applied (in dependency order), nodes each added or
    removed, the dependency graph, and which rule's output activated which other rule."""

    loaded: tuple[str, ...]
    classes: dict[str, str]
    order: tuple[str, ...]
    applied: tuple[str, ...]
    added: dict[str, int]
    removed: dict[str, int]
    depends_on: tuple[tuple[str, str], ...]
    consumes: tuple[tuple[str, str], ...]
    seconds: float = 0.0
    phases: dict[str, float] = field(default_factory=dict)  # seconds of each part (rules_load, ...)


def _q(value: str) -> str:
    return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _term(value: str) -> str:
    if _IDENT.match(value):
        return value
    if re.fullmatch(r"-?\d+", value):
        return value
    return _q(value)


_PARAM_KEY = re.compile(r"\bt?param\(\s*[A-Z_][A-Za-z0-9_]*\s*,\s*([a-z][A-Za-z0-9_]*)")


def _facts(root: _Node, target: Target, keys: frozenset[str] | None = None) -> str:
    """The preliminary program as facts (program text); ``param/3`` only for ``keys``.

    One compact fact a node (``i/4`` for an inner node, ``l/4`` for a leaf, of a leaf type ``lt/6``
    written once with each component it uses), from which ``reasoner/encoding/tree_rules.lp`` derives the
    facts it lists (node, parent, kind, leaf, ...):
    clingo parses a fifth of the text (seed 002, VI.A: the mapping time).
    """
    text, node_facts = _split_facts(root, target, keys)
    return "\n".join([text, *(f"{fact}." for facts in node_facts.values() for fact in facts)])


# the node facts :func:`_split_facts` hands over as terms, with their arities
_NODE_FACTS = {"i": 4, "l": 4, "iu": 2, "has_pre": 1, "param": 3}


def _split_facts(root: _Node, target: Target, keys: frozenset[str] | None = None
                 ) -> tuple[str, dict[str, list[str]]]:
    """:func:`_facts` in two parts: the program text of the root, the leaf types and the target, and
    the facts about each node (``_NODE_FACTS``) by predicate, each without its period."""
    quoted: dict[str, str] = {}
    kinds: dict[str, str] = {}
    types: dict[tuple[Any, ...], str] = {}  # leaf types (lt/6): kind, command, manipulator, length, components
    ident = _IDENT.match

    def q(value: str) -> str:
        got = quoted.get(value)
        if got is None:
            got = quoted[value] = _q(value)
        return got

    mo_root = root.seats[0][0]
    out: list[str] = [f"root({root.id}).node({root.id}).inner({root.id}).mo_root({mo_root.id})."]
    add = out.append
    node_facts: dict[str, list[str]] = {name: [] for name in _NODE_FACTS}
    inner, leaf, inner_uses, has_pre, param = (node_facts[name].append for name in _NODE_FACTS)
    stack = [root]
    pop, push = stack.pop, stack.append
    while stack:
        n = pop()
        pid = n.id
        for seat in n.seats:
            for c in seat:
                push(c)
                i = c.id
                kind = kinds.get(c.kind)
                if kind is None:
                    kind = kinds[c.kind] = c.kind if ident(c.kind) else "0"
                command = c.command
                mo = "0" if c.source is None else "1"
                if command is not None:
                    mm = int(round(c.length * 1000)) if command == "move_arm" and c.length is not None else -1
                    key = (kind, command, c.manipulator, mm, c.resources)
                    t = types.get(key)
                    if t is None:
                        t = types[key] = str(len(types))
                        head = f"lt({t},{kind},{command},{q(c.manipulator) if c.manipulator else '0'},{mm},"
                        for r in c.resources or ("",):
                            add(f"{head}{q(r) if r else '0'}).")
                    leaf(f"l({i},{pid},{t},{mo})")
                else:
                    inner(f"i({i},{pid},{kind},{mo})")
                    for r in c.resources:
                        inner_uses(f"iu({i},{q(r)})")
                if c.pre.conditions:
                    has_pre(f"has_pre({i})")
                if c.params:
                    for k, v in c.params.items():
                        if (keys is None or k in keys) and ident(k):
                            param(f"param({i},{k},{q(v)})")
    for m in target.manipulators.values():
        add(f"manipulator({q(m.name)},{q(m.arm)},{q(m.hand)}).")
    for r in sorted(target.exclusive):
        add(f"exclusive({q(r)}).")
    for cmd in target.commands.values():
        for use in cmd.uses:
            add(f"command_uses({cmd.name},{q(use)}).")
    for key, values in target.settings.items():
        for v in values:
            add(f"setting({key},{_term(v)}).")
    if target.mobile:
        add("mobile.")
    return "\n".join(out), node_facts


class _NodeFacts:
    """The context of the rule engine's ground call: ``@node_facts(l)`` gives the ``l/4`` facts as clingo
    symbols, each predicate's read as one term (``clingo.parse_term``), which is several times faster
    than clingo parsing them as facts (seed 002, VI.A: the mapping time); :func:`_handover` writes the
    rules that take them."""

    def __init__(self, node_facts: dict[str, list[str]]) -> None:
        import clingo

        self.symbols = {name: clingo.parse_term(f"({','.join(facts)},)").arguments
                        for name, facts in node_facts.items() if facts}

    def node_facts(self, name: Any) -> list[Any]:
        return self.symbols[name.name]


def _handover(facts: _NodeFacts) -> str:
    """The rules that make the handed-over terms facts: ``l(X1,X2,X3,X4) :- l(X1,X2,X3,X4) = @node_facts(l).``"""
    rules = []
    for name in facts.symbols:
        args = ",".join(f"X{k}" for k in range(1, _NODE_FACTS[name] + 1))
        rules.append(f"{name}({args}) :- {name}({args}) = @node_facts({name}).")
    return "\n".join(rules)


def _check_rules(rule_files: dict[str, Path]) -> frozenset[str]:
    """Check the rule files' heads; returns the parameter keys the rules read."""
    keys: set[str] = set()
    for name, path in rule_files.items():
        text = path.read_text(encoding="utf-8")
        if not text.lstrip().startswith("%"):
            raise RuleError(f"{path}:1: a rule file opens with a comment block documenting its predicates")
        if not re.search(rf"^\s*rule\(\s*{re.escape(name)}\s*,\s*(mandatory|convenience)\s*\)\s*\.", text, re.M):
            raise RuleError(f"{path}:1: the file must declare rule({name}, mandatory) or rule({name}, convenience)")
        keys.update(_PARAM_KEY.findall(text))
    return frozenset(keys)


_PARSED: dict[tuple[Any, ...], tuple[list[Any], frozenset[str], bool]] = {}
_ENGINE: list[Path] = []


def _engine_path() -> Path:
    """``reasoner/encoding/tree_rules.lp`` (package data), looked up once."""
    if not _ENGINE:
        _ENGINE.append(Path(str(resources.files("reasoner").joinpath("encoding", "tree_rules.lp"))))
    return _ENGINE[0]


_CONSTANT = re.compile(r'^(?:_*[a-z][A-Za-z0-9_\']*|-?\d+|"(?:[^"\\]|\\.)*")$')  # a name, number, string
_VARIABLE = re.compile(r"^_*[A-Z][A-Za-z0-9_']*$|^_$")
_NAME = re.compile(r"^_*[a-z][A-Za-z0-9_']*$")


def _pattern(term: Any) -> tuple[str, int, tuple[str | None, ...]] | None:
    """An atom's predicate and its arguments as a pattern (the text of a constant, None for anything
    else), else None (a pool, an interval, classical negation, an external function); read from the
    atom's printed form (one call into clingo instead of one per part)."""
    text = str(term)
    if ";" in text or ".." in text or "@" in text:
        return None
    name, args = _term_args(text)
    if not _NAME.match(name):
        return None
    out: list[str | None] = []
    for a in args:
        if _CONSTANT.match(a):
            out.append(a)
        elif _VARIABLE.match(a) or "(" in a:
            out.append(None)
        else:  # arithmetic, ...: anything
            out.append(None)
    return name, len(out), tuple(out)


def _literal_atoms(lit: Any) -> tuple[list[tuple[str, int, tuple[str | None, ...]] | None], bool]:
    """The atoms a body literal reads (their patterns, None for one that cannot be told) and whether
    it reads them negatively (negation; aggregates and conditional literals count as negation)."""
    key = str(lit)  # the printed literal tells its atoms: read once
    got = _LITERAL_ATOMS.get(key)
    if got is None:
        got = _LITERAL_ATOMS[key] = _read_literal_atoms(lit)
    return got


_LITERAL_ATOMS: dict[str, tuple[list[tuple[str, int, tuple[str | None, ...]] | None], bool]] = {}


def _read_literal_atoms(lit: Any) -> tuple[list[tuple[str, int, tuple[str | None, ...]] | None], bool]:
    from clingo import ast
    from clingo.ast import ASTType, Sign

    if lit.ast_type == ASTType.Literal:
        atom = lit.atom
        kind = atom.ast_type
        if kind == ASTType.SymbolicAtom:
            return [_pattern(atom.symbol)], lit.sign != Sign.NoSign
        if kind in (ASTType.Comparison, ASTType.BooleanConstant):
            return [], False
        if kind == ASTType.TheoryAtom:
            return [None], True
    found: list[tuple[str, int, tuple[str | None, ...]] | None] = []

    class _Atoms(ast.Transformer):
        def visit_SymbolicAtom(self, node: Any) -> Any:  # noqa: N802 (clingo's visitor names)
            found.append(_pattern(node.symbol))
            return node

    _Atoms()(lit)
    return found, True


def _unify(a: tuple[str, int, tuple[str | None, ...]], b: tuple[str, int, tuple[str | None, ...]]) -> bool:
    return a[:2] == b[:2] and all(x is None or y is None or x == y for x, y in zip(a[2], b[2], strict=True))


def _decided_by_grounding(statements: Sequence[Any]) -> bool:
    """Whether grounding alone decides the program's answer set (seed 002, IV.C: "the stratified answer set").

    True for a normal program without constraints, choices, disjunctions, classical negation and
    directives other than ``#show p/n`` and ``#const``, whose negation (aggregates and conditional
    literals taken as negation) is stratified, rule by rule (a body literal depends on the rules
    whose head it unifies with, constants compared): its unique answer set is then the set of facts
    the grounder derives, and the shown atoms are read from the ground program without solving.
    Any other program is solved.
    """
    from clingo.ast import ASTType, Sign

    heads: list[tuple[str, int, tuple[str | None, ...]]] = []
    bodies: list[list[tuple[tuple[str, int, tuple[str | None, ...]], bool]]] = []  # (pattern, negative)
    skip = (ASTType.Program, ASTType.ShowSignature, ASTType.Definition, ASTType.Defined, ASTType.Comment)
    for stmt in statements:
        if stmt.ast_type in skip:
            continue
        if stmt.ast_type != ASTType.Rule:
            return False
        head = stmt.head
        if head.ast_type != ASTType.Literal or head.sign != Sign.NoSign or head.atom.ast_type != ASTType.SymbolicAtom:
            return False
        pattern = _pattern(head.atom.symbol)
        if pattern is None:
            return False
        body: list[tuple[tuple[str, int, tuple[str | None, ...]], bool]] = []
        for lit in stmt.body:
            found, negative = _literal_atoms(lit)
            for p in found:
                if p is None:
                    return False
                body.append((p, negative))
        heads.append(pattern)
        bodies.append(body)
    by_name: dict[tuple[str, int], list[int]] = {}
    for r, h in enumerate(heads):
        by_name.setdefault(h[:2], []).append(r)
    uses: list[set[int]] = [set() for _ in heads]  # rule -> the rules its body depends on
    negative_uses: list[tuple[int, int]] = []
    for r, body in enumerate(bodies):
        for p, negative in body:
            for r2 in by_name.get(p[:2], ()):
                if _unify(p, heads[r2]):
                    uses[r].add(r2)
                    if negative:
                        negative_uses.append((r, r2))
    for r, r2 in negative_uses:  # stratified: r2 must not depend on r
        seen, stack = {r2}, [r2]
        while stack:
            for nxt in uses[stack.pop()]:
                if nxt == r:
                    return False
                if nxt not in seen:
                    seen.add(nxt)
                    stack.append(nxt)
    return True


def _without_projection(stmt: Any) -> Any:
    """A rule with the anonymous variables of its positive body literals named (fresh names).

    The same rule (an anonymous variable of a positive literal is a variable of its own), but the
    grounder does not project the literal onto an auxiliary predicate: for a program of facts the
    projections are atoms and rules more to ground (seed 002, VI.A: the mapping time).
    """
    from clingo import ast
    from clingo.ast import ASTType, Sign

    if stmt.ast_type != ASTType.Rule:
        return stmt
    text = str(stmt)
    if not _ANONYMOUS.search(text):
        return stmt
    count = [0]

    class _Fresh(ast.Transformer):
        def visit_Variable(self, node: Any) -> Any:  # noqa: N802 (clingo's visitor names)
            if node.name != "_":
                return node
            while True:
                count[0] += 1
                name = f"_A{count[0]}"
                if name not in text:
                    return node.update(name=name)

    fresh = _Fresh()
    body = []
    for lit in stmt.body:
        if lit.ast_type == ASTType.Literal and lit.sign == Sign.NoSign and lit.atom.ast_type == ASTType.SymbolicAtom \
                and _ANONYMOUS.search(str(lit)):
            lit = fresh(lit)
        body.append(lit)
    return stmt.update(body=body)


_ANONYMOUS = re.compile(r"(?<![A-Za-z0-9_'])_(?![A-Za-z0-9_'])")


_CONSTRAINT = ("", -1, ())


def _statement_reads(stmt: Any) -> tuple[str, Any, list[Any], list[Any]]:
    """What a statement defines and reads, as atom patterns (:func:`_pattern`; None: cannot be told):
    (``show``, the signature, [], []) for ``#show p/n``; (``rule``, the head's pattern or None when it
    is not a plain atom, the atoms a head that is not one holds, the atoms its body and head
    conditions read); (``none``, ...) for a statement without atoms; else (``other``, ...)."""
    from clingo.ast import ASTType

    kind = stmt.ast_type
    if kind == ASTType.ShowSignature:
        return "show", (stmt.name, stmt.arity, (None,) * stmt.arity), [], []
    if kind in (ASTType.Program, ASTType.Comment, ASTType.Definition):
        return "none", None, [], []
    if kind != ASTType.Rule:
        return "other", None, [], []
    found = [p for lit in stmt.body for p in _literal_atoms(lit)[0]]
    head = stmt.head
    if head.ast_type == ASTType.Literal and head.atom.ast_type == ASTType.SymbolicAtom:
        return "rule", _pattern(head.atom.symbol), [], found
    if head.ast_type == ASTType.Literal and head.atom.ast_type == ASTType.BooleanConstant:
        return "rule", _CONSTRAINT, [], found  # an integrity constraint: defines nothing
    held = _literal_atoms(head)[0]  # a choice, disjunction, ...: defines and reads (conditions) its atoms
    return "rule", None, held, found + held


def _engine_prune(statements: Sequence[Any], engine: set[int], memo: dict[int, Any]) -> list[Any]:
    """The statements without the engine's rules nobody reads, and the engine's other rules
    restricted to the constants their predicates are read with.

    An atom is read when a rule file's rule mentions it, a kept engine rule's body reads it, or its
    predicate is shown; an engine rule for a predicate nothing reads is left out (the answer set
    restricted to the rest is the same, seed 002, IV.C).  When every literal that reads a predicate
    the engine defines has a constant at some argument (``tcommand(D, drive)``, ``tparam(G, object,
    O)``), the engine's rules for it only derive the atoms with those constants there (the variable
    replaced by each constant).  A predicate a rule file defines too is left as it is; nothing is
    changed when an atom cannot be told (a pool, ...) or a statement is other than a rule, ``#show
    p/n``, ``#program`` or ``#const``.  One step; :func:`_parsed_rules` repeats it to a fixpoint.
    """
    import clingo
    from clingo import ast
    from clingo.ast import ASTType

    class _Bind(ast.Transformer):
        def __init__(self, name: str, value: str) -> None:
            self.name, self.value = name, clingo.parse_term(value)

        def visit_Variable(self, node: Any) -> Any:  # noqa: N802
            return ast.SymbolicTerm(node.location, self.value) if node.name == self.name else node

    defined: dict[tuple[str, int], list[int]] = {}  # engine predicate -> its rules
    foreign: set[tuple[str, int]] = set()  # predicates rule files define
    reads: dict[tuple[str, int], list[tuple[str | None, ...]]] = {}  # by rule files, #show, kept engine rules
    engine_reads: dict[tuple[str, int], list[Any]] = {}  # engine predicate -> what its rules read
    for k, stmt in enumerate(statements):
        got = memo.get(id(stmt))  # (the caller keeps the statements alive)
        if got is None:
            got = memo[id(stmt)] = _statement_reads(stmt)
        kind, head, held, found = got
        if kind == "other" or any(p is None for p in (*held, *found)):
            return list(statements)
        if kind == "show":
            reads.setdefault(head[:2], []).append(head[2])
        elif kind == "rule" and id(stmt) in engine and head is not _CONSTRAINT:
            if head is None:
                return list(statements)
            defined.setdefault(head[:2], []).append(k)
            engine_reads.setdefault(head[:2], []).extend(found)
        elif kind == "rule":
            if head is not None:
                foreign.add(head[:2])
            foreign.update(p[:2] for p in held)
            for p in found:
                reads.setdefault(p[:2], []).append(p[2])
    todo = [sig for sig in engine_reads if sig in reads or sig in foreign]
    done = set(todo)
    while todo:  # the engine's predicates read, through the engine's rules
        for p in engine_reads[todo.pop()]:
            reads.setdefault(p[:2], []).append(p[2])
            if p[:2] in engine_reads and p[:2] not in done:
                done.add(p[:2])
                todo.append(p[:2])
    out: list[Any] = list(statements)
    for sig, rules in defined.items():
        if sig in foreign:
            continue
        patterns = reads.get(sig, [])
        constants = {i: {p[i] for p in patterns} for i in range(sig[1]) if all(p[i] is not None for p in patterns)}
        if patterns and not constants:
            continue
        for k in rules:
            copies = [statements[k]] if patterns else []
            for i, values in constants.items():
                arg = statements[k].head.atom.symbol.arguments[i]
                if arg.ast_type == ASTType.Variable:
                    copies = [_Bind(arg.name, v)(c) for c in copies for v in sorted(values)]
                    engine.update(id(c) for c in copies)  # (kept alive in out)
                elif memo[id(statements[k])][1][2][i] not in values:
                    copies = []  # a constant head argument nothing reads
            out[k] = copies
    return [s for item in out for s in (item if isinstance(item, list) else [item])]


def _parsed_rules(rule_files: dict[str, Path], logger: Callable[[Any, str], None]
                  ) -> tuple[list[Any], frozenset[str], bool]:
    """The engine and the rule files parsed once (clingo ASTs, locations kept for error messages),
    the parameter keys the rules read, and whether grounding alone decides the answer set
    (:func:`_decided_by_grounding`); parsed again when a file changes."""
    from clingo import ast

    paths = [_engine_path(), *rule_files.values()]
    key = (tuple(rule_files),) + tuple((str(p), st.st_mtime_ns, st.st_size) for p in paths for st in [p.stat()])
    hit = _PARSED.get(key)
    if hit is not None:
        return hit
    keys = _check_rules(rule_files)
    statements: list[Any] = []
    ast.parse_files([str(p) for p in paths], statements.append, logger=logger, message_limit=20)
    if len(_PARSED) > 32:
        _PARSED.clear()
        _LITERAL_ATOMS.clear()
    decided = _decided_by_grounding(statements)
    # comments carry no rules; anonymous variables of positive literals named (no projections)
    engine_file = str(paths[0])
    engine = {id(s) for s in statements if s.location.begin.filename == engine_file}  # the engine's statements
    program: list[Any] = list(statements)
    memo: dict[int, Any] = {}
    keep = [program]  # the statements memo's ids name stay alive
    for _ in range(8):  # a pruned rule reads with constants in turn (tcommand(N, drive): command(N, drive))
        again = _engine_prune(program, engine, memo)
        keep.append(again)
        if len(again) == len(program) and all(a is b for a, b in zip(again, program, strict=True)):
            break
        program = again
    out, part = [], ("base", 0)
    for stmt in program:  # comments carry no rules, a #program of the part already open no statements
        if stmt.ast_type == ast.ASTType.Program:
            if (stmt.name, len(stmt.parameters)) == part:
                continue
            part = (stmt.name, len(stmt.parameters))
        if stmt.ast_type != ast.ASTType.Comment:
            out.append(_without_projection(stmt))
    program = out
    _PARSED[key] = (program, keys, decided)
    return _PARSED[key]


_SHOWN_NAMES: dict[int, tuple[Sequence[Any], frozenset[str] | None]] = {}


def _shown_names(statements: Sequence[Any]) -> frozenset[str] | None:
    """The names of the predicates the rule program shows, when every shown atom is one of a
    ``#show p/n`` with n > 0 (what :func:`_shown_rows` cuts at), else None; read once a program."""
    from clingo.ast import ASTType

    got = _SHOWN_NAMES.get(id(statements))
    if got is not None and got[0] is statements:
        return got[1]
    names: set[str] | None = set()
    for stmt in statements:
        kind = stmt.ast_type
        if kind == ASTType.ShowSignature and names is not None and stmt.arity > 0 and stmt.positive:
            names.add(stmt.name)
        elif kind in (ASTType.ShowSignature, ASTType.ShowTerm):
            names = None
    if len(_SHOWN_NAMES) > 32:
        _SHOWN_NAMES.clear()
    _SHOWN_NAMES[id(statements)] = (statements, None if names is None else frozenset(names))
    return _SHOWN_NAMES[id(statements)][1]


def _load_rules(ctl: Any, statements: Sequence[Any]) -> None:
    """Add the parsed engine and rule files to a control."""
    from clingo import ast

    with ast.ProgramBuilder(ctl) as builder:
        for stmt in statements:
            builder.add(stmt)


class _Facts:
    """Ground-program observer (clingo's ``Observer`` protocol) that keeps the shown atoms and
    replaces the solver: it is registered only for programs grounding decides, and marks the
    step undecided when a shown atom is not a fact (then the program is solved)."""

    def __init__(self) -> None:
        self.shown: list[Any] = []
        self.undecided = False

    def output_atom(self, symbol: Any, atom: int) -> None:
        if atom:
            self.undecided = True
        self.shown.append(symbol)

    def output_term(self, symbol: Any, condition: Sequence[int]) -> None:
        self.undecided = True


_QUOTED = re.compile(r'("(?:[^"\\]|\\.)*")')
_PLAIN = re.compile(r'"[^"\\(),\n]*"')  # a string without what masks: text between strings has a comma


def _term_args(text: str) -> tuple[str, list[str]]:
    """``name(a,f(b,c),"x,y")`` -> ``("name", ["a", "f(b,c)", '"x,y"'])`` (a printed clingo term).

    Quoted strings are masked, the body split at its top-level commas (:func:`_split_masked`), and
    the strings put back; a one-tuple's trailing comma ends no argument.
    """
    open_at = text.find("(")
    if open_at < 0:
        return text, []
    name, body = text[:open_at], text[open_at + 1 : -1]
    if not body:
        return name, []
    strings = _QUOTED.findall(body) if '"' in body else []
    args = _split_masked(_QUOTED.sub('"', body) if strings else body)
    if len(args) > 1 and not args[-1]:
        args.pop()
    if strings:
        found = iter(strings)
        args = [_PLACEHOLDER.sub(lambda _: next(found), a) for a in args]
    return name, args


_PLACEHOLDER = re.compile('"')


def _text(term: str) -> str:
    """A printed term as plain text: strings unquoted, ``pose(X)`` as the slot name ``pose_X``."""
    if term.startswith('"'):
        return term[1:-1].replace('\\"', '"').replace("\\\\", "\\")
    if term.startswith("pose("):
        return f"pose_{_text(term[5:-1])}"
    return term


def _split_masked(body: str) -> list[str]:
    """The top-level comma-separated pieces of ``body``, a term's arguments without quoted strings."""
    if "(" not in body:
        return body.split(",")
    args: list[str] = []
    cur = ""
    depth = 0
    for j, piece in enumerate(body.split(",")):
        if j:
            if depth == 0:
                args.append(cur)
                cur = ""
            else:
                cur += ","
        cur += piece
        if "(" in piece or ")" in piece:
            depth += piece.count("(") - piece.count(")")
    args.append(cur)
    return args


def _split_bodies(bodies: list[str]) -> list[list[str]]:
    """:func:`_split_masked` of each body: split at every comma, and split again with the nesting
    counted where a body has more pieces than the first body has arguments (a nested term with a
    comma, such as ``safe_arm(p3,right)``; rare)."""
    n = len(_split_masked(bodies[0]))
    rows = [b.split(",") for b in bodies]
    for k, row in enumerate(rows):
        if len(row) != n:
            rows[k] = _split_masked(bodies[k])
    return rows


_BOUNDARIES: dict[frozenset[str], re.Pattern[str]] = {}


def _boundary(names: frozenset[str]) -> re.Pattern[str]:
    """Where one printed atom of the shown tuple ends and the next begins: ``),`` before one of ``names``
    and its parenthesis."""
    got = _BOUNDARIES.get(names)
    if got is None:
        if len(_BOUNDARIES) > 32:
            _BOUNDARIES.clear()
        alternatives = "|".join(sorted(map(re.escape, names), key=lambda n: (-len(n), n)))
        got = _BOUNDARIES[names] = re.compile(rf"\),(?=(?:{alternatives})\()")
    return got


def _shown_rows(symbols: Sequence[Any], names: frozenset[str] | None = None) -> dict[str, list[list[str]]]:
    """The shown atoms' printed arguments by predicate name, each predicate's rows sorted.

    The atoms are printed at once, as one tuple (one call into clingo instead of one per atom), the
    quoted strings masked where one holds a comma, a parenthesis or an escaped quote, and the text
    cut before every ``name(`` of a shown predicate that follows ``),``.  ``names``: the names of
    every shown atom, each with arguments (the program's ``#show p/n`` with n > 0); default: read
    from the symbols.  Every atom boundary is such a cut, so the cut is right when it gives as many
    atoms as there are symbols (a nested term named like a shown predicate cuts one more); else
    each atom is printed on its own.  The arguments are those :func:`_term_args` gives.
    """
    import clingo

    by: dict[str, list[list[str]]] = {}
    if not symbols:
        return by
    if names is None:
        named = {s.name for s in symbols if s.type == clingo.SymbolType.Function and s.name and s.positive
                 and s.arguments}
        names = frozenset(named) if all(s.type == clingo.SymbolType.Function and s.name in named
                                        and s.positive and s.arguments for s in symbols) else frozenset()
    pieces: list[str] = []
    strings: list[str] = []
    if names:
        text = str(clingo.Function("", symbols if isinstance(symbols, list) else list(symbols)))[1:-1]
        if len(symbols) == 1:
            text = text.removesuffix(",")
        if '"' in text and 2 * len(_PLAIN.findall(text)) != text.count('"'):  # a string with , ( ) or \\"
            strings = _QUOTED.findall(text)
            text = _QUOTED.sub('"', text)
        pieces = _boundary(names).split(text)
    if len(pieces) != len(symbols) or not pieces[-1].endswith(")"):
        for sym in symbols:  # not cut cleanly (an atom without arguments, a nested shown name): one at a time
            name, args = _term_args(str(sym))
            by.setdefault(name, []).append(args)
    else:
        pieces[-1] = pieces[-1][:-1]
        bodies: dict[str, list[str]] = {}
        firsts: dict[str, list[int]] = {}
        k = 0
        for piece in pieces:
            name, _, body = piece.partition("(")
            got = bodies.get(name)
            if got is None:
                got = bodies[name] = []
                firsts[name] = []
            got.append(body)
            if strings:
                firsts[name].append(k if '"' in body else -1)
                k += body.count('"')
        for name, items in bodies.items():
            rows = _split_bodies(items)
            if strings:  # put the quoted strings back
                for args, k in zip(rows, firsts[name], strict=True):
                    if k >= 0:
                        for j, a in enumerate(args):
                            if '"' in a:
                                parts = a.split('"')
                                a = parts[0]
                                for rest in parts[1:]:
                                    a += strings[k] + rest
                                    k += 1
                                args[j] = a
            by[name] = rows
    for rows in by.values():
        rows.sort()
    return by


def apply_rules(root: _Node, target: Target, rule_files: dict[str, Path] | None = None) -> RuleReport:
    """Rule-based tree manipulation (seed 002, IV.C), in place, with clingo.

    The target's rule files (``kb/program_rules/<rule>.lp``, or ``rule_files``) and the engine
    ``reasoner/encoding/tree_rules.lp`` are grounded with the preliminary program as facts; the one
    model of this stratified program lists every insertion and removal, which are then made in the
    tree: ``before``/``after`` an ingress (inside a wrapper when the ingress shares its seat or group),
    ``first``/``last`` in it, as an ``alternative`` candidate, or ``under`` a new inner node.  Rule
    dependencies must be declared (``depends_on``) and acyclic; the application order reported is a
    topological order of them.  Raises RuleError with the file and line of a rule file that clingo
    rejects, and for an undeclared or cyclic dependency.

    Seed 002, VI.A (the mapping time): the engine's rules nobody reads are not grounded
    (:func:`_engine_prune`), anonymous variables are not projected
    (:func:`_without_projection`), and when grounding alone decides the answer set
    (:func:`_decided_by_grounding`) the shown atoms are taken from the ground program by an observer
    that replaces the solver; they are read all at once (:func:`_shown_rows`).  The facts about the
    nodes reach clingo as terms, not as text to parse (:class:`_NodeFacts`).
    """
    import clingo

    t0 = time.perf_counter()
    files = dict(rule_files if rule_files is not None else target.rule_paths)
    messages: list[str] = []

    def logger(code: Any, message: str) -> None:
        messages.append(message)

    phases: dict[str, float] = {}
    try:
        statements, keys, decided = _parsed_rules(files, logger)
        ctl = clingo.Control(["--warn=none"], logger=logger, message_limit=20)
        observer = _Facts() if decided else None
        if observer is not None:  # grounding decides the answer set: no solver needed
            ctl.register_observer(observer, True)
        _load_rules(ctl, statements)
        t1 = time.perf_counter()
        phases["rules_load"] = t1 - t0
        text, node_facts = _split_facts(root, target, keys)
        t2 = time.perf_counter()
        phases["rules_facts"] = t2 - t1
        facts = _NodeFacts(node_facts)
        handover = _handover(facts)
        ctl.add("base", [], f"{text}\n{handover}")
        t3 = time.perf_counter()
        phases["rules_parse"] = t3 - t2
        ctl.ground([("base", [])], context=facts)
        if observer is not None and observer.undecided:  # a shown atom is not a fact: solve after all
            observer = None
            ctl = clingo.Control(["--warn=none"], logger=logger, message_limit=20)
            _load_rules(ctl, statements)
            ctl.add("base", [], f"{text}\n{handover}")
            ctl.ground([("base", [])], context=facts)
    except RuntimeError as exc:
        raise RuleError(_clingo_message(messages, exc)) from None
    t4 = time.perf_counter()
    phases["rules_ground"] = t4 - t3
    if observer is not None:
        shown = observer.shown
    else:
        models: list[Any] = []  # the stratified program has one model
        ctl.solve(on_model=lambda m: models.append(m.symbols(shown=True)))
        shown = models[0] if models else []
    t5 = time.perf_counter()
    phases["rules_solve"] = t5 - t4
    by = _shown_rows(shown, _shown_names(statements))
    t6 = time.perf_counter()
    phases["rules_read"] = t6 - t5
    free_on_reaper(ctl)  # the ground program is not needed any more: freed on the other core meanwhile
    del ctl
    phases["rules_free"] = time.perf_counter() - t6
    classes = {a[0]: a[1] for a in by.get("rule", [])}
    deps = tuple(sorted((a[0], a[1]) for a in by.get("depends_on", [])))
    consumes = tuple(sorted((a[0], a[1]) for a in by.get("consumes", [])))
    for a in by.get("cyclic", []):
        raise RuleError(f"{files.get(str(a[0]), str(a[0]))}:1: rule {a[0]} depends on itself "
                        "through depends_on: rule dependencies must be acyclic")
    for a in by.get("undeclared", []):
        r, r2 = a[0], a[1]
        raise RuleError(f"{files.get(r, r)}:1: rule {r} matches nodes that rule {r2} adds; declare "
                        f"depends_on({r}, {r2}).")
    order = _dependency_order(tuple(files), deps)
    applied = {a[0] for a in by.get("applied", [])}
    t7 = time.perf_counter()
    _assemble(root, target, by)
    phases["rules_assemble"] = time.perf_counter() - t7
    counts = Counter(rule for rule, _node in {(a[0], a[1]) for a in by.get("insert", [])})  # origin/2 from insert/5
    # in application order (then any other name, sorted): the same dict whatever the string hashing
    added = {r: counts[r] for r in (*order, *sorted(set(counts) - set(order))) if r in counts}
    removed: dict[str, int] = {}
    for a in by.get("remove", []):
        removed[a[0]] = removed.get(a[0], 0) + 1
    return RuleReport(
        loaded=tuple(files),
        classes=classes,
        order=order,
        applied=tuple(r for r in order if r in applied),
        added=added,
        removed=removed,
        depends_on=deps,
        consumes=consumes,
        seconds=time.perf_counter() - t0,
        phases=phases,
    )


def _clingo_message(messages: list[str], exc: Exception) -> str:
    """The first clingo message that names a rule file's line (:func:`reasoner.clingo_messages.located`)."""
    return located(messages) or f"rule files: {messages[0].strip() if messages else exc}"


def _dependency_order(rules: Sequence[str], deps: Sequence[tuple[str, str]]) -> tuple[str, ...]:
    """Rules in dependency order: a rule after every rule it depends on (ties: as the target lists them).

    The lexicographical topological order by the rules' ranks (Kahn's algorithm with a heap; a few
    rules: no graph library needed); rules on a dependency cycle are left out.
    """
    rank = {r: i for i, r in enumerate(rules)}
    after: dict[str, list[str]] = {r: [] for r in rules}
    indegree = dict.fromkeys(rules, 0)
    for a, b in dict.fromkeys(deps):  # a depends on b: b first
        if a in rank and b in rank:
            after[b].append(a)
            indegree[a] += 1
    ready = [(rank[r], r) for r in rules if indegree[r] == 0]
    heapq.heapify(ready)
    order: list[str] = []
    while ready:
        _, r = heapq.heappop(ready)
        order.append(r)
        for a in after[r]:
            indegree[a] -= 1
            if indegree[a] == 0:
                heapq.heappush(ready, (rank[a], a))
    return tuple(order)


def _assemble(root: _Node, target: Target, by: dict[str, list[Any]]) -> None:
    index: dict[str, _Node] = {}
    stack = [root]
    pop, extend = stack.pop, stack.extend
    while stack:  # every node by its id (ids are unique in a program)
        n = pop()
        index[n.id] = n
        for seat in n.seats:
            extend(seat)
    new: dict[str, _Node] = {}
    everything = dict(index)  # the tree's nodes and the added ones, by id

    def get(key: str) -> _Node:
        node = everything.get(key)
        if node is None:
            node = everything[key] = new[key] = _Node(key, key, "", origin="")
        return node

    for rule, sym, *_ in by.get("insert", []):
        get(sym).origin = rule
    for sym, c in by.get("new_command", []):
        get(sym).command = c
    for sym, k in by.get("new_kind", []):
        get(sym).kind = k
    for sym, m in by.get("new_manipulator", []):
        n = get(sym)
        n.manipulator = _text(m)
        n.params.setdefault("hand", n.manipulator)
    multi: dict[tuple[str, str], list[str]] = {}
    for sym, k, v in by.get("new_param", []):
        multi.setdefault((sym, k), []).append(_text(v))
    for (key, k), values in multi.items():
        new[key].params[k] = ",".join(sorted(values))
    pres: dict[str, list[Condition]] = {}
    for sym, pred, args in by.get("new_pre", []):
        parts = _term_args(args)[1] if args.startswith("(") else [args]
        pres.setdefault(sym, []).append(Condition(pred, tuple(_text(a) for a in parts)))
    for key, conds in pres.items():
        new[key].pre = Precondition(tuple(sorted(conds)))
    for sym, slot, var in by.get("new_reads", []):
        get(sym).reads.append((_text(slot), _text(var)))
    for sym, slot, var in by.get("new_writes", []):
        get(sym).writes.append((_text(slot), _text(var)))
    for n in new.values():
        if n.command is not None:
            if n.command not in target.commands:
                raise RuleError(
                    f"{target.rule_paths.get(n.origin, n.origin)}:1: rule {n.origin} adds a {n.command} "
                    f"leaf, a command the robot {target.name} does not have "
                    f"(known: {', '.join(sorted(target.commands))})"
                )
            man = target.manipulators.get(n.manipulator or "")
            n.resources = target.resources_of(n.command, man)
    for n in new.values():
        if n.command is not None:
            n.name = _leaf_name(n)
        elif n.kind == "handler":
            n.name = f"exception handling for {str(n.id)[len('handler('):-1]}"
    # texts and guards refer to nodes by id: resolve after all nodes exist
    for sym, prefix, about in by.get("new_text", []):
        n, topic = get(sym), get(about)
        n.params["text"] = f"{_text(prefix)} {topic.name.replace('_', ' ')}"
    for sym, about in by.get("new_topic", []):
        get(sym).topic = about
    for sym, about in by.get("new_guard", []):
        guarded = get(about)
        get(sym).pre = Precondition(guarded.pre.conditions, inverse=True)
        get(sym).rating = Rating("constant", -1.0)
    for n in new.values():
        if n.command in ("say", "display"):
            n.name = _leaf_name(n)
        elif n.kind == "handler":
            n.name = f"exception handling for {index[str(n.id)[len('handler('):-1]].name}" if str(
                n.id)[len("handler("):-1] in index else n.name
    # removals
    removed = {a[1] for a in by.get("remove", [])}
    if removed:
        for n in list(index.values()):
            if n.seats:
                seats, groups = [], []
                for seat, g in zip(n.seats, n.groups, strict=True):
                    kept = [c for c in seat if c.id not in removed]
                    if kept:
                        seats.append(kept)
                        groups.append(g)
                n.seats, n.groups = seats, groups
                for seat in seats:
                    for c in seat:
                        c.follows = [f for f in c.follows if f not in removed]
    # placements, ordered by rank then id so that the result is deterministic
    inserts = sorted(by.get("insert", []), key=lambda a: (int(a[4]), a[1]))
    unders: dict[str, list[tuple[int, _Node]]] = {}
    firsts: dict[str, list[tuple[int, _Node]]] = {}
    lasts: dict[str, list[tuple[int, _Node]]] = {}
    for _rule, sym, where, ingress, rank in inserts:
        node, at, r = get(sym), get(ingress), int(rank)
        w = where
        if w == "before":
            at.before.append((r, node))
        elif w == "after":
            at.after.append((r, node))
        elif w == "alternative":
            at.alternatives.append(node)
        elif w == "first":
            firsts.setdefault(at.id, []).append((r, node))
        elif w == "last":
            lasts.setdefault(at.id, []).append((r, node))
        elif w == "under":
            unders.setdefault(at.id, []).append((r, node))
        else:
            raise RuleError(f"{target.rule_paths.get(str(_rule), _rule)}:1: insert position {w!r} is not "
                            "before, after, first, last, alternative or under")
    for key, items in unders.items():
        parent = everything[key]
        for _, child in sorted(items, key=lambda x: x[0]):
            parent.add_seat([child])
    for key, items in firsts.items():
        parent = everything[key]
        items = sorted(items, key=lambda x: x[0])
        low = min(parent.groups, default=0)
        parent.seats[:0] = [[c] for _, c in items]
        parent.groups[:0] = [low - len(items) + i for i in range(len(items))]
    for key, items in lasts.items():
        parent = everything[key]
        for _, c in sorted(items, key=lambda x: x[0]):
            parent.add_seat([c], max(parent.groups, default=0) + 1)
    for n in new.values():
        if n.command is None and not n.seats:
            raise RuleError(f"{target.rule_paths.get(n.origin, n.origin)}:1: rule {n.origin} adds the inner "
                            f"node {n.id} without children (insert(..., under, {n.id}, K))")


# --- IV.D parallelisation ------------------------------------------------------------------------------


def _allowed_kinds(target: Target) -> tuple[set[tuple[str, str]], set[str], set[str]]:
    pairs: set[tuple[str, str]] = set()
    anything: set[str] = set()
    commenters: set[str] = set()
    for p in target.parallelisms:
        if p.with_ == "any":
            anything.add(p.kind)
        elif p.with_ == "topic":
            commenters.add(p.kind)
        else:
            pairs.add((p.kind, p.with_))
            pairs.add((p.with_, p.kind))
    return pairs, anything, commenters


@dataclass(slots=True)
class _Unit:
    seats: list[list[_Node]]
    core: _Node
    explicit: int | None
    resources: frozenset[str] = frozenset()


def _rank(item: tuple[int, _Node]) -> int:
    return item[0]


def _minus_rank(item: tuple[int, _Node]) -> int:
    return -item[0]


def parallelise(root: _Node, target: Target) -> int:
    """Parallelisation (seed 002, IV.D), in place; returns how many parallel groups were formed.

    In every inner node: an ingress and the nodes rules put before and after it form a unit; units
    of an explicit parallel group (from the macro operator) stay together while their exclusive
    resources are disjoint, else they are serialised (a robot with one manipulator); adjacent units
    are joined when every pair across them has disjoint exclusive resources, neither follows the
    other, and a declared parallelism allows their kinds.  A unit of several nodes inside a parallel
    group (or beside other candidates) becomes a wrapper node.  Commenting nodes (``with: topic``)
    then join their topic's group.
    """
    pairs, anything, commenters = _allowed_kinds(target)
    exclusive = target.exclusive
    formed = 0
    ids = _Ids()
    ids.n = _next_id(root)
    stack = [root]
    seen: set[int] = set()
    res_cache: dict[int, frozenset[str]] = {}

    own_cache: dict[tuple[str, ...], frozenset[str]] = {}

    def res(n: _Node) -> frozenset[str]:
        got = res_cache.get(id(n))
        if got is None:
            own = own_cache.get(n.resources)
            if own is None:
                own = own_cache[n.resources] = frozenset(r for r in n.resources if r in exclusive)
            if n.seats or n.before or n.after or n.alternatives:
                out = set(own)
                for seat in n.seats:
                    for c in seat:
                        out |= res(c)
                for _, b in n.before:
                    out |= res(b)
                for _, b in n.after:
                    out |= res(b)
                for a in n.alternatives:
                    out |= res(a)
                got = frozenset(out)
            else:
                got = own
            res_cache[id(n)] = got
        return got

    def kind_of(n: _Node) -> str:
        return n.command if (n.command and n.origin not in ("structure", "eo_mapping")) else n.kind

    def allowed(a: _Unit, b: _Unit) -> bool:
        if a.resources & b.resources:
            return False
        if a.core.id in b.core.follows or b.core.id in a.core.follows:
            return False
        ka, kb = kind_of(a.core), kind_of(b.core)
        return ka in anything or kb in anything or (ka, kb) in pairs

    def wrap(unit: _Unit) -> _Node:
        core = unit.core
        w = _Node(ids(), core.name, "block", origin="parallelisation", wraps=core.id, pre=core.pre,
                  rating=core.rating, follows=list(core.follows), source=None)
        for seat in unit.seats:
            w.add_seat(seat)
        core.follows = []
        return w

    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if node.seats:
            units: list[_Unit] = []
            for seat, g in zip(node.seats, node.groups, strict=True):
                core = seat[0]
                if not (core.before or core.after or core.alternatives):
                    # the common case: nothing inserted around the ingress, its seat is its unit
                    if len(seat) == 1:
                        units.append(_Unit([seat], core, g, res(core)))
                        continue
                    for c in seat:
                        if c.alternatives and c is not core:
                            c.alternatives = []
                    units.append(_Unit([list(seat)], core, g, frozenset().union(*(res(c) for c in seat))))
                    continue
                core_seat = [core, *seat[1:], *core.alternatives]
                chunk = [[b, *b.alternatives] for _, b in sorted(core.before, key=_rank)]
                chunk.append(core_seat)
                chunk += [[a, *a.alternatives] for _, a in sorted(core.after, key=_minus_rank)]
                for s in chunk:
                    for c in s:
                        if c.alternatives and c is not core:
                            c.alternatives = []
                core.before, core.after, core.alternatives = [], [], []
                if len(chunk) > 1 and len(core_seat) > 1:
                    # the ingress shares its seat with other candidates: its unit becomes one candidate
                    inner = [[core] if s is core_seat else s for s in chunk]
                    w = wrap(_Unit(inner, core, g))
                    unit = _Unit([[w, *core_seat[1:]]], w, g)
                else:
                    unit = _Unit(chunk, core, g)
                unit.resources = frozenset().union(*(res(c) for s in unit.seats for c in s))
                units.append(unit)
            # explicit groups: consecutive units with the same group number, serialised on conflicts
            groups: list[list[_Unit]] = []
            last_g: int | None = None
            for u in units:
                if groups and u.explicit == last_g:
                    ur = u.resources
                    current = groups[-1]
                    if not any(ur & v.resources for v in current):
                        current.append(u)
                        continue
                groups.append([u])
                last_g = u.explicit
            # declared parallelisms: greedy joining of adjacent groups
            merged: list[list[_Unit]] = []
            merged_res: list[frozenset[str]] = []  # the union of each merged group's resources
            for grp in groups:
                grp_res = frozenset().union(*(u.resources for u in grp)) if len(grp) > 1 else grp[0].resources
                if merged:
                    previous = merged[-1]
                    # every pair across disjoint <=> the unions disjoint (allowed's first test, at once)
                    if not (merged_res[-1] & grp_res) and all(allowed(a, b) for a in previous for b in grp) and not any(
                        kind_of(u.core) in commenters for u in grp + previous
                    ):
                        previous.extend(grp)
                        merged_res[-1] = merged_res[-1] | grp_res
                        continue
                merged.append(grp)
                merged_res.append(grp_res)
            seats: list[list[_Node]] = []
            gids: list[int] = []
            gid = 0
            for grp in merged:
                if len(grp) > 1:
                    for u in grp:
                        seats.append([wrap(u)] if len(u.seats) > 1 else u.seats[0])
                        gids.append(gid)
                    gid += 1
                else:
                    for s in grp[0].seats:
                        seats.append(s)
                        gids.append(gid)
                        gid += 1
            # commenters join their topic's group
            movers = [k for k, s in enumerate(seats) if len(s) == 1 and s[0].topic and kind_of(s[0]) in commenters]
            if movers:
                position = {s[0].id: k for k, s in enumerate(seats)}
                busy: dict[int, set[str]] = {}
                for s, g in zip(seats, gids, strict=True):
                    got = busy.get(g)
                    if got is None:
                        busy[g] = set(res(s[0]))
                    else:
                        got.update(res(s[0]))
                for k in movers:
                    c = seats[k][0]
                    if c.topic in position:
                        g = gids[position[c.topic]]
                        if not res(c) & busy[g]:
                            gids[k] = g
                            busy[g] |= res(c)
            # keep the seats of a group consecutive, groups in order of their first seat
            renumber: dict[int, int] = {}
            distinct = len(set(gids))
            if gids == sorted(gids):  # already so: number the groups 0, 1, ... (they are unless a commenter moved)
                node.seats = seats
                if gids[0] == 0 and gids[-1] == distinct - 1:
                    node.groups = gids
                else:
                    node.groups = [renumber.setdefault(g, len(renumber)) for g in gids]
            else:
                first_pos: dict[int, int] = {}
                for k, g in enumerate(gids):
                    first_pos.setdefault(g, k)
                order = sorted(range(len(seats)), key=lambda k: (first_pos[gids[k]], k))
                node.seats = [seats[k] for k in order]
                node.groups = [renumber.setdefault(gids[k], len(renumber)) for k in order]
            if distinct < len(gids):
                formed += sum(1 for v in Counter(node.groups).values() if v > 1)
        for seat in node.seats:
            for c in seat:
                if c.seats:  # a leaf has nothing to parallelise
                    stack.append(c)
    return formed


# --- the whole compilation -----------------------------------------------------------------------------


def precedence_tree(graph: Any) -> tuple[OperatorNode, Callable[[OperatorNode, frozenset[int], int], float]]:
    """The operator tree of a task precedence graph (seed 001, V) and a rating of orderings.

    Each graph node becomes a segment (the first demonstration's instance of it, so its EOs and hand
    come along); the root keeps the graph's precedences as a partial order.  The rating of an
    ordering candidate that does segment x after the set D is the number of demonstrated instances
    of x done right after exactly D (seed 001, V.B, Table II: the alternatives available).
    """
    chosen: dict[str, ManipulationSegment] = {}
    for inst in sorted(graph.instances, key=lambda i: (i.demo_index, i.start)):
        chosen.setdefault(inst.node, inst.segment)
    names = list(graph.nodes)
    # lay the chosen segments end to end in a topological order so they never look simultaneous
    import networkx as nx

    order = list(nx.lexicographical_topological_sort(graph.to_networkx(reduced=False)))
    segments, t = [], 0.0
    for name in order:
        seg = chosen[name]
        segments.append(replace(seg, label=name, start=t, end=t + max(seg.duration, 1e-3)))
        t += max(seg.duration, 1e-3) + 1.0
    macro = MacroOperator.from_segments(graph.task, "precedence graph", segments)
    tree = operator_tree(macro)
    position = {c.label: i for i, c in enumerate(tree.children)}
    prec = tuple(sorted((position[a], position[b]) for a, b in graph.precedences))
    tree = replace(tree, precedences=prec, parallel=())
    instances: dict[str, list[frozenset[str]]] = {}
    for inst in graph.instances:
        instances.setdefault(inst.node, []).append(inst.before)
    labels = [c.label for c in tree.children]

    def support(op: OperatorNode, done: frozenset[int], first: int) -> float:
        if op is not tree:
            return 1.0
        before = frozenset(labels[i] for i in done)
        return float(sum(1 for b in instances.get(labels[first], ()) if b == before))

    del names
    return tree, support


def compile_program(
    source: MacroOperator | OperatorNode | ManipulationSegment | Pick | Place | Any,
    target: Target | str,
    *,
    rules: bool = True,
    parallel: bool = True,
    rule_files: dict[str, Path] | None = None,
    max_orderings: int = 256,
) -> Program:
    """Compile a macro operator into a Flexible Program for a target robot (seed 002, IV, Fig. 2).

    source: a macro operator, one of its parts (segment, pick, place), an operator tree, or a task
        precedence graph (:class:`reasoner.precedence.PrecedenceGraph`; partially ordered).
    target: a :class:`kb.targets.Target` or its name (``dual-panda``, ``panda``, ``albert``).
    rules, parallel: switch off IV.C / IV.D (to inspect the preliminary program).
    Returns the program; ``stats`` holds node counts, the time of each step and the rule report.
    Raises CompileError for an operator the target cannot map, RuleError for a broken rule file.

    >>> from reasoner.program_compile import generated_macro
    >>> program = compile_program(generated_macro("approach", 5), "dual-panda")
    >>> program.root.kind, program.stats["mo_nodes"]
    ('program', 5)

    Python's cyclic garbage collector is paused while compiling (and restored after): the compiler
    allocates tens of thousands of short-lived, acyclic objects, and the collections they trigger
    traverse every live object, which grows faster than linearly with the operator (VI.A: mapping time).
    """
    collecting = gc.isenabled()
    gc.disable()
    try:
        return _compile(source, target, rules, parallel, rule_files, max_orderings)
    finally:
        if collecting:
            gc.enable()


def _compile(source: Any, target: Target | str, rules: bool, parallel: bool, rule_files: dict[str, Path] | None,
             max_orderings: int) -> Program:
    """:func:`compile_program`'s four steps."""
    t0 = time.perf_counter()
    tgt = load_target(target) if isinstance(target, str) else target
    support = None
    if hasattr(source, "precedences") and hasattr(source, "instances"):
        tree, support = precedence_tree(source)
    else:
        tree = operator_tree(source)
    name = tree.label
    times: dict[str, float] = {}
    root, first_id = _map_structure(tree, support, max_orderings, name)
    _annotate_positions(root)
    t1 = time.perf_counter()
    times["structure"] = t1 - t0
    map_elementary(root, tgt, first_id=first_id)
    t2 = time.perf_counter()
    times["eo_mapping"] = t2 - t1
    report = None
    if rules:
        report = apply_rules(root, tgt, rule_files)
    t3 = time.perf_counter()
    times["rules"] = t3 - t2
    if report is not None:
        times.update(report.phases)
    groups = parallelise(root, tgt) if parallel else 0
    if not parallel:
        _flatten_inserts(root)
    t4 = time.perf_counter()
    times["parallelisation"] = t4 - t3
    frozen, fp_nodes = root.frozen()
    t5 = time.perf_counter()
    times["freeze"] = t5 - t4
    man_names = {m.name for m in tgt.manipulators.values()}
    tree_pre, tree_post = _context(tree)
    post = tuple(c for c in _rename_hands(tree_post, tgt) if c.predicate != "holding")
    pre = tuple(c for c in _rename_hands(tree_pre, tgt) if c.predicate != "holding")
    # the environment model knows the places (objects must be localised): their slots start filled
    place_set: set[str] = set()
    for n in tree.walk():
        for conds in (n.pre, n.post):
            for c in conds:
                if c.predicate == "at" and len(c.args) == 2:
                    place_set.add(c.args[1])
        if n.kind == "transport" and n.target:
            place_set.add(n.target)
    places = sorted(place_set)
    program = Program(
        name=name,
        robot=tgt.name,
        root=frozen,
        database=tuple((f"pose_{p}", f"place:{p}") for p in places),
        pre=pre,
        post=post,
        stats={
            "mo_nodes": tree.size,
            "fp_nodes": fp_nodes,
            "seconds": times,
            "parallel_groups": groups,
            "manipulators": sorted(man_names),
            "rules": None if report is None else {
                "order": list(report.order),
                "applied": list(report.applied),
                "added": report.added,
                "removed": report.removed,
                "classes": report.classes,
                "consumes": [list(p) for p in report.consumes],
            },
        },
    )
    t6 = time.perf_counter()
    times["finish"] = t6 - t5
    times["total"] = t6 - t0
    return program


def _context(tree: OperatorNode) -> tuple[tuple[Condition, ...], tuple[Condition, ...]]:
    """The tree's context and effect: its own, else propagated from its nodes in depth-first order
    (seed 001, IV; a pick or an approach alone has no conditions of its own)."""
    if tree.pre or tree.post:
        return tree.pre, tree.post
    established: dict[Condition, bool] = {}
    pre: set[Condition] = set()
    for node in tree.walk():
        for c in node.pre:
            if c.atom not in established:
                pre.add(c)
        for c in node.post:
            established[c.atom] = c.holds
    return tuple(sorted(pre)), tuple(sorted(a if v else a.negated() for a, v in established.items()))


def _flatten_inserts(root: _Node) -> None:
    """Place rule insertions without parallelisation: befores/afters as plain seats beside the ingress."""
    for node in list(root.walk()):
        if not node.seats:
            continue
        seats, groups = [], []
        g = 0
        for seat in node.seats:
            core = seat[0]
            for _, b in sorted(core.before, key=lambda x: x[0]):
                seats.append([b, *b.alternatives])
                groups.append(g)
                g += 1
            seats.append(seat + core.alternatives)
            groups.append(g)
            g += 1
            for _, a in sorted(core.after, key=lambda x: -x[0]):
                seats.append([a, *a.alternatives])
                groups.append(g)
                g += 1
        node.seats, node.groups = seats, groups


# --- generated macro operators of Table I ------------------------------------------------------------

TABLE_I_KINDS = ("approach", "transport", "retreat", "pick", "place", "pick and place", "lay table")


def _eo(kind: str, hand: str, t: float, obj: str | None = None, **kw: Any) -> ElementaryOperator:
    length = kw.pop("length", 0.12)
    return ElementaryOperator(kind, hand, t, t + 0.5, obj, params=(("length", f"{length:.3f}"),), **kw)  # type: ignore[arg-type]


def _moves(n: int, hand: str, t: float, obj: str | None) -> tuple[ElementaryOperator, ...]:
    kinds = ("linear_move", "circular_move")
    return tuple(_eo(kinds[i % 2], hand, t + 0.5 * i, obj) for i in range(n))


def _pick(obj: str, place: str, hand: str, a: int, d: int, t: float) -> Pick:
    grasp = ElementaryOperator("grasp", hand, t + a * 0.5, t + a * 0.5 + 0.3, obj,
                               pre=(Condition("at", (obj, place)),),
                               post=(Condition("holding", (hand, obj)), Condition("at", (obj, place), False)))
    return Pick(_moves(a, hand, t, None), grasp, _moves(d, hand, t + a * 0.5 + 0.3, obj))


def _place(obj: str, goal: str, hand: str, a: int, d: int, t: float) -> Place:
    release = ElementaryOperator("release", hand, t + a * 0.5, t + a * 0.5 + 0.3, obj,
                                 pre=(Condition("holding", (hand, obj)),),
                                 post=(Condition("holding", (hand, obj), False), Condition("at", (obj, goal))))
    return Place(_moves(a, hand, t, obj), release, _moves(d, hand, t + a * 0.5 + 0.3, None))


def _split(total: int, parts: int) -> list[int]:
    base, extra = divmod(total, parts)
    return [base + (1 if i < extra else 0) for i in range(parts)]


def _segment(obj: str, place: str, goal: str, hand: str, moves: int, t: float) -> ManipulationSegment:
    """A pick and place of ``obj`` with ``moves`` move EOs in all (at least 5: a, d, t, a, d >= 1)."""
    a1, d1, tr, a2, d2 = _split(moves, 5)
    pick = _pick(obj, place, hand, a1, d1, t)
    ops = _moves(tr, hand, pick.end, obj)
    place_ = _place(obj, goal, hand, a2, d2, ops[-1].end if ops else pick.end)
    return ManipulationSegment(
        f"place_{obj}_at_{goal}", "place", obj, None, "transport", pick.start, place_.end, hand, pick, ops,
        place_, pre=(Condition("at", (obj, place)),), post=(Condition("at", (obj, goal)),
                                                              Condition("at", (obj, place), False)),
    )


def generated_macro(
    kind: str, nodes: int, *, hands: Sequence[str] = ("right",), objects: int | None = None
) -> OperatorNode:
    """A macro operator of one of Table I's kinds with exactly ``nodes`` operator nodes (seed 002, VI.A).

    kind: ``approach``, ``transport``, ``retreat`` (a dis-approach), ``pick``, ``place``,
    ``pick and place`` or ``lay table`` (several pick and place segments; with two ``hands`` they
    alternate).  The node count is met by the number of move EOs; a ``lay table`` MO gets
    ``objects`` pick and place segments (default: one per 45 nodes, at least 3); with several
    ``hands`` they are demonstrated in parallel, whose ``branch`` nodes come on top of ``nodes``.
    Raises ValueError when ``nodes`` is too small.
    """
    hand = hands[0]
    if kind in ("approach", "transport", "retreat"):
        if nodes < 2:
            raise ValueError(f"an {kind} needs at least 2 nodes")
        op_kind = {"approach": "approach", "transport": "transport", "retreat": "disapproach"}[kind]
        obj = "cup" if kind != "approach" else None
        moves = _moves(nodes - 1, hand, 0.0, obj)
        from kb.program import OperatorNode as _Op

        children = tuple(
            _Op(f"o{i + 1}", e.kind, f"{e.kind.replace('_', ' ')}", hand=hand, object=e.object, params=e.params)
            for i, e in enumerate(moves)
        )
        return _Op("o0", op_kind, kind, children, hand=hand, object="cup" if kind == "approach" else obj,
                   target="setting" if kind == "transport" else None)
    if kind == "pick":
        if nodes < 6:
            raise ValueError("a pick needs at least 6 nodes")
        a, d = _split(nodes - 4, 2)
        return operator_tree(_pick("cup", "storage", hand, a, d, 0.0))
    if kind == "place":
        if nodes < 6:
            raise ValueError("a place needs at least 6 nodes")
        a, d = _split(nodes - 4, 2)
        return operator_tree(_place("cup", "setting", hand, a, d, 0.0))
    if kind == "pick and place":
        if nodes < 16:
            raise ValueError("a pick and place needs at least 16 nodes")
        return operator_tree(_segment("cup", "storage", "setting", hand, nodes - 10, 0.0))
    if kind == "lay table":
        count = objects if objects is not None else max(3, (nodes - 1) // 45)
        if count < 1 or nodes - 1 < 15 * count:
            raise ValueError(f"laying the table with {count} objects needs at least {1 + 15 * count} nodes")
        per = _split(nodes - 1 - 10 * count, count)
        segments = []
        for i in range(count):
            # with k hands, k segments at a time: they overlap and form explicit parallel branches
            start = (i // len(hands)) * 100.0
            segments.append(_segment(f"object{i}", "storage", f"setting{i}", hands[i % len(hands)], per[i], start))
        return operator_tree(MacroOperator.from_segments("lay table", f"generated-{nodes}", segments))
    raise ValueError(f"unknown macro operator kind {kind!r}; known: {', '.join(TABLE_I_KINDS)}")
