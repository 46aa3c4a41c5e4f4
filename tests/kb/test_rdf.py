"""Plan -> RDF -> plan is the identity (seed 000, 3.1: the task graph as ontology individuals)."""

from __future__ import annotations

import json

import pytest
from rdflib import RDF, Graph, Literal

from executor.cli import main
from kb.model import FunctionalUnit, HandNode, MotionNode, ObjectNode, Plan
from kb.rdf import (
    PLAN_BASE,
    PlanRDFError,
    dataset_to_plans,
    graph_to_plan,
    plan_id,
    plan_iri,
    plan_to_graph,
    plans_to_dataset,
    read_plan_file,
    write_plan_ttl,
)
from ontology.namespace import SOUS
from tests.fixtures.generated_plans import generated_plan
from tests.fixtures.paper_plans import fry_plan, paper_plans, potato_plan


@pytest.mark.parametrize("name", ["paper-potato", "paper-fry"])
def test_paper_plans_round_trip(name):
    plan = paper_plans()[name]
    graph = plan_to_graph(plan, name)
    assert graph.identifier == plan_iri(name)
    assert (plan_iri(name), RDF.type, SOUS.Plan) in graph
    back = graph_to_plan(graph)
    assert back == plan
    assert back.stats == plan.stats
    assert back.to_json() == plan.to_json()


@pytest.mark.parametrize("seed", range(5))
def test_generated_40_unit_plans_round_trip(seed, tmp_path):
    plan = generated_plan(40, seed)
    assert len(plan.units) == 40
    assert graph_to_plan(plan_to_graph(plan)) == plan
    path = write_plan_ttl(plan, tmp_path / "plan.ttl")
    pid, again, graph = read_plan_file(path)
    assert again == plan and pid == plan_id(plan) and graph.identifier == plan_iri(pid)


def test_turtle_file_round_trip_keeps_the_given_name(tmp_path):
    path = write_plan_ttl(potato_plan(), tmp_path / "plan.ttl", "paper-potato")
    pid, plan, _ = read_plan_file(path)
    assert (pid, plan) == ("paper-potato", potato_plan())


def test_dataset_has_one_named_graph_per_plan():
    ds = plans_to_dataset(paper_plans().items())
    assert dataset_to_plans(ds) == paper_plans()


def test_plan_id_is_a_stable_content_hash():
    a, b = potato_plan(), potato_plan()
    assert plan_id(a) == plan_id(b) and len(plan_id(a)) == 16
    assert plan_id(a) != plan_id(fry_plan())
    # the solver's statistics are not content
    c = Plan(
        a.units,
        a.hands,
        a.makespan,
        a.optimal,
        a.lower_bound,
        a.initial,
        a.final,
        a.recipe,
        a.scene,
        stats={"seconds": 3.2},
    )
    assert plan_id(c) == plan_id(a)
    assert plan_to_graph(a).identifier == plan_iri(plan_id(a))


