"""Hierarchical task representation learned from demonstrations (seed 001, section IV).

A demonstration becomes a sequence of *elementary operators* (EOs: moves, grasps, releases,
object interactions); EOs are grouped into *pick* (approach, grasp, dis-approach) and *place*
(approach, release, dis-approach) actions (Fig. 2); a pick, the basic operations while the object
is held (transport, pouring, tool use, device handling) and the place form a closed *manipulation
segment* (Fig. 3); the sequence of segments is a *macro operator* (MO) whose context (pre-conditions)
and effect (post-conditions) are propagated up from the segments' own conditions.

Conditions are first-order literals over symbolic relations (``on(cup, saucer)``,
``in(water, glass)``, ``at(plate, setting)``, ``state(tomato, cut)``,
``opening_angle(door, 90)``).  Generalisation (section IV) drops metric positions (only symbolic
relations are ever stored) and replaces object names by their types (:meth:`Condition.generalised`).

This module also holds the persistent *task library* (section V): tasks, each with one or more
precedence graphs built from the MOs of equal conditions, stored as one RDF Turtle file per task.
Which graph a new MO joins is decided by :func:`reasoner.precedence.integrate`; this module only
stores what the reasoner decided (kb sits below reasoner).
"""

from __future__ import annotations

import os
import re
import tempfile
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Literal

__all__ = [
    "Condition",
    "ElementaryOperator",
    "Pick",
    "Place",
    "ManipulationSegment",
    "MacroOperator",
    "propagate_conditions",
    "TaskGraph",
    "Task",
    "TaskLibrary",
    "LibraryError",
    "TASKS",
]

EOKind = Literal["linear_move", "circular_move", "grasp", "release", "pour", "tool_use", "device"]
SegmentKind = Literal["transport", "device", "tool"]
"""Manipulation classes of seed 001, Fig. 1: transport (pick & place), device handling, tool handling."""


class LibraryError(ValueError):
    """A task library directory or file is unreadable or inconsistent; the message names the file."""


_CONDITION_RE = re.compile(r"^\s*(not\s+)?([A-Za-z_][\w-]*)\((.*)\)\s*$")


@dataclass(frozen=True, order=True)
class Condition:
    """A first-order literal ``predicate(arg, ...)``, negated when ``holds`` is False (seed 001, IV).

    predicate: the relation (``on``, ``in``, ``inside``, ``at``, ``state``, ``opening_angle``,
        ``holding``, ``done``).
    args: its arguments: object names (or types, once generalised), places, state words, numbers.
    holds: False for a negative literal (``not on(cup, saucer)``), used in post-conditions to say
        that a relation stops holding.
    """

    predicate: str
    args: tuple[str, ...]
    holds: bool = True

    def __str__(self) -> str:
        text = f"{self.predicate}({', '.join(self.args)})"
        return text if self.holds else f"not {text}"

    @property
    def atom(self) -> Condition:
        """The positive atom of this literal."""
        return self if self.holds else replace(self, holds=True)

    def negated(self) -> Condition:
        return replace(self, holds=not self.holds)

    def generalised(self, types: Mapping[str, str]) -> Condition:
        """Replace object names by their types (section IV: generalisation of object types)."""
        return replace(self, args=tuple(types.get(a, a) for a in self.args))

    @staticmethod
    def parse(text: str) -> Condition:
        """Read ``on(cup, saucer)`` or ``not on(cup, saucer)``; raises ValueError if malformed."""
        match = _CONDITION_RE.match(text)
        if not match:
            raise ValueError(f"condition {text!r} is not of the form 'predicate(arg, ...)'")
        args = tuple(a.strip() for a in match.group(3).split(",") if a.strip())
        return Condition(match.group(2), args, holds=match.group(1) is None)


def _conditions(items: Iterable[Condition]) -> tuple[Condition, ...]:
    return tuple(sorted(set(items)))


@dataclass(frozen=True)
class ElementaryOperator:
    """An elementary operator (EO, seed 001, III): a primitive the robot implements.

    kind: ``linear_move`` / ``circular_move`` (move types), ``grasp`` / ``release`` (grasp types),
        ``pour`` / ``tool_use`` / ``device`` (object interactions found during a grasp).
    hand: the demonstrating hand (``left``, ``right``).
    start, end: seconds from the start of the demonstration.
    object: the object grasped, released or held (None for a free-hand move).
    target: the object interacted with (the glass poured into), if any.
    params: further parameters as sorted pairs (``("length", "0.31")``, ``("radius", "0.12")``).
    pre, post: conditions before and after the EO, from the observed scene.
    """

    kind: EOKind
    hand: str
    start: float
    end: float
    object: str | None = None
    target: str | None = None
    params: tuple[tuple[str, str], ...] = ()
    pre: tuple[Condition, ...] = ()
    post: tuple[Condition, ...] = ()

    @property
    def duration(self) -> float:
        return self.end - self.start


