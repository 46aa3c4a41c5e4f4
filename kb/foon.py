"""FOON interoperability: read and write FOON's text format, map it onto the sous ontology.

Seed 000, 3.1 extends FOON (the Functional Object-Oriented Network of Paulius et al.): a functional
unit joins input object nodes through one motion node to output object nodes; sous adds hand nodes
and tools.  This module reads FOON subgraph files (FOON-111) and universal FOONs into typed records,
writes any of them back, exports sous plans as FOON (hand nodes as objects, as FOON draws hands),
and bridges FOON to the sous planner (:func:`to_instructions`, :func:`scene_for`).

The text format, as found in the FOON-111 files and the course's universal ``FOON.txt``::

    # Source: ...                    comment (kept as the graph's header)
    //                               unit separator
    O278<TAB>mixing bowl<TAB>1       object: O + optional id, label, optional motion flag (1: moves),
                                     optional dish-type marker (set on a recipe's goal node)
    S41<TAB>empty                    state of the object above: S + optional id, label
    S65<TAB>in<TAB>[carton]          ... with a related object
    S23<TAB>contains<TAB>{a,b}       ... with an ingredient set
    M54<TAB>pour<TAB>1:15<TAB>1:31   motion: M + optional id, label, optional start and end times
    O...                             objects after the motion line are the unit's outputs

The course dialect leaves out every id, flag and time (``O<TAB>onion``); both dialects read into
the same records and are written back in the dialect they came in.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from kb.names import snake
from kb.stocking import COOKERS

__all__ = [
    "FoonError",
    "FoonProblem",
    "FoonState",
    "FoonObject",
    "FoonMotion",
    "FoonUnit",
    "FoonGraph",
    "ObjectKey",
    "parse_foon",
    "read_foon",
    "write_foon",
    "object_from_json",
    "Dropped",
    "FoonTranslation",
    "dependency_order",
    "translate",
    "foon_unit_dir",
    "to_instructions",
    "instruction_text",
    "scene_for",
    "map_to_ontology",
    "plan_to_foon",
]

CONTAINMENT = ("in", "on", "under", "below", "inside", "into", "onto")
"""State labels whose related object is where the object is: FOON's container."""

INGREDIENT_STATE = "contains"
"""The state whose ingredient set lists what a container holds."""


class FoonError(ValueError):
    """A FOON file is malformed; the message names the file, the line and what was expected."""

    def __init__(self, source: str, line: int, message: str) -> None:
        super().__init__(f"{source}:{line}: {message}")
        self.source = source
        self.line = line
        self.reason = message


@dataclass(frozen=True)
class FoonProblem:
    """A defect the lenient reader worked around (recorded, never silent)."""

    source: str
    line: int
    reason: str

    def __str__(self) -> str:
        return f"{self.source}:{self.line}: {self.reason}"


@dataclass(frozen=True)
class FoonState:
    """One ``S`` line: a state label, optionally a related object ``[x]`` or an ingredient set ``{a,b}``.

    related: the bracketed object (``"carton"`` for ``in [carton]``; ``""`` for ``[]``), else None.
    ingredients: the braced set, as written in order, else None.
    id: FOON's state id (``S65``), None in the course dialect.
    """

    label: str
    related: str | None = None
    ingredients: tuple[str, ...] | None = None
    id: int | None = None

    @property
    def text(self) -> str:
        """The state as one phrase: ``in [carton]``, ``contains {a,b}``, ``chopped``."""
        if self.related is not None:
            return f"{self.label} [{self.related}]"
        if self.ingredients is not None:
            return f"{self.label} {{{','.join(self.ingredients)}}}"
        return self.label


ObjectKey = tuple[str, tuple[str, ...], tuple[str, ...], str | None]
"""(label, sorted states, sorted ingredients, container): when two FOON object nodes are one node."""


@dataclass(frozen=True)
class FoonObject:
    """One FOON object node (``O`` line and its ``S`` lines).

    label: FOON's object label (``mixing bowl``).
    states: its state lines in file order.
    in_motion: FOON's motion identifier (True: the object moves in this unit), None when not written.
    id: FOON's object id (``O278``), None in the course dialect.
    dish_type: FOON's dish-type marker, written on a recipe's goal node, else None.
    """

    label: str
    states: tuple[FoonState, ...] = ()
    in_motion: bool | None = None
    id: int | None = None
    dish_type: int | None = None

    @property
    def container(self) -> str | None:
        """The object this one is in or on (``in [bowl]``, ``on [plate]``, ``under [pan]``), else None."""
        where = None
        for s in self.states:
            if s.label in CONTAINMENT and s.related:
                where = s.related
            elif s.label in CONTAINMENT and s.ingredients and len(s.ingredients) == 1:
                where = s.ingredients[0]  # FOON-111 also writes "on {pizza dough}"
        return where

    @property
    def ingredients(self) -> tuple[str, ...]:
        """What the object contains (``contains {a,b}``), in file order."""
        found: tuple[str, ...] = ()
        for s in self.states:
            if s.label == INGREDIENT_STATE:
                if s.ingredients is not None:
                    found = s.ingredients
                elif s.related:
                    found = (s.related,)
        return found

    @property
    def state_labels(self) -> tuple[str, ...]:
        """The states other than container and ingredients, as phrases (``chopped``, ``with mixing bowl``)."""
        out = []
        for s in self.states:
            if s.label == INGREDIENT_STATE and (s.ingredients is not None or s.related):
                continue
            if s.label in CONTAINMENT and (s.related or (s.ingredients and len(s.ingredients) == 1)):
                continue
            if s.related:
                out.append(f"{s.label} {s.related}")
            elif s.ingredients is not None:
                out.append(f"{s.label} {{{','.join(sorted(s.ingredients))}}}")
            else:
                out.append(s.label)
        return tuple(out)

    @functools.cached_property
    def key(self) -> ObjectKey:
        """Identity of the node in a universal FOON: label, states, ingredients and container.

        Two object nodes with equal keys are the same node (FOON merges them when it builds a
        universal FOON); ids, motion flags and the order of states do not matter.
        """
        return (self.label, tuple(sorted(self.state_labels)), tuple(sorted(self.ingredients)), self.container)

    @staticmethod
    def make(label: str, states: Iterable[str] = (), ingredients: Iterable[str] = (),
             container: str | None = None) -> FoonObject:
        """An object node from the course's JSON form (label, states, ingredients, container)."""
        lines = [FoonState(s) for s in states]
        ingredients = tuple(ingredients)
        if ingredients:
            lines.append(FoonState(INGREDIENT_STATE, ingredients=ingredients))
        if container:
            lines.append(FoonState("in", related=container))
        return FoonObject(label, tuple(lines))

    def to_json(self) -> dict[str, Any]:
        """The course's JSON form of the node (``goal_nodes.json``, ``kitchen.json``)."""
        return {"label": self.label, "states": sorted(self.state_labels),
                "ingredients": sorted(self.ingredients), "container": self.container}


def object_from_json(data: dict[str, Any], where: str = "goal") -> FoonObject:
    """Read a node in the course's JSON form; raise FoonError naming what is missing."""
    if not isinstance(data, dict) or not isinstance(data.get("label"), str):
        raise FoonError(where, 0, "expected an object {\"label\": ..., \"states\": [...], "
                                  "\"ingredients\": [...], \"container\": ... or null}")
    for key in ("states", "ingredients"):
        value = data.get(key, [])
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise FoonError(where, 0, f"{key!r} must be a list of strings, got {value!r}")
    container = data.get("container")
    if container is not None and not isinstance(container, str):
        raise FoonError(where, 0, f"'container' must be a string or null, got {container!r}")
    return FoonObject.make(data["label"], data.get("states", []), data.get("ingredients", []), container)


@dataclass(frozen=True)
class FoonMotion:
    """A FOON motion node (``M`` line): label and, when recorded, the video times it spans."""

    label: str
    start: str | None = None
    end: str | None = None
    id: int | None = None

    @property
    def times(self) -> tuple[str, str] | None:
        return None if self.start is None or self.end is None else (self.start, self.end)


@dataclass(frozen=True)
class FoonUnit:
    """A FOON functional unit: input objects, one motion, output objects (seed 000, 3.1.4).

    line: the line of the file the unit starts on (0 when the unit was built, not read).
    """

    inputs: tuple[FoonObject, ...]
    motion: FoonMotion
    outputs: tuple[FoonObject, ...]
    line: int = field(default=0, compare=False)

    @property
    def key(self) -> tuple[frozenset[ObjectKey], str, frozenset[ObjectKey]]:
        """Identity of the unit in a universal FOON (inputs, motion label, outputs as node keys)."""
        return (frozenset(o.key for o in self.inputs), self.motion.label,
                frozenset(o.key for o in self.outputs))


@dataclass(frozen=True)
class FoonGraph:
    """A FOON subgraph or universal FOON as read from one file.

    units: the functional units in file order.  source: the file (or a name).
    comments: the ``#`` lines, without the ``#``.  problems: what the lenient reader skipped or
    found incomplete (empty when the file is clean).
    """

    units: tuple[FoonUnit, ...]
    source: str = ""
    comments: tuple[str, ...] = ()
    problems: tuple[FoonProblem, ...] = ()

    @property
    def objects(self) -> tuple[FoonObject, ...]:
        """Every object node occurrence, inputs before outputs, unit by unit."""
        return tuple(o for u in self.units for o in (*u.inputs, *u.outputs))

    @property
    def motions(self) -> tuple[FoonMotion, ...]:
        return tuple(u.motion for u in self.units)

    @property
    def goals(self) -> tuple[FoonObject, ...]:
        """The nodes carrying a dish-type marker (a recipe's goal), in file order."""
        return tuple(o for o in self.objects if o.dish_type is not None)

    @property
    def starting_objects(self) -> tuple[FoonObject, ...]:
        """Input nodes that no unit of the graph produces (by key), first occurrence of each key."""
        produced = {o.key for u in self.units for o in u.outputs}
        seen: dict[ObjectKey, FoonObject] = {}
        for u in self.units:
            for o in u.inputs:
                if o.key not in produced:
                    seen.setdefault(o.key, o)
        return tuple(seen.values())


