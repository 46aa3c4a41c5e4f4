"""Every named query's rows on the paper's two recipes (seed 000, 4.2, Figs. 17 and 19), exactly.

Each query runs over the same two plans held by rdflib (plan files) and by a local Oxigraph store; both
must give the same rows.
"""

from __future__ import annotations

from decimal import Decimal as D

import pytest

from executor.cli import main
from kb.queries import QueryError, bind_parameters, check_read_only, parse_spec
from kb.rdf import write_plan_ttl
from kb.store import PlanFiles, PlanStore
from queries import UnknownQueryError, load_query, named_queries
from tests.fixtures.paper_plans import FRY_RECIPE, POTATO_RECIPE, paper_plans

POT, FRY = "plan:paper-potato", "plan:paper-fry"


@pytest.fixture(scope="module", params=["rdflib", "oxigraph"])
def kb(request, tmp_path_factory):
    from kb.rdf import plan_to_graph

    if request.param == "rdflib":
        yield PlanFiles(plans=list(paper_plans().items()))
        return
    store = PlanStore(tmp_path_factory.mktemp("store"), create=True)
    store.add([plan_to_graph(p, name) for name, p in paper_plans().items()])
    yield store
    store.close()


def rows(kb, name, **params):
    spec = parse_spec(load_query(name), name)
    return kb.query(bind_parameters(spec, params)).values()


def test_every_named_query_documents_its_question_and_parameters():
    names = named_queries()
    assert {
        "inserted_submotions",
        "hand_timeline",
        "parallel_units",
        "state_changes",
        "main_motion_tools",
        "fetch_from_storage",
        "makespan_hands",
        "recipes_needing_tool",
        "common_units",
    } <= set(names)
    for name, question in names.items():
        spec = parse_spec(load_query(name), name)
        assert question.endswith("?") and spec.question == question
        assert check_read_only(spec.text, name) == "SELECT"
        for p in spec.parameters:
            assert f"?{p.name}" in spec.text and p.description


def test_inserted_submotions_fig_11(kb):
    assert rows(kb, "inserted_submotions", plan="paper-potato") == [
        (
            POT,
            "u1",
            "sous:PickAndPlace",
            "u5",
            "sous:Cut",
            None,
            "cutting_board",
            "work_space",
            "cut(half) needs the cutting board on the work space",
        ),
        (
            POT,
            "u2",
            "sous:PickAndPlace",
            "u6",
            "sous:Pour",
            None,
            "bowl",
            "work_space",
            "pour needs the bowl on the work space",
        ),
        (
            POT,
            "u3",
            "sous:PickAndPlace",
            "u5",
            "sous:Cut",
            None,
            "potato",
            "cutting_board",
            "cut(half) needs the potato on the cutting board",
        ),
        (
            POT,
            "u4",
            "sous:Grasp",
            "u5",
            "sous:Cut",
            "sous:right",
            "knife",
            None,
            "cut(half) needs the knife in the right hand",
        ),
        (
            POT,
            "u7",
            "sous:Release",
            "u5",
            "sous:Cut",
            "sous:right",
            "knife",
            None,
            "cut(half) leaves the knife in the right hand; the plan ends with free hands",
        ),
    ]
    assert rows(kb, "inserted_submotions", plan="paper-fry") == [
        (
            FRY,
            "u1",
            "sous:PickAndPlace",
            "u3",
            "sous:Pour",
            None,
            "frying_pan",
            "stove",
            "pour needs the frying pan on the stove",
        ),
        (
            FRY,
            "u5",
            "sous:PickAndPlace",
            "u7",
            "sous:StirFry",
            None,
            "pork",
            "frying_pan",
            "stir-fry needs the pork in the frying pan",
        ),
        (
            FRY,
            "u6",
            "sous:Grasp",
            "u7",
            "sous:StirFry",
            "sous:right",
            "spatula",
            None,
            "stir-fry needs the spatula in the right hand",
        ),
    ]


