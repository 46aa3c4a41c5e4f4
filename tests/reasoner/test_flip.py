"""The Flip unit (kb/units/main/flip.lp): "flip it", "turn the pork over" -- a hand with a spatula
turns the food over in its pan; the food is then flipped."""

from __future__ import annotations

from kb.model import HandNode, ObjectNode
from reasoner import SolveOptions
from reasoner.plan import plan_recipe

FAST = SolveOptions(time_limit=10)


def test_the_pork_is_flipped_in_the_pan_after_it_is_fried_with_the_spatula_still_in_hand() -> None:
    plan = plan_recipe("Fry the pork, then flip it.", "paper-fry", options=FAST)
    fry = next(u for u in plan.main_units if u.motion.motion == "StirFry")
    flip = next(u for u in plan.main_units if u.motion.motion == "Flip")
    assert flip.start >= fry.end and flip.duration == 4
    assert any(isinstance(n, HandNode) and n.hand == flip.hand and n.holding == "spatula" for n in flip.inputs)
    pork = next(n for n in flip.outputs if isinstance(n, ObjectNode) and n.name == "pork")
    assert pork.place == "frying_pan" and {"fried", "flipped"} <= set(pork.state)
    # the spatula stays in the hand from the fry to the flip: no release and grasp between them
    between = [u for u in plan.units if fry.end <= u.start < flip.start]
    assert between == []
    assert plan.optimal and len(plan.units) == 8


def test_turning_the_pork_over_puts_it_in_a_frying_pan_first() -> None:
    """With no pan named, the food is flipped in a frying pan: the pork is taken there from its plate."""
    plan = plan_recipe("Turn the pork over.", "paper-fry", options=FAST)
    flip = next(u for u in plan.main_units if u.motion.motion == "Flip")
    assert {n.name for n in flip.inputs if isinstance(n, ObjectNode)} >= {"pork", "frying_pan", "spatula"}
    final = {n.name: n for n in plan.final}
    assert final["pork"].place == "frying_pan" and "flipped" in final["pork"].state
    assert "fried" not in final["pork"].state  # flipping cooks nothing by itself
