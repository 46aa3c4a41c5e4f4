"""Stocking a scene with what a recipe names: one object of each class the scene lacks, in storage.

A scene is a kitchen (seed 000, Fig. 15: objects in the storage spaces, a work space, a stove); a
recipe from the web names butter, flour and an oven that the shipped kitchen does not hold.  Like the
scene generated for a FOON graph (:func:`kb.foon.scene_for`), a stocked scene puts in one object of
each class the recipe's instructions name (not what a step makes: "it", "the mixture" resolved to
an earlier step), in the scene's storage spaces, laid out by their props (:func:`kb.layout.lay_out`):

- a liquid (its prop pours: milk, vinegar) stands in a cup of its own, ``<name>_cup``;
- a cooker (an oven, a grill) stands at the stove place, another appliance (a blender) on the work
  space: too heavy to fetch;
- a class that names no particular thing (food, container, mixture) is not stocked.

The scene's own objects keep their names, classes and states, and where they stand when they stand
apart (the new ones keep clear of them; a place grows where they do not fit).  Where they do not (a
scene laid out for planning only, like the shipped kitchen), its storage is laid out anew with the new
objects (or alone, when the scene lacks nothing), so that the stocked scene can be simulated.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace
from typing import Any

from kb.names import snake
from kb.scene import Scene, SceneObject, load_robot

__all__ = ["GENERIC", "COOKERS", "named_classes", "stock_scene", "stocked_for"]

GENERIC = frozenset({"PhysicalObject", "Food", "Container", "Seasoning", "Appliance", "Tool", "Mixture",
                     "Ingredient", "Utensil"})
"""Classes that name no particular thing to fetch ("the ingredients", "the mixture")."""

COOKERS = ("Stove", "Oven", "BarbecueGrill", "Toaster", "SlowCooker", "WaffleIron")
"""Appliances that heat: a stocked one stands at the stove place."""

STORAGE = ("left_storage", "right_storage")


def _apart(objects: list[SceneObject]) -> bool:
    """Whether the objects' footprints (their props', where they stand) keep clear of each other."""
    from kb.layout import table_box
    from kb.props import prop_for

    boxes = [table_box(prop_for(o).footprint(), o) for o in objects]
    return not any(a[0] < b[1] and b[0] < a[1] and a[2] < b[3] and b[2] < a[3]
                   for k, a in enumerate(boxes) for b in boxes[k + 1:])


def named_classes(reading: Any) -> list[str]:
    """The classes the instructions of a :class:`kb.recipe.Reading` name for their objects, tools and
    targets, in text order, each once; not a phrase that stands for an earlier step's product."""
    out: dict[str, None] = {}
    for ins in reading.instructions:
        for m in (*ins.objects, ins.tool, ins.target):
            if m is not None and m.refers_to is None and m.cls is not None:
                out.setdefault(m.cls)
    return list(out)


def stock_scene(scene: Scene, classes: Iterable[str], vocabulary: Any, *, name: str | None = None
                ) -> tuple[Scene, list[SceneObject]]:
    """``scene`` with one object of each of ``classes`` that no object of the scene is (nor a
    subclass of), and the objects put in (see the module).  ``vocabulary``: the ontology's
    (:class:`ontology.vocabulary.Vocabulary`), for the class hierarchy; ``name``: the new scene's
    name (default: the scene's with ``+stocked``)."""
    from kb.layout import lay_out
    from kb.props import prop_for

    def is_a(cls: str, ancestor: str) -> bool:
        try:
            return vocabulary.is_a(cls, ancestor)
        except KeyError:
            return cls == ancestor

    have = [o.type for o in scene.objects]
    taken = {o.name for o in scene.objects} | set(scene.places)
    added: list[SceneObject] = []
    standing: dict[str, list[SceneObject]] = {place: [] for place in scene.places}

    def fresh(base: str) -> str:
        got, k = base, 2
        while got in taken:
            got, k = f"{base}_{k}", k + 1
        taken.add(got)
        return got

    side = 0
    for cls in classes:
        if cls in GENERIC or any(is_a(t, cls) for t in (*have, *(o.type for o in added))):
            continue
        obj = SceneObject(fresh(snake(cls)), cls, STORAGE[side % 2])
        if any(is_a(cls, c) for c in COOKERS):
            if "stove" not in standing:
                continue  # a scene without a stove place has no room for a cooker
            obj = replace(obj, place="stove")
            standing["stove"].append(obj)
        elif is_a(cls, "Appliance") and "work_space" in standing:
            obj = replace(obj, place="work_space")
            standing["work_space"].append(obj)
        elif prop_for(obj).kind == "liquid":
            cup = SceneObject(fresh(f"{obj.name}_cup"), "Cup", STORAGE[side % 2])
            obj = replace(obj, place=cup.name)
            standing[cup.place].append(cup)
            added.append(cup)
            side += 1
        else:
            standing[obj.place].append(obj)
            side += 1
        added.append(obj)
    stored = [o for o in scene.objects if o.place in STORAGE and o.at is not None]
    apart = _apart(stored)
    if not added and apart:
        return scene, []
    # a scene laid out for planning only (the shipped kitchen): its storage is laid out anew, with
    # nothing to add as well, so that a stocked scene always loads in the simulation
    again = {o.name for o in stored} if not apart else set()
    laid = {place: [o for o in stored if o.name in again and o.place == place] + objs
            for place, objs in standing.items()}
    laid = {place: objs for place, objs in laid.items() if objs}
    at, places = lay_out(scene.places, laid, load_robot(scene.robot),
                         kept=[o for o in scene.objects if o.at is not None and o.name not in again])
    # the places that hold new objects grow to hold them; the others keep their size
    places = {n: (places[n] if n in laid else place) for n, place in scene.places.items()}
    mine = tuple(replace(o, at=at[o.name]) if o.name in again else o for o in scene.objects)
    added = [replace(o, at=at[o.name]) if o.name in at else o for o in added]
    objects = (*mine, *added)
    return Scene(name or f"{scene.name}+stocked", scene.robot, places, objects, scene.source), added


def stocked_for(scene: Scene, reading: Any, vocabulary: Any) -> tuple[Scene, list[SceneObject]]:
    """:func:`stock_scene` with the classes the reading's instructions name (:func:`named_classes`)."""
    return stock_scene(scene, named_classes(reading), vocabulary)

