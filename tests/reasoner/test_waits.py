"""Units that take no hand (planning.lp's handless/1): Rest, Cool and SetAside wait while the hands work on."""

from __future__ import annotations

import pytest

from kb.model import Plan
from kb.rdf import graph_to_plan, plan_to_graph
from kb.recipe import duration_seconds
from reasoner import SolveOptions
from reasoner.plan import plan_recipe

FAST = SolveOptions(time_limit=10)


@pytest.fixture(scope="module")
def cool_plan() -> Plan:
    return plan_recipe("Boil the potato. Let it cool for 10 minutes. Cut the cucumber.", "kitchen", options=FAST)


@pytest.mark.parametrize(("value", "seconds"), [
    ("10 min", 600), ("12-14 min", 720), ("1 1/2 h", 5400), ("1/2 h", 1800), ("1.5 h", 5400), ("30 s", 30),
    ("2 d", 172800), ("overnight", 8 * 3600), ("a while", None), ("min", None),
])
def test_the_readers_durations_in_seconds(value: str, seconds: int | None) -> None:
    assert duration_seconds(value) == seconds


def test_the_food_cools_while_the_hands_work_on(cool_plan: Plan) -> None:
    cool = next(u for u in cool_plan.main_units if u.motion.motion == "Cool")
    assert cool.hand is None and cool.occupied == () and cool.duration == 600
    assert cool.objects == ("potato",) and cool.source.text == "it cool for 10 minutes"
    boil = next(u for u in cool_plan.main_units if u.motion.motion == "Boil")
    cut = next(u for u in cool_plan.main_units if u.motion.motion == "Cut")
    assert cool.start >= boil.end  # it cools what was boiled ...
    assert cool.start < cut.end and cut.start < cool.end  # ... while a hand cuts the cucumber
    assert cool_plan.optimal and cool_plan.makespan == cool.end
    potato = {n.name: n for n in cool_plan.final}["potato"]
    assert "cooled" in potato.state and "boiled" in potato.state and "hot" not in potato.state


def test_a_wait_keeps_its_food_busy(cool_plan: Plan) -> None:
    """Nothing else is done to the potato while it cools; and it cools where it lies, not in a hand."""
    cool = next(u for u in cool_plan.main_units if u.motion.motion == "Cool")
    for u in cool_plan.units:
        if u is not cool and "potato" in u.objects:
            assert u.end <= cool.start or u.start >= cool.end
    assert all(n.holding != "potato" for n in cool_plan.final if hasattr(n, "holding"))
    assert {n.name: n.place for n in cool.inputs}["potato"] == "pot"


def test_resting_and_setting_aside_take_their_own_times() -> None:
    plan = plan_recipe("Cut the tomato into slices. Set aside. Let the cucumber rest. Peel the cucumber.",
                       "kitchen", options=FAST)
    motions = {u.motion.motion: u for u in plan.main_units}
    assert motions["SetAside"].duration == 1 and motions["SetAside"].objects == ("tomato",)
    assert motions["Rest"].duration == 300 and motions["Rest"].objects == ("cucumber",)
    assert motions["Rest"].end <= motions["Peel"].start  # the text's order through the cucumber
    assert "rested" in {n.name: n for n in plan.final}["cucumber"].state


def test_a_plan_with_a_wait_round_trips_through_rdf_and_passes_the_shapes(cool_plan: Plan) -> None:
    from kb.checks import check_plan_graphs

    graph = plan_to_graph(cool_plan, "cool")
    back = graph_to_plan(graph)
    assert back.units == cool_plan.units
    assert [u.hand for u in back.main_units if u.motion.motion == "Cool"] == [None]
    report = check_plan_graphs({"cool": graph}, reasoner=False)
    assert report.conforms, report.findings


def test_the_schedule_prints_a_wait_on_no_hand(cool_plan: Plan) -> None:
    from executor.commands.plan import format_schedule

    line = next(s for s in format_schedule(cool_plan).splitlines() if "Cool(10 min)" in s)
    assert line.split()[2:4] == ["no", "hand"]


def test_parallel_units_asks_for_the_hand_work_done_while_the_food_waits(cool_plan: Plan) -> None:
    from kb.queries import bind_parameters, parse_spec
    from kb.store import PlanFiles
    from queries import load_query

    spec = parse_spec(load_query("parallel_units"), "parallel_units")
    got = PlanFiles(plans=[("cool", cool_plan)]).query(bind_parameters(spec, {})).values()
    cool = next(u for u in cool_plan.main_units if u.motion.motion == "Cool")
    beside = [row for row in got if cool.id in (str(row[1]), str(row[3]))]
    cut = next(u for u in cool_plan.main_units if u.motion.motion == "Cut")
    assert any(cut.id in (str(row[1]), str(row[3])) for row in beside)
    for row in beside:  # the wait has no hand, the unit beside it one
        hands = [row[2], row[4]] if str(row[1]) == cool.id else [row[4], row[2]]
        assert hands[0] is None and str(hands[1]).endswith(("left", "right"))


def test_the_images_show_a_wait_on_a_row_and_a_node_of_its_own(cool_plan: Plan, tmp_path) -> None:
    from PIL import Image

    from kb.render import render_schedule, render_task_graph

    cool = next(u for u in cool_plan.main_units if u.motion.motion == "Cool")
    svg = render_task_graph(cool_plan, tmp_path / "graph.svg").read_text()
    assert f"{cool.id} · no hand" in svg
    assert "waits" in render_schedule(cool_plan, tmp_path / "schedule.svg").read_text()
    width, _ = Image.open(render_schedule(cool_plan, tmp_path / "schedule.png")).size
    assert width < 6000  # a 600-s wait beside units of seconds keeps the chart readable
