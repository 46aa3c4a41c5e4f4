"""Main motion AdjustHeat (kb/units/main/adjust_heat.lp): a hand turns the switch of a stove that is on
to the level the text names ("reduce the heat to low"); the text's "heat" is the scene's stove."""

from __future__ import annotations

from reasoner import SolveOptions
from reasoner.plan import plan_recipe

FAST = SolveOptions(time_limit=10)


def _adjust(plan):
    return next(u for u in plan.main_units if u.motion.motion == "AdjustHeat")


def test_lowering_the_heat_turns_the_stove_that_is_on_to_the_level() -> None:
    plan = plan_recipe("Heat oil in a frying pan over high heat. Lower the heat to medium. Fry the pork.",
                       "paper-fry", options=FAST)
    heat = next(u for u in plan.main_units if u.motion.motion == "Heat")
    adjust = _adjust(plan)
    assert adjust.source.text == "Lower the heat to medium"
    assert adjust.motion.params == (("heat", "medium"),) and adjust.motion.label == "AdjustHeat(medium)"
    assert adjust.objects == ("stove_burner",)  # "the heat" is the stove: a stove is a HeatSource
    assert adjust.hand in ("left", "right") and adjust.end - adjust.start == 2
    stove = next(n for n in adjust.inputs if getattr(n, "name", None) == "stove_burner")
    assert "on" in stove.state
    turn_on = next(u for u in plan.units if u.motion.motion == "TurnOn")
    assert turn_on.end <= heat.start and adjust.start >= turn_on.end
    assert {n.name: n for n in plan.final}["stove_burner"].state == ("on",)


def test_reducing_the_heat_after_frying_keeps_the_pork_cooking() -> None:
    # "reduce the heat" is the verb: the object is what the step before made (the pork), not the stove
    plan = plan_recipe("Heat oil in a frying pan over high heat, and fry pork. Reduce the heat to low.",
                       "paper-fry", options=FAST)
    adjust = _adjust(plan)
    fry = next(u for u in plan.main_units if u.source is not None and u.source.text == "fry pork")
    assert set(adjust.objects) == {"pork", "stove_burner"}
    assert adjust.motion.params == (("heat", "low"),)
    assert adjust.start >= fry.end  # the pork is busy until it has fried
    final = {n.name: n for n in plan.final}
    assert final["pork"].place == "frying_pan" and "fried" in final["pork"].state


def test_a_stove_that_is_off_is_turned_on_before_its_heat_is_lowered() -> None:
    plan = plan_recipe("Lower the heat to low.", "paper-fry", options=FAST)
    adjust = _adjust(plan)
    turn_on = next(u for u in plan.units if u.motion.motion == "TurnOn")
    assert turn_on.inserted_for is not None and turn_on.end <= adjust.start
