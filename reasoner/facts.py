"""Model objects to answer-set facts (and back): the only place that knows how kb records look
as clingo terms.

Ontology classes become snake-case constants (``CuttingBoard`` -> ``cutting_board``) so that unit
files read like the domain; object and place names stay as written when they are valid constants
and become strings otherwise.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import clingo

from kb.names import camel, snake
from kb.recipe import duration_seconds
from kb.scene import Robot, Scene, hand_costs, out_of_reach
from reasoner.symbols import read, text

__all__ = [
    "snake",
    "camel",
    "term",
    "name_of",
    "InstructionFacts",
    "scene_facts",
    "instruction_facts",
    "OBJECT_ROLES",
]

_CONSTANT = re.compile(r"^[a-z][A-Za-z0-9_]*$")
OBJECT_ROLES = ("object",) + tuple(f"object{k}" for k in range(2, 10))
"""Role names for the ingredients of an instruction, in the order the text names them."""

PLACE_TYPES = {"StorageSpace": "storage", "WorkSpace": "work_space", "StoveArea": "stove"}


def term(name: str) -> clingo.Symbol:
    """A name as a clingo term: a constant when it is one, else a string."""
    return clingo.Function(name) if _CONSTANT.match(name) else clingo.String(name)


def name_of(symbol: clingo.Symbol) -> str:
    """The name a term stands for (the inverse of :func:`term`)."""
    parts = read(symbol)
    if parts.type == clingo.SymbolType.String:
        return parts.string
    if parts.type == clingo.SymbolType.Number:
        return str(parts.number)
    return text(symbol)


def _term_text(name: str) -> str:
    """``str(term(name))`` without building the clingo symbol: a constant is written as it is."""
    return name if _CONSTANT.match(name) else str(clingo.String(name))


def _fact(pred: str, *args: clingo.Symbol | int | str) -> str:
    terms = []
    for a in args:
        if isinstance(a, clingo.Symbol):
            terms.append(str(a))
        elif isinstance(a, int):
            terms.append(str(a))
        else:
            terms.append(_term_text(a))
    return f"{pred}({','.join(terms)})."


def _place_type(name: str, declared: str | None) -> str:
    if declared:
        return PLACE_TYPES.get(declared, snake(declared))
    for key, kind in (("storage", "storage"), ("stove", "stove"), ("work", "work_space")):
        if key in name:
            return kind
    return "work_space"


def scene_facts(scene: Scene, robot: Robot, superclasses) -> list[str]:
    """Facts for the scene's objects and places and the robot's hands (seed 000, 3.2.2, Fig. 7(3):
    the objects initially in the environment become output nodes of empty units).

    ``superclasses(cls)`` gives an ontology class's ancestors (local names).
    """
    facts: list[str] = []
    for place in scene.places.values():
        facts.append(_fact("place", place.name))
        facts.append(_fact("place_type", place.name, _place_type(place.name, place.type)))
    for obj in scene.objects:
        facts.append(_fact("object", obj.name))
        for cls in dict.fromkeys((obj.type, *superclasses(obj.type))):
            facts.append(_fact("isa", obj.name, snake(cls)))
        facts.append(_fact("origin", obj.name, obj.place))
        facts.append(f"init({_fact('at', obj.name, obj.place)[:-1]}).")
        for state in obj.state:
            facts.append(f"init({_fact('state', obj.name, state)[:-1]}).")
    for hand in robot.hands:
        facts.append(_fact("hand", hand))
    facts.append(_fact("hands", len(robot.hands)))
    for (hand, target), cost in sorted(hand_costs(scene, robot).items()):
        pred = "place_cost" if target in scene.places else "object_cost"
        facts.append(_fact(pred, hand, target, cost))
    facts.extend(_fact("out_of_reach", hand, target) for hand, target in sorted(out_of_reach(scene, robot)))
    facts.extend(_fact("object_role", role) for role in OBJECT_ROLES)
    return facts


@dataclass(frozen=True)
class InstructionFacts:
    """What the planner is asked: main motion per instruction, the classes the text names for
    each role, pronouns resolved to earlier instructions, and parameters."""

    index: int
    motion: str
    roles: tuple[tuple[str, str], ...]
    same_as: tuple[tuple[str, int, str], ...] = ()
    params: tuple[tuple[str, str], ...] = ()
    kinds: tuple[tuple[str, str], ...] = ()
    """(role, class): every class the object the text names in a role is of, its own and its
    ontology superclasses (``("object", "seasoning")`` for "salt"), so that a unit can tell what
    the text named where (mention_isa/3)."""
    named: tuple[tuple[str, str], ...] = ()
    """(role, name): the words the text names the object of a role by, as an object's name
    ("the mixing bowl": ``mixing_bowl``), so that the object of the scene so named fills the role
    (mention_object/3) rather than any object of its class."""


def instruction_facts(instructions: Sequence[InstructionFacts]) -> list[str]:
    facts: list[str] = []
    for ins in instructions:
        facts.append(_fact("text", ins.index))
        facts.append(_fact("instruction", ins.index, ins.motion))
        for role, cls in ins.roles:
            facts.append(_fact("mention", ins.index, role, snake(cls)))
        for role, cls in ins.kinds:
            facts.append(_fact("mention_isa", ins.index, role, snake(cls)))
        for role, name in ins.named:
            facts.append(_fact("mention_object", ins.index, role, name))
        for role, other, other_role in ins.same_as:
            facts.append(_fact("same_object", ins.index, role, other, other_role))
        for key, value in ins.params:
            facts.append(f"param({ins.index},{_term_text(key)},{clingo.String(value)}).")
            if _CONSTANT.match(value):
                facts.append(_fact("param", ins.index, key, value))
        # "rest for 10 minutes": how long a unit that waits waits (the first duration the text gives)
        seconds = next((duration_seconds(v) for k, v in ins.params if k == "duration"), None)
        if seconds is not None:
            facts.append(_fact("text_duration", ins.index, seconds))
    return facts


def symbols_named(symbols: Iterable[clingo.Symbol], name: str, arity: int) -> list[clingo.Symbol]:
    return [s for s in symbols if s.type == clingo.SymbolType.Function and s.name == name
            and len(s.arguments) == arity]