@dataclass(frozen=True)
class Pick:
    """A pick action (seed 001, Fig. 2): approach moves, one grasp, dis-approach moves."""

    approach: tuple[ElementaryOperator, ...]
    grasp: ElementaryOperator
    disapproach: tuple[ElementaryOperator, ...]

    @property
    def start(self) -> float:
        return self.approach[0].start if self.approach else self.grasp.start

    @property
    def end(self) -> float:
        return self.disapproach[-1].end if self.disapproach else self.grasp.end

    @property
    def operators(self) -> tuple[ElementaryOperator, ...]:
        return (*self.approach, self.grasp, *self.disapproach)


@dataclass(frozen=True)
class Place:
    """A place action, analogous to a pick (seed 001, IV): approach, release, dis-approach."""

    approach: tuple[ElementaryOperator, ...]
    release: ElementaryOperator
    disapproach: tuple[ElementaryOperator, ...]

    @property
    def start(self) -> float:
        return self.approach[0].start if self.approach else self.release.start

    @property
    def end(self) -> float:
        return self.disapproach[-1].end if self.disapproach else self.release.end

    @property
    def operators(self) -> tuple[ElementaryOperator, ...]:
        return (*self.approach, self.release, *self.disapproach)


@dataclass(frozen=True)
class ManipulationSegment:
    """A closed manipulation segment (seed 001, Fig. 3): pick, basic operations, place.

    label: the segment's name, ``verb_object[_preposition_target]`` (``place_cup_onto_saucer``,
        ``pour_bottle_into_glass``), or the dataset's label for a segment list (``cut_tomato``).
    action, object, target: the parsed label: verb, manipulated object, optional target object.
    kind: manipulation class (Fig. 1): ``transport``, ``device`` or ``tool``.
    start, end: seconds from the start of the demonstration.
    hand: the demonstrating hand, when known (recorded traces); None for segment lists.
    pick, operations, place: the EO hierarchy (recorded traces only; None/() for segment lists,
        which record no hand motion).
    pre, post: conditions at the segment's start and end (propagated from its EOs).
    path_length: length of the hand path in metres (0 when not recorded).
    """

    label: str
    action: str
    object: str
    target: str | None
    kind: SegmentKind
    start: float
    end: float
    hand: str | None = None
    pick: Pick | None = None
    operations: tuple[ElementaryOperator, ...] = ()
    place: Place | None = None
    pre: tuple[Condition, ...] = ()
    post: tuple[Condition, ...] = ()
    path_length: float = 0.0

    @property
    def duration(self) -> float:
        return self.end - self.start

    @property
    def operators(self) -> tuple[ElementaryOperator, ...]:
        """Every EO of the segment in time order."""
        ops = [
            *(self.pick.operators if self.pick else ()),
            *self.operations,
            *(self.place.operators if self.place else ()),
        ]
        return tuple(sorted(ops, key=lambda eo: (eo.start, eo.end)))


def propagate_conditions(
    segments: Iterable[ManipulationSegment],
) -> tuple[tuple[Condition, ...], tuple[Condition, ...]]:
    """Context and effect of a segment sequence (seed 001, IV, "propagated to a context and an effect").

    Segments are applied in time order as STRIPS-like operators: a segment's pre-condition belongs
    to the context unless an earlier segment's post-condition established it; each post-condition
    literal sets (or, negated, clears) its atom.  The effect is every atom set or cleared by some
    segment, in its final value.  Returns ``(pre, post)``, each sorted.
    """
    established: dict[Condition, bool] = {}
    pre: set[Condition] = set()
    for segment in sorted(segments, key=lambda s: (s.start, s.end)):
        for literal in segment.pre:
            if literal.atom not in established:
                pre.add(literal)
            # a pre-condition already established (or contradicted) by an earlier segment is internal
        for literal in segment.post:
            established[literal.atom] = literal.holds
    post = {atom if holds else atom.negated() for atom, holds in established.items()}
    return _conditions(pre), _conditions(post)