# ----------------------------------------------------------------------------------------------
# Reading

_ID = re.compile(r"^([OSM])(\d*)$")


class _Reader:
    """Line-by-line FOON reader; ``strict`` raises on a malformed unit, else records and skips it."""

    def __init__(self, source: str, strict: bool) -> None:
        self.source = source
        self.strict = strict
        self.units: list[FoonUnit] = []
        self.comments: list[str] = []
        self.problems: list[FoonProblem] = []
        self._reset(0)

    def _reset(self, line: int) -> None:
        self.inputs: list[FoonObject] = []
        self.outputs: list[FoonObject] = []
        self.motion: FoonMotion | None = None
        self.current: tuple[str, int | None, bool | None, int | None] | None = None
        self.states: list[FoonState] = []
        self.start = line
        self.skipping = False

    def fail(self, line: int, message: str) -> None:
        """Raise (strict) or record the problem and skip to the next separator."""
        if self.strict:
            raise FoonError(self.source, line, message)
        self.problems.append(FoonProblem(self.source, line, f"{message}; unit skipped"))
        self.skipping = True

    def _close_object(self) -> None:
        if self.current is None:
            return
        label, oid, flag, dish = self.current
        obj = FoonObject(label, tuple(self.states), flag, oid, dish)
        (self.outputs if self.motion is not None else self.inputs).append(obj)
        self.current = None
        self.states = []

    def close_unit(self, line: int) -> None:
        if not self.skipping:
            self._close_object()
            if self.motion is None:
                if self.inputs:
                    self.fail(self.start, f"unit of {len(self.inputs)} objects has no motion line (M) "
                                          f"before the separator on line {line}")
            else:
                if not self.outputs:
                    self.problems.append(FoonProblem(self.source, self.start,
                                                     f"unit '{self.motion.label}' has no output objects"))
                self.units.append(FoonUnit(tuple(self.inputs), self.motion, tuple(self.outputs),
                                           self.start))
        self._reset(line + 1)

    @staticmethod
    def _int(text: str) -> int | None:
        return int(text) if text else None

    def line(self, number: int, raw: str) -> None:
        text = raw.rstrip("\r\n")
        if not text.strip():
            return
        if text.startswith("#"):
            self.comments.append(text[1:])
            return
        if text.startswith("//"):
            self.close_unit(number)
            return
        if self.skipping:
            return
        fields = [f.strip() for f in text.split("\t")]
        head = _ID.match(fields[0])
        if head is None:
            self.fail(number, f"cannot read {text[:40]!r}: a FOON line starts with O (object), S (state), "
                              "M (motion) followed by an optional number and a tab, or is // or a # comment")
            return
        kind, number_text = head.group(1), head.group(2)
        if len(fields) < 2 or not fields[1]:
            self.fail(number, f"{kind} line has no label after the tab")
            return
        if not self.inputs and self.current is None and self.motion is None:
            self.start = number
        if kind == "O":
            self._object(number, fields, self._int(number_text))
        elif kind == "S":
            self._state(number, fields, self._int(number_text))
        else:
            self._motion(number, fields, self._int(number_text))

    def _object(self, number: int, fields: list[str], oid: int | None) -> None:
        if len(fields) > 4:
            self.fail(number, f"object line has {len(fields)} fields; expected O<id>, label, motion flag "
                              "(0 or 1) and an optional dish-type number")
            return
        flag: bool | None = None
        dish: int | None = None
        if len(fields) >= 3:
            if not fields[2].isdigit():
                self.fail(number, f"object '{fields[1]}': motion flag must be 0 or 1, got {fields[2]!r}")
                return
            flag = int(fields[2]) != 0  # FOON-111 also writes 00
        if len(fields) == 4:
            if not fields[3].isdigit():
                self.fail(number, f"object '{fields[1]}': dish-type marker must be a number, "
                                  f"got {fields[3]!r}")
                return
            dish = int(fields[3])
        self._close_object()
        self.current = (fields[1], oid, flag, dish)

    def _state(self, number: int, fields: list[str], sid: int | None) -> None:
        if self.current is None:
            self.fail(number, f"state '{fields[1]}' comes before any object line (O) of its unit")
            return
        if len(fields) > 3:
            self.fail(number, f"state line has {len(fields)} fields; expected S<id>, label and an "
                              "optional [related object] or {ingredients}")
            return
        related: str | None = None
        ingredients: tuple[str, ...] | None = None
        if len(fields) == 3 and fields[2]:
            extra = fields[2]
            if extra.startswith("[") and extra.endswith("]"):
                related = extra[1:-1].strip()
            elif extra.startswith("{") and extra.endswith("}"):
                inner = extra[1:-1]
                ingredients = tuple(i.strip() for i in inner.split(",")) if inner.strip() else ()
            else:
                self.fail(number, f"state '{fields[1]}': third field {extra!r} must be a related object "
                                  "in [brackets] or ingredients in {braces}")
                return
        self.states.append(FoonState(fields[1], related, ingredients, sid))

    def _motion(self, number: int, fields: list[str], mid: int | None) -> None:
        if self.motion is not None:
            self.fail(number, f"second motion line '{fields[1]}' in one unit (after "
                              f"'{self.motion.label}'); separate units with //")
            return
        if len(fields) not in (2, 4):
            self.fail(number, f"motion '{fields[1]}' has {len(fields)} fields; expected M<id>, label and "
                              "either no times or a start and an end time")
            return
        self._close_object()
        if not self.inputs:
            self.fail(number, f"motion '{fields[1]}' has no input objects before it")
            return
        start, end = (fields[2], fields[3]) if len(fields) == 4 else (None, None)
        self.motion = FoonMotion(fields[1], start, end, mid)


def parse_foon(text: str, source: str = "<foon>", strict: bool = True) -> FoonGraph:
    """Read FOON text into a :class:`FoonGraph` (both dialects; see the module docstring).

    Raises FoonError naming ``source`` and the line for a malformed line or unit.  With
    ``strict=False`` a malformed unit is skipped instead and recorded in ``graph.problems``.
    A unit with no outputs is kept (FOON's own files have some) and recorded as a problem.
    """
    reader = _Reader(source, strict)
    number = 0
    for number, raw in enumerate(text.splitlines(), 1):
        reader.line(number, raw)
    reader.close_unit(number + 1)
    return FoonGraph(tuple(reader.units), source, tuple(reader.comments), tuple(reader.problems))


def read_foon(path: str | Path, strict: bool = True) -> FoonGraph:
    """Read a FOON file (see :func:`parse_foon`); an unreadable file raises FoonError too."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="strict")
    except UnicodeDecodeError as exc:
        raise FoonError(str(path), 0, f"not UTF-8 text ({exc.reason})") from None
    except OSError as exc:
        raise FoonError(str(path), 0, f"cannot read ({exc.strerror or exc})") from None
    return parse_foon(text, str(path), strict)


# ----------------------------------------------------------------------------------------------
# Writing

def _tag(kind: str, number: int | None) -> str:
    return kind if number is None else f"{kind}{number}"


def _object_lines(obj: FoonObject) -> list[str]:
    head = [_tag("O", obj.id), obj.label]
    if obj.in_motion is not None:
        head.append("1" if obj.in_motion else "0")
        if obj.dish_type is not None:
            head.append(str(obj.dish_type))
    elif obj.dish_type is not None:
        head += ["0", str(obj.dish_type)]
    lines = ["\t".join(head)]
    for s in obj.states:
        parts = [_tag("S", s.id), s.label]
        if s.related is not None:
            parts.append(f"[{s.related}]")
        elif s.ingredients is not None:
            parts.append("{" + ",".join(s.ingredients) + "}")
        lines.append("\t".join(parts))
    return lines


def write_foon(graph: FoonGraph | Sequence[FoonUnit], comments: Sequence[str] = ()) -> str:
    """FOON text for a graph (or units): ``#`` comments, then each unit between ``//`` lines.

    Ids, motion flags and times are written when the records have them, so a FOON-111 file comes
    back in its dialect and a course file in its own; :func:`parse_foon` reads the text back to
    equal records.
    """
    if isinstance(graph, FoonGraph):
        units, comments = graph.units, tuple(comments) or graph.comments
    else:
        units = tuple(graph)
    lines = [f"#{c}" for c in comments]
    lines.append("//")
    for unit in units:
        for obj in unit.inputs:
            lines += _object_lines(obj)
        m = unit.motion
        motion = [_tag("M", m.id), m.label]
        if m.start is not None and m.end is not None:
            motion += [m.start, m.end]
        lines.append("\t".join(motion))
        for obj in unit.outputs:
            lines += _object_lines(obj)
        lines.append("//")
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------------------------
# Mapping onto the ontology

FOONX_IRI = "https://w3id.org/sous/foon-extension#"
"""Namespace of the classes and states a FOON import adds to the ontology."""


def _norm(label: str) -> str:
    """FOON label to a comparable phrase: lower case, ``*`` (FOON's mark) and hyphens dropped."""
    label = re.sub(r"\s*\([^)]*\)\s*$", "", label)  # "cut (half)": parameters, as plan_to_foon writes
    return " ".join(label.lower().rstrip("*").replace("-", " ").replace("_", " ").split())


def _instance_base(label: str) -> str | None:
    """The label FOON wrote for an object :func:`kb.foon_instances.distinct_instances` named apart
    (``second bowl``: ``bowl``), else None."""
    from kb.foon_instances import instance_base

    return instance_base(label)


def _distinct_objects(graph: FoonGraph) -> tuple[FoonGraph, list[str]]:
    """The graph (its units in the order they happen) with each object of a label FOON writes twice
    on one side of a unit named apart (:func:`kb.foon_instances.distinct_instances`), and a note for
    each such label."""
    from kb.foon_instances import distinct_instances, instance_base, split_labels

    split = split_labels(graph)
    if not split:
        return graph, []
    graph = distinct_instances(graph, graph.units)
    objects: dict[str, list[str]] = {label: [label] for label in sorted(split)}
    for o in graph.objects:
        base = instance_base(o.label)
        if base in objects and o.label not in objects[base]:
            objects[base].append(o.label)
    notes = [f"'{label}': {len(names)} objects (FOON writes two nodes of it on one side of a unit): "
             + ", ".join(names) for label, names in objects.items()]
    return graph, notes


def _camel(label: str) -> str:
    name = "".join(w[:1].upper() + w[1:] for w in re.split(r"[^0-9A-Za-z]+", label) if w)
    return name if name and not name[0].isdigit() else f"F{name}"


@dataclass(frozen=True)
class Extension:
    """One term a FOON import added: FOON's label, its kind, new local name, and where it hangs."""

    kind: str          # "motion", "object" or "state"
    label: str         # FOON's label as written
    name: str          # local name in FOONX_IRI
    parent: str        # ontology local name: superclass (motion, object) or class (state)
    count: int         # occurrences in the graphs
    node: bool = True  # an object of a node, not only named in a state (on [sheet])

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "label": self.label, "class": self.name, "parent": self.parent,
                "count": self.count, "node": self.node}


