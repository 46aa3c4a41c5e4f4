"""Plan the part of a recipe the robot can do, and say what it leaves out and why.

A recipe from the web is long and free: some of its steps hold words the ontology lacks ("gochujang"),
motions no functional unit does ("serve", "refrigerate"), or objects the scene does not have.  Seed
000 (3.2.2) plans a recipe whose every instruction maps to a unit; this module keeps that planner and
narrows the recipe to the instructions it can plan.  An instruction is left out when

- the text between its verb and the next instruction (or its sentence's end) holds a word the reader
  could not read (:attr:`kb.recipe.Reading.unrecognized`);
- no functional unit does its motion (nor one of its superclasses);
- one of its objects is of no class of the ontology, or of a class no object of the scene is;
- it acts on what a left-out instruction made ("it", "the mixture" resolved to that step) and that
  cannot stand for the left-out step's objects as they were (a step left out does not change them:
  in "Let the dough rest. Roll it out.", "it" is the dough); or
- the planner's explanation of why no plan exists names it (the minimal unsatisfiable core,
  :attr:`kb.model.PlanningError.instructions`): then the rest is planned again.

What the reader could not read outside every instruction (a sentence opening with an unknown verb) is
listed too.  Each left-out piece is a :class:`Skipped` with its text, span and reason; the plan keeps
them in ``plan.stats["skipped"]`` (and ``stats["instructions_read"]``, how many the reader found).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from kb.model import Plan, PlanningError
from kb.scene import Robot, Scene, load_robot, load_scene
from kb.stocking import GENERIC
from reasoner.library import UnitLibrary, load_library
from reasoner.plan import instruction_text, plan_reading, superclasses_of, unit_motion, vocabulary_for
from reasoner.solve import SolveOptions

__all__ = ["Skipped", "plan_partial", "plan_text", "plannable_part"]

_REPLANS = 12
"""Times the rest is planned again after the planner names instructions it cannot plan."""


@dataclass(frozen=True)
class Skipped:
    """A piece of the recipe left out of the plan: its text, its span in the recipe, why, and which
    of the reader's instructions it is (its index; None for text the reader found no instruction in,
    such as a sentence opening with an unknown verb)."""

    text: str
    span: tuple[int, int]
    reason: str
    instruction: int | None = None

    def to_json(self) -> dict[str, Any]:
        return {"text": self.text, "span": list(self.span), "reason": self.reason, "instruction": self.instruction}


def _mentions(ins: Any) -> list[Any]:
    return [m for m in (*ins.objects, ins.tool, ins.target) if m is not None]


def _left_out(reading: Any, position: int, reason: str) -> Skipped:
    """Instruction ``position`` of the reading left out: its text (a main unit's source) and why."""
    start, text = instruction_text(reading, position)
    return Skipped(text, (start, start + len(text)), reason, reading.instructions[position].index)


def plannable_part(reading: Any, scene: Scene | None, library: UnitLibrary, vocabulary: Any,
                   left_out: dict[int, Skipped] | None = None) -> tuple[Any, list[Skipped], list[int]]:
    """The reading narrowed to the instructions that can be planned in ``scene`` with ``library``
    (the module's first four reasons; ``left_out``: instructions already left out, by position in
    ``reading``), the pieces left out in text order, and for each kept instruction its position in
    ``reading``.  The kept instructions are numbered again from 0, and "it" / "the mixture" point to
    the new numbers.  With no ``scene``, the objects are not checked against one."""
    from kb.recipe import Reading

    superclasses = superclasses_of(vocabulary)
    have: set[str] = set()
    for obj in scene.objects if scene is not None else ():
        have.add(obj.type)
        have.update(superclasses(obj.type))
    unread = list(reading.unrecognized)
    claimed: set[int] = set()  # the unrecognized items inside some instruction's text
    skipped: dict[int, Skipped] = dict(left_out or {})
    position_of = {ins.index: p for p, ins in enumerate(reading.instructions)}

    def leave_out(position: int, reason: str) -> None:
        if position not in skipped:
            skipped[position] = _left_out(reading, position, reason)

    instructions = list(reading.instructions)  # as their mentions of left-out steps' products are re-pointed

    def stand_in(m: Any, role: str, source: int, seen: frozenset[int] = frozenset()) -> Any:
        """What ``m`` (of ``role``) stands for when the step whose product it names is left out: that
        step's objects as they were -- its vessel for a target, else its first object -- or None."""
        if m.cls is not None and m.cls not in GENERIC:  # "the dough": a dough, made or not
            return replace(m, refers_to=None)
        step = instructions[source]
        pick = step.target if role == "target" and step.target is not None else next(iter(step.objects), None)
        if pick is None or source in seen:
            return None
        if pick.refers_to is not None:
            earlier = position_of.get(pick.refers_to)
            if earlier in skipped:
                return stand_in(replace(m, cls=None), role if pick is step.target else "object", earlier,
                                seen | {source})
            return replace(m, refers_to=pick.refers_to, cls=pick.cls, head=pick.head)
        if pick.cls is None or pick.cls in GENERIC:
            return None
        return replace(m, refers_to=None, cls=pick.cls, head=pick.head)

    def products_of_left_out() -> None:
        """A step left out leaves its objects as they were: what names its product ("it", "the
        mixture") names them (:func:`stand_in`); where it cannot, the step that names it is left
        out too (in text order, so that a chain of products falls at once)."""
        for position, ins in enumerate(instructions):
            if position in skipped:
                continue
            roles = [("object", m) for m in ins.objects] + [("tool", ins.tool), ("target", ins.target)]
            changed: list[Any] = []
            for role, m in roles:
                source = position_of.get(m.refers_to) if m is not None and m.refers_to is not None else None
                if source in skipped:
                    replaced = stand_in(m, role, source)
                    if replaced is None:
                        leave_out(position, f"'{m.text or 'it'}' is what a left-out step made "
                                            f"({skipped[source].text!r})")
                        break
                    m = replaced
                changed.append(m)
            else:
                objects = tuple(changed[:len(ins.objects)])
                instructions[position] = replace(ins, objects=objects, tool=changed[-2], target=changed[-1])

    for position, ins in enumerate(reading.instructions):
        start, text = instruction_text(reading, position)
        for k, item in enumerate(unread):
            if start <= item.span[0] < start + len(text):
                claimed.add(k)
                leave_out(position, f"the reader cannot read it: {item.reason}")
        if unit_motion(ins.motion, library, superclasses) is None:
            leave_out(position, f"no functional unit does {ins.motion} (verb '{ins.verb}')")
        for m in _mentions(ins):
            if m.refers_to is None and m.cls is None:
                leave_out(position, f"'{m.text}' is of no class of the ontology")
    products_of_left_out()
    if scene is not None:  # last: a step left out for another reason is not blamed on the scene
        for position, ins in enumerate(instructions):
            for m in _mentions(ins):
                if m.refers_to is None and m.cls is not None and m.cls not in have:
                    leave_out(position, f"the scene has no {m.cls} ('{m.text}')")
        products_of_left_out()
    kept = [p for p in range(len(reading.instructions)) if p not in skipped]
    renumber = {reading.instructions[p].index: new for new, p in enumerate(kept)}

    def again(m: Any) -> Any:
        return m if m is None or m.refers_to is None else replace(m, refers_to=renumber[m.refers_to])

    narrowed = tuple(
        replace(ins, index=new, objects=tuple(again(m) for m in ins.objects), tool=again(ins.tool),
                target=again(ins.target))
        for new, ins in enumerate(instructions[p] for p in kept))
    out = list(skipped.values())
    out += [Skipped(item.text, item.span, f"the reader cannot read it: {item.reason}")
            for k, item in enumerate(unread) if k not in claimed]
    out.sort(key=lambda s: s.span)
    return Reading(reading.text, narrowed, ()), out, kept


def _numbered(match: re.Match[str], reading: Any, kept: list[int]) -> str:
    """``instruction N`` of the narrowed recipe as the reader's ``instruction M``."""
    k = int(match.group(1)) - 1
    return f"instruction {reading.instructions[kept[k]].index + 1}" if 0 <= k < len(kept) else match.group(0)


def plan_partial(reading: Any, scene: Scene | str = "kitchen", robot: Robot | str | None = None, *,
                 units: Sequence[str | Path] = (), hands: int | None = None,
                 options: SolveOptions | None = None, vocabulary: Any = None,
                 progress: Callable[[str], None] | None = None) -> Plan:
    """Plan the instructions of ``reading`` that can be planned (see the module), leaving out the
    others; the plan's ``stats["skipped"]`` lists them (text, span, reason) in text order.
    ``progress`` is told each time the planner names instructions it cannot plan.

    Raises PlanningError when no instruction is left (naming the first reasons), or when the planner
    fails for a reason that names no instruction.
    """
    scene = load_scene(scene) if isinstance(scene, str | Path) else scene
    robot = robot or scene.robot
    robot = load_robot(robot) if isinstance(robot, str | Path) else robot
    library = load_library(tuple(units))
    vocabulary = vocabulary or vocabulary_for(units)
    left_out: dict[int, Skipped] = {}
    for _ in range(_REPLANS + 1):
        part, skipped, kept = plannable_part(reading, scene, library, vocabulary, left_out)
        if not part.instructions:
            reasons = "; ".join(f"{s.text!r}: {s.reason}" for s in skipped[:3])
            raise PlanningError(f"nothing to plan: every instruction of the recipe is left out ({reasons}"
                                f"{'; ...' if len(skipped) > 3 else ''})")
        try:
            plan = plan_reading(part, scene, robot, units=units, hands=hands, options=options,
                                vocabulary=vocabulary)
        except PlanningError as exc:
            blamed = [kept[i] for i in exc.instructions if 0 <= i < len(kept)]
            if not blamed:
                raise
            if progress is not None:
                progress(f"leaving out {len(blamed)} instruction(s) the planner cannot do: {exc}")
            # the explanation counts the narrowed recipe's instructions: count the reader's
            why = re.sub(r"\binstruction (\d+)\b", lambda m, kept=kept: _numbered(m, reading, kept), str(exc))
            for p in blamed:
                left_out[p] = _left_out(reading, p, f"the planner cannot do it: {why}")
            last = exc
            continue
        plan.stats["skipped"] = [s.to_json() for s in skipped]
        plan.stats["instructions_read"] = len(reading.instructions)
        return plan
    raise PlanningError(f"no plan after leaving out instructions {_REPLANS} times; the last reason: {last}")


def plan_text(text: str, scene: Scene | str = "kitchen", robot: Robot | str | None = None, *,
              units: Sequence[str | Path] = (), hands: int | None = None, options: SolveOptions | None = None,
              partial: bool = False, stock: bool = False,
              progress: Callable[[str], None] | None = None) -> tuple[Plan, Scene | None]:
    """Read a recipe and plan it (:func:`reasoner.plan.plan_recipe`), with ``partial`` the part that can
    be planned (:func:`plan_partial`), with ``stock`` in the scene stocked with what the recipe names
    (:func:`kb.stocking.stock_scene`; only the objects of instructions that are not left out for
    another reason).  Returns the plan and the stocked scene (None without ``stock``)."""
    from kb.recipe import read_recipe, require_plannable
    from kb.stocking import stocked_for

    vocabulary = vocabulary_for(units)
    reading = read_recipe(text, vocabulary)
    base = load_scene(scene) if isinstance(scene, str | Path) else scene
    stocked = None
    if stock:
        wanted = plannable_part(reading, None, load_library(tuple(units)), vocabulary)[0] if partial else reading
        stocked = base = stocked_for(base, wanted, vocabulary)[0]
    if partial:
        plan = plan_partial(reading, base, robot, units=units, hands=hands, options=options, vocabulary=vocabulary,
                            progress=progress)
    else:
        require_plannable(reading, vocabulary)
        plan = plan_reading(reading, base, robot, units=units, hands=hands, options=options, vocabulary=vocabulary)
    return plan, stocked