@dataclass(frozen=True)
class MacroOperator:
    """A macro operator (MO, seed 001, IV): one demonstration as a sequence of segments.

    task: the task's name (``set table``), possibly empty until the library assigns one.
    demo: where the demonstration came from (a file name, ``demo 1``).
    segments: the manipulation segments in time order.
    pre, post: context and effect (:func:`propagate_conditions` of the segments).
    objects: the type of each object, as sorted ``(name, type)`` pairs, used to generalise.
    """

    task: str
    demo: str
    segments: tuple[ManipulationSegment, ...]
    pre: tuple[Condition, ...] = ()
    post: tuple[Condition, ...] = ()
    objects: tuple[tuple[str, str], ...] = ()

    @staticmethod
    def from_segments(
        task: str,
        demo: str,
        segments: Iterable[ManipulationSegment],
        objects: Mapping[str, str] | None = None,
    ) -> MacroOperator:
        """Build an MO, propagating the segments' conditions to its context and effect."""
        ordered = tuple(sorted(segments, key=lambda s: (s.start, s.end)))
        pre, post = propagate_conditions(ordered)
        return MacroOperator(task, demo, ordered, pre, post, tuple(sorted((objects or {}).items())))

    @property
    def types(self) -> dict[str, str]:
        return dict(self.objects)

    @property
    def context(self) -> frozenset[Condition]:
        """Generalised pre-conditions: what :func:`reasoner.precedence.integrate` compares."""
        types = self.types
        return frozenset(c.generalised(types) for c in self.pre)

    @property
    def effect(self) -> frozenset[Condition]:
        """Generalised post-conditions."""
        types = self.types
        return frozenset(c.generalised(types) for c in self.post)

    @property
    def labels(self) -> frozenset[str]:
        """The set of segment labels (repeats collapsed), compared when merging (section VI)."""
        return frozenset(s.label for s in self.segments)


# --- the task library (section V) -------------------------------------------------------------


@dataclass
class TaskGraph:
    """One precedence graph of a task: the MOs merged into it and its learned precedences.

    pre, post: the generalised context/effect shared by its MOs.
    macros: the demonstrations (alternatives) merged into this graph.
    precedences: the (transitively closed) precedence pairs ``(before, after)`` the reasoner learned.
    """

    pre: frozenset[Condition]
    post: frozenset[Condition]
    macros: list[MacroOperator] = field(default_factory=list)
    precedences: list[tuple[str, str]] = field(default_factory=list)

    @property
    def labels(self) -> frozenset[str]:
        return frozenset().union(*(m.labels for m in self.macros)) if self.macros else frozenset()


@dataclass
class Task:
    """A task of the library: a name and one or more precedence graphs (section VI: a task may have
    several graphs when demonstrated with different segments to the same effect)."""

    name: str
    graphs: list[TaskGraph] = field(default_factory=list)


def _slug(name: str) -> str:
    slug = re.sub(r"[^A-Za-z0-9]+", "-", name).strip("-").lower()
    return slug or "task"


class TaskLibrary:
    """Tasks learned from demonstrations, persisted as RDF Turtle, one file per task (seed 001, V).

    ``TaskLibrary.load(directory)`` reads every ``*.ttl`` task file; :meth:`save` writes each task
    atomically (a temporary file in the same directory, then ``os.replace``).  Stored per MO: its
    source, conditions, object types and segments (label, parse, times, hand, conditions, path
    length); the EO level below segments is not persisted.
    """

    def __init__(self, directory: Path | str | None = None) -> None:
        self.directory = Path(directory) if directory is not None else None
        self.tasks: dict[str, Task] = {}

    def task(self, name: str) -> Task:
        if name not in self.tasks:
            self.tasks[name] = Task(name)
        return self.tasks[name]

    @staticmethod
    def load(directory: Path | str) -> TaskLibrary:
        """Read a library directory (created if missing)."""
        library = TaskLibrary(directory)
        path = Path(directory)
        if not path.exists():
            return library
        if not path.is_dir():
            raise LibraryError(f"{path}: knowledge base must be a directory")
        for file in sorted(path.glob("*.ttl")):
            task = _read_task(file)
            library.tasks[task.name] = task
        return library

    def save(self, directory: Path | str | None = None) -> list[Path]:
        """Write every task to ``<directory>/<task-slug>.ttl`` atomically; returns the paths."""
        target = Path(directory) if directory is not None else self.directory
        if target is None:
            raise LibraryError("no knowledge base directory given to save to")
        target.mkdir(parents=True, exist_ok=True)
        written = []
        for task in self.tasks.values():
            file = target / f"{_slug(task.name)}.ttl"
            _atomic_write(file, _task_graph(task).serialize(format="turtle"))
            written.append(file)
        return written