@dataclass(frozen=True)
class FoonMapping:
    """How FOON's labels map onto the sous ontology, and what a FOON import adds to it.

    motions, objects, states: FOON label -> ontology local name, for labels the ontology has
    (by rdfs:label or skos:altLabel, matched on lemmas).  added: the labels it lacks, each a new
    subclass (or state individual) with FOON's label in :data:`FOONX_IRI`; ``extension`` holds them
    as an rdflib Graph (:meth:`extension_turtle`).  named: the same as ``objects`` for objects FOON
    names only in a state (``on [sheet]``), no node's label.  own_classes: whether an object of a
    label the ontology lacks is of the class added for it or, coarser, of that class's parent.
    """

    motions: dict[str, str]
    objects: dict[str, str]
    states: dict[str, str]
    added: tuple[Extension, ...]
    extension: Any = field(compare=False, repr=False)  # rdflib.Graph
    named: dict[str, str] = field(default_factory=dict)
    own_classes: bool = True  # objects of added classes are of them (False: of their parents)

    def ontology_class(self, label: str, kind: str = "object") -> str | None:
        """The ontology class (local name) of a FOON label of a node: its own, or the added
        class's parent."""
        table = {"motion": self.motions, "object": self.objects, "state": self.states}[kind]
        if label in table:
            return table[label]
        for ext in self.added:
            if ext.kind == kind and ext.label == label and ext.node:
                return ext.parent
        base = _instance_base(label) if kind == "object" else None
        return self.ontology_class(base, kind) if base else None

    def object_class(self, label: str) -> str | None:
        """The class an object of this label is of: the ontology's, or the one the import added
        (``Grinder``, a subclass of ``Container``), so that the planner tells it from the other
        objects of the parent class (:attr:`vocabulary` knows the added classes)."""
        found = self.objects.get(label) or self.named.get(label)
        found = found or next((e.name if self.own_classes else e.parent for e in self.added
                               if e.kind == "object" and e.label == label), None)
        base = None if found else _instance_base(label)  # the second bowl is a bowl
        return self.object_class(base) if base else found

    @functools.cached_property
    def vocabulary(self) -> Any:
        """The ontology's vocabulary with the object and motion classes this import added, each a
        subclass of its parent (:meth:`ontology.vocabulary.Vocabulary.with_subclasses`)."""
        return self.extend(_terms().vocabulary)

    @property
    def parents(self) -> dict[str, str]:
        """The parent class of each class this import added (what :func:`kb.props.prop_for` reads)."""
        return {e.name: e.parent for e in self.added if e.kind != "state"}

    def extend(self, vocabulary: Any) -> Any:
        """``vocabulary`` (the ontology's, or one with a domain expert's classes) with the classes
        this import added."""
        return vocabulary.with_subclasses(self.parents)

    def plan_terms(self, types: Iterable[str], states: Iterable[str]) -> tuple[tuple[str, str, str], ...]:
        """The added classes among a plan's object ``types`` and the added states among its
        ``states`` (as the planner names them), each as :attr:`kb.model.Plan.extension` holds it."""
        types, states = set(types), set(states)
        terms = {(e.name, FOONX_IRI + e.name, e.parent) for e in self.added if e.kind == "object" and e.name in types}
        terms |= {(_snake(e.label), FOONX_IRI + e.name, e.parent) for e in self.added
                  if e.kind == "state" and _snake(e.label) in states}
        return tuple(sorted(terms))

    def unmapped(self, kind: str) -> dict[str, int]:
        return {e.label: e.count for e in self.added if e.kind == kind}

    def extension_turtle(self) -> str:
        return self.extension.serialize(format="turtle")

    def to_json(self) -> dict[str, Any]:
        return {"mapped": {"motions": dict(sorted(self.motions.items())),
                           "objects": dict(sorted(self.objects.items())),
                           "states": dict(sorted(self.states.items())),
                           "named": dict(sorted(self.named.items()))},
                "added": [e.to_json() for e in self.added]}


class _Terms:
    """The ontology's labels for motions (main and sub), objects and states, via the Vocabulary."""

    def __init__(self) -> None:
        from rdflib import RDF, RDFS, SKOS, URIRef

        from ontology.namespace import SOUS_IRI
        from ontology.vocabulary import Vocabulary

        self.vocabulary = Vocabulary.default()
        graph = self.vocabulary._graph  # the merged ontology the vocabulary was built from
        self.sous = SOUS_IRI
        self.motion_labels: dict[str, str] = {}
        self.state_labels: dict[str, str] = {}
        self.state_names: dict[str, str] = {}
        states = set(graph.subjects(RDF.type, URIRef(SOUS_IRI + "ObjectState")))
        for pred in (RDFS.label, SKOS.altLabel):
            for subj, obj in graph.subject_objects(pred):
                text = str(subj)
                if not text.startswith(SOUS_IRI):
                    continue
                name = text[len(SOUS_IRI):]
                if subj in states:
                    self.state_labels.setdefault(_norm(str(obj)), name)
                    self.state_names.setdefault(name, str(obj))
                    self.state_labels.setdefault(_norm(name), name)
                elif self.vocabulary.is_a(name, "Motion"):
                    self.motion_labels.setdefault(_norm(str(obj)), name)
                    self.motion_labels.setdefault(_norm(name), name)

    def motion(self, label: str) -> tuple[str | None, str]:
        """(class, parent if not found) for a FOON motion label."""
        phrase = _norm(label)
        found = self.motion_labels.get(phrase) or self.vocabulary.lookup_motion(phrase)
        if found:
            return found, ""
        first = phrase.split(" ")[0] if phrase else ""
        parent = self.motion_labels.get(first) or self.vocabulary.lookup_motion(first) or "MainMotion"
        return None, parent

    def object(self, label: str, role: str) -> tuple[str | None, str]:
        """(class, parent if not found) for a FOON object label; ``role`` is the fallback parent."""
        words = [self.vocabulary.object_noun(w) for w in _norm(label).split(" ") if w]
        if words and words[-1] == "hand" and len(words) <= 2:
            return "Hand", ""  # a hand node written as a FOON object (plan_to_foon)
        match = self.vocabulary.match_object(words) if words else None
        if match and match[1] == 0 and match[2] == len(words):
            return match[0], ""
        if match and match[2] == len(words):  # "refined sugar": a kind of sugar
            return None, match[0]
        return None, role

    def state(self, label: str) -> str | None:
        return self.state_labels.get(_norm(label))


@functools.lru_cache(maxsize=1)
def _terms() -> _Terms:
    return _Terms()


