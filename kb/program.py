"""Flexible Programs: robot programs as task trees instantiated at run time (seed 002, III.B).

A Flexible Program (FP) is a hierarchical network processed depth first, left to right.  *Leaves*
hold an action: a command to one of the robot's hardware abstractions (``move_arm``, ``close_hand``,
``say``, ...) or the call of another flexible program; their prospect is empty.  *Inner nodes* hold a
non-empty *prospect* of ``n > 0`` *seats*, each with ``m > 0`` *candidates*; the seats are arranged in
``p <= n`` *parallel groups* (consecutive seats with the same group number run at the same time).  At
run time one candidate is chosen per seat: first by its preconditions, then by its rating function.
Nodes fill parameter slots from a global database and store results in it, by named variables.

This module also holds :class:`OperatorNode`, the macro operator's hierarchy (seed 001, IV: task,
manipulation segments, pick / place, approach / dis-approach, elementary operators) in the form that
structure mapping (seed 002, IV.A) reads, with builders from the :mod:`kb.macro` records.

Everything is a frozen dataclass with a JSON round trip (``Program.to_json`` / ``Program.from_json``).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

from kb.macro import Condition, ElementaryOperator, MacroOperator, ManipulationSegment, Pick, Place

__all__ = [
    "PROGRAM_SCHEMA",
    "ProgramError",
    "Precondition",
    "Rating",
    "Action",
    "Seat",
    "ProgramNode",
    "Program",
    "OperatorNode",
    "operator_tree",
    "parallel_clusters",
]

PROGRAM_SCHEMA = "sous.program/1"
"""Version tag written into every program JSON; bump on an incompatible change."""

RatingFunction = Literal["constant", "duration"]

_new = object.__new__


class ProgramError(ValueError):
    """A program (or its JSON) is malformed; the message names the node and what was expected."""


def _pairs(items: Iterable[tuple[str, str]] | dict[str, str]) -> tuple[tuple[str, str], ...]:
    if isinstance(items, dict):
        items = items.items()
    return tuple(sorted((str(k), str(v)) for k, v in items))


@dataclass(frozen=True)
class Precondition:
    """A candidate's precondition ``Ppre`` (seed 002, III.B): a conjunction of condition literals.

    conditions: literals over the world (``at(cup, storage)``, ``visible(cup)``).
    inverse: the exception-handling guard of IV.C: true exactly when *not all* conditions hold.
    The empty precondition always holds (``inverse`` then never does).
    """

    conditions: tuple[Condition, ...] = ()
    inverse: bool = False

    @property
    def nil(self) -> bool:
        return not self.conditions

    def holds(self, facts: frozenset[Condition] | set[Condition]) -> bool:
        """Evaluate against a set of true atoms (closed world: an atom not in ``facts`` is false)."""
        every = all((c.atom in facts) == c.holds for c in self.conditions)
        return (not every) if (self.inverse and self.conditions) else every

    def __str__(self) -> str:
        text = " and ".join(str(c) for c in self.conditions) or "true"
        return f"not ({text})" if self.inverse else text

    def to_json(self) -> dict[str, Any]:
        return {"conditions": [str(c) for c in self.conditions], "inverse": self.inverse}

    @staticmethod
    def from_json(data: dict[str, Any]) -> Precondition:
        return Precondition(
            tuple(Condition.parse(c) for c in data.get("conditions", ())), bool(data.get("inverse", False))
        )


@dataclass(frozen=True)
class Rating:
    """A candidate's rating function ``R`` (seed 002, III.B): a continuous measure of applicability.

    function: ``constant`` (rating = ``value``; e.g. how many demonstrations showed this ordering)
        or ``duration`` (rating = ``value`` minus the candidate's expected duration on the robot, so
        the quicker candidate wins).
    """

    function: RatingFunction = "constant"
    value: float = 0.0

    def to_json(self) -> dict[str, Any]:
        return {"function": self.function, "value": self.value}

    @staticmethod
    def from_json(data: dict[str, Any]) -> Rating:
        function = data.get("function", "constant")
        if function not in ("constant", "duration"):
            raise ProgramError(f"rating function {function!r} is not one of constant, duration")
        return Rating(function, float(data.get("value", 0.0)))


@dataclass(frozen=True)
class Action:
    """A leaf's action (seed 002, III.B): a command to a hardware abstraction, or another program.

    command: ``move_arm``, ``open_hand``, ``close_hand``, ``localise``, ``drive``, ``say``,
        ``display``, ``allocate``, ``release``, ``locking``, ``stop``, ``wait``, or ``call``.
    params: the command's parameters as sorted pairs (``("hand", "right")``, ``("goal", "cup")``).
    program: for ``call``, the name of the flexible program to run.
    """

    command: str
    params: tuple[tuple[str, str], ...] = ()
    program: str | None = None

    def param(self, key: str, default: str | None = None) -> str | None:
        return dict(self.params).get(key, default)

    @classmethod
    def make(cls, command: str, params: tuple[tuple[str, str], ...], program: str | None) -> Action:
        """``Action(command, params, program)`` without the frozen dataclass's ``__init__`` (see
        :meth:`ProgramNode.make`)."""
        action = _new(cls)
        action.__dict__.update(command=command, params=params, program=program)
        return action

    def to_json(self) -> dict[str, Any]:
        data: dict[str, Any] = {"command": self.command, "params": dict(self.params)}
        if self.program is not None:
            data["program"] = self.program
        return data

    @staticmethod
    def from_json(data: dict[str, Any]) -> Action:
        return Action(str(data["command"]), _pairs(data.get("params", {})), data.get("program"))


@dataclass(frozen=True)
class Seat:
    """A seat of an inner node's prospect: one or more candidates, exactly one chosen at run time.

    group: the parallel group (seats with the same number, consecutive, run at the same time).
    """

    candidates: tuple[ProgramNode, ...]
    group: int = 0

    @classmethod
    def make(cls, candidates: tuple[ProgramNode, ...], group: int) -> Seat:
        """``Seat(candidates, group)`` without the frozen dataclass's ``__init__`` (see
        :meth:`ProgramNode.make`)."""
        seat = _new(cls)
        seat.__dict__.update(candidates=candidates, group=group)
        return seat

    def to_json(self) -> dict[str, Any]:
        return {"group": self.group, "candidates": [c.to_json() for c in self.candidates]}

    @staticmethod
    def from_json(data: dict[str, Any]) -> Seat:
        return Seat(tuple(ProgramNode.from_json(c) for c in data["candidates"]), int(data.get("group", 0)))


@dataclass(frozen=True)
class ProgramNode:
    """A node of a Flexible Program (seed 002, III.B); it is a candidate of its parent's seat.

    id: unique within the program.
    name: what it does, for people (``pick cup``, ``open right hand``).
    kind: the operator it comes from (``task``, ``segment``, ``pick``, ``approach``, ``grasp``,
        ``ordering`` for the nodes structure mapping adds to keep precedences) or, for leaves added
        by rules, the command.
    action: the leaf's action (None for inner nodes).
    seats: the inner node's prospect (empty for leaves).
    pre, rating: precondition and rating function of this node as a candidate.
    reads: ``(slot, variable)``: parameter slots filled from the global database before the action.
    writes: ``(result, variable)``: results stored into the database afterwards.
    resources: physical components the action uses (``right_arm``, ``camera``); leaves only.
    effects: condition literals the action establishes that the robot cannot observe by itself
        (interaction operators such as pouring); the symbolic robot applies them.
    origin: what created the node: ``structure`` (IV.A), ``eo_mapping`` (IV.B), a rule's name (IV.C)
        or ``parallelisation`` (IV.D, wrapper nodes).
    source: the id of the macro-operator node it maps, if any.
    follows: ids of earlier sibling nodes it must come after (precedences kept from the macro
        operator; parallelisation never groups a node with one it follows).
    wraps: for a wrapper node (IV.C/IV.D), the id of the node it wraps.
    """

    id: str
    name: str
    kind: str
    action: Action | None = None
    seats: tuple[Seat, ...] = ()
    pre: Precondition = Precondition()
    rating: Rating = Rating()
    reads: tuple[tuple[str, str], ...] = ()
    writes: tuple[tuple[str, str], ...] = ()
    resources: tuple[str, ...] = ()
    effects: tuple[Condition, ...] = ()
    origin: str = "structure"
    source: str | None = None
    follows: tuple[str, ...] = ()
    wraps: str | None = None

    def __post_init__(self) -> None:
        if self.action is None and not self.seats:
            raise ProgramError(f"node {self.id} ({self.name}): an inner node needs at least one seat")
        if self.action is not None and self.seats:
            raise ProgramError(f"node {self.id} ({self.name}): a leaf has an action and no seats")
        for seat in self.seats:
            if not seat.candidates:
                raise ProgramError(f"node {self.id} ({self.name}): every seat needs at least one candidate")

    @classmethod
    def make(cls, fields: dict[str, Any]) -> ProgramNode:
        """``ProgramNode(**fields)`` with every field given, checked the same way, without the frozen
        dataclass's field-by-field ``__init__`` (a compiler builds thousands of nodes; seed 002, VI.A)."""
        node = _new(cls)
        node.__dict__.update(fields)
        node.__post_init__()
        return node

    @property
    def leaf(self) -> bool:
        return self.action is not None

    @property
    def command(self) -> str | None:
        return self.action.command if self.action is not None else None

    def param(self, key: str, default: str | None = None) -> str | None:
        return self.action.param(key, default) if self.action is not None else default

    @property
    def groups(self) -> tuple[tuple[Seat, ...], ...]:
        """The seats as parallel groups, in execution order (consecutive seats of equal group)."""
        out: list[list[Seat]] = []
        last: int | None = None
        for seat in self.seats:
            if out and seat.group == last:
                out[-1].append(seat)
            else:
                out.append([seat])
            last = seat.group
        return tuple(tuple(g) for g in out)

    def walk(self) -> Iterator[ProgramNode]:
        """This node and every candidate below it, depth first, left to right."""
        stack = [self]
        while stack:
            node = stack.pop()
            yield node
            for seat in reversed(node.seats):
                stack.extend(reversed(seat.candidates))

    def resource_set(self) -> frozenset[str]:
        """Every resource a leaf at or below this node uses (over all candidates)."""
        return frozenset(r for n in self.walk() for r in n.resources)

    def to_json(self) -> dict[str, Any]:
        data: dict[str, Any] = {"id": self.id, "name": self.name, "kind": self.kind, "origin": self.origin}
        if self.action is not None:
            data["action"] = self.action.to_json()
        if self.seats:
            data["seats"] = [s.to_json() for s in self.seats]
        if not self.pre.nil:
            data["pre"] = self.pre.to_json()
        if self.rating != Rating():
            data["rating"] = self.rating.to_json()
        for key in ("reads", "writes"):
            if getattr(self, key):
                data[key] = [list(p) for p in getattr(self, key)]
        if self.resources:
            data["resources"] = list(self.resources)
        if self.effects:
            data["effects"] = [str(c) for c in self.effects]
        if self.source is not None:
            data["source"] = self.source
        if self.follows:
            data["follows"] = list(self.follows)
        if self.wraps is not None:
            data["wraps"] = self.wraps
        return data

    @staticmethod
    def from_json(data: dict[str, Any]) -> ProgramNode:
        try:
            return ProgramNode(
                id=str(data["id"]),
                name=str(data.get("name", data["id"])),
                kind=str(data.get("kind", "")),
                action=Action.from_json(data["action"]) if "action" in data else None,
                seats=tuple(Seat.from_json(s) for s in data.get("seats", ())),
                pre=Precondition.from_json(data["pre"]) if "pre" in data else Precondition(),
                rating=Rating.from_json(data["rating"]) if "rating" in data else Rating(),
                reads=tuple((str(a), str(b)) for a, b in data.get("reads", ())),
                writes=tuple((str(a), str(b)) for a, b in data.get("writes", ())),
                resources=tuple(str(r) for r in data.get("resources", ())),
                effects=tuple(Condition.parse(c) for c in data.get("effects", ())),
                origin=str(data.get("origin", "structure")),
                source=data.get("source"),
                follows=tuple(str(f) for f in data.get("follows", ())),
                wraps=data.get("wraps"),
            )
        except KeyError as exc:
            raise ProgramError(f"program node {data.get('id', '?')}: missing key {exc}") from None


