"""Plan a FOON subgraph for one or two hands, exactly as a text recipe (seed 000, 3.1-3.3).

The FOON graph becomes recipe instructions (:func:`kb.foon.translate`) and, unless a scene is
given, a scene of its starting objects in storage (:func:`kb.foon.scene_for`); the planner then
inserts the missing sub-units, assigns hands and schedules (:func:`reasoner.plan.plan_reading`),
with FOON's extra main units (:func:`kb.foon.foon_unit_dir`) beside the shipped library.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from kb.foon import FoonGraph, FoonMapping, FoonTranslation, foon_unit_dir, map_to_ontology, scene_for, translate
from kb.model import ObjectNode, Plan, PlanningError
from kb.scene import Robot, Scene
from reasoner.plan import plan_reading, vocabulary_for
from reasoner.solve import SolveOptions

__all__ = ["plan_foon", "foon_reading", "plan_task_tree", "planned_scene"]


def foon_reading(graph: FoonGraph, mapping: FoonMapping | None = None,
                 translation: FoonTranslation | None = None):
    """The graph as a :class:`kb.recipe.Reading` (what ``sous plan --foon`` plans); ``translation``
    is its :func:`kb.foon.translate` when the caller has it."""
    from kb.recipe import Reading

    if translation is None:
        translation = translate(graph, mapping)
    return Reading(translation.text, translation.instructions, ())


def plan_foon(graph: FoonGraph, scene: Scene | str | None = None, robot: Robot | str | None = None, *,
              units: Sequence[str | Path] = (), hands: int | None = None,
              options: SolveOptions | None = None) -> Plan:
    """Complete and schedule a FOON subgraph (seed 000, 3.2-3.3); raise PlanningError with the
    reason in domain words when no plan exists.

    An object whose label the ontology lacks is of the class the import adds for it
    (:meth:`kb.foon.FoonMapping.object_class`, ``Grinder`` under ``Container``), so that it is not
    mistaken for another object of that class; a ``scene`` given for the graph types such objects
    with that class, as ``sous foon import`` reports it.  When the generated scene has no plan so,
    the graph is planned with those objects of their parent classes (any object of that class may
    then stand for one: its label names no particular object), and ``plan.stats
    ["coarse_classes"]`` lists their labels (the error is the first one when neither plans).
    """
    mapping = map_to_ontology(graph)
    units = (foon_unit_dir(), *units)
    vocabulary = mapping.extend(vocabulary_for(units))

    def plan_as(mapping: FoonMapping, unnamed: frozenset[str] = frozenset()) -> Plan:
        translation = translate(graph, mapping)  # one translation: the instructions and their scene
        start = scene if scene is not None else scene_for(graph, mapping, translation)
        return plan_reading(foon_reading(graph, mapping, translation), start, robot, units=units,
                            hands=hands, options=options, vocabulary=vocabulary, unnamed=unnamed)

    try:
        return _with_extension(plan_as(mapping), mapping)
    except PlanningError as precise:
        coarse = [e.label for e in mapping.added if e.kind == "object"]
        if not coarse or scene is not None:
            raise
        # FOON's label says too little of what the object is for (its "egg beater" is beaten with
        # the eggs): as its parent class, another object of that class may take its place
        try:
            plan = plan_as(replace(mapping, own_classes=False), frozenset(label.lower() for label in coarse))
        except PlanningError:
            raise precise from None
        plan.stats["coarse_classes"] = coarse
        return _with_extension(plan, mapping)


def planned_scene(graph: FoonGraph, plan: Plan) -> Scene:
    """The scene :func:`plan_foon` generated for ``plan`` of ``graph`` (with the coarse classes when
    the plan says it took them), to save beside the plan: ``sous run`` needs it."""
    mapping = map_to_ontology(graph)
    return scene_for(graph, replace(mapping, own_classes=False) if plan.stats.get("coarse_classes") else mapping)


def _with_extension(plan: Plan, mapping: FoonMapping) -> Plan:
    """The plan with the classes and states of the FOON import that it names (Plan.extension), so
    that its RDF declares them (kb.rdf)."""
    nodes = [*plan.initial, *plan.final, *(n for u in plan.units for n in (*u.inputs, *u.outputs))]
    objects = [n for n in nodes if isinstance(n, ObjectNode)]
    return replace(plan, extension=mapping.plan_terms({n.type for n in objects}, {s for n in objects for s in n.state}))


def plan_task_tree(tree, *, hands: int | None = 2, options: SolveOptions | None = None,
                   units: Sequence[str | Path] = ()) -> Plan:
    """Complete and schedule a retrieved task tree (seed 000, 3.1-3.3: FOON's task tree is the
    recipe; the planner inserts the sub-units and assigns the hands), in a scene of the tree's
    starting objects -- the kitchen items it uses (:func:`kb.foon.scene_for`)."""
    return plan_foon(tree.to_graph(), hands=hands, options=options, units=units)
