"""Objects FOON writes with one label: which node is which object (seed 000, 3.1).

A FOON object node is a label with states; the graph joins a unit's output to a later unit's
input when the two nodes are equal.  That identifies nodes, not objects.  When one side of a unit
holds two nodes of one label, they are two objects: FOON-111's omelette pours the egg out of one
``bowl`` into another ``bowl``, and lists as the pour's outputs a ``bowl`` that contains the egg
(the other one now) and a dirty ``bowl`` (the first).  Read by label, the two are one bowl and the
egg is poured from the bowl into itself.

:func:`distinct_instances` follows each such label through the units in the order they happen
and writes the second object of that label as ``second bowl``, the third as ``third bowl``, and
so on, in the nodes and wherever a state names the object (``in [bowl]``).  The first object keeps
the label.  Labels FOON never writes twice on one side of a unit are left as they are.
:func:`instance_base` reads such a label back (``second bowl``: ``bowl``).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from itertools import permutations

from kb.foon import _HANDS, CONTAINMENT, FoonGraph, FoonObject, FoonState, FoonUnit, _norm

__all__ = ["distinct_instances", "instance_base", "instance_label", "split_labels"]

ORDINALS = ("second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth")
_MAX_EXACT = 6  # outputs and inputs of one label in a unit up to which every assignment is scored


def instance_label(label: str, k: int) -> str:
    """The label of the ``k``-th object (from 0) FOON writes as ``label``: ``bowl``, ``second bowl``..."""
    if k == 0:
        return label
    n = k + 1
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    ordinal = ORDINALS[k - 1] if k <= len(ORDINALS) else f"{n}{suffix}"
    return f"{ordinal} {label}"


def instance_base(label: str) -> str | None:
    """The label an :func:`instance_label` was made from (``second bowl``: ``bowl``), else None."""
    first, _, rest = label.partition(" ")
    if rest and (first in ORDINALS or (first[-2:] in ("st", "nd", "rd", "th") and first[:-2].isdigit())):
        return rest
    return None


def split_labels(graph: FoonGraph) -> frozenset[str]:
    """The labels written twice (or more) on one side of a unit: each names several objects."""
    out: set[str] = set()
    for unit in graph.units:
        for side in (unit.inputs, unit.outputs):
            seen: set[str] = set()
            for o in side:
                if o.label in seen and _norm(o.label) not in _HANDS:  # FOON's hand is the robot's own
                    out.add(o.label)
                seen.add(o.label)
    return frozenset(out)


def distinct_instances(graph: FoonGraph, order: Sequence[FoonUnit] | None = None) -> FoonGraph:
    """The graph with each object of a :func:`split_labels` label under a label of its own.

    ``order``: the graph's units in the order they happen (:func:`kb.foon.dependency_order`),
    default the file's.  Units are followed in that order with the state each object of a split
    label is in.  An input node is the object of that label (not yet taken by the unit) that is in
    exactly that state; else one holding some of the same ingredients; else, for a node holding
    nothing, one that holds nothing; else a further object (FOON's "empty bowl" when every bowl
    holds something).  The unit's outputs of the label are then matched to its inputs so that the
    contents move: an output is scored by the ingredients and states it shares with the input, and
    against an input that the unit moves while another of the label stays (the source of a pour)
    keeping its contents, or any input staying exactly as it was while the unit acts on several of
    the label.  The best-scored assignment wins (the first in order on a tie); an output left over
    is a further object.  A state naming a split label (``in [bowl]``, ``contains {...}``) names
    the object of that side of the unit that holds the food, else the first there.
    The graph's units keep their file order.
    """
    split = split_labels(graph)
    if not split:
        return graph
    units = tuple(order) if order is not None else graph.units
    current: dict[str, list[FoonObject]] = {label: [] for label in split}  # the state of each object
    chosen: dict[int, tuple[dict[int, int], dict[int, int]]] = {}  # id(unit) -> input / output positions -> object
    for unit in units:
        taken: dict[str, set[int]] = {}
        ins: dict[int, int] = {}
        for pos, o in enumerate(unit.inputs):
            if o.label not in split:
                continue
            objects = current[o.label]
            used = taken.setdefault(o.label, set())
            k = _match_input(objects, o, used)
            if k is None:
                objects.append(o)
                k = len(objects) - 1
            used.add(k)
            ins[pos] = k
        outs: dict[int, int] = {}
        for label in dict.fromkeys(o.label for o in unit.outputs if o.label in split):
            out_pos = [p for p, o in enumerate(unit.outputs) if o.label == label]
            in_pos = [p for p in ins if unit.inputs[p].label == label]
            for p, q in zip(out_pos, _assign(unit, out_pos, in_pos), strict=True):
                objects = current[label]
                if q is None:
                    objects.append(unit.outputs[p])
                    outs[p] = len(objects) - 1
                else:
                    outs[p] = ins[q]
                    objects[ins[q]] = unit.outputs[p]
        chosen[id(unit)] = (ins, outs)
    renamed = tuple(_renamed(u, *chosen.get(id(u), ({}, {})), split) for u in graph.units)
    return FoonGraph(renamed, graph.source, graph.comments, graph.problems)


def _match_input(objects: list[FoonObject], node: FoonObject, used: set[int]) -> int | None:
    """Which object of ``node``'s label (not in ``used``) the input ``node`` is, or None for a further one."""
    free = [k for k in range(len(objects)) if k not in used]
    for k in free:
        if objects[k].key == node.key:
            return k
    holds = set(node.ingredients)
    if holds:
        shared = [(len(holds & set(objects[k].ingredients)), -k) for k in free]
        best = max(shared, default=(0, 0))
        return -best[1] if best[0] > 0 else None
    states = set(node.state_labels)
    empty = [(len(states & set(objects[k].state_labels)), -k) for k in free if not objects[k].ingredients]
    return -max(empty)[1] if empty else None


