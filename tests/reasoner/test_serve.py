"""Main motion Serve (kb/units/main/serve.lp): put on or into the dish the text names."""

from __future__ import annotations

import pytest

from kb.model import PlanningError
from reasoner import SolveOptions
from reasoner.plan import plan_recipe

FAST = SolveOptions(time_limit=5)


def test_serving_on_a_plate_is_placing_it_there() -> None:
    plan = plan_recipe("Cut the tomato into slices. Serve it on a plate.", "kitchen", options=FAST)
    serve = plan.main_units[-1]
    assert serve.motion.motion == "Place" and serve.source.text == "Serve it on a plate"
    moved = {n.name: n.place for n in serve.outputs if getattr(n, "name", None) == "tomato"}
    assert moved == {"tomato": "plate"}
    final = {n.name: n for n in plan.final}
    assert final["tomato"].place == "plate" and "sliced" in final["tomato"].state


def test_a_liquid_is_served_by_pouring_it() -> None:
    plan = plan_recipe("Pour the water into the pot. Serve the water in a bowl.", "kitchen", options=FAST)
    assert [u.motion.motion for u in plan.main_units] == ["Pour", "Pour"]
    assert {n.name: n.place for n in plan.final}["water"] == "bowl"


def test_serving_with_no_dish_named_is_nothing_a_unit_does() -> None:
    with pytest.raises(PlanningError, match=r"serve\(\?\) \(instruction 2\): no unit does it as the text says it "
                                            r"\(the unit of serve gives it no duration\)") as err:
        plan_recipe("Cut the tomato into slices. Serve immediately.", "kitchen", options=FAST)
    assert err.value.instructions == (1,)
