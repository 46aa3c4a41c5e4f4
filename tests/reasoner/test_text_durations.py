"""Times in the text for the units that heat (heat.lp, boil.lp): "boil for 10 minutes" takes ten
minutes, and the stove does it by itself -- no hand takes part, and the hands work on meanwhile.
Without a time, a hand sets the heat as in seed 000 (4.2)."""

from __future__ import annotations

from kb.model import ObjectNode
from reasoner import SolveOptions
from reasoner.plan import plan_recipe

FAST = SolveOptions(time_limit=10)


def _unit(plan, motion):
    return next(u for u in plan.main_units if u.motion.motion == motion)


def _puts(u, name: str, place: str) -> bool:
    """Whether unit u leaves object ``name`` at ``place``."""
    return any(isinstance(n, ObjectNode) and n.name == name and n.place == place for n in u.outputs)


def test_boiling_for_ten_minutes_takes_no_hand_and_the_cucumber_is_cut_meanwhile() -> None:
    plan = plan_recipe("Boil the potato for 10 minutes. Cut the cucumber.", "kitchen", options=FAST)
    boil, cut = _unit(plan, "Boil"), _unit(plan, "Cut")
    assert boil.hand is None and boil.occupied == ()
    assert boil.duration == 600 and boil.motion.label == "Boil(10 min)"
    assert cut.start < boil.end and boil.start < cut.end  # the cut runs while the potato boils
    assert plan.makespan == boil.end and plan.optimal
    assert "boiled" in {n.name: n for n in plan.final}["potato"].state


def test_heating_the_oil_for_two_minutes_comes_before_frying_in_it() -> None:
    plan = plan_recipe("Heat oil in a frying pan over high heat for 2 minutes, and fry pork.", "paper-fry",
                       options=FAST)
    heat, fry = _unit(plan, "Heat"), _unit(plan, "StirFry")
    assert heat.hand is None and heat.duration == 120
    assert dict(heat.motion.params) == {"duration": "2 min", "heat": "high"}
    assert fry.start >= heat.end  # the fry uses the pan the oil heats in
    assert plan.makespan >= 120


def test_without_a_time_a_hand_sets_the_heat_as_in_the_paper() -> None:
    plan = plan_recipe("Heat oil in a frying pan over high heat, and fry pork.", "paper-fry", options=FAST)
    heat = _unit(plan, "Heat")
    assert heat.hand in ("left", "right") and heat.duration == 5
    boil = _unit(plan_recipe("Boil the potato.", "kitchen", options=FAST), "Boil")
    assert boil.hand in ("left", "right") and boil.duration == 10


def test_the_pork_goes_into_the_pan_after_the_oil_has_heated_for_its_two_minutes() -> None:
    """The stove heats the oil for the text's two minutes by itself; the pork the next instruction
    fries goes into the pan after that, not with the oil (planning.lp: brought_after/2).  The right
    hand, which takes the spatula meanwhile, brings the plate with the pork within the left hand's
    reach, and the left hand puts the pork in once the heat is done."""
    plan = plan_recipe("Heat oil in a frying pan over high heat for 2 minutes, and fry pork.", "paper-fry",
                       options=FAST)
    heat, fry = _unit(plan, "Heat"), _unit(plan, "StirFry")
    into_pan = [u for u in plan.units if _puts(u, "pork", "frying_pan") and u.motion.motion == "PickAndPlace"]
    assert len(into_pan) == 1 and into_pan[0].hand == "left"
    assert heat.end <= into_pan[0].start < fry.start
    plate = next(u for u in plan.units if _puts(u, "plate", "work_space"))
    assert plate.hand == "right" and plate.end <= heat.end
    assert plan.makespan == 145 and plan.optimal


def test_a_heat_with_a_hand_still_has_the_pork_in_the_pan_first_as_in_the_paper() -> None:
    """Seed 000, Fig. 19: with no time in the text a hand sets the heat for 5 s, and the pork is put
    into the pan before it (brought_after/2 holds only for handless instructions)."""
    plan = plan_recipe("Heat oil in a frying pan over high heat, and fry pork.", "paper-fry", options=FAST)
    heat = _unit(plan, "Heat")
    into_pan = next(u for u in plan.units if _puts(u, "pork", "frying_pan"))
    assert into_pan.end <= heat.start
    assert (len(plan.units), plan.makespan) == (8, 30)
