"""Units of the motions web recipes ask for most after the paper's (kb/units/main): cover, spread and
brush, coat and grease, roll, scoop, fill, drain, dry, divide, garnish and marinate -- each planned
in the shipped kitchen stocked with what the text names, and checked by where its objects end up,
their states and the tools the hands hold."""

from __future__ import annotations

from kb.model import HandNode, ObjectNode
from reasoner import SolveOptions
from reasoner.partial import plan_text

FAST = SolveOptions(time_limit=10)


def _plan(text: str):
    plan, _ = plan_text(text, "kitchen", options=FAST, stock=True)
    final = {n.name: n for n in plan.final}
    return plan, final


def _main(plan, motion: str):
    return next(u for u in plan.main_units if u.motion.motion == motion)


def _held(unit) -> set[str]:
    return {n.holding for n in unit.inputs if isinstance(n, HandNode) and n.holding}


def _objects(unit) -> set[str]:
    return {n.name for n in unit.inputs if isinstance(n, ObjectNode)}


def test_the_wrap_the_text_names_is_laid_over_the_bowl_and_stays_there() -> None:
    plan, final = _plan("Cover the bowl with plastic wrap.")
    cover = _main(plan, "Cover")
    assert {"bowl", "plastic_wrap"} <= _objects(cover)
    assert final["plastic_wrap"].place == "bowl" and "covered" in final["bowl"].state
    assert not final["bowl"].place.endswith("_storage")  # taken out of storage first
    assert not any(u.motion.motion == "Release" and "plastic_wrap" in _held(u) for u in plan.units)


def test_a_pot_covered_with_no_cover_named_and_no_lid_at_hand_moves_nothing_else() -> None:
    plan, final = _plan("Cover the pot.")
    assert _objects(_main(plan, "Cover")) == {"pot"} and "covered" in final["pot"].state
    assert len(plan.units) == 2  # the pot out of storage, then the cover


def test_butter_is_spread_on_the_bread_with_the_knife() -> None:
    plan, final = _plan("Spread the butter on the bread.")
    spread = _main(plan, "Spread")
    assert "knife" in _held(spread)
    assert final["butter"].place == "bread" and "spread" in final["butter"].state
    assert "coated" in final["bread"].state


def test_the_pork_is_brushed_with_oil_from_its_cup() -> None:
    """"brush X with Y": X is the surface, Y the stuff; with no pastry brush in the kitchen, a spoon."""
    plan, final = _plan("Brush the pork with oil.")
    assert _held(_main(_plan("Spread the butter on the pork.")[0], "Spread")) == {"knife"}
    brush = _main(plan, "Spread")
    assert "spoon" in _held(brush)
    assert final["oil"].place == "pork" and "coated" in final["pork"].state


def test_the_chicken_is_coated_in_flour_and_the_pan_greased_with_butter() -> None:
    plan, final = _plan("Coat the chicken in flour.")
    assert _objects(_main(plan, "Coat")) >= {"chicken", "flour"}
    assert "coated" in final["chicken"].state and "coated" not in final["flour"].state
    plan, final = _plan("Grease the baking pan with butter.")
    coat = _main(plan, "Coat")
    [pan] = [n for n in coat.inputs if isinstance(n, ObjectNode) and n.type == "CakePan"]
    assert "coated" in final[pan.name].state and "coated" not in final["butter"].state


def test_dough_is_rolled_out_with_the_pin_on_the_work_space_or_by_hand_into_balls() -> None:
    plan, final = _plan("Roll out the dough with a rolling pin.")
    roll = _main(plan, "Roll")
    assert "rolling_pin" in _held(roll)
    assert final["dough"].place == "work_space" and "rolled" in final["dough"].state
    plan, final = _plan("Roll the dough into 12 small balls.")
    roll = _main(plan, "Roll")
    assert ("manner", "12 small balls") in roll.motion.params and not _held(roll)
    assert "rolled" in final["dough"].state


def test_the_batter_is_scooped_into_the_muffin_pan_with_a_spoon() -> None:
    plan, final = _plan("Scoop the batter into the muffin pan.")
    assert "spoon" in _held(_main(plan, "Scoop"))
    assert final["batter"].place == "muffin_pan"


def test_the_pot_is_filled_with_water_poured_from_its_jug_and_a_tortilla_with_lettuce_by_hand() -> None:
    plan, final = _plan("Fill the pot with water.")
    fill = _main(plan, "Fill")
    assert _objects(fill) >= {"pot", "water", "water_jug"}
    assert final["water"].place == "pot"
    plan, final = _plan("Fill each tortilla with lettuce.")
    assert final["lettuce"].place == "tortilla"


def test_filling_a_pot_with_nothing_named_is_no_unit_the_robot_can_do() -> None:
    import pytest

    from kb.model import PlanningError

    with pytest.raises(PlanningError, match="fill.*no duration"):
        plan_text("Fill the pot.", "kitchen", options=FAST)