def map_to_ontology(graphs: FoonGraph | Iterable[FoonGraph]) -> FoonMapping:
    """Map every FOON motion, object and state label of ``graphs`` onto the sous ontology.

    Seed 000, 3.1: sous's functional units are FOON's plus hands and tools, so FOON's motions and
    objects are the ontology's classes.  A label the ontology has (rdfs:label/skos:altLabel, by
    lemma) maps to its class; one it lacks becomes a new subclass with FOON's label - under the
    class its head noun names ("refined sugar" under Sugar), its first verb names ("cut open" under
    Cut), or by its role in the graphs (Food if it is an ingredient, Container if things are in it,
    Tool if a unit leaves it dirty, as FOON's utensils, else PhysicalObject; MainMotion) - recorded
    in the mapping's extension graph, never dropped.
    Objects FOON names only in a state (``on [sheet]``, an ingredient set's ``{salt}``) are mapped
    the same way but kept apart (``named``, and extensions with ``node`` false): they are no node,
    so what a unit does is decided without them, but a scene holds one that an instruction names
    or a starting container holds, and it is then of its own class (:meth:`FoonMapping.object_class`).
    """
    from collections import Counter

    from rdflib import OWL, RDF, RDFS, Graph, Literal, Namespace, URIRef
    from rdflib.namespace import DCTERMS

    if isinstance(graphs, FoonGraph):
        graphs = [graphs]
    graphs = list(graphs)
    terms = _terms()
    motions: Counter[str] = Counter()
    objects: Counter[str] = Counter()
    states: Counter[str] = Counter()
    containers: set[str] = set()
    ingredients: set[str] = set()
    sources: dict[tuple[str, str], str] = {}
    named: Counter[str] = Counter()  # objects FOON names only in a state: on [sheet], {salt, pepper}
    dirtied: set[str] = set()  # objects a unit leaves dirty: FOON's utensils
    for raw in graphs:
        g = _with_full_labels(raw, _shortened(raw))  # "ribs" in the sets is the node "rib"
        for unit in g.units:
            motions[unit.motion.label] += 1
            sources.setdefault(("motion", unit.motion.label), g.source)
            for obj in (*unit.inputs, *unit.outputs):
                objects[obj.label] += 1
                sources.setdefault(("object", obj.label), g.source)
                if obj in unit.outputs and "dirty" in obj.state_labels:
                    dirtied.add(obj.label)
                for s in obj.states:
                    if s.label in CONTAINMENT and s.related:
                        containers.add(s.related)
                        named[s.related] += 1
                        sources.setdefault(("object", s.related), g.source)
                    elif s.label == INGREDIENT_STATE:
                        containers.add(obj.label)
                        ingredients.update(s.ingredients or ())
                        named.update(s.ingredients or ())
                        for item in s.ingredients or ():
                            sources.setdefault(("object", item), g.source)
                    if s.related is None and s.ingredients is None:
                        states[s.label] += 1
                        sources.setdefault(("state", s.label), g.source)
    only_named = {label: count for label, count in named.items() if label not in objects and _norm(label) not in _HANDS}
    sous = Namespace(terms.sous)
    foonx = Namespace(FOONX_IRI)
    ext = Graph()
    ext.bind("sous", sous)
    ext.bind("foonx", foonx)
    ext.bind("owl", OWL)
    ext.bind("dcterms", DCTERMS)
    onto = URIRef(FOONX_IRI.rstrip("#"))
    ext.add((onto, RDF.type, OWL.Ontology))
    ext.add((onto, OWL.imports, URIRef(terms.sous.rstrip("#"))))
    ext.add((onto, RDFS.comment, Literal("Terms a FOON import added to the sous ontology: FOON labels the "
                                         "ontology lacks, each under its nearest sous class.", lang="en")))
    mapped: dict[str, dict[str, str]] = {"motion": {}, "object": {}, "state": {}}
    added: list[Extension] = []
    # a new class never takes the local name of one the ontology has (FOON's food "wrap" is no Wrap)
    used: set[str] = set(terms.vocabulary.class_names())

    def add(kind: str, label: str, parent: str, count: int, node: bool = True) -> None:
        base = _camel(label)
        name = base if base not in used else base + kind.capitalize()
        used.add(name)
        iri = foonx[name]
        if kind == "state":
            ext.add((iri, RDF.type, OWL.NamedIndividual))
            ext.add((iri, RDF.type, sous[parent]))
        else:
            ext.add((iri, RDF.type, OWL.Class))
            ext.add((iri, RDFS.subClassOf, sous[parent]))
        ext.add((iri, RDFS.label, Literal(label, lang="en")))
        ext.add((iri, DCTERMS.source, Literal(sources[(kind, label)])))
        added.append(Extension(kind, label, name, parent, count, node))

    for label, count in sorted(motions.items()):
        cls, parent = terms.motion(label)
        if cls:
            mapped["motion"][label] = cls
        else:
            add("motion", label, parent, count)
    named_classes: dict[str, str] = {}
    for table, node in ((objects, True), (only_named, False)):
        for label, count in sorted(table.items()):
            role = ("Food" if label in ingredients else "Container" if label in containers
                    else "Tool" if label in dirtied else "PhysicalObject")
            cls, parent = terms.object(label, role)
            if cls:
                (mapped["object"] if node else named_classes)[label] = cls
            else:
                add("object", label, parent, count, node)
    for label, count in sorted(states.items()):
        name = terms.state(label)
        if name:
            mapped["state"][label] = name
        else:
            add("state", label, "ObjectState", count)
    return FoonMapping(mapped["motion"], mapped["object"], mapped["state"], tuple(added), ext, named_classes)


# ----------------------------------------------------------------------------------------------
# Bridges to the sous planner and back

def _mapping(graph: FoonGraph, mapping: FoonMapping | None) -> FoonMapping:
    return mapping if mapping is not None else map_to_ontology(graph)


def _main_motion(mapping: FoonMapping, label: str) -> tuple[str, tuple[tuple[str, str], ...]] | None:
    """The MainMotion class (and manner parameters) a FOON motion label stands for, or None."""
    vocabulary = _terms().vocabulary
    cls = mapping.ontology_class(label, "motion")
    if cls is None or cls == "MainMotion" or not vocabulary.is_a(cls, "MainMotion"):
        return None
    motion, manners = vocabulary.reported_motion(cls)
    return motion, tuple(sorted(("manner", m) for m in manners))


def _is(mapping: FoonMapping, label: str, *ancestors: str) -> bool:
    cls = mapping.ontology_class(label, "object")
    vocabulary = _terms().vocabulary
    return cls is not None and any(vocabulary.is_a(cls, a) for a in ancestors)


FOON_UNITS = "foon_units"
"""Package directory (in ``kb``) of the units for FOON motions the shipped library lacks
(``kb/foon_units/main/*.lp``): pass it to the planner as a unit directory (:func:`foon_unit_dir`)."""

_MAIN_MOTION_FACT = re.compile(r"^\s*main_motion\(\s*([a-z][A-Za-z0-9_]*)\s*\)\s*\.", re.MULTILINE)


def foon_unit_dir() -> Path:
    """The directory of FOON's extra main units, for ``plan_reading(..., units=[foon_unit_dir()])``."""
    from importlib import resources

    return Path(str(resources.files("kb") / FOON_UNITS))


@functools.lru_cache(maxsize=1)
def _unit_motions() -> frozenset[str]:
    """Snake-case main motions with a unit: the shipped library's and FOON's extra units."""
    from importlib import resources

    found: set[str] = set()
    for folder in (resources.files("kb") / "units" / "main", resources.files("kb") / FOON_UNITS / "main"):
        if not folder.is_dir():
            continue
        for entry in folder.iterdir():
            if entry.name.endswith(".lp"):
                found.update(_MAIN_MOTION_FACT.findall(entry.read_text(encoding="utf-8")))
    return frozenset(found)



_GENERIC = {"physical_object", "container", "food", "seasoning", "appliance"}


@functools.lru_cache(maxsize=1)
def _default_needs() -> dict[str, tuple[tuple[str, str], ...]]:
    """Main motion -> (role, class) the units fill by default (``default_needs/3``), for the
    concrete classes only (a whisk, a knife; not "a container"): what a scene must offer."""
    from importlib import resources

    texts = []
    for folder in (resources.files("kb") / "units" / "main", resources.files("kb") / FOON_UNITS / "main"):
        if folder.is_dir():
            texts += [e.read_text(encoding="utf-8") for e in folder.iterdir() if e.name.endswith(".lp")]
    text = "\n".join(texts)
    helpers: dict[str, set[str]] = {}
    for pred, motion in re.findall(r"^(\w+)\(I\)\s*:-\s*instruction\(I,(\w+)\)\s*\.", text, re.MULTILINE):
        helpers.setdefault(pred, set()).add(motion)
    needs: dict[str, list[tuple[str, str]]] = {}
    pattern = r"^default_needs\(I,(\w+),(\w+)\)\s*:-\s*(?:instruction\(I,(\w+)\)|(\w+)\(I\))\s*\."
    for role, cls, motion, pred in re.findall(pattern, text, re.MULTILINE):
        if cls in _GENERIC:
            continue
        for m in ([motion] if motion else sorted(helpers.get(pred, ()))):
            needs.setdefault(m, []).append((role, cls))
    return {m: tuple(v) for m, v in needs.items()}


_HANDS = frozenset({"hand", "hands"})
_IN_PLACE_UNITS = frozenset({"mix", "stir"})  # units that work the foods where they are
_HEATER_UNITS = frozenset({"heat", "boil", "stir_fry"})  # units whose heater role is the stove


def _unit_of(cls: str) -> str | None:
    """The snake-case unit motion an instruction of class ``cls`` is done by (itself or a superclass)."""
    vocabulary = _terms().vocabulary
    try:
        chain = (cls, *vocabulary.superclasses(cls))
    except KeyError:
        chain = (cls,)
    for c in chain:
        name = snake(c)
        if name in _unit_motions():
            return name
    return None


def _has_unit(cls: str) -> bool:
    vocabulary = _terms().vocabulary
    try:
        chain = (cls, *vocabulary.superclasses(cls))
    except KeyError:
        chain = (cls,)
    snake_case = (snake(c) for c in chain)
    return any(s in _unit_motions() for s in snake_case)


@dataclass(frozen=True)
class Dropped:
    """A FOON unit that became no instruction, and why (in domain words)."""

    line: int
    motion: str
    reason: str

    def __str__(self) -> str:
        return f"line {self.line}: {self.motion}: {self.reason}"


@dataclass(frozen=True)
class FoonTranslation:
    """A FOON graph as planner input (seed 000, 3.2): the generated text, one instruction per
    FOON unit with a main motion (several for a unit that moves several ingredients one by one),
    the units that became none (with the reason), and the notes on units realised by another
    motion than their own.  ``unit_of[i]`` is the file line of the FOON unit instruction ``i``
    came from.  ``needed``: labels an instruction names that neither the graph's starting objects
    nor an earlier instruction provide (the scene must hold them)."""

    text: str
    instructions: tuple[Any, ...]
    dropped: tuple[Dropped, ...]
    notes: tuple[str, ...]
    unit_of: tuple[int, ...]
    needed: tuple[FoonObject, ...]