def test_hand_timeline(kb):
    assert rows(kb, "hand_timeline", plan="paper-potato", hand="right") == [
        (POT, "sous:right", D(0), D(4), "u2", "sous:PickAndPlace", True, None, None),
        (POT, "sous:right", D(4), D(6), "u4", "sous:Grasp", True, None, "knife"),
        (POT, "sous:right", D(8), D(14), "u5", "sous:Cut", True, "knife", "knife"),
        (POT, "sous:right", D(14), D(16), "u7", "sous:Release", True, "knife", None),
    ]
    # stir-frying occupies the left hand too (seed 000, 3.1.2), though the right hand acts
    assert rows(kb, "hand_timeline", plan="paper-fry", hand="left") == [
        (FRY, "sous:left", D(0), D(4), "u1", "sous:PickAndPlace", True, None, None),
        (FRY, "sous:left", D(4), D(9), "u3", "sous:Pour", True, None, None),
        (FRY, "sous:left", D(9), D(15), "u4", "sous:Heat", True, None, None),
        (FRY, "sous:left", D(15), D(25), "u7", "sous:StirFry", False, None, None),
    ]


def test_parallel_units_fig_17_and_19(kb):
    assert rows(kb, "parallel_units") == [
        (FRY, "u1", "sous:left", "u2", "sous:right", D(0), D(2)),
        (FRY, "u4", "sous:left", "u5", "sous:right", D(9), D(13)),
        (FRY, "u4", "sous:left", "u6", "sous:right", D(13), D(15)),
        (POT, "u1", "sous:left", "u2", "sous:right", D(0), D(4)),
        # section 4.2: "the pick and place of potato and grasp of the knife are performed in parallel"
        (POT, "u3", "sous:left", "u4", "sous:right", D(4), D(6)),
        (POT, "u6", "sous:left", "u7", "sous:right", D(14), D(16)),
    ]


def test_state_changes(kb):
    assert rows(kb, "state_changes") == [
        (FRY, "u2", "sous:TurnOn", "stove_burner", "sous:off", "sous:on"),
        (FRY, "u4", "sous:Heat", "oil", "sous:raw", "sous:hot"),
        (FRY, "u7", "sous:StirFry", "pork", "sous:raw", "sous:stir_fried"),
        (FRY, "u7", "sous:StirFry", "spatula", "sous:clean", "sous:dirty"),
        (POT, "u5", "sous:Cut", "knife", "sous:clean", "sous:dirty"),
        (POT, "u5", "sous:Cut", "potato", "sous:whole", "sous:cut_half"),
    ]


def test_main_motion_tools(kb):
    assert rows(kb, "main_motion_tools") == [
        (FRY, "u7", "sous:StirFry", "spatula", "sous:Spatula"),
        (POT, "u5", "sous:Cut", "knife", "sous:Knife"),
    ]


def test_fetch_from_storage(kb):
    assert rows(kb, "fetch_from_storage") == [
        (FRY, "frying_pan", "sous:left_storage", "u1", "sous:PickAndPlace", "sous:left"),
        (FRY, "spatula", "sous:right_storage", "u6", "sous:Grasp", "sous:right"),
        (POT, "cutting_board", "sous:left_storage", "u1", "sous:PickAndPlace", "sous:left"),
        (POT, "bowl", "sous:right_storage", "u2", "sous:PickAndPlace", "sous:right"),
        (POT, "potato", "sous:left_storage", "u3", "sous:PickAndPlace", "sous:left"),
        (POT, "knife", "sous:right_storage", "u4", "sous:Grasp", "sous:right"),
    ]


def test_makespan_and_busy_time_per_hand(kb):
    assert rows(kb, "makespan_hands") == [
        (FRY, D(25), "sous:left", D(25), D(0)),
        (FRY, D(25), "sous:right", D(18), D(7)),
        (POT, D(19), "sous:left", D(13), D(6)),
        (POT, D(19), "sous:right", D(14), D(5)),
    ]


def test_recipes_needing_a_tool(kb):
    assert rows(kb, "recipes_needing_tool", tool="Knife") == [(POTATO_RECIPE, "paper-potato", POT, "sous:Knife")]
    assert rows(kb, "recipes_needing_tool", tool="sous:Spatula") == [(FRY_RECIPE, "paper-fry", FRY, "sous:Spatula")]
    assert rows(kb, "recipes_needing_tool", tool="Tool") == [
        (POTATO_RECIPE, "paper-potato", POT, "sous:Knife"),
        (FRY_RECIPE, "paper-fry", FRY, "sous:Spatula"),
    ]
    assert rows(kb, "recipes_needing_tool", tool="Whisk") == []