def test_drained_dried_and_divided_foods() -> None:
    _, final = _plan("Drain the potatoes.")
    assert "drained" in final["potato"].state
    plan, final = _plan("Pat the chicken dry with paper towels.")
    assert "paper_towel" in _held(_main(plan, "Dry")) and "dried" in final["chicken"].state
    plan, final = _plan("Divide the dough into 12 equal portions.")
    assert final["dough"].place == "work_space" and "divided" in final["dough"].state
    _, final = _plan("Divide the salad among 4 plates.")
    assert final["salad"].place == "plate" and "divided" in final["salad"].state


def test_a_garnish_goes_on_a_plate_unless_the_text_names_the_dish() -> None:
    _, final = _plan("Garnish with basil leaves.")
    assert final["basil"].place == "plate"
    _, final = _plan("Garnish the soup with basil.")
    assert final["basil"].place == "soup"


def test_marinating_takes_no_hand_and_the_text_s_time() -> None:
    plan, final = _plan("Marinate the chicken for 1 hour, then chop the onion.")
    marinate = _main(plan, "Marinate")
    chop = _main(plan, "Cut")
    assert marinate.hand is None and marinate.duration == 3600
    assert chop.start < marinate.end  # the hands chop while the chicken marinates
    assert "marinated" in final["chicken"].state and "chopped" in final["onion"].state


def test_the_parchment_is_laid_in_the_tray_not_the_tray_put_somewhere() -> None:
    """Line is a kind of Place in the ontology, but what "line the tray with parchment" puts is the liner."""
    plan, final = _plan("Line a baking tray with parchment paper.")
    line = _main(plan, "Line")
    assert final["parchment_paper"].place == "baking_sheet" and "lined" in final["baking_sheet"].state
    assert not final["baking_sheet"].place.endswith("_storage")
    assert _objects(line) >= {"baking_sheet", "parchment_paper"}


def test_storing_puts_the_food_in_the_container_the_text_names_and_nothing_else_is_a_store() -> None:
    import pytest

    from kb.model import PlanningError

    plan, final = _plan("Store the cookies in an airtight container.")
    assert final["cookie"].place == "storage_container"
    with pytest.raises(PlanningError, match="store.*no duration"):
        plan_text("Store the potato.", "kitchen", options=FAST)


def test_dough_is_kneaded_for_the_text_s_time_and_shaped_on_the_tray_it_names() -> None:
    plan, final = _plan("Knead the dough for 2 minutes.")
    knead = _main(plan, "Knead")
    assert knead.duration == 120 and knead.hand is not None and final["dough"].place == "work_space"
    assert "kneaded" in final["dough"].state
    plan, final = _plan("Shape the dough into a loaf on the baking sheet.")
    shape = _main(plan, "Shape")
    assert ("manner", "loaf") in shape.motion.params  # a shape, not a loaf of bread to fetch
    assert final["dough"].place == "baking_sheet" and "shaped" in final["dough"].state
    assert not any(n.type == "Bread" for n in plan.initial)


def test_a_crust_is_pressed_into_the_pie_plate_and_flour_sifted_into_the_bowl() -> None:
    _, final = _plan("Press the graham crackers into the pie plate.")
    [crackers] = [n for n in final.values() if n.type == "Cracker"]
    assert "pressed" in crackers.state and final[crackers.place].type == "CakePan"  # the pie plate
    plan, final = _plan("Sift the flour into the bowl.")
    assert [u.motion.motion for u in plan.main_units] == ["Place"] and final["flour"].place == "bowl"


def test_taking_the_pan_off_the_heat_turns_the_stove_off_under_it() -> None:
    plan, final = _plan("Heat oil in a frying pan. Take the pan off the heat.")
    off = plan.main_units[-1]
    assert off.motion.motion == "TurnOff" and off.source.text == "Take the pan off the heat"
    assert final["frying_pan"].place == "stove" and "off" in final["stove_burner"].state


def test_a_pot_is_covered_with_the_lid_the_text_leaves_unsaid_when_the_kitchen_has_one() -> None:
    from kb.scene import load_scene
    from kb.stocking import stock_scene
    from ontology.vocabulary import Vocabulary
    from reasoner.plan import plan_recipe

    kitchen, added = stock_scene(load_scene("kitchen"), ["Lid"], Vocabulary.default())
    assert [o.type for o in added] == ["Lid"]
    plan = plan_recipe("Cover the pot.", kitchen, options=FAST)
    final = {n.name: n for n in plan.final}
    assert final["lid"].place == "pot" and "covered" in final["pot"].state


def test_potatoes_are_mashed_with_the_fork_named_a_lemon_squeezed_over_the_fish_and_rice_rinsed() -> None:
    plan, final = _plan("Mash the potatoes with a fork.")
    assert "fork" in _held(_main(plan, "Mash")) and "mashed" in final["potato"].state
    _, final = _plan("Squeeze the lemon over the fish.")
    assert "squeezed" in final["lemon"].state and "seasoned" in final["fish"].state
    _, final = _plan("Rinse the rice.")
    assert "clean" in final["rice"].state and not final["rice"].place.endswith("_storage")