def test_cut_unit_as_individuals_fig_3():
    """Fig. 3, "cut potato in half": the unit, its motion node, parameter, hand and provenance."""
    g = plan_to_graph(potato_plan(), "paper-potato")
    base = PLAN_BASE + "paper-potato/"
    cut = next(g.subjects(SOUS.unitId, Literal("u5")))
    assert str(cut) == base + "unit/u5"
    assert {SOUS.FunctionalUnit, SOUS.MainUnit} <= set(g.objects(cut, RDF.type))
    motion = g.value(cut, SOUS.hasMotionNode)
    assert set(g.objects(motion, RDF.type)) == {SOUS.MotionNode, SOUS.Cut}
    param = g.value(motion, SOUS.hasParameter)
    assert (str(g.value(param, SOUS.parameterName)), str(g.value(param, SOUS.parameterValue))) == (
        "manner",
        "half",
    )
    assert g.value(cut, SOUS.assignedHand) == SOUS.right
    assert (g.value(cut, SOUS.startTime).toPython(), g.value(cut, SOUS.endTime).toPython()) == (8, 14)
    span = g.value(cut, SOUS.derivedFrom)
    assert str(g.value(span, SOUS.spanText)) == "Cut a potato into half"
    # the grasp of the knife was inserted for the cut's input "right hand holding knife"
    grasp = next(g.subjects(SOUS.unitId, Literal("u4")))
    assert g.value(grasp, SOUS.insertedFor) == cut
    needed = g.value(grasp, SOUS.satisfiesInput)
    assert (cut, SOUS.hasInput, needed) in g
    assert g.value(needed, SOUS.ofHand) == SOUS.right
    assert str(g.value(g.value(needed, SOUS.holdsObject), SOUS.objectName)) == "knife"
    # nodes are shared: the potato the pick-and-place puts on the board is the one the cut takes
    pick = next(g.subjects(SOUS.unitId, Literal("u3")))
    assert set(g.objects(pick, SOUS.hasOutput)) & set(g.objects(cut, SOUS.hasInput))
    potato = next(g.subjects(SOUS.objectName, Literal("potato")))
    assert g.value(potato, RDF.type) == SOUS.Potato


def test_places_map_to_ontology_places_objects_and_hands():
    g = plan_to_graph(potato_plan(), "paper-potato")
    places = {
        str(g.value(g.value(n, SOUS.ofObject), SOUS.objectName)) + "@" + g.qname(p)
        if str(p).startswith(str(SOUS._NS))
        else "obj"
        for n, p in g.subject_objects(SOUS.hasPlace)
    }
    assert {"potato@sous:left_storage", "knife@sous:right", "cutting_board@sous:work_space"} <= places


def test_unknown_type_is_refused_naming_the_unit():
    bad = FunctionalUnit(
        "u1",
        MotionNode("Juggle"),
        "main",
        "left",
        0,
        1,
        (HandNode("left"),),
        (HandNode("left"),),
        hands=("left",),
    )
    with pytest.raises(PlanRDFError, match=r"unit u1: 'Juggle' is not a class of the sous ontology"):
        plan_to_graph(Plan((bad,), ("left",), 1, True, 1))
    bad_state = FunctionalUnit(
        "u1",
        MotionNode("Cut"),
        "main",
        "left",
        0,
        1,
        (ObjectNode("potato", "Potato", "work_space", ("mushy",)),),
        (),
        hands=("left",),
    )
    with pytest.raises(PlanRDFError, match="'mushy' is not a state"):
        plan_to_graph(Plan((bad_state,), ("left",), 1, True, 1))


def test_graph_missing_a_triple_names_it():
    g = plan_to_graph(potato_plan(), "paper-potato")
    cut = next(g.subjects(SOUS.unitId, Literal("u5")))
    g.remove((cut, SOUS.startTime, None))
    with pytest.raises(PlanRDFError, match=r"unit <.*unit/u5> has no sous:startTime"):
        graph_to_plan(g)
    with pytest.raises(PlanRDFError, match="holds 0 sous:Plan"):
        graph_to_plan(Graph())


def test_corrupt_plan_files_exit_2_with_the_file_named(tmp_path, capsys):
    bad_json = tmp_path / "plan.json"
    bad_json.write_text('{"schema": "sous.plan/1", "units": [\n  {"id": ', encoding="utf-8")
    bad_ttl = tmp_path / "plan.ttl"
    bad_ttl.write_text("@prefix sous: <https://w3id.org/sous/ontology#> .\n<a> sous:x ", encoding="utf-8")
    wrong = tmp_path / "other.json"
    wrong.write_text(json.dumps({"schema": "sous.plan/0"}), encoding="utf-8")
    for path, words in ((bad_json, ":2:"), (bad_ttl, "not a Turtle plan file"), (wrong, "schema")):
        assert main(["query", "plans", str(path)]) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"sous: {path}") and words in err, err
