"""Complete and schedule a recipe: instructions + scene + unit library -> optimal two-hand plan.

Seed 000, 3.2-3.3: the main units come from the text; every sub-unit the text leaves unsaid is
inserted; each unit goes to a hand; the two hands work at once wherever objects allow.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Callable, Collection, Sequence
from pathlib import Path

import clingo

from kb.model import ObjectNode, Plan, PlanningError, SourceSpan
from kb.scene import Robot, Scene, load_robot, load_scene
from reasoner.extract import TextSource, build_plan
from reasoner.facts import (
    OBJECT_ROLES,
    InstructionFacts,
    camel,
    instruction_facts,
    name_of,
    scene_facts,
    snake,
)
from reasoner.library import UnitLibrary, load_library
from reasoner.solve import SolveOptions, solve_plan, timed

__all__ = ["plan_instructions", "plan_reading", "plan_recipe", "instructions_from_reading", "instruction_text",
           "superclasses_of", "unit_motion", "vocabulary_for"]


def vocabulary_for(units: Sequence[str | Path] = ()):
    """The reader's vocabulary: the ontology's labels, plus any Turtle files (new classes and their
    rdfs:label/skos:altLabel) in the unit directories a domain expert adds."""
    from ontology.vocabulary import Vocabulary

    extra = sorted(p for d in units for p in Path(d).rglob("*.ttl")) if units else []
    if not extra:
        return Vocabulary.default()
    import rdflib

    from ontology.load import load_graph

    graph = load_graph()
    for path in extra:
        try:
            graph.parse(path, format="turtle")
        except (OSError, SyntaxError, ValueError) as exc:
            raise PlanningError(f"{path}: not valid Turtle ({str(exc).splitlines()[0]})") from None
        except rdflib.exceptions.Error as exc:  # pragma: no cover - rdflib's own parser errors
            raise PlanningError(f"{path}: not valid Turtle ({exc})") from None
    return Vocabulary.from_graph(graph)


def superclasses_of(vocabulary) -> Callable[[str], tuple[str, ...]]:
    def superclasses(cls: str) -> tuple[str, ...]:
        try:
            return tuple(vocabulary.superclasses(cls))
        except KeyError:
            return ()

    return superclasses


def unit_motion(cls: str, library: UnitLibrary, superclasses) -> str | None:
    for candidate in (cls, *superclasses(cls)):
        if snake(candidate) in library.main_motions:
            return snake(candidate)
    return None


def instructions_from_reading(reading, library: UnitLibrary, vocabulary=None, *, unnamed: Collection[str] = (),
                              ) -> tuple[list[InstructionFacts], dict[int, TextSource]]:
    """The reader's instructions as planner input: the unit each motion is done by, the classes
    the text names for each role and the objects it names by their name ("the mixing bowl"; but
    for the words in ``unnamed``), pronouns resolved, parameters; raise PlanningError naming the
    word when a motion has no unit or an object is unknown."""
    vocabulary = vocabulary or vocabulary_for()
    superclasses = superclasses_of(vocabulary)
    known = sorted(camel(m) for m in library.main_motions)
    facts: list[InstructionFacts] = []
    sources: dict[int, TextSource] = {}
    by_index: dict[int, InstructionFacts] = {}
    for position, ins in enumerate(reading.instructions):
        motion = unit_motion(ins.motion, library, superclasses)
        where = f"'{ins.verb}' at {ins.span[0]}-{ins.span[1]}"
        if motion is None:
            near = difflib.get_close_matches(ins.motion, known, n=3, cutoff=0.0)
            raise PlanningError(
                f"no functional unit for motion {ins.motion} (verb {where}); units exist for "
                f"{', '.join(known)}. Nearest: {', '.join(near)}. Add a unit file with --units DIR")
        params = list(ins.params)
        if snake(ins.motion) != motion:
            params.append(("variant", snake(ins.motion)))
        roles: list[tuple[str, str]] = []
        kinds: list[tuple[str, str]] = []
        same_as: list[tuple[str, int, str]] = []
        named: list[tuple[str, str]] = []
        slots = [(OBJECT_ROLES[k], m) for k, m in enumerate(_ingredients(ins)[: len(OBJECT_ROLES)])]
        slots += [(r, m) for r, m in (("tool", ins.tool), ("target", ins.target)) if m is not None]
        for role, mention in slots:
            if mention.refers_to is not None and mention.refers_to in by_index:
                same_as.append((role, mention.refers_to, _product_role(by_index[mention.refers_to], mention)))
            elif mention.cls is not None:
                roles.append((role, mention.cls))
                if (name := _object_name(mention)) is not None and mention.text.lower() not in unnamed:
                    named.append((role, name))
            else:
                near = vocabulary.nearest(mention.head, "object") if hasattr(vocabulary, "nearest") else []
                raise PlanningError(
                    f"unknown object '{mention.text}' at {mention.span[0]}-{mention.span[1]} "
                    f"(in '{ins.verb}'); nearest known: {', '.join(near[:3]) or 'none'}. "
                    "Add it as a class with an rdfs:label to the ontology")
            if mention.cls is not None:  # what the text names, or what a pronoun stands for ("in it": the oil)
                kinds += [(role, cls) for cls in dict.fromkeys((mention.cls, *superclasses(mention.cls)))]
        fact = InstructionFacts(ins.index, motion, tuple(roles), tuple(same_as), tuple(sorted(params)), tuple(kinds),
                                tuple(named))
        facts.append(fact)
        by_index[ins.index] = fact
        start, text = instruction_text(reading, position)
        sources[ins.index] = TextSource(tuple(sorted(ins.params)),
                                        SourceSpan(ins.index, start, start + len(text), text))
    return facts, sources


_INDEFINITE = frozenset(("a", "an", "some", "any", "another"))
_DEFINITE = frozenset(("the", "this", "that", "these", "those", "my", "your", "our", "its", "their"))


def instruction_text(reading, position: int) -> tuple[int, str]:
    """Where instruction ``position`` of a reading starts in the recipe, and its text: from its verb (or
    a word of it written before the verb: "in a bowl, whisk ...") to the next instruction's verb or
    its sentence's end, without the trailing comma or "and" (a main unit's source)."""
    ins = reading.instructions[position]
    mentions = [m for m in (*ins.objects, ins.tool, ins.target) if m is not None and m.span[1] > m.span[0]]
    start = min([ins.span[0], *(m.span[0] for m in mentions)])
    end = ins.sentence[1]
    following = reading.instructions[position + 1].span[0] if position + 1 < len(reading.instructions) else -1
    if ins.sentence[0] <= following < end:
        end = following
    return start, reading.text[start:end].strip().rstrip(",;").removesuffix(" and").strip()


def _object_name(mention) -> str | None:
    """The name a definite phrase gives its object, as the scene would write it ("the mixing bowl":
    ``mixing_bowl``; FOON's "cutting board"); None for an indefinite one ("a bowl": any bowl will
    do).  The planner takes the object of that name when the scene has one (mention_object/3)."""
    words = re.findall(r"[a-z]+", mention.text.lower())
    if not words or words[0] in _INDEFINITE:
        return None
    quantity = re.findall(r"[a-z]+", (mention.quantity or "").lower())
    while words and words[0] in _DEFINITE:
        words = words[1:]
    if quantity and words[:len(quantity)] == quantity:
        words = words[len(quantity):]
    return "_".join(words) or None


def _ingredients(ins) -> list:
    """The instruction's objects, each named once: a class the text repeats ("the pine nuts ... the
    pine nuts") or that is also the target ("mix the bowl in the bowl") is one object, not two."""
    seen = {ins.target.cls} if ins.target is not None and ins.target.cls else set()
    kept = []
    for mention in ins.objects:
        if mention.refers_to is None and mention.cls is not None:
            if mention.cls in seen:
                continue
            seen.add(mention.cls)
        kept.append(mention)
    return kept