@dataclass(frozen=True)
class Program:
    """A Flexible Program for one robot (seed 002, III.B), compiled from a macro operator (IV).

    name: the program's name (the task).
    robot: the target system it was compiled for (``kb/targets/<robot>.yaml``).
    root: the root node.
    database: initial variables of the global database, as sorted pairs.
    pre, post: the macro operator's context and effect, with hands named as the robot's; ``post`` is
        what the final-state check compares with.
    subprograms: further programs that ``call`` leaves may run, by name.
    stats: compilation figures (node counts, time per step, rules applied).
    """

    name: str
    robot: str
    root: ProgramNode
    database: tuple[tuple[str, str], ...] = ()
    pre: tuple[Condition, ...] = ()
    post: tuple[Condition, ...] = ()
    subprograms: tuple[Program, ...] = ()
    stats: dict[str, Any] = field(default_factory=dict, compare=False)

    def nodes(self) -> Iterator[ProgramNode]:
        return self.root.walk()

    @property
    def size(self) -> int:
        """Number of nodes, counting every candidate (Table I's "#nodes FP")."""
        return sum(1 for _ in self.root.walk())

    def node(self, node_id: str) -> ProgramNode:
        for n in self.root.walk():
            if n.id == node_id:
                return n
        raise KeyError(node_id)

    def parents(self) -> dict[str, ProgramNode]:
        """The parent of every node but the root, by id."""
        out: dict[str, ProgramNode] = {}
        for n in self.root.walk():
            for seat in n.seats:
                for c in seat.candidates:
                    out[c.id] = n
        return out

    def subprogram(self, name: str) -> Program:
        for p in self.subprograms:
            if p.name == name:
                return p
        raise KeyError(name)

    def to_json(self) -> dict[str, Any]:
        return {
            "schema": PROGRAM_SCHEMA,
            "name": self.name,
            "robot": self.robot,
            "database": dict(self.database),
            "pre": [str(c) for c in self.pre],
            "post": [str(c) for c in self.post],
            "root": self.root.to_json(),
            "subprograms": [p.to_json() for p in self.subprograms],
            "stats": self.stats,
        }

    @staticmethod
    def from_json(data: dict[str, Any]) -> Program:
        schema = data.get("schema")
        if schema != PROGRAM_SCHEMA:
            raise ProgramError(f"program schema {schema!r} is not {PROGRAM_SCHEMA!r}")
        try:
            return Program(
                name=str(data["name"]),
                robot=str(data["robot"]),
                root=ProgramNode.from_json(data["root"]),
                database=_pairs(data.get("database", {})),
                pre=tuple(Condition.parse(c) for c in data.get("pre", ())),
                post=tuple(Condition.parse(c) for c in data.get("post", ())),
                subprograms=tuple(Program.from_json(p) for p in data.get("subprograms", ())),
                stats=dict(data.get("stats", {})),
            )
        except KeyError as exc:
            raise ProgramError(f"program: missing key {exc}") from None


