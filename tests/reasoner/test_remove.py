"""Main motion Remove (kb/units/main/remove.lp): off the heat the stove is turned off; to a dish, a Place."""

from __future__ import annotations

import pytest

from kb.model import PlanningError
from reasoner import SolveOptions
from reasoner.plan import plan_recipe

FAST = SolveOptions(time_limit=10)


def test_removing_from_the_heat_turns_the_stove_off_under_the_food() -> None:
    plan = plan_recipe("Heat the oil in a frying pan. Remove from the heat. Cut the tomato.", "kitchen",
                       options=FAST)
    heat = next(u for u in plan.main_units if u.motion.motion == "Heat")
    off = next(u for u in plan.main_units if u.source is not None and u.source.text == "Remove from the heat")
    assert off.motion.motion == "TurnOff" and off.hand is not None
    assert set(off.objects) == {"oil", "stove_burner"}  # "it": what was heated, and the stove under it
    assert off.start >= heat.end
    final = {n.name: n for n in plan.final}
    assert final["stove_burner"].state == ("off",)
    assert final["oil"].place == "frying_pan" and "hot" in final["oil"].state  # it stays, still hot


def test_removing_to_a_dish_places_it_there() -> None:
    plan = plan_recipe("Cut the tomato into slices. Remove the tomato to a plate.", "kitchen", options=FAST)
    remove = plan.main_units[-1]
    assert remove.motion.motion == "Place" and remove.source.text == "Remove the tomato to a plate"
    assert {n.name: n.place for n in plan.final}["tomato"] == "plate"


def test_removing_from_anything_else_is_nothing_a_unit_does() -> None:
    with pytest.raises(PlanningError, match=r"no unit does it as the text says it \(the unit of remove gives it "
                                            r"no duration\)"):
        plan_recipe("Cut the tomato into slices. Remove the knife from the board.", "kitchen", options=FAST)
