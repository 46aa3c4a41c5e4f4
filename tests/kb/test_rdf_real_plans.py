"""Plans the planner really makes (seed 000's two recipes, a longer one, and a FOON-111 graph)
survive the trip to RDF and back unchanged, and the named queries answer over them."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from kb.queries import bind_parameters, parse_spec
from kb.rdf import graph_to_plan, plan_to_graph, plans_to_dataset
from queries import load_query
from reasoner import SolveOptions, plan_recipe


@pytest.fixture(scope="module")
def real_plans():
    return {
        "potato": plan_recipe("Cut a potato into half, and pour it into a bowl.", "paper-potato"),
        "fry": plan_recipe("Heat oil in a frying pan over high heat, and fry pork.", "paper-fry"),
        "salad": plan_recipe("Peel the carrot. Cut the carrot into slices. Chop the onion. "
                             "Put the carrot in the bowl. Put the onion in the bowl. Stir the carrot in the bowl.",
                             "kitchen", options=SolveOptions(time_limit=10)),
        **_foon_plan(),
    }


FOON_0047 = Path(__file__).resolve().parents[2] / "../shared/data/foon/FOON-111/0047-seasoned_green_beans.txt"


def _foon_plan() -> dict:
    """FOON-111 0047 (when the data is here): objects and states the ontology lacks (the sheet, a
    grinder; the state empty: wrapped is the ontology's covered) and units with two results."""
    if not FOON_0047.exists():
        return {}
    from kb.foon import read_foon
    from reasoner.foon_plan import plan_foon

    return {"foon": plan_foon(read_foon(FOON_0047, strict=False), hands=2, options=SolveOptions(time_limit=2))}


def test_real_plans_round_trip_through_rdf(real_plans) -> None:
    for name, plan in real_plans.items():
        graph = plan_to_graph(plan, name)
        assert graph_to_plan(graph) == plan, name


def test_a_foon_plan_declares_the_terms_the_ontology_lacks(real_plans) -> None:
    from rdflib import RDF, RDFS, URIRef

    from kb.foon import FOONX_IRI
    from ontology.namespace import SOUS

    if "foon" not in real_plans:
        pytest.skip(f"FOON-111 file not found: {FOON_0047}")
    plan = real_plans["foon"]
    terms = {name: (iri, parent) for name, iri, parent in plan.extension}
    assert terms["Sheet"] == (FOONX_IRI + "Sheet", "Container")
    assert terms["empty"] == (FOONX_IRI + "Empty", "ObjectState")
    assert "wrapped" not in terms  # the ontology's covered (its altLabel)
    graph = plan_to_graph(plan, "foon")
    assert (URIRef(FOONX_IRI + "Sheet"), RDFS.subClassOf, SOUS.Container) in graph
    assert (URIRef(FOONX_IRI + "Empty"), RDF.type, SOUS.ObjectState) in graph
    # a unit with two results keeps both
    twice = [u for u in plan.units if [k for k, _ in u.motion.params].count("result") > 1]
    assert twice and graph_to_plan(graph).unit(twice[0].id).motion.params == twice[0].motion.params


def test_inserted_submotions_query_over_a_real_plan(real_plans) -> None:
    plan = real_plans["potato"]
    dataset = plans_to_dataset([("potato", plan)])
    spec = parse_spec(load_query("inserted_submotions"), "inserted_submotions")
    rows = list(dataset.query(bind_parameters(spec, {})))
    assert len(rows) == len(plan.sub_units) == 5


@pytest.mark.skipif(shutil.which("java") is None, reason="HermiT needs Java")
def test_real_plans_agree_with_the_ontology_and_the_shapes(real_plans) -> None:
    from kb.checks import check_plan_graphs

    report = check_plan_graphs({name: plan_to_graph(plan, name) for name, plan in real_plans.items()})
    assert report.consistent is True and report.conforms, [f.message for f in report.findings]
    assert report.ok