# --- the macro operator's hierarchy, as structure mapping reads it ---------------------------------


@dataclass(frozen=True)
class OperatorNode:
    """A node of a macro operator's hierarchy (seed 001, IV; the source tree of seed 002, IV.A).

    kind: ``task`` (the MO), ``branch`` (one hand's segments inside an explicit parallel group),
        ``segment``, ``pick``, ``place``, ``approach``, ``disapproach``, ``transport``, or an
        elementary operator's kind (``linear_move``, ``circular_move``, ``grasp``, ``release``,
        ``pour``, ``tool_use``, ``device``).
    label: its name (a segment's label, ``approach cup``).
    children: the successors ``M``.
    precedences: ``N`` as pairs of child indices; None when the children are fully ordered.
    parallel: explicit parallel groups of child indices (children observed at the same time).
    hand: the demonstrating hand; object: the object manipulated; target: where it goes (a support
        object or a place), for segments and places.
    params: further parameters (an EO's ``length``, ``radius``, ``goal``, ``grasp``).
    pre, post: conditions before and after (seed 001, IV).
    """

    id: str
    kind: str
    label: str
    children: tuple[OperatorNode, ...] = ()
    precedences: tuple[tuple[int, int], ...] | None = None
    parallel: tuple[tuple[int, ...], ...] = ()
    hand: str | None = None
    object: str | None = None
    target: str | None = None
    params: tuple[tuple[str, str], ...] = ()
    pre: tuple[Condition, ...] = ()
    post: tuple[Condition, ...] = ()

    @property
    def size(self) -> int:
        """Number of nodes in this subtree (Table I's "#nodes MO")."""
        count, stack = 0, [self]
        while stack:
            node = stack.pop()
            count += 1
            stack.extend(node.children)
        return count

    def walk(self) -> Iterator[OperatorNode]:
        stack = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children))