def _result_states(mapping: FoonMapping, before: FoonObject | None, after: FoonObject) -> list[str]:
    """States ``after`` has that ``before`` lacks, as sous state names (valid constants only)."""
    had = set(before.state_labels) if before is not None else set()
    out = []
    for s in after.state_labels:
        if s in had or (" " in s and s not in mapping.states):
            continue
        name = mapping.states.get(s) or _snake(s)
        if re.fullmatch(r"[a-z][a-z0-9_]*", name):
            out.append(name)
    return out


def _class_of(mapping: FoonMapping, label: str) -> str:
    """The class of an object label (:meth:`FoonMapping.object_class`: one the import added is a
    class of its own); a label the mapping does not know is looked up as a food."""
    cls = mapping.object_class(label)
    if cls is None:
        found, parent = _terms().object(label, "Food")
        cls = found or parent
    return cls or "PhysicalObject"


def _product_role(antecedent: Any, cls: str | None) -> str:
    """Which role of an earlier instruction a mention of its product stands for, as the planner
    resolves it (reasoner.plan: the role of the same class, else the first referring object role)."""
    roles = [("object" if k == 0 else f"object{k + 1}", m) for k, m in enumerate(antecedent.objects)]
    roles += [("tool", antecedent.tool), ("target", antecedent.target)]
    for role, m in roles:
        if m is not None and m.refers_to is None and m.cls == cls:
            return role
    for role, m in roles:
        if m is not None and m.refers_to is not None and role.startswith("object"):
            return role
    return "object"


def _bears_food(mapping: FoonMapping, obj: FoonObject) -> bool:
    """The node is a food (or seasoning) somewhere, or a container holding some: what a unit's
    order matters for (an appliance's or a tool's state, such as the faucet off, recurs in FOON)."""
    return bool(obj.ingredients) or (obj.container is not None and _is(mapping, obj.label, "Food", "Seasoning"))


def _shortened(graph: FoonGraph) -> dict[str, str]:
    """Objects FOON writes under another label than their node's, mapped to the node's label: a
    related object or an ingredient no node has that is a node's label in the singular or plural
    (the course FOON's "ribs" for its node "rib"), an ingredient named by the head noun of the one
    node in its container (the box holds {foil}: the aluminium foil), or a related object cut short (``in [muff]`` for
    the muffin pan, ``in [pan]`` for the cooking pan) -- it starts (cut inside a word) or ends (its
    head noun) the label of exactly one node that every object said to be in it could be in (not
    itself: the muffin cup in the muff is not the muff)."""
    labels = {o.label for o in graph.objects}
    by_norm: dict[str, set[str]] = {}
    by_head: dict[str, set[str]] = {}
    for x in labels:
        by_norm.setdefault(_norm(x), set()).add(x)
        words = _norm(x).split(" ")
        if len(words) > 1:
            by_head.setdefault(words[-1], set()).add(x)
    inside_of: dict[str, set[str]] = {}  # container -> the labels of the nodes FOON puts in it
    for o in graph.objects:
        if o.container:
            inside_of.setdefault(o.container, set()).add(o.label)
    vocabulary = _terms().vocabulary
    candidates: dict[str, set[str]] = {}
    plurals: set[str] = set()
    for o in graph.objects:
        for st in o.states:
            for item in (*(st.ingredients or ()), *((st.related,) if st.related else ())):
                if item in labels or item in plurals:
                    continue
                word = _norm(item)
                forms = (word + "s", word + "es", word[:-1] if word.endswith("s") else "",
                         word[:-2] if word.endswith("es") else "")
                plural = {x for f in forms if f for x in by_norm.get(f, ())}
                if st.ingredients and item in st.ingredients and not plural:  # the box holds {foil}:
                    plural = {x for x in inside_of.get(o.label, ())  # the aluminium foil in the box
                              if _norm(x).endswith(" " + word)}
                if len(plural) == 1:
                    candidates[item] = plural
                    plurals.add(item)
            short = st.related
            if not short or st.label not in CONTAINMENT or short in labels or short in plurals or len(short) < 3:
                continue
            word = _norm(short)
            words = word.split(" ")
            full = {x for x in by_head.get(words[-1], ()) if x != o.label and _norm(x).endswith(" " + word)}
            # cut short inside a word; a word of its own ("pan" beside a pancake) is no such cut
            if not any(vocabulary.is_object_word(w) for w in words):
                full |= {x for x in labels if x != o.label and _norm(x).startswith(word)}
            candidates[short] = candidates[short] & full if short in candidates else full
    return {short: next(iter(full)) for short, full in candidates.items() if len(full) == 1}


def _with_full_labels(graph: FoonGraph, shortened: dict[str, str]) -> FoonGraph:
    """The graph with each object FOON names by another label written with its node's label (see
    :func:`_shortened`), in related objects and ingredient sets."""
    if not shortened:
        return graph

    def fix(o: FoonObject) -> FoonObject:
        states = tuple(FoonState(st.label, shortened.get(st.related, st.related),
                                 None if st.ingredients is None
                                 else tuple(dict.fromkeys(shortened.get(i, i) for i in st.ingredients)), st.id)
                       for st in o.states)
        return FoonObject(o.label, states, o.in_motion, o.id, o.dish_type) if states != o.states else o

    units = tuple(FoonUnit(tuple(map(fix, u.inputs)), u.motion, tuple(map(fix, u.outputs)), u.line)
                  for u in graph.units)
    return FoonGraph(units, graph.source, graph.comments, graph.problems)


def _products(graph: FoonGraph) -> set[str]:
    """Labels a unit makes (the egg white and yolk of a cracked egg, the pizza dough of a fermented
    dough): first seen as an output that is none of the unit's inputs nor in them.  A container's
    ingredient set that names one later is no starting object."""
    made: set[str] = set()
    seen: set[str] = set()
    for unit in graph.units:
        had = {o.label for o in unit.inputs} | {i for o in unit.inputs for i in o.ingredients}
        seen.update(o.label for o in unit.inputs)
        made.update(o.label for o in unit.outputs if o.label not in had and o.label not in seen)
        seen.update(o.label for o in unit.outputs)
    return made


def dependency_order(graph: FoonGraph, mapping: FoonMapping | None = None) -> FoonGraph:
    """The graph with its units in an order where each unit comes after the units that make its
    inputs (seed 000, 3.1: a FOON subgraph is a network, its file order only one way to write it).

    FOON-111 files are written in the order the video shows, which sometimes lists a unit after the
    one that uses its output (basil scooped into a spoon written after the spoon is poured into the
    bowl).  A unit ``C`` whose input node (food or a container holding food, by key) no earlier
    unit makes but a later unit ``P`` does is moved after ``P`` -- unless ``P`` depends on ``C``
    (then the node is a starting node FOON writes again, such as green beans on their plate at the
    start and at the end) or the video's times do not show ``P`` starting before ``C`` ends --
    and every unit keeps its file order otherwise.  ``unit.line`` keeps the file line.
    """
    import heapq

    mapping = _mapping(graph, mapping)
    units = graph.units
    producers: dict[ObjectKey, list[int]] = {}
    for k, unit in enumerate(units):
        for o in unit.outputs:
            producers.setdefault(o.key, []).append(k)
    after: list[set[int]] = [set() for _ in units]  # after[c]: the units c must follow
    late: list[tuple[int, int]] = []
    for c, unit in enumerate(units):
        for o in unit.inputs:
            made_by = [p for p in producers.get(o.key, ()) if p != c]
            earlier = [p for p in made_by if p < c]
            if earlier:
                after[c].add(max(earlier))
            elif made_by and _bears_food(mapping, o):
                late.append((c, min(made_by)))
    if not late:
        return graph

    def reaches(start: int, goal: int) -> bool:
        """Does ``start`` depend on ``goal`` (through the constraints so far)?"""
        stack, seen = [start], {start}
        while stack:
            k = stack.pop()
            if k == goal:
                return True
            for j in after[k]:
                if j not in seen:
                    seen.add(j)
                    stack.append(j)
        return False

    def seconds(text: str | None) -> float | None:
        parts = (text or "").split(":")
        try:
            return sum(float(x) * 60 ** k for k, x in enumerate(reversed(parts))) if text else None
        except ValueError:  # FOON-111 writes "Assumed" for a unit the video does not show
            return None

    def shown_before(p: int, c: int) -> bool:
        """The video shows ``p`` start before ``c`` ends (else ``p`` makes another node of the same
        key: FOON's one label "bowl" for two bowls).  Without the video's times (the course dialect,
        a retrieved task tree, "Assumed") the written order stands."""
        start, end = seconds(units[p].motion.start), seconds(units[c].motion.end)
        return start is not None and end is not None and start < end

    moved = False
    for c, p in late:
        if shown_before(p, c) and not reaches(p, c):
            after[c].add(p)
            moved = True
    if not moved:
        return graph
    waiting = [len(a) for a in after]
    followers: list[list[int]] = [[] for _ in units]
    for c, deps in enumerate(after):
        for p in deps:
            followers[p].append(c)
    ready = [k for k, n in enumerate(waiting) if n == 0]
    heapq.heapify(ready)
    order: list[int] = []
    while ready:
        k = heapq.heappop(ready)
        order.append(k)
        for c in followers[k]:
            waiting[c] -= 1
            if waiting[c] == 0:
                heapq.heappush(ready, c)
    if len(order) < len(units):  # a cycle of forward constraints (FOON takes its own output): keep it
        return graph
    return FoonGraph(tuple(units[k] for k in order), graph.source, graph.comments, graph.problems)