def _atomic_write(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


# RDF vocabulary of the task library (terms listed once here; see TASKS below).  Its own namespace:
# these terms are not (yet) in ontology/sous.ttl.
_SOUS_IRI = "https://w3id.org/sous/tasks#"


def _namespace():
    from rdflib.namespace import DefinedNamespace, Namespace

    class _Sous(DefinedNamespace):
        _NS = Namespace(_SOUS_IRI)
        _fail = True
        Task: object
        TaskPrecedenceGraph: object
        MacroOperator: object
        ManipulationSegment: object
        ObjectBinding: object
        Precedence: object
        hasGraph: object
        hasMacroOperator: object
        hasSegment: object
        hasPrecedence: object
        before: object
        after: object
        precondition: object
        postcondition: object
        graphPrecondition: object
        graphPostcondition: object
        demonstration: object
        segmentIndex: object
        graphIndex: object
        macroIndex: object
        action: object
        manipulatedObject: object
        target: object
        manipulationClass: object
        hand: object
        startTime: object
        endTime: object
        pathLength: object
        hasObject: object
        objectName: object
        objectType: object

    return _Sous


class _LazySous:
    """The library's RDF namespace, built on first use so importing kb.macro stays light."""

    _ns = None

    def __getattr__(self, name: str):
        if _LazySous._ns is None:
            _LazySous._ns = _namespace()
        return getattr(_LazySous._ns, name)


TASKS = _LazySous()
"""Namespace of the task-library terms (``TASKS.MacroOperator``, ``TASKS.hasSegment``, ...)."""


def _task_graph(task: Task):
    from rdflib import BNode, Graph, Literal, Namespace, URIRef
    from rdflib.namespace import RDF, RDFS, XSD

    base = Namespace(f"https://w3id.org/sous/kb/{_slug(task.name)}#")
    g = Graph()
    g.bind("tasks", _SOUS_IRI)
    g.bind("task", base)
    t = URIRef(base["task"])
    g.add((t, RDF.type, TASKS.Task))
    g.add((t, RDFS.label, Literal(task.name)))
    for gi, tg in enumerate(task.graphs, start=1):
        gnode = URIRef(base[f"graph{gi}"])
        g.add((t, TASKS.hasGraph, gnode))
        g.add((gnode, RDF.type, TASKS.TaskPrecedenceGraph))
        g.add((gnode, TASKS.graphIndex, Literal(gi)))
        for c in tg.pre:
            g.add((gnode, TASKS.graphPrecondition, Literal(str(c))))
        for c in tg.post:
            g.add((gnode, TASKS.graphPostcondition, Literal(str(c))))
        for before, after in tg.precedences:
            p = BNode()
            g.add((gnode, TASKS.hasPrecedence, p))
            g.add((p, RDF.type, TASKS.Precedence))
            g.add((p, TASKS.before, Literal(before)))
            g.add((p, TASKS.after, Literal(after)))
        for mi, mo in enumerate(tg.macros, start=1):
            m = URIRef(base[f"graph{gi}_mo{mi}"])
            g.add((gnode, TASKS.hasMacroOperator, m))
            g.add((m, RDF.type, TASKS.MacroOperator))
            g.add((m, TASKS.macroIndex, Literal(mi)))
            g.add((m, TASKS.demonstration, Literal(mo.demo)))
            for c in mo.pre:
                g.add((m, TASKS.precondition, Literal(str(c))))
            for c in mo.post:
                g.add((m, TASKS.postcondition, Literal(str(c))))
            for name, typ in mo.objects:
                b = BNode()
                g.add((m, TASKS.hasObject, b))
                g.add((b, RDF.type, TASKS.ObjectBinding))
                g.add((b, TASKS.objectName, Literal(name)))
                g.add((b, TASKS.objectType, Literal(typ)))
            for si, seg in enumerate(mo.segments, start=1):
                s = URIRef(base[f"graph{gi}_mo{mi}_s{si}"])
                g.add((m, TASKS.hasSegment, s))
                g.add((s, RDF.type, TASKS.ManipulationSegment))
                g.add((s, TASKS.segmentIndex, Literal(si)))
                g.add((s, RDFS.label, Literal(seg.label)))
                g.add((s, TASKS.action, Literal(seg.action)))
                g.add((s, TASKS.manipulatedObject, Literal(seg.object)))
                if seg.target is not None:
                    g.add((s, TASKS.target, Literal(seg.target)))
                g.add((s, TASKS.manipulationClass, Literal(seg.kind)))
                if seg.hand is not None:
                    g.add((s, TASKS.hand, Literal(seg.hand)))
                g.add((s, TASKS.startTime, Literal(repr(float(seg.start)), datatype=XSD.double)))
                g.add((s, TASKS.endTime, Literal(repr(float(seg.end)), datatype=XSD.double)))
                g.add((s, TASKS.pathLength, Literal(repr(float(seg.path_length)), datatype=XSD.double)))
                for c in seg.pre:
                    g.add((s, TASKS.precondition, Literal(str(c))))
                for c in seg.post:
                    g.add((s, TASKS.postcondition, Literal(str(c))))
    return g


def _read_task(file: Path) -> Task:
    from rdflib import Graph
    from rdflib.namespace import RDF, RDFS

    g = Graph()
    try:
        g.parse(file, format="turtle")
    except Exception as exc:  # rdflib raises several parser-specific types
        raise LibraryError(f"{file}: not readable Turtle: {exc}") from exc

    def one(subject, predicate, default=None):
        value = g.value(subject, predicate)
        if value is None:
            if default is not None:
                return default
            raise LibraryError(f"{file}: {subject} has no {predicate}")
        return value.toPython()

    def conditions(subject, predicate) -> list[Condition]:
        try:
            return [Condition.parse(str(o)) for o in g.objects(subject, predicate)]
        except ValueError as exc:
            raise LibraryError(f"{file}: {exc}") from exc

    tasks = list(g.subjects(RDF.type, TASKS.Task))
    if len(tasks) != 1:
        raise LibraryError(f"{file}: expected one tasks:Task, found {len(tasks)}")
    t = tasks[0]
    task = Task(str(one(t, RDFS.label)))
    for gnode in sorted(g.objects(t, TASKS.hasGraph), key=lambda n: one(n, TASKS.graphIndex)):
        tg = TaskGraph(
            frozenset(conditions(gnode, TASKS.graphPrecondition)),
            frozenset(conditions(gnode, TASKS.graphPostcondition)),
        )
        tg.precedences = sorted(
            (str(one(p, TASKS.before)), str(one(p, TASKS.after)))
            for p in g.objects(gnode, TASKS.hasPrecedence)
        )
        for m in sorted(g.objects(gnode, TASKS.hasMacroOperator), key=lambda n: one(n, TASKS.macroIndex)):
            segments = []
            for s in sorted(g.objects(m, TASKS.hasSegment), key=lambda n: one(n, TASKS.segmentIndex)):
                target = g.value(s, TASKS.target)
                hand = g.value(s, TASKS.hand)
                segments.append(
                    ManipulationSegment(
                        label=str(one(s, RDFS.label)),
                        action=str(one(s, TASKS.action)),
                        object=str(one(s, TASKS.manipulatedObject)),
                        target=None if target is None else str(target),
                        kind=str(one(s, TASKS.manipulationClass)),  # type: ignore[arg-type]
                        start=float(one(s, TASKS.startTime)),
                        end=float(one(s, TASKS.endTime)),
                        hand=None if hand is None else str(hand),
                        pre=_conditions(conditions(s, TASKS.precondition)),
                        post=_conditions(conditions(s, TASKS.postcondition)),
                        path_length=float(one(s, TASKS.pathLength, 0.0)),
                    )
                )
            objects = tuple(
                sorted(
                    (str(one(b, TASKS.objectName)), str(one(b, TASKS.objectType)))
                    for b in g.objects(m, TASKS.hasObject)
                )
            )
            tg.macros.append(
                MacroOperator(
                    task.name,
                    str(one(m, TASKS.demonstration)),
                    tuple(segments),
                    _conditions(conditions(m, TASKS.precondition)),
                    _conditions(conditions(m, TASKS.postcondition)),
                    objects,
                )
            )
        task.graphs.append(tg)
    return task