def _product_role(antecedent: InstructionFacts, mention) -> str:
    """Which role of the earlier instruction a pronoun stands for: the one of the same class,
    else its first ingredient (the product of a step is what it acted on)."""
    for role, cls in antecedent.roles:
        if cls == mention.cls:
            return role
    for role, _, _ in antecedent.same_as:
        if role.startswith("object"):
            return role
    return "object"


def _explain(instructions: Sequence[InstructionFacts], blamed: list[int] | None = None
             ) -> Callable[[list[clingo.Symbol], str, clingo.Control], str]:
    """Why no plan exists, in domain words, from a minimal unsatisfiable core over the instructions'
    ``check`` assumptions (seed 000, 3.2.3); ``blamed`` is set to the indices of the instructions the
    last explanation names."""
    by_index = {i.index: i for i in instructions}

    def describe(index: int) -> str:
        ins = by_index[index]
        objs = ", ".join(cls for role, cls in ins.roles if role.startswith("object")) or "?"
        return f"{ins.motion}({objs})"

    def explain(core: list[clingo.Symbol], kind: str, ctl: clingo.Control) -> str:
        needs: dict[tuple[int, str], list[str]] = {}
        for atom in ctl.symbolic_atoms.by_signature("needs", 3):
            i, role, cls = atom.symbol.arguments
            if i.type == clingo.SymbolType.Number:
                needs.setdefault((i.number, name_of(role)), []).append(name_of(cls))
        reasons = []
        named: list[int] = []
        for sym in core:
            if sym.name != "check":
                continue
            inner = sym.arguments[0]
            if inner.arguments and inner.arguments[0].type == clingo.SymbolType.Number:
                named.append(inner.arguments[0].number)
            if inner.name == "filled" and inner.arguments[0].type == clingo.SymbolType.Number:
                index, role = inner.arguments[0].number, name_of(inner.arguments[1])
                classes = " that is a ".join(camel(c) for c in needs.get((index, role), []))
                article = "an" if classes[:1] in "AEIOU" else "a"
                reasons.append(f"{describe(index)} needs {article} {classes} as its {role}; the scene has none")
            elif inner.name == "distinct":
                index = inner.arguments[0].number
                clashes = [tuple(name_of(x) for x in a.symbol.arguments[1:])
                           for a in ctl.symbolic_atoms.by_signature("role_clash", 4)
                           if a.symbol.arguments[0] == inner.arguments[0]]
                what = "; ".join(f"{obj} as both its {r1} and its {r2}" for r1, r2, obj in clashes)
                what = what or "one object twice"
                reasons.append(f"{describe(index)} (instruction {index + 1}) names {what}: "
                               "each role of a motion is a different object")
            elif inner.name == "done" and not timed(ctl, inner.arguments[0]):
                index = inner.arguments[0].number
                reasons.append(f"{describe(index)} (instruction {index + 1}): no unit does it as the text says it "
                               f"(the unit of {by_index[index].motion} gives it no duration)")
            elif inner.name == "done":
                index = inner.arguments[0].number
                missing = _unreachable(ctl, index)
                detail = f": nothing in the library can make {missing}" if missing else ""
                reasons.append(f"{describe(index)} (instruction {index + 1}) cannot be carried out{detail}")
        if blamed is not None:
            blamed[:] = dict.fromkeys(named)
        return "; ".join(reasons) or f"no plan exists ({kind})"

    return explain