def _stands_for(antecedent: Any, label: str, cls: str, vocabulary: Any) -> str:
    """The class a mention of an earlier instruction's product carries, so that the planner takes
    it for the right object of that instruction (seed 000, 3.2: a product is the food it was made
    from).  ``reasoner.plan`` resolves the mention to the antecedent's role of the mention's class,
    else to its first object that refers further back.

    The product is the antecedent's object of the same label (the chocolate chips mixed with
    flour are the chocolate chips), else its first food (:func:`translate` writes foods before
    seasonings, poured ones last): the meat mix of ground beef, wine and sauces is the beef, which
    a hand can carry to the grill, not the hot sauce.
    """
    objects = antecedent.objects
    named = [m.cls for m in (*objects, antecedent.tool, antecedent.target)
             if m is not None and m.refers_to is None]
    meant = next((m for m in objects if m.text == label), None)
    if meant is None:
        meant = next((m for m in objects if m.cls is not None and vocabulary.is_a(m.cls, "Food")), None)
    if meant is None or meant.cls is None:
        return cls
    if meant.refers_to is None:
        return meant.cls
    first = next((m for m in objects if m.refers_to is not None), None)
    if first is meant and cls in named:  # the class would pick another role: one no role has
        return next((c for c in ("Food", "PhysicalObject") if c not in named), cls)
    return cls


def translate(graph: FoonGraph, mapping: FoonMapping | None = None) -> FoonTranslation:
    """Translate a FOON graph into recipe instructions for the sous planner (seed 000, 3.2: the
    main motions of the text become main units; FOON's own units are the recipe's steps).

    Per FOON unit: the motion label maps to an ontology MainMotion class; a class with no unit in
    the library (nor in FOON's extra units, :func:`foon_unit_dir`), is realised by the closest
    motion its effect names (an ingredient that lands in another container: Place) or dropped
    with the reason; pick-and-place is a sub-motion, which the planner inserts itself; a unit that
    changes only FOON's hand (a wet hand) is dropped.  A motion that works foods in place (mix, stir) but only
    moves one food out of its container (paprika shaken into the mortar) is a Pour.  Roles:
    ``object``, ``object2``... the unit's input foods (or, when it names only a container, what the
    container holds; or what the unit changes, such as a jar it opens), ``tool`` its utensil,
    ``target`` the container the food lands in or is worked in; an appliance is the object of
    turning on and off.  A food an earlier instruction made refers to it (``refers_to``), with the
    class of the object it stands for (:func:`_stands_for`).  Labels FOON writes short or in the
    plural are read as their nodes' (:func:`_shortened`, recorded in the notes).  Pour,
    place and season move one ingredient each: a unit moving several becomes one per ingredient.
    No food moves into a product made where it already lies, and a unit that works foods together
    (a mix, not a pour) works every food its product is made of there, also one FOON leaves out of
    the product's ingredients (the egg of the omelette's egg mixture).
    The states a unit gives its objects are its ``result`` parameters.  Units are taken in
    :func:`dependency_order` (a unit after the units that make its inputs), not always the file's,
    and the objects of a label FOON writes twice on one side of a unit are told apart
    (:func:`kb.foon_instances.distinct_instances`: the second bowl), with a note for each label.
    """
    from kb.recipe import Instruction, Mention

    mapping = _mapping(graph, mapping)
    shortened = _shortened(graph)
    graph, instance_notes = _distinct_objects(dependency_order(_with_full_labels(graph, shortened), mapping))
    vocabulary = mapping.vocabulary
    text = ""
    out: list[Any] = []
    unit_of: list[int] = []
    dropped: list[Dropped] = []
    notes: list[str] = [f"'{short}' read as '{full}' (no node has that label; it is short for this one)"
                        for short, full in shortened.items()] + instance_notes
    made: dict[str, int] = {}
    starting = {o.label for o in graph.starting_objects}
    known = set(starting)
    products = _products(graph)
    for o in graph.starting_objects:
        known.update(i for i in o.ingredients if i not in products)
    needed: dict[str, FoonObject] = {}
    switched: dict[str, str] = {}  # appliance -> on/off, as the instructions leave it
    where: dict[str, str] = {}  # object -> the object it is in or on, as the units leave it

    def locate(objs: Iterable[FoonObject]) -> None:
        for o in objs:
            if o.container:
                where[o.label] = o.container
            for item in o.ingredients:
                if item != o.label:
                    where[item] = o.label

    def vessel(label: str | None) -> str | None:
        """A landing place that is a food (dressing on the carrots) stands for the container it is in."""
        seen = set()
        while label is not None and label not in seen and _is(mapping, label, "Food", "Seasoning"):
            seen.add(label)
            label = here.get(label) or where.get(label)  # a product of this unit: where it is made
        return None if label in seen else label

    locate(graph.starting_objects)
    for o in graph.starting_objects:
        if _is(mapping, o.label, "Appliance"):
            names = {mapping.states.get(x, _snake(x)) for x in o.state_labels}
            switched.setdefault(o.label, "on" if "on" in names else "off")

    def cls_of(label: str) -> str:
        return _class_of(mapping, label)

    def mention(label: str, start: int, product: bool) -> Mention:
        words = _norm(label).split(" ")
        refers = made.get(label) if product else None
        if refers is None and label not in known:
            needed.setdefault(label, FoonObject(label))
            known.add(label)
        cls = cls_of(label) if refers is None else _stands_for(out[refers], label, cls_of(label), vocabulary)
        return Mention(label, (start, start + len(label)), cls, words[-1] if words else label,
                       None, refers)

    def emit(verb: str, motion: str, params: tuple[tuple[str, str], ...], objects: list[str],
             tool: str | None, target: str | None, unit: FoonUnit) -> None:
        nonlocal text
        start = len(text)
        text += verb
        # the foods first, poured ones last: what the unit's product stands for (the beef of a meat
        # mix, not the wine or the sauce poured over it)
        objects = sorted(objects, key=lambda o: (not vocabulary.is_a(cls_of(o), "Food"), o in poured))
        objs = []
        for k, label in enumerate(objects):
            text += " and " if k else " "
            objs.append(mention(label, len(text), True))
            text += label
        kept, seen = [], set()
        for m in objs:  # two mentions of one earlier product are one object (the planner's pronouns)
            key = (m.refers_to, _product_role(out[m.refers_to], m.cls)) if m.refers_to is not None else m.text
            if key not in seen:
                seen.add(key)
                kept.append(m)
        objs = kept
        tool_m = target_m = None
        if tool:
            text += " with "
            tool_m = mention(tool, len(text), False)
            text += tool
        if target:
            text += " into " if motion not in ("TurnOn", "TurnOff") else " on "
            target_m = mention(target, len(text), False)
            text += target
        text += "."
        out.append(Instruction(index=len(out), motion=motion, verb=verb, span=(start, start + len(verb)),
                               objects=tuple(objs), tool=tool_m, target=target_m,
                               params=tuple(sorted(set(params))), sentence=(start, len(text))))
        unit_of.append(unit.line)
        text += "\n"
        if motion in ("Pour", "Season"):
            poured.update(objects)

    previous: tuple[FoonObject, ...] = ()
    here: dict[str, str] = {}  # product -> where this unit makes it
    left: dict[str, str] = {}  # food -> where the last unit that moved it left it
    poured: set[str] = set()  # what an instruction poured (a liquid or a powder, not a solid food)
    for unit in graph.units:
        locate(previous)
        left.update((i, o.label) for o in previous for i in o.ingredients if i != o.label)
        left.update((o.label, o.container) for o in previous if o.container)
        previous = unit.outputs
        here = {o.label: o.container for o in unit.outputs if o.container}
        label = unit.motion.label.rstrip("*").strip()
        after = {}
        for o in unit.outputs:
            after.setdefault(o.label, o)
        # FOON's "hand" is the robot's own hand: a free hand of the unit, not an object to fetch
        inputs = [o for o in dict((o.label, o) for o in unit.inputs).values() if _norm(o.label) not in _HANDS]
        appliances = [o for o in inputs if _is(mapping, o.label, "Appliance")]
        tools = [o for o in inputs if _is(mapping, o.label, "Tool")]
        foods = [o for o in inputs if _is(mapping, o.label, "Food", "Seasoning")]
        medium = [o for o in foods if any(st.label == "from" and st.related and
                                          _is(mapping, st.related, "Appliance") for st in o.states)]
        if medium and len(foods) > len(medium):  # rinsing under the tap: the water is no ingredient
            foods = [o for o in foods if o not in medium]
        moved = [o for o in foods if after.get(o.label) is not None and after[o.label].container
                 and after[o.label].container != o.container]
        into: dict[str, str] = {}  # food -> the output container that now holds it (contains {...})
        for o in foods:
            if o.label not in after:
                # not into a product made where the food is (egg, salt and pepper mixed in their bowl
                # into the egg mixture, which FOON says holds the salt and pepper): worked in place
                into.update((o.label, c.label) for c in unit.outputs
                            if o.label in c.ingredients and c.label not in (o.label, o.container)
                            and (c.container is None or c.container != o.container))
        # a food that becomes a new product somewhere else lands there (the egg cracked into the bowl
        # is the egg white and yolk in the bowl)
        own_labels = {o.label for o in unit.inputs}
        new_foods = [c for c in unit.outputs if c.label not in own_labels and c.container
                     and _is(mapping, c.label, "Food", "Seasoning")]
        for o in foods:
            if o.label not in after and o.label not in into and new_foods:
                if new_foods[0].container not in (o.label, o.container):
                    into[o.label] = new_foods[0].container
        moved += [o for o in foods if o.label in into and o not in moved]
        reworked = any(o.label not in after or after[o.label] != o for o in foods)
        if not moved and not reworked:  # a container-less unit: what went into which container
            moved = [o for o in inputs if o not in tools and o not in appliances
                     and after.get(o.label) is not None and after[o.label].container
                     and after[o.label].container != o.container and after[o.label].container != o.label]
        cls = mapping.ontology_class(unit.motion.label, "motion")
        resolved = _main_motion(mapping, unit.motion.label)
        makers = [made[o.label] for o in unit.inputs if o.label in made]

        def carry(unit: FoonUnit = unit, makers: list[int] = makers) -> None:
            own = {o.label for o in unit.inputs} | {i for o in unit.inputs for i in o.ingredients}
            for o in unit.outputs:  # a new product of a unit with no instruction: its inputs' maker
                if makers and o.label not in own and o.label not in known:
                    made[o.label] = max(makers)

        if unit.outputs and all(_norm(o.label) in _HANDS for o in unit.outputs):
            what = ", ".join(" ".join(o.state_labels) or "as it was" for o in unit.outputs)
            dropped.append(Dropped(unit.line, label, f"it changes only the hand ({what}), the robot's own "
                                                     "gripper, whose state the planner does not model"))
            continue
        if cls is not None and vocabulary.is_a(cls, "SubMotion"):
            dropped.append(Dropped(unit.line, label, f"{cls} is a sub-motion: the planner inserts it "
                                                     "wherever an object must be somewhere"))
            carry()
            continue
        motion, params = resolved if resolved is not None else (None, ())
        if motion is not None and not _has_unit(motion):
            if moved:
                notes.append(f"line {unit.line}: {label}: no unit for {motion}; realised as Place (it "
                             f"moves {moved[0].label})")
                params = (*params, ("variant", _snake(motion)))
                motion = "Place"
            else:
                dropped.append(Dropped(unit.line, label, f"no functional unit for {motion} (nor for a "
                                                         "superclass) and it moves no ingredient"))
                carry()
                continue
        if motion is None:
            if moved:
                notes.append(f"line {unit.line}: {label}: not an ontology motion; realised as Place "
                             f"(it moves {moved[0].label})")
                motion, params = "Place", (("variant", _snake(label)),)
            else:
                what = ", ".join(f"{o.label} {' '.join(o.state_labels)}".strip() for o in unit.outputs)
                dropped.append(Dropped(unit.line, label, "the ontology has no main motion for it and it "
                                       f"moves no ingredient (its outputs: {what})"))
                carry()
                continue
        if (_unit_of(motion) in _IN_PLACE_UNITS and len(moved) == 1 and foods == moved
                and moved[0].container is not None):
            # one food shaken out of its shaker into the mortar: a transfer, not a mix in place
            notes.append(f"line {unit.line}: {label}: it only moves {moved[0].label} out of the "
                         f"{moved[0].container}; realised as Pour")
            motion, params = "Pour", (*params, ("variant", _snake(motion)))
        # --- roles
        if motion in ("TurnOn", "TurnOff"):
            device = appliances[0].label if appliances else "stove"
            if not appliances:
                notes.append(f"line {unit.line}: {label}: no appliance named; the stove assumed")
            wanted = "on" if motion == "TurnOn" else "off"
            if switched.get(device, "off") == wanted:
                dropped.append(Dropped(unit.line, label, f"the {device} is already {wanted} (FOON switches "
                                                         "it twice)"))
                continue
            switched[device] = wanted
            emit(label, motion, params, [device], None, None, unit)
            made[device] = len(out) - 1
            continue
        landing = [into.get(o.label) or after[o.label].container for o in moved]
        target = landing[0] if landing else None
        if target is None:  # worked in place: the container the foods are in
            holders = [o.container for o in foods if o.container]
            holders += [o.label for o in inputs if o.ingredients and o not in foods]
            target = holders[0] if holders else None
        changed = [o.label for o in inputs if o not in tools and o not in appliances
                   and after.get(o.label) is not None and after[o.label] != o]
        # a unit that works foods together (not one that only moves them) also works the foods a product
        # is made of where they are (the coriander in the pan the pepper goes into, for the spice mixture)
        made_at = {c.container for c in unit.outputs if c.container and c.label not in own_labels
                   and _is(mapping, c.label, "Food", "Seasoning")}
        in_place = [o for o in foods if o not in moved and o.label not in after and o.container in made_at]
        objects = [o.label for o in (moved + (in_place if motion not in ("Pour", "Place", "Season") else [])
                                     if moved else foods)]
        if _unit_of(motion) in ("open", "cover"):  # a vessel (or an appliance's lid) opened or covered
            lids = [o.label for o in inputs if o not in tools and o not in foods
                    and after.get(o.label) is not None and after[o.label] != o]
            objects = lids or objects
        if not objects:  # the unit names only a container: what it holds
            objects = [i for o in inputs for i in o.ingredients if i in known or i in made]
        if not objects:  # what the unit changes (a jar it opens, a pan it heats)
            objects = changed
        if not objects:
            objects = [o.label for o in inputs if o not in tools and o not in appliances][:1]
        target = vessel(target)
        if target in objects or (target is not None and _norm(target) in _HANDS):
            target = None
        if target is not None and _unit_of(motion) in _HEATER_UNITS and _is(mapping, target, "Appliance"):
            notes.append(f"line {unit.line}: {label}: the {target} is the heater, not a vessel (heated itself)")
            target = None
        sources = {o.container for o in moved}  # where the food comes from is no tool (the foil it lies on)
        sources |= {o.label for o in inputs if any(m.label in o.ingredients for m in moved)}
        tool = next((o.label for o in tools if o.label != target and o.label not in sources
                     and o.label not in objects), None)
        results = []
        for name in objects:
            before = next((o for o in inputs if o.label == name), None)
            if name in after:
                results += _result_states(mapping, before, after[name])
        params = (*params, *(("result", r) for r in dict.fromkeys(results)))
        if landing and target is not None and target == vessel(landing[0]):
            params = (*params, ("foon", "moves"))
        if not objects:
            dropped.append(Dropped(unit.line, label, "it acts on no object the planner can name "
                                                     f"(inputs: {', '.join(o.label for o in inputs)})"))
            carry()
            continue
        one_each = motion in ("Pour", "Place", "Season") and len(objects) > 1
        groups = [[o] for o in objects] if one_each else [objects]
        for group in groups:
            m = motion
            # where the earlier units left it (scooped into the serving spoon), else where FOON says
            source = left.get(group[0]) or next((o.container for o in foods if o.label == group[0]), None)
            if m in ("Pour", "Season") and not (source and _is(mapping, source, "Container")):
                notes.append(f"line {unit.line}: {label}: {group[0]} is not in a container "
                             f"({source or 'loose'}); realised as Place")
                m = "Place"
            emit(label, m, params if m == motion else (*params, ("variant", _snake(motion))),
                 group, tool, target, unit)
            for name in group:
                made[name] = len(out) - 1
        inputs_labels = {o.label for o in unit.inputs} | {i for o in unit.inputs for i in o.ingredients}
        worked_food = any(_is(mapping, name, "Food", "Seasoning") for group in groups for name in group)
        for o in unit.outputs:  # a new product refers to this instruction; what passes through keeps its maker
            if o.label not in inputs_labels and (worked_food or o.label not in known):
                made[o.label] = len(out) - 1
    return FoonTranslation(text, tuple(out), tuple(dropped), tuple(notes), tuple(unit_of),
                           tuple(needed.values()))