class _Ids:
    def __init__(self) -> None:
        self.n = 0

    def __call__(self) -> str:
        self.n += 1
        return f"o{self.n - 1}"


def _eo_node(eo: ElementaryOperator, ids: _Ids) -> OperatorNode:
    return OperatorNode(
        ids(),
        eo.kind,
        f"{eo.kind.replace('_', ' ')}" + (f" {eo.object}" if eo.object else ""),
        hand=eo.hand,
        object=eo.object,
        target=eo.target,
        params=eo.params,
        pre=eo.pre,
        post=eo.post,
    )


def _moves(kind: str, label: str, eos: Sequence[ElementaryOperator], ids: _Ids, **kw: Any) -> OperatorNode:
    node_id = ids()
    children = tuple(_eo_node(e, ids) for e in eos)
    return OperatorNode(node_id, kind, label, children, **kw)


def _target_of(release: ElementaryOperator, fallback: str | None) -> str | None:
    for c in release.post:
        if c.holds and c.predicate in ("on", "at", "in") and c.args and c.args[0] == release.object:
            return c.args[1]
    return fallback


def _pick_node(pick: Pick, ids: _Ids) -> OperatorNode:
    node_id = ids()
    obj, hand = pick.grasp.object, pick.grasp.hand
    children = []
    if pick.approach:
        children.append(_moves("approach", f"approach {obj}", pick.approach, ids, hand=hand, object=obj))
    children.append(_eo_node(pick.grasp, ids))
    if pick.disapproach:
        children.append(_moves("disapproach", f"lift {obj}", pick.disapproach, ids, hand=hand, object=obj))
    return OperatorNode(node_id, "pick", f"pick {obj}", tuple(children), hand=hand, object=obj)