def _unreachable(ctl: clingo.Control, index: int) -> str:
    """Input nodes of an instruction's unit that no sequence of units can make true, in words."""
    from reasoner.bounds import unreachable_inputs
    from reasoner.extract import describe_fluent
    from reasoner.search import GroundAtoms

    return ", ".join(describe_fluent(f) for f in unreachable_inputs(GroundAtoms(ctl), clingo.Number(index)))


def plan_instructions(instructions: Sequence[InstructionFacts], scene: Scene, robot: Robot, *,
                      library: UnitLibrary | None = None, sources: dict[int, TextSource] | None = None,
                      recipe: str = "", options: SolveOptions | None = None, vocabulary=None) -> Plan:
    """Plan given instructions in the scene for the robot (seed 000, 3.2.2-3.3).

    Raises PlanningError, with the reason in domain words, when no plan exists.
    """
    library = library or load_library()
    options = options or SolveOptions()
    vocabulary = vocabulary or vocabulary_for()
    superclasses = superclasses_of(vocabulary)
    if not instructions:
        raise PlanningError("nothing to plan: the text has no instruction with a known motion")
    facts = scene_facts(scene, robot, superclasses) + instruction_facts(instructions)
    blamed: list[int] = []
    try:
        solution = solve_plan(library, facts, instructions=instructions,
                              hands=len(robot.hands), options=options, explain=_explain(instructions, blamed))
    except PlanningError as exc:
        if not exc.instructions and blamed:
            exc.instructions = tuple(blamed)
        raise
    types = {o.name: o.type for o in scene.objects}
    initial = tuple(ObjectNode(o.name, o.type, o.place, tuple(sorted(o.state))) for o in scene.objects)
    return build_plan(solution, hands=robot.hands, types=types, sources=sources or {},
                      main_motions=library.main_motions, recipe=recipe, scene=scene.name, initial=initial)


def plan_reading(reading, scene: Scene | str = "kitchen", robot: Robot | str | None = None, *,
                 units: Sequence[str | Path] = (), hands: int | None = None,
                 options: SolveOptions | None = None, vocabulary=None, unnamed: Collection[str] = ()) -> Plan:
    """Plan what the recipe reader understood (a :class:`kb.recipe.Reading`); ``unnamed``: words that
    name no particular object of the scene, only one of their class (see :func:`instructions_from_reading`)."""
    scene = load_scene(scene) if isinstance(scene, str | Path) else scene
    robot = robot or scene.robot
    robot = load_robot(robot) if isinstance(robot, str | Path) else robot
    if hands is not None:
        robot = robot.with_hands(hands)
    library = load_library(tuple(units))
    vocabulary = vocabulary or vocabulary_for(units)
    instructions, sources = instructions_from_reading(reading, library, vocabulary, unnamed=unnamed)
    return plan_instructions(instructions, scene, robot, library=library, sources=sources,
                             recipe=reading.text, options=options, vocabulary=vocabulary)


def plan_recipe(text: str, scene: Scene | str = "kitchen", robot: Robot | str | None = None, *,
                units: Sequence[str | Path] = (), hands: int | None = None,
                options: SolveOptions | None = None) -> Plan:
    """Read a recipe and plan it: ``plan_recipe("Cut a potato into half, and pour it into a bowl.",
    "paper-potato")`` gives the paper's Fig. 17 task graph with its two-hand schedule."""
    from kb.recipe import read_recipe, require_plannable

    vocabulary = vocabulary_for(units)
    reading = read_recipe(text, vocabulary)
    require_plannable(reading, vocabulary)
    return plan_reading(reading, scene, robot, units=units, hands=hands, options=options,
                        vocabulary=vocabulary)