def to_instructions(graph: FoonGraph, mapping: FoonMapping | None = None) -> list[Any]:
    """The FOON graph as recipe instructions for the sous planner (see :func:`translate`)."""
    return list(translate(graph, mapping).instructions)


def instruction_text(graph: FoonGraph, mapping: FoonMapping | None = None) -> str:
    """The generated sentences the spans of :func:`to_instructions` point into."""
    return translate(graph, mapping).text


_PLACES = {
    "left_storage": ((-0.50, 0.40), (0.30, 0.50)),
    "work_space": ((0.00, 0.30), (0.45, 0.25)),
    "stove": ((0.00, 0.60), (0.40, 0.20)),
    "right_storage": ((0.50, 0.40), (0.30, 0.50)),
}


def _snake(label: str) -> str:
    return re.sub(r"[^0-9a-z]+", "_", label.lower()).strip("_") or "object"


def _brought_in(graph: FoonGraph) -> set[ObjectKey]:
    """Starting nodes (by key) of a food in a container that an earlier unit put it in: the egg white
    and yolk a later unit writes in the bowl it was poured into (the pour lists the bowl that holds
    it, not the food's node there).  A food a unit lists in a container without bringing it there
    (the sugar FOON writes into the blender jar, no input of the unit) is not brought in."""
    filled: dict[tuple[str, str], int] = {}  # (food, container) -> the first unit that puts it there
    used: dict[ObjectKey, int] = {}  # a node -> the first unit that takes it
    for k, u in enumerate(graph.units):
        had = {(item, o.label) for o in u.inputs for item in o.ingredients}
        had |= {(o.label, o.container) for o in u.inputs if o.container}
        moving = {item for item, _ in had} | {o.label for o in u.inputs}  # what the unit can put somewhere
        for o in u.inputs:
            used.setdefault(o.key, k)
        for o in u.outputs:
            for item in o.ingredients:
                if item in moving and (item, o.label) not in had:
                    filled.setdefault((item, o.label), k)
    return {o.key for o in graph.starting_objects
            if filled.get((o.label, o.container or ""), len(graph.units)) < used[o.key]}


