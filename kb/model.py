"""The typed model every layer speaks (DESIGN.md, "Contracts that stay stable").

Seed 000, section 3.1: a task is a graph of *functional units*; each unit joins input
*object nodes* and *hand nodes* through one *motion node* to output nodes.  Two nodes of the
same object with different attributes are different nodes (a knife in storage is not the
knife in the right hand).

Everything here is a plain, immutable record (frozen dataclasses) with a JSON form, so the
reasoner can hand plans to the executor, the RDF store and the command line without any
solver or simulator type leaking out.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

__all__ = [
    "PLAN_SCHEMA",
    "ObjectNode",
    "HandNode",
    "MotionNode",
    "InsertedFor",
    "SourceSpan",
    "FunctionalUnit",
    "Plan",
    "PlanningError",
]

PLAN_SCHEMA = "sous.plan/1"
"""Version tag written into every plan JSON; bump on an incompatible change."""

UnitKind = Literal["main", "sub"]


class PlanningError(Exception):
    """No plan exists (or the input cannot be planned); the message says why in domain words.

    instructions: the indices of the instructions the reason names (the minimal unsatisfiable core's,
    or the one no plan was found for in time), when it names any.
    """

    def __init__(self, message: str, instructions: tuple[int, ...] = ()) -> None:
        super().__init__(message)
        self.instructions = instructions


@dataclass(frozen=True, order=True)
class ObjectNode:
    """An object in one configuration (seed 000, 3.1.1, Table 1).

    name: the scene's name of the object (``potato``, ``knife``).
    type: its ontology class, local name (``Potato``, ``Knife``).
    place: where it is: a place of the scene (``left_storage``, ``work_space``, ``stove``),
        another object it lies on or in (``cutting_board``, ``bowl``), or a hand (``left_hand``).
    state: its states, sorted (``("whole",)``, ``("cut_half",)``, ``("on",)``, ``("hot",)``).
    """

    name: str
    type: str
    place: str
    state: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {"node": "object", "name": self.name, "type": self.type, "place": self.place,
                "state": list(self.state)}

    @staticmethod
    def from_json(data: dict[str, Any]) -> ObjectNode:
        return ObjectNode(data["name"], data["type"], data["place"], tuple(data.get("state", ())))


@dataclass(frozen=True, order=True)
class HandNode:
    """A robot hand and what it holds (seed 000, 3.1.2); ``holding`` is None for a free hand."""

    hand: str
    holding: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {"node": "hand", "hand": self.hand, "holding": self.holding}

    @staticmethod
    def from_json(data: dict[str, Any]) -> HandNode:
        return HandNode(data["hand"], data.get("holding"))


Node = ObjectNode | HandNode


def node_from_json(data: dict[str, Any]) -> Node:
    """Read an object or hand node from its JSON form (the ``node`` key tells which)."""
    if data.get("node") == "hand":
        return HandNode.from_json(data)
    return ObjectNode.from_json(data)


@dataclass(frozen=True)
class MotionNode:
    """A motion (seed 000, 3.1.3, Table 2): a main motion from the text or an inserted sub-motion.

    motion: the ontology class's local name (``Cut``, ``Pour``, ``PickAndPlace``).
    params: parameters such as ``{"manner": "half"}`` or ``{"heat": "high"}``, as sorted pairs.
    """

    motion: str
    params: tuple[tuple[str, str], ...] = ()

    @property
    def label(self) -> str:
        """``Cut(half)``-style label, as the paper draws motion nodes."""
        if not self.params:
            return self.motion
        return f"{self.motion}({', '.join(v for _, v in self.params)})"


@dataclass(frozen=True)
class InsertedFor:
    """Provenance of an inserted sub-unit: it satisfies ``input`` of unit ``unit`` (seed 000, Fig. 11)."""

    unit: str
    input: Node
    reason: str = ""

    def to_json(self) -> dict[str, Any]:
        return {"unit": self.unit, "input": self.input.to_json(), "reason": self.reason}

    @staticmethod
    def from_json(data: dict[str, Any]) -> InsertedFor:
        return InsertedFor(data["unit"], node_from_json(data["input"]), data.get("reason", ""))


@dataclass(frozen=True)
class SourceSpan:
    """Where a main unit came from in the recipe text: instruction index and character span."""

    instruction: int
    start: int
    end: int
    text: str

    def to_json(self) -> dict[str, Any]:
        return {"instruction": self.instruction, "start": self.start, "end": self.end, "text": self.text}

    @staticmethod
    def from_json(data: dict[str, Any]) -> SourceSpan:
        return SourceSpan(data["instruction"], data["start"], data["end"], data["text"])


@dataclass(frozen=True)
class FunctionalUnit:
    """One scheduled functional unit (seed 000, 3.1.4) of a plan.

    id: unique within the plan (``u3``).
    kind: ``main`` (from the text) or ``sub`` (inserted from the sub-motion database).
    hand: the acting hand, None for a unit that takes no hand (the food cools or rests by itself
        while the hands work on); ``hands`` lists every hand the unit occupies (stir-frying holds
        the pan with the other hand), ``hand`` first (:attr:`occupied`: that list, however built).
    start, end: seconds from the start of the plan.
    inputs, outputs: object and hand nodes before and after the motion.
    inserted_for: for sub-units, which input of which unit this one satisfies.
    source: for main units, the recipe text it came from.
    """

    id: str
    motion: MotionNode
    kind: UnitKind
    hand: str | None
    start: float
    end: float
    inputs: tuple[Node, ...]
    outputs: tuple[Node, ...]
    hands: tuple[str, ...] = ()
    inserted_for: InsertedFor | None = None
    source: SourceSpan | None = None

    @property
    def duration(self) -> float:
        return self.end - self.start

    @property
    def occupied(self) -> tuple[str, ...]:
        """Every hand the unit occupies, the acting hand first; none for a unit that takes no hand."""
        return self.hands or ((self.hand,) if self.hand is not None else ())

    @property
    def objects(self) -> tuple[str, ...]:
        """Names of the objects the unit touches, in input order, without repeats."""
        names: dict[str, None] = {}
        for node in self.inputs:
            if isinstance(node, ObjectNode):
                names.setdefault(node.name)
        return tuple(names)

    def to_json(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "id": self.id,
            "motion": self.motion.motion,
            "params": dict(self.motion.params),
            "kind": self.kind,
            "hand": self.hand,
            "hands": list(self.occupied),
            "start": self.start,
            "end": self.end,
            "inputs": [n.to_json() for n in self.inputs],
            "outputs": [n.to_json() for n in self.outputs],
        }
        if self.inserted_for is not None:
            data["inserted_for"] = self.inserted_for.to_json()
        if self.source is not None:
            data["source"] = self.source.to_json()
        return data

    @staticmethod
    def from_json(data: dict[str, Any]) -> FunctionalUnit:
        return FunctionalUnit(
            id=data["id"],
            motion=MotionNode(data["motion"], tuple(sorted(data.get("params", {}).items()))),
            kind=data["kind"],
            hand=data.get("hand"),
            hands=tuple(data.get("hands", (data["hand"],) if data.get("hand") else ())),
            start=float(data["start"]),
            end=float(data["end"]),
            inputs=tuple(node_from_json(n) for n in data["inputs"]),
            outputs=tuple(node_from_json(n) for n in data["outputs"]),
            inserted_for=InsertedFor.from_json(data["inserted_for"]) if data.get("inserted_for") else None,
            source=SourceSpan.from_json(data["source"]) if data.get("source") else None,
        )


@dataclass(frozen=True)
class Plan:
    """A complete task graph with its two-hand schedule (seed 000, 3.2-3.3).

    units: every functional unit, ordered by start time then id.
    hands: the robot's hands (``("left", "right")`` or ``("right",)``).
    makespan: seconds until the last unit ends.
    optimal: True when the solver proved no shorter makespan (then fewer units) exists.
    lower_bound: a proven lower bound on the makespan (equal to it when optimal).
    initial, final: object nodes before the first and after the last unit.
    recipe: the text planned (empty for plans made from other sources).
    scene: the scene's name.
    extension: the classes and states the plan names that the ontology lacks (those a FOON import
        adds, kb.foon), each as (name in the plan, its IRI, its parent in the ontology):
        ``("Sheet", "https://w3id.org/sous/foon-extension#Sheet", "Container")``,
        ``("empty", ".../foon-extension#Empty", "ObjectState")``; sorted by name.
    """

    units: tuple[FunctionalUnit, ...]
    hands: tuple[str, ...]
    makespan: float
    optimal: bool
    lower_bound: float
    initial: tuple[ObjectNode, ...] = ()
    final: tuple[ObjectNode, ...] = ()
    recipe: str = ""
    scene: str = ""
    stats: dict[str, Any] = field(default_factory=dict, compare=False)
    extension: tuple[tuple[str, str, str], ...] = ()

    def unit(self, unit_id: str) -> FunctionalUnit:
        for u in self.units:
            if u.id == unit_id:
                return u
        raise KeyError(unit_id)

    @property
    def main_units(self) -> tuple[FunctionalUnit, ...]:
        return tuple(u for u in self.units if u.kind == "main")

    @property
    def sub_units(self) -> tuple[FunctionalUnit, ...]:
        return tuple(u for u in self.units if u.kind == "sub")

    def to_json(self) -> dict[str, Any]:
        return {
            "schema": PLAN_SCHEMA,
            "recipe": self.recipe,
            "scene": self.scene,
            "hands": list(self.hands),
            "makespan": self.makespan,
            "optimal": self.optimal,
            "lower_bound": self.lower_bound,
            "units": [u.to_json() for u in self.units],
            "initial": [n.to_json() for n in self.initial],
            "final": [n.to_json() for n in self.final],
            "stats": self.stats,
            **({"extension": [{"name": n, "iri": i, "parent": p} for n, i, p in self.extension]}
               if self.extension else {}),
        }

    @staticmethod
    def from_json(data: dict[str, Any]) -> Plan:
        schema = data.get("schema")
        if schema != PLAN_SCHEMA:
            raise ValueError(f"plan schema {schema!r} is not {PLAN_SCHEMA!r}")
        return Plan(
            units=tuple(FunctionalUnit.from_json(u) for u in data["units"]),
            hands=tuple(data["hands"]),
            makespan=float(data["makespan"]),
            optimal=bool(data["optimal"]),
            lower_bound=float(data.get("lower_bound", 0.0)),
            initial=tuple(ObjectNode.from_json(n) for n in data.get("initial", ())),
            final=tuple(ObjectNode.from_json(n) for n in data.get("final", ())),
            recipe=data.get("recipe", ""),
            scene=data.get("scene", ""),
            stats=dict(data.get("stats", {})),
            extension=tuple((e["name"], e["iri"], e["parent"]) for e in data.get("extension", ())),
        )
