"""HermiT and SHACL checks over plans, reported in domain words (seed 000, 3.1.1-3.1.2)."""

from __future__ import annotations

import shutil

import pytest
from rdflib import Literal

from executor.cli import main
from kb.checks import check_plan_graphs, check_shapes, situations
from kb.model import FunctionalUnit, HandNode, MotionNode, ObjectNode, Plan
from kb.rdf import plan_to_graph, write_plan_ttl
from ontology.namespace import SOUS
from tests.fixtures.paper_plans import paper_plans, potato_plan

needs_java = pytest.mark.skipif(shutil.which("java") is None, reason="HermiT needs Java on PATH")


def _with(plan: Plan, *units: FunctionalUnit, replace: dict[str, FunctionalUnit] | None = None) -> Plan:
    kept = tuple((replace or {}).get(u.id, u) for u in plan.units)
    return Plan(
        kept + units,
        plan.hands,
        plan.makespan,
        plan.optimal,
        plan.lower_bound,
        plan.initial,
        plan.final,
        plan.recipe,
        plan.scene,
    )


def two_objects_plan() -> Plan:
    """The potato plan with a stir by the right hand, holding the spatula, while it cuts with the knife."""
    spatula = ObjectNode("spatula", "Spatula", "right_hand", ("clean",))
    stir = FunctionalUnit(
        "u8",
        MotionNode("Stir"),
        "main",
        "right",
        10.0,
        12.0,
        (spatula, HandNode("right", "spatula")),
        (spatula, HandNode("right", "spatula")),
        hands=("right",),
    )
    return _with(potato_plan(), stir)


def two_places_plan() -> Plan:
    """The potato plan where grasping the knife also needs the potato in the bowl, while it is in storage."""
    p = potato_plan()
    grasp = p.unit("u4")
    odd = FunctionalUnit(
        "u4",
        grasp.motion,
        "sub",
        "right",
        grasp.start,
        grasp.end,
        grasp.inputs + (ObjectNode("potato", "Potato", "bowl", ("whole",)),),
        grasp.outputs,
        hands=grasp.hands,
        inserted_for=grasp.inserted_for,
    )
    return _with(p, replace={"u4": odd})


def test_situations_find_the_clashing_moment():
    _, clashes = situations(plan_to_graph(two_objects_plan(), "x"))
    assert clashes == [
        (
            "u5, u8",
            "at 10 s the right hand holds knife and spatula at once (units u5, u8); a hand holds at most one object",
        )
    ]
    _, clashes = situations(plan_to_graph(two_places_plan(), "y"))
    assert clashes == [("u3, u4", "at 4 s potato is in two places at once: bowl and left_storage (units u3, u4)")]
    for plan in paper_plans().values():
        assert situations(plan_to_graph(plan))[1] == []


def test_shapes_every_unit_one_motion_every_step_a_hand():
    assert check_shapes("paper-potato", plan_to_graph(potato_plan(), "paper-potato")) == []
    g = plan_to_graph(potato_plan(), "broken")
    cut = next(g.subjects(SOUS.unitId, Literal("u5")))
    pour = next(g.subjects(SOUS.unitId, Literal("u6")))
    g.remove((cut, SOUS.hasMotionNode, None))
    g.remove((pour, SOUS.assignedHand, None))
    g.add((cut, SOUS.assignedHand, SOUS.left))  # the cut is done by the right hand, which it occupies
    assert [str(f) for f in check_shapes("broken", g)] == [
        "broken: unit u5: every functional unit has exactly one motion node",
        "broken: unit u5: every step is done by one hand at most (a wait by none)",
        "broken: unit u5: every step occupies the hand that does it (left hand)",
        "broken: unit u6: every step that has a hand node is done by a hand (only a wait is done by none)",
    ]
    assert [str(f) for f in check_shapes("b", plan_to_graph(two_objects_plan(), "b"))] == [
        "b: unit u5: a hand does two steps at once (right hand)",
        "b: unit u8: a hand does two steps at once (right hand)",
    ]


@needs_java
def test_hermit_finds_the_paper_plans_consistent():
    report = check_plan_graphs({n: plan_to_graph(p, n) for n, p in paper_plans().items()})
    assert (report.consistent, report.conforms, report.findings, report.ok) == (True, True, [], True)


@needs_java
def test_sous_check_reports_inconsistent_plans_in_domain_words(tmp_path, capsys):
    files = [
        str(write_plan_ttl(two_objects_plan(), tmp_path / "a.ttl", "two-objects")),
        str(write_plan_ttl(two_places_plan(), tmp_path / "b.ttl", "two-places")),
    ]
    assert main(["check", *files]) == 1
    assert capsys.readouterr().out.splitlines() == [
        "shape: two-objects: unit u5: a hand does two steps at once (right hand)",
        "shape: two-objects: unit u8: a hand does two steps at once (right hand)",
        "ontology: two-objects: at 10 s the right hand holds knife and spatula at once (units u5, u8); "
        "a hand holds at most one object",
        "ontology: two-places: at 4 s potato is in two places at once: bowl and left_storage (units u3, u4)",
        "4 problems in 2 plans",
    ]


def test_sous_check_a_store_with_shapes_only(tmp_path, capsys):
    store = tmp_path / "kb"
    files = [str(write_plan_ttl(p, tmp_path / f"{n}.ttl", n)) for n, p in paper_plans().items()]
    assert main(["kb", "add", *files, "--store", str(store)]) == 0
    capsys.readouterr()
    assert main(["check", "--store", str(store), "--no-reasoner"]) == 0
    assert capsys.readouterr().out == "ok: 2 plans agree with the plan shapes (SHACL)\n"