def test_units_in_every_plan(kb):
    assert rows(kb, "common_units") == [
        ("sous:Grasp", 2, 2),
        ("sous:PickAndPlace", 2, 5),
        ("sous:Pour", 2, 2),
    ]


def test_plans_overview(kb):
    assert rows(kb, "plans") == [
        (FRY, "paper-fry", FRY_RECIPE, D(25), True, 4, 3),
        (POT, "paper-potato", POTATO_RECIPE, D(19), True, 2, 5),
    ]


# ---------------------------------------------------------------------------------------------- safety


def test_parameters_are_terms_not_text(kb):
    spec = parse_spec(
        "# scenes\n# param scene (string): a scene name\n"
        "PREFIX sous: <https://w3id.org/sous/ontology#>\n"
        "SELECT ?plan WHERE { GRAPH ?plan { ?plan sous:sceneName ?scene } }",
        "scene.rq",
    )
    assert kb.query(bind_parameters(spec, {"scene": "paper-fry"})).values() == [(FRY,)]
    evil = 'paper-fry" } } ; DROP ALL ; SELECT * { ?s ?p "'
    assert kb.query(bind_parameters(spec, {"scene": evil})).values() == []
    with pytest.raises(QueryError, match="not usable in an IRI"):
        bind_parameters(parse_spec(load_query("plans")), {"plan": "x> } DROP ALL {"})
    with pytest.raises(QueryError, match="not an absolute IRI"):
        bind_parameters(parse_spec(load_query("plans")), {"plan": "<http://x> } DROP ALL { <y>"})
    with pytest.raises(QueryError, match=r"takes no parameter 'tol' \(its parameters: tool\)"):
        bind_parameters(parse_spec(load_query("recipes_needing_tool"), "recipes_needing_tool"), {"tol": "Knife"})


def test_update_is_refused():
    with pytest.raises(QueryError, match="is a SPARQL UPDATE.*read-only"):
        check_read_only("DROP ALL", "drop.rq")


def test_malformed_query_shows_line_and_column(tmp_path, capsys):
    path = tmp_path / "bad.rq"
    path.write_text("# broken\nSELECT ?x\nWHERE { ?x ?y }\n", encoding="utf-8")
    assert main(["query", str(path), "--store", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"sous: {path}:3:") and "malformed SPARQL query" in err, err


def test_unknown_query_name_lists_the_known_ones(capsys):
    with pytest.raises(UnknownQueryError, match="known queries: common_units, fetch_from_storage"):
        load_query("tools")
    assert main(["query", "tools", "plan.json"]) == 2
    assert "parallel_units" in capsys.readouterr().err


def test_cli_over_plan_files_in_three_formats(tmp_path, capsys):
    files = []
    for name, plan in paper_plans().items():
        files.append(str(write_plan_ttl(plan, tmp_path / f"{name}.ttl", name)))
    assert main(["query", "main_motion_tools", *files, "--param", "plan=paper-potato"]) == 0
    table = capsys.readouterr().out.splitlines()
    assert table[0].split() == ["plan", "unit", "motion", "tool", "toolClass"]
    assert table[2].split() == ["plan:paper-potato", "u5", "sous:Cut", "knife", "sous:Knife"]
    assert table[-1] == "(1 row)"
    assert main(["query", "main_motion_tools", *files, "--format", "csv"]) == 0
    assert capsys.readouterr().out.splitlines()[1] == (
        "https://w3id.org/sous/plan/paper-fry,u7,https://w3id.org/sous/ontology#StirFry,spatula,"
        "https://w3id.org/sous/ontology#Spatula"
    )
    assert main(["query", "common_units", *files, "--format", "json"]) == 0
    import json

    data = json.loads(capsys.readouterr().out)
    assert [b["motion"]["value"].split("#")[1] for b in data["results"]["bindings"]] == [
        "Grasp",
        "PickAndPlace",
        "Pour",
    ]
    update = tmp_path / "drop.rq"
    update.write_text("DROP ALL", encoding="utf-8")
    assert main(["query", str(update), *files]) == 2
    assert "read-only" in capsys.readouterr().err