def scene_for(graph: FoonGraph, mapping: FoonMapping | None = None,
              translation: FoonTranslation | None = None) -> Any:
    """A generated :class:`kb.scene.Scene` holding the graph's starting objects (seed 000, Fig. 15).

    The starting objects are the inputs no unit produces, one per label (the objects of a label FOON
    writes twice on one side of a unit are told apart first: :mod:`kb.foon_instances`), but not a
    food in a container an earlier unit put it in (FOON lists the bowl the egg was poured into,
    not the egg's node there), plus what a starting container holds (``contains {...}``) without a
    node of its own, and any object an instruction names that nothing provides
    (:attr:`FoonTranslation.needed`).  An object that starts in or on
    another object of the scene stays there (cream in its carton); a liquid or a seasoning that FOON
    puts in nothing starts in a cup of its own (``<name>_cup``, without a FOON label), which pours it.
    The others, and the cups, stand alternately in the left and right storage spaces, apart by their
    props' footprints (the space grown where they do not fit: :func:`kb.layout.lay_out`).  A stove
    stands on the stove place (one is added, switched off, when the graph names none), and any other
    cooker (an oven, a grill) on it, side by side; the work space is free.
    ``translation`` is the graph's :func:`translate` under ``mapping`` when the caller has it (the
    one that is planned); the scene serves its instructions.
    """
    from dataclasses import replace

    from kb.layout import lay_out
    from kb.props import prop_for
    from kb.scene import Place, Scene, SceneObject, load_robot

    mapping = _mapping(graph, mapping)
    if translation is None:
        translation = translate(graph, mapping)
    graph = _distinct_objects(dependency_order(_with_full_labels(graph, _shortened(graph)), mapping))[0]
    firsts: dict[str, FoonObject] = {}
    brought = _brought_in(graph)
    for obj in graph.starting_objects:
        if _norm(obj.label) in _HANDS or obj.key in brought:  # FOON's hand is the robot's own
            continue
        firsts.setdefault(obj.label, obj)
    inside_of: dict[str, set[str]] = {}  # container -> the labels of the nodes FOON puts in it
    for o in graph.objects:
        if o.container:
            inside_of.setdefault(o.container, set()).add(o.label)

    def named_by(item: str, holder: str) -> bool:
        """A node in the container that the ingredient set names for short ("rice" for the white
        rice in the measuring cup): one object, not two."""
        cls = _class_of(mapping, item)
        return any(_norm(x).endswith(" " + _norm(item)) or (cls not in ("Food", "PhysicalObject")
                                                           and _class_of(mapping, x) == cls)
                   for x in inside_of.get(holder, ()) if x != item)

    made_here = _products(graph)
    for obj in graph.starting_objects:
        for item in obj.ingredients:
            if (item not in firsts and item != obj.label and item not in made_here
                    and not named_by(item, obj.label)):
                firsts[item] = FoonObject(item, (FoonState("in", related=obj.label),))
    for obj in translation.needed:
        firsts.setdefault(obj.label, obj)
    vocabulary = mapping.vocabulary
    if not any(vocabulary.is_a(_class_of(mapping, label), "Stove") for label in firsts):
        firsts["stove"] = FoonObject("stove", (FoonState("off"),))
    classes = {label: _class_of(mapping, label) for label in firsts}
    extra: dict[str, str] = {}  # label -> class: utensils the units use by default
    for ins in translation.instructions:
        unit = _unit_of(ins.motion)
        named = {"tool": ins.tool, "target": ins.target, "object": ins.objects[0] if ins.objects else None}
        for role, snake_cls in _default_needs().get(unit or "", ()):
            cls = "".join(w[:1].upper() + w[1:] for w in snake_cls.split("_"))
            if named.get(role) is not None or role == "heater":
                continue
            if not any(vocabulary.is_a(c, cls) for c in (*classes.values(), *extra.values())):
                extra[snake_cls.replace("_", " ")] = cls
    for label, cls in extra.items():
        if label not in firsts:
            firsts[label] = FoonObject(label)
            classes[label] = cls

    def chain(cls: str) -> set[str]:
        try:
            found = (cls, *vocabulary.superclasses(cls))
        except KeyError:
            found = (cls,)
        return {snake(c) for c in found}

    kinds = {label: chain(classes.get(label) or _class_of(mapping, label)) for label in firsts}
    names: dict[str, str] = {}
    for label in firsts:
        base = _snake(label)
        # an object is not named as a class another object is of (FOON's "container" beside a bowl):
        # the planner's facts name classes and objects alike (isa(bowl,container))
        clash = any(base in kinds[other] for other in firsts if other != label)
        name, k = (f"{base}_1", 2) if clash else (base, 2)
        while name in names.values() or name in _PLACES:
            name, k = f"{base}_{k}", k + 1
        names[label] = name
    inside: dict[str, str] = {}
    for label, obj in firsts.items():
        holder = obj.container
        if holder in names and holder != label:
            up = holder
            while up in inside and up != label:
                up = inside[up]
            if up != label:  # no cycle of objects in each other
                inside[label] = holder

    def states_of(obj: FoonObject) -> tuple[str, ...]:
        return tuple(dict.fromkeys(mapping.states.get(s, _snake(s)) for s in obj.state_labels
                                   if " " not in s or s in mapping.states))

    storage: list[str] = []
    counter: list[str] = []
    objects: list[SceneObject] = []
    cups: dict[str, str] = {}  # label -> the cup that holds it
    cookers: list[str] = []
    parents = mapping.parents
    for label, obj in firsts.items():
        cls = classes.get(label) or _class_of(mapping, label)
        if label in inside:
            objects.append(SceneObject(names[label], cls, names[inside[label]], states_of(obj),
                                       props={"foon_label": label}))
        elif any(vocabulary.is_a(cls, c) for c in COOKERS):
            if prop_for(SceneObject(names[label], cls, "stove"), parents).fixed:  # the stove itself
                objects.append(SceneObject(names[label], cls, "stove", states_of(obj), _PLACES["stove"][0],
                                           props={"foon_label": label}))
            else:  # an oven, a grill, a toaster: on the stove's top, side by side
                cookers.append(label)
        elif vocabulary.is_a(cls, "Appliance"):  # too heavy to fetch: it stands on the counter
            counter.append(label)
        elif prop_for(SceneObject(names[label], cls, "left_storage"), parents).kind == "liquid":
            # milk or sugar that FOON puts in no container: in a cup of its own, that pours it
            cup, k = f"{names[label]}_cup", 2
            while cup in names.values() or cup in cups.values() or cup in _PLACES:
                cup, k = f"{names[label]}_cup_{k}", k + 1
            cups[label] = cup
            objects.append(SceneObject(names[label], cls, cup, states_of(obj), props={"foon_label": label}))
            storage.append(label)
        else:
            storage.append(label)
    sides = {"left_storage": storage[0::2], "right_storage": storage[1::2], "work_space": counter, "stove": cookers}

    def standing(label: str, side: str) -> SceneObject:
        """What stands in the place for ``label``: the object, or the cup that holds it."""
        if label in cups:
            return SceneObject(cups[label], "Cup", side)
        return SceneObject(names[label], classes.get(label) or _class_of(mapping, label), side,
                           states_of(firsts[label]), props={"foon_label": label})

    laid = {side: [standing(label, side) for label in labels] for side, labels in sides.items()}
    at, places = lay_out({name: Place(name, center, size) for name, (center, size) in _PLACES.items()}, laid,
                         load_robot("dual-panda"), parents)
    objects += [replace(o, at=at[o.name]) for items in laid.values() for o in items]
    stem = Path(graph.source).stem if graph.source else "graph"
    return Scene(f"foon-{stem}", "dual-panda", places, tuple(objects), graph.source)


def _clock(seconds: float) -> str:
    minutes, rest = divmod(max(seconds, 0.0), 60.0)
    text = f"{int(minutes)}:{rest:05.2f}"
    return text[:-3] if text.endswith(".00") else text


def _motion_label(motion: str) -> str:
    labels = _terms().vocabulary.labels(motion)
    if labels:
        return labels[0]
    return re.sub(r"(?<!^)(?=[A-Z])", " ", motion).lower()


def plan_to_foon(plan: Any) -> str:
    """A sous plan (:class:`kb.model.Plan`) as FOON text (seed 000, 3.1.5: FOON plus hands and tools).

    Every unit - main and inserted sub-units - becomes a FOON unit: object nodes keep their states
    and say where they are (``in [left storage]``, ``in [right hand]``); hand nodes become FOON
    objects such as ``right hand`` with state ``empty`` or ``holding [knife]``; the motion line
    carries the unit's ontology label (parameters in parentheses) and its start and end times.  An
    object whose node changes in a unit is marked as moving (FOON's motion flag).
    """
    from kb.model import HandNode, ObjectNode

    def label(name: str) -> str:
        return name.replace("_", " ")

    def node_key(node: Any) -> tuple[str, str]:
        return ("hand", node.hand) if isinstance(node, HandNode) else ("object", node.name)

    def foon_object(node: Any, moved: bool) -> FoonObject:
        if isinstance(node, HandNode):
            states = ((FoonState("empty"),) if node.holding is None
                      else (FoonState("holding", related=label(node.holding)),))
            return FoonObject(f"{label(node.hand)} hand", states, moved)
        assert isinstance(node, ObjectNode)
        names = _terms().state_names
        states = (tuple(FoonState(names.get(s, label(s))) for s in node.state)
                  + (FoonState("in", related=label(node.place)),))
        return FoonObject(label(node.name), states, moved)

    units = []
    for unit in plan.units:
        after = {node_key(n): n for n in unit.outputs}
        inputs = tuple(foon_object(n, after.get(node_key(n), n) != n) for n in unit.inputs)
        before = {node_key(n): n for n in unit.inputs}
        outputs = tuple(foon_object(n, before.get(node_key(n), n) != n) for n in unit.outputs)
        name = _motion_label(unit.motion.motion)
        if unit.motion.params:
            name += f" ({', '.join(v for _, v in unit.motion.params)})"
        units.append(FoonUnit(inputs, FoonMotion(name, _clock(unit.start), _clock(unit.end)), outputs))
    comments = [f" sous plan: {len(plan.units)} units, makespan {plan.makespan:g} s, "
                f"hands {', '.join(plan.hands)}"]
    if plan.scene:
        comments.append(f" scene: {plan.scene}")
    if plan.recipe:
        comments += [f" recipe: {line}" for line in plan.recipe.splitlines()]
    return write_foon(units, comments)