def _assign(unit: FoonUnit, out_pos: list[int], in_pos: list[int]) -> list[int | None]:
    """For each output position of one label, the input position it is the next state of (None: a further object)."""
    outputs, inputs = unit.outputs, unit.inputs
    moving = [p for p in in_pos if inputs[p].in_motion]
    sources = set(moving) if moving and len(moving) < len(in_pos) else set()  # what moves while another stays
    several = len(in_pos) > 1

    def score(o: int, i: int | None) -> float:
        if i is None:
            return -1.0
        out, inp = outputs[o], inputs[i]
        s = float(len(set(out.ingredients) & set(inp.ingredients)))
        s += 0.5 * len(set(out.state_labels) & set(inp.state_labels))
        if i in sources and out.ingredients and set(inp.ingredients) & set(out.ingredients):
            s -= 2.0  # the source of a transfer does not keep what it held
        if several and out.key == inp.key:
            s -= 2.0  # the unit acted on the objects of this label: not on none of them
        return s

    slots: list[int | None] = [*in_pos, *([None] * max(0, len(out_pos) - len(in_pos)))]
    if len(slots) > _MAX_EXACT:  # greedy, in order
        free, got = list(slots), []
        for o in out_pos:
            pick = max(free, key=lambda i, o=o: score(o, i))
            free.remove(pick)
            got.append(pick)
        return got
    best: tuple[float, tuple[int | None, ...]] | None = None
    for perm in dict.fromkeys(permutations(slots, len(out_pos))):
        total = sum(score(o, i) for o, i in zip(out_pos, perm, strict=True))
        if best is None or total > best[0]:
            best = (total, perm)
    return list(best[1]) if best is not None else []


def _renamed(unit: FoonUnit, ins: dict[int, int], outs: dict[int, int], split: frozenset[str]) -> FoonUnit:
    """The unit with its nodes of split labels, and the states naming them, under their objects' labels."""
    if not ins and not outs and not any(_names_split(o, split) for o in (*unit.inputs, *unit.outputs)):
        return unit

    def side(nodes: tuple[FoonObject, ...], which: dict[int, int], other: tuple[FoonObject, ...],
             other_which: dict[int, int]) -> tuple[FoonObject, ...]:
        labels = {p: instance_label(o.label, which[p]) for p, o in enumerate(nodes) if p in which}
        other_labels = {p: instance_label(o.label, other_which[p]) for p, o in enumerate(other) if p in other_which}
        here = [(nodes[p], lab) for p, lab in labels.items()]
        there = [(other[p], lab) for p, lab in other_labels.items()]
        out = []
        for p, o in enumerate(nodes):
            states = tuple(_state_renamed(st, o, split, here, there) for st in o.states)
            label = labels.get(p, o.label)
            out.append(o if label == o.label and states == o.states
                       else FoonObject(label, states, o.in_motion, o.id, o.dish_type))
        return tuple(out)

    return FoonUnit(side(unit.inputs, ins, unit.outputs, outs), unit.motion,
                    side(unit.outputs, outs, unit.inputs, ins), unit.line)


def _names_split(o: FoonObject, split: frozenset[str]) -> bool:
    return any(st.related in split or any(i in split for i in st.ingredients or ()) for st in o.states)


def _state_renamed(st: FoonState, owner: FoonObject, split: frozenset[str],
                   here: list[tuple[FoonObject, str]], there: list[tuple[FoonObject, str]]) -> FoonState:
    related = st.related
    if related in split:
        related = _which(related, owner.label, here, there, holds=st.label in CONTAINMENT)
    ingredients = st.ingredients
    if ingredients is not None and any(i in split for i in ingredients):
        ingredients = tuple(_which(i, owner.label, here, there, holds=False) if i in split else i
                            for i in ingredients)
    if related == st.related and ingredients == st.ingredients:
        return st
    return FoonState(st.label, related, ingredients, st.id)


def _which(label: str, food: str, here: Iterable[tuple[FoonObject, str]], there: Iterable[tuple[FoonObject, str]],
           holds: bool) -> str:
    """The label of the object of ``label`` a state names: on the same side of the unit, the one
    whose ingredients hold ``food`` (for ``in [label]``), else the first; else so on the other side."""
    for group in (list(here), list(there)):
        named = [(node, lab) for node, lab in group if node.label == label]
        if not named:
            continue
        if holds:
            for node, lab in named:
                if food in node.ingredients:
                    return lab
        return named[0][1]
    return label
