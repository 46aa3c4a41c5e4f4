"""Task precedence graphs, alternatives and knowledge-base integration (seed 001, V-VI)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kb.macro import Condition, MacroOperator, ManipulationSegment, TaskLibrary
from reasoner.precedence import (
    PrecedenceError,
    alternatives,
    choose_order,
    draw_precedence_graph,
    integrate,
    learn_precedence_graph,
    precedence_to_jobs,
    shared_segments,
)

DATA = Path(__file__).resolve().parents[2] / "../shared/data"
TYPES = {"plate": "Plate", "saucer": "Saucer", "cup": "Cup", "pot": "CoffeePot"}

# The table-setting segments of seed 001, V.A, with the conditions a scene observation gives them:
# each object goes from the storage to the setting; the cup goes onto the saucer, which must be there.
SEGMENTS = {
    "P": ("plate", ["at(plate, storage)"], ["at(plate, setting)", "not at(plate, storage)"]),
    "S": ("saucer", ["at(saucer, storage)"], ["at(saucer, setting)", "not at(saucer, storage)"]),
    "C": ("cup", ["at(cup, storage)", "at(saucer, setting)"], ["on(cup, saucer)", "not at(cup, storage)"]),
    "K": ("pot", ["at(pot, storage)"], ["at(pot, setting)", "not at(pot, storage)"]),
}


def table_demo(name: str, order: str, durations: dict[str, float] | None = None) -> MacroOperator:
    segments, t = [], 0.0
    for key in order:
        obj, pre, post = SEGMENTS[key]
        d = (durations or {}).get(key, 2.0)
        segments.append(
            ManipulationSegment(
                key,
                "place",
                obj,
                None,
                "transport",
                t,
                t + d,
                pre=tuple(Condition.parse(c) for c in pre),
                post=tuple(Condition.parse(c) for c in post),
            )
        )
        t += d + 0.5
    return MacroOperator.from_segments("set table", name, segments, TYPES)


def listed(name: str, *labels: str) -> MacroOperator:
    segs = [
        ManipulationSegment(lab.split("@")[0], "do", lab, None, "tool", i, i + 1.0)
        for i, lab in enumerate(labels)
    ]
    return MacroOperator.from_segments("t", name, segs)


# Fig. 4: demo 1 plate, saucer, cup; demo 2 saucer, plate, cup; demo 3 saucer, cup, plate (V.A text).
DEMOS = [table_demo("demo 1", "PSC"), table_demo("demo 2", "SPC"), table_demo("demo 3", "SCP")]


def test_fig4_precedence_graph_grows_with_each_demonstration():
    one = learn_precedence_graph(DEMOS[:1])
    assert one.reduced == [("P", "S"), ("S", "C")]  # one demonstration: the sequence itself (eq. 1-2)
    two = learn_precedence_graph(DEMOS[:2])
    assert two.reduced == [("P", "C"), ("S", "C")]  # plate and saucer on parallel branches (eq. 5)
    three = learn_precedence_graph(DEMOS)
    assert three.reduced == [("S", "C")]  # the final graph of Fig. 4: plate independent (eq. 6)
    assert three.support == {("S", "C"): 3}


def test_table2_alternatives_for_the_execution_order_saucer_plate_cup():
    """Table II: S|0 fits demos 2 and 3, P|S only demo 2, C|(P and S) demos 1 and 2.

    (The paper's text says the saucer's two alternatives come "from the second and one from the
    first demonstration"; Table II and its closing example, the saucer as in demo 3, show demos 2 and 3.)
    """
    graph = learn_precedence_graph(DEMOS)
    steps = alternatives(graph, ["S", "P", "C"])
    assert [(s.node, [i.demo for i in s.alternatives]) for s in steps] == [
        ("S", ["demo 2", "demo 3"]),
        ("P", ["demo 2"]),
        ("C", ["demo 1", "demo 2"]),
    ]
    assert [sorted(i.before) for i in steps[2].alternatives] == [["P", "S"], ["P", "S"]]
    with pytest.raises(PrecedenceError, match="violates"):
        alternatives(graph, ["C", "S", "P"])


def test_table2_execution_column_is_the_order_with_most_alternatives():
    order = choose_order(learn_precedence_graph(DEMOS), "alternatives")
    assert order.order == ("S", "P", "C") and order.optimal
    assert order.cost[0] == -5  # 2 + 1 + 2 fitting instances
    assert all(s.chosen in s.alternatives for s in order.steps)


def test_time_criterion_imitates_the_fastest_fitting_demonstrations():
    demos = [
        table_demo("slow", "PSC", {"P": 3.0, "S": 3.0, "C": 3.0}),
        table_demo("fast", "SCP", {"P": 1.0, "S": 1.0, "C": 1.0}),
    ]
    order = choose_order(learn_precedence_graph(demos), "time")
    assert order.order == ("S", "C", "P")
    assert [s.chosen.demo for s in order.steps] == ["fast", "fast", "fast"]


def test_precedence_to_jobs_for_the_two_hand_scheduler():
    jobs = precedence_to_jobs(learn_precedence_graph(DEMOS))
    assert jobs == [("P", 2.0, ()), ("S", 2.0, ()), ("C", 2.0, ("S",))]


def test_repeated_segments_under_the_completion_and_all_rules():
    # cut, place, cut, place: the final place comes after every cut
    a = listed("a", "cut", "place", "cut", "place", "serve")
    b = listed("b", "cut", "cut", "place", "serve")
    completion = learn_precedence_graph([a, b])
    assert completion.reduced == [("cut", "place"), ("place", "serve")]
    strict = learn_precedence_graph([a, b], rule="all")
    assert strict.reduced == [("cut", "serve"), ("place", "serve")]  # interleaving: no cut -> place
    indexed = learn_precedence_graph([a, b], occurrences="indexed")
    assert "cut#2" in indexed.nodes and ("cut#2", "place") not in indexed.precedences
    assert ("cut", "cut#2") in indexed.precedences


def test_missing_segments_do_not_vote():
    full = listed("full", "x", "y", "z")
    partial = listed("partial", "z", "x")  # no y; reverses x and z
    graph = learn_precedence_graph([full, partial])
    assert graph.precedences == {("x", "y")}
    assert graph.support == {("x", "y"): 1}
    assert graph.allows(listed("held out", "z", "x", "y")) and not graph.allows(listed("bad", "y", "x"))


def test_implied_precedences_contradicted_by_a_partial_demo_are_not_kept():
    # x<y seen twice, y<z once; the closure would imply x<z, but demo "c" does z before x
    demos = [listed("a", "x", "y"), listed("b", "x", "y"), listed("c", "z", "x"), listed("d", "y", "z")]
    graph = learn_precedence_graph(demos)
    assert graph.precedences == {("x", "y")}
    assert all(graph.allows(d) for d in demos)


def test_integration_alternative_second_graph_and_new_task():
    """Seed 001, V and VI: compare the new MO's conditions and segments with the stored tasks."""
    library = TaskLibrary()
    kinds = [integrate(library, d, task="set table").kind for d in DEMOS]
    assert kinds == ["new_task", "alternative", "alternative"]
    assert library.tasks["set table"].graphs[0].precedences == [("S", "C")]
    # moving the saucer with the cup on top: same conditions, different segments -> a second graph
    both = ManipulationSegment(
        "SC",
        "place",
        "saucer",
        None,
        "transport",
        0,
        2,
        pre=(Condition.parse("at(saucer, storage)"), Condition.parse("at(cup, storage)")),
        post=tuple(Condition.parse(c) for c in SEGMENTS["S"][2] + SEGMENTS["C"][2]),
    )
    plate = table_demo("x", "P").segments[0]
    together = MacroOperator.from_segments(
        "set table", "demo 4", [both, plate.__class__(**{**plate.__dict__, "start": 3.0, "end": 5.0})], TYPES
    )
    assert integrate(library, together).kind == "new_graph"
    assert len(library.tasks["set table"].graphs) == 2
    # with a coffee pot the effect differs: a new task, but plate, saucer and cup are shared (VI)
    pot = table_demo("demo 5", "PSCK")
    result = integrate(library, pot, task="set table")
    assert (result.kind, result.task) == ("new_task", "set table (2)")
    shared = [s for s in shared_segments(library, pot) if s.task == "set table"]
    assert shared[0].pairs == (("C", "C"), ("P", "P"), ("S", "S")) and shared[0].fraction == 0.75


def test_graph_image_png_and_svg(tmp_path):
    graph = learn_precedence_graph(DEMOS)
    png = draw_precedence_graph(graph, tmp_path / "g.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = draw_precedence_graph(graph, tmp_path / "g.svg")
    assert "<svg" in svg.read_text(encoding="utf-8")[:500]


def test_cli_learn_json_and_kb(tmp_path, capsys):
    from executor.cli import main

    files = []
    for i, order in enumerate(("PSC", "SPC", "SCP"), start=1):
        rows = ["label\tstart_frame\tend_frame", "SIL\t0\t9"]
        for k, key in enumerate(order):
            rows.append(f"place_{SEGMENTS[key][0]}\t{10 + 20 * k}\t{29 + 20 * k}")
        path = tmp_path / f"demo{i}.tsv"
        path.write_text("\n".join(rows) + "\n", encoding="utf-8")
        files.append(str(path))
    kb = tmp_path / "kb"
    assert (
        main(["learn", *files, "--task", "set table", "--kb", str(kb), "--json", "--out", str(tmp_path)]) == 0
    )
    data = json.loads(capsys.readouterr().out)
    assert data["task"] == "set table"
    assert data["precedences"] == [["place_saucer", "place_cup"]]
    assert data["order"] == ["place_saucer", "place_plate", "place_cup"]
    assert [(a["segment"], a["demos"]) for a in data["alternatives"]] == [
        ("place_saucer", ["demo2.tsv", "demo3.tsv"]),
        ("place_plate", ["demo2.tsv"]),
        ("place_cup", ["demo1.tsv", "demo2.tsv"]),
    ]
    assert (tmp_path / "set-table.png").exists()
    stored = TaskLibrary.load(kb).tasks["set table"].graphs[0]
    assert len(stored.macros) == 3 and stored.precedences == [("place_saucer", "place_cup")]


@pytest.mark.parametrize("task", ["50salads", "breakfast/coffee", "breakfast/tea"])
def test_real_data_graph_is_respected_by_every_demonstration(task):
    from kb.demonstration import segment_list_macro

    folder = DATA / task
    if not folder.exists():
        pytest.skip(f"real data not present at {folder}")
    macros = [segment_list_macro(p, task) for p in sorted(folder.glob("*.tsv"))]
    graph = learn_precedence_graph(macros)
    assert all(graph.allows(m) for m in macros)
    assert "SIL" not in graph.nodes and "action_start" not in graph.nodes
    # every kept precedence is voted for by some demonstration and contradicted by none
    for a, b in graph.precedences:
        voters = [m for m in macros if {a, b} <= m.labels]
        assert voters and graph.support[(a, b)] == len(voters)