def _place_node(place: Place, ids: _Ids, target: str | None) -> OperatorNode:
    node_id = ids()
    obj, hand = place.release.object, place.release.hand
    target = _target_of(place.release, target)
    children = []
    if place.approach:
        children.append(
            _moves("approach", f"approach {target}", place.approach, ids, hand=hand, object=obj, target=target)
        )
    children.append(_eo_node(place.release, ids))
    if place.disapproach:
        children.append(
            _moves("disapproach", f"retreat from {target}", place.disapproach, ids, hand=hand, object=obj,
                   target=target)
        )
    return OperatorNode(node_id, "place", f"place {obj}", tuple(children), hand=hand, object=obj,
                        target=target)


def _segment_node(seg: ManipulationSegment, ids: _Ids) -> OperatorNode:
    node_id = ids()
    children: list[OperatorNode] = []
    target = seg.target
    if seg.place is not None:
        target = _target_of(seg.place.release, target)
    if seg.pick is not None:
        children.append(_pick_node(seg.pick, ids))
    if seg.operations:
        children.append(_moves("transport", f"transport {seg.object}", seg.operations, ids, hand=seg.hand,
                               object=seg.object, target=target))
    if seg.place is not None:
        children.append(_place_node(seg.place, ids, target))
    return OperatorNode(node_id, "segment", seg.label, tuple(children), hand=seg.hand, object=seg.object,
                        target=target, pre=seg.pre, post=seg.post)


def parallel_clusters(segments: Sequence[ManipulationSegment]) -> list[list[ManipulationSegment]]:
    """Group time-ordered segments into clusters that overlap in time (explicit parallel operations).

    Segments of different hands that overlap in time were demonstrated in parallel (seed 001, VI,
    two-hand demonstrations); a cluster is a maximal run of segments each overlapping the run so far.
    """
    clusters: list[list[ManipulationSegment]] = []
    end = -float("inf")
    for seg in sorted(segments, key=lambda s: (s.start, s.end)):
        if clusters and seg.start < end - 1e-9 and any(s.hand != seg.hand for s in clusters[-1] + [seg]):
            clusters[-1].append(seg)
            end = max(end, seg.end)
        else:
            clusters.append([seg])
            end = seg.end
    return clusters


def operator_tree(
    item: MacroOperator | ManipulationSegment | Pick | Place | OperatorNode,
) -> OperatorNode:
    """The hierarchy of a macro operator (or of one segment, pick or place) as an OperatorNode tree.

    Seed 001, IV: task -> segments -> pick / transport / place -> approach, grasp or release,
    dis-approach -> elementary moves.  Segments that overlap in time with different hands become an
    explicit parallel group of ``branch`` nodes, one per hand, each holding that hand's segments in
    order.  Node ids are ``o0, o1, ...`` in depth-first order.
    """
    if isinstance(item, OperatorNode):
        return item
    ids = _Ids()
    if isinstance(item, Pick):
        return _pick_node(item, ids)
    if isinstance(item, Place):
        return _place_node(item, ids, None)
    if isinstance(item, ManipulationSegment):
        return _segment_node(item, ids)
    root_id = ids()
    children: list[OperatorNode] = []
    parallel: list[tuple[int, ...]] = []
    for cluster in parallel_clusters(item.segments):
        if len(cluster) == 1:
            children.append(_segment_node(cluster[0], ids))
            continue
        hands = sorted({s.hand or "" for s in cluster})
        first = len(children)
        for hand in hands:
            branch_id = ids()
            segs = tuple(_segment_node(s, ids) for s in cluster if (s.hand or "") == hand)
            children.append(OperatorNode(branch_id, "branch", f"{hand} hand", segs, hand=hand or None))
        parallel.append(tuple(range(first, len(children))))
    return OperatorNode(root_id, "task", item.task or item.demo or "task", tuple(children),
                        parallel=tuple(parallel), pre=item.pre, post=item.post)

