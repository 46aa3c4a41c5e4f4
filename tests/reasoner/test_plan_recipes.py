"""Seed 000's two recipes (section 4.2, Figs. 17 and 19) planned end to end: text -> reader ->
unit library -> clingo -> optimal two-hand plan."""

from __future__ import annotations

from collections import Counter

import pytest

from kb.model import HandNode, Plan
from reasoner import SolveOptions, plan_recipe

POTATO = "Cut a potato into half, and pour it into a bowl."
FRY = "Heat oil in a frying pan over high heat, and fry pork."


@pytest.fixture(scope="module")
def potato() -> Plan:
    return plan_recipe(POTATO, "paper-potato")


@pytest.fixture(scope="module")
def fry() -> Plan:
    return plan_recipe(FRY, "paper-fry")


def _motions(units) -> Counter:
    return Counter(u.motion.label for u in units)


def _overlap(a, b) -> bool:
    return a.start < b.end and b.start < a.end


def test_fig17_potato_main_and_sub_units(potato: Plan) -> None:
    assert _motions(potato.main_units) == Counter({"Cut(half)": 1, "Pour": 1})
    assert _motions(potato.sub_units) == Counter({"PickAndPlace": 3, "Grasp": 1, "Release": 1})
    moved = sorted(u.objects[0] for u in potato.sub_units if u.motion.motion == "PickAndPlace")
    assert moved == ["bowl", "cutting_board", "potato"]


def test_fig17_potato_pick_and_place_parallel_to_knife_grasp(potato: Plan) -> None:
    (pp_potato,) = [u for u in potato.units if u.motion.motion == "PickAndPlace" and u.objects[0] == "potato"]
    (grasp,) = [u for u in potato.units if u.motion.motion == "Grasp"]
    assert grasp.objects == ("knife",)
    assert pp_potato.hand != grasp.hand
    assert _overlap(pp_potato, grasp)


def test_potato_plan_is_proven_optimal(potato: Plan) -> None:
    assert potato.optimal
    assert potato.makespan == potato.lower_bound == 19
    cut = next(u for u in potato.units if u.motion.motion == "Cut")
    pour = next(u for u in potato.units if u.motion.motion == "Pour")
    assert cut.end <= pour.start  # the potato is poured after it is cut
    assert cut.source is not None and POTATO[cut.source.start:cut.source.end].startswith("Cut a potato")


def test_every_inserted_unit_says_which_input_it_satisfies(potato: Plan, fry: Plan) -> None:
    for plan in (potato, fry):
        ids = {u.id for u in plan.units}
        for u in plan.sub_units:
            assert u.inserted_for is not None
            assert u.inserted_for.unit in ids | {"end"}
            if u.inserted_for.unit != "end":
                later = plan.unit(u.inserted_for.unit)
                assert later.start >= u.end
                assert u.inserted_for.input in later.inputs
    grasp = next(u for u in potato.units if u.motion.motion == "Grasp")
    cut = next(u for u in potato.units if u.motion.motion == "Cut")
    assert grasp.inserted_for.unit == cut.id
    assert grasp.inserted_for.input == HandNode(cut.hand, "knife")


def test_a_unit_that_brings_an_object_within_the_other_arms_reach_says_so() -> None:
    """A sub-unit that establishes no input node may move an object where the other arm reaches it:
    in paper-fry the left hand cannot reach the pork on its plate in the right storage, so the right
    hand brings the plate to the work space first.  It is recorded for the unit that then reaches it,
    not for the robot's end (reasoner/extract.py)."""
    plan = plan_recipe("Fry the pork.", "paper-fry")
    move = next(u for u in plan.sub_units if u.motion.motion == "PickAndPlace" and u.objects[0] == "plate")
    later = plan.unit(move.inserted_for.unit)
    assert later.hand != move.hand and "pork" in later.objects and later.start >= move.end
    assert move.inserted_for.input in later.inputs
    assert move.inserted_for.reason == f"PickAndPlace by the {later.hand} hand reaches pork on/in plate there"
    assert all(u.motion.motion == "Release" for u in plan.sub_units if u.inserted_for.unit == "end")


def test_fig19_fry_main_units(fry: Plan) -> None:
    assert _motions(fry.main_units) == Counter({"Pour": 1, "TurnOn": 1, "Heat(high)": 1, "StirFry": 1})
    pour = next(u for u in fry.main_units if u.motion.motion == "Pour")
    assert pour.objects[0] == "oil" and "frying_pan" in pour.objects
    assert pour.inserted_for is not None and fry.unit(pour.inserted_for.unit).motion.motion == "Heat"


def test_fig19_fry_inserts_pan_pick_and_place_and_spatula_grasp(fry: Plan) -> None:
    subs = [(u.motion.motion, u.objects[0]) for u in fry.sub_units]
    assert ("PickAndPlace", "frying_pan") in subs
    assert ("Grasp", "spatula") in subs
    pan = next(u for u in fry.sub_units if u.objects[0] == "frying_pan")
    assert [n.place for n in pan.outputs if getattr(n, "name", None) == "frying_pan"] == ["stove"]


def test_fry_one_hand_holds_the_pan_while_the_other_stirs(fry: Plan) -> None:
    stir = next(u for u in fry.units if u.motion.motion == "StirFry")
    assert sorted(stir.hands) == ["left", "right"]
    before = {n.hand: n.holding for n in stir.inputs if isinstance(n, HandNode)}
    assert before[stir.hand] == "spatula"
    (support,) = [h for h in stir.hands if h != stir.hand]
    assert before[support] is None  # free, so it can hold the pan's handle
    heat = next(u for u in fry.units if u.motion.motion == "Heat")
    assert heat.end <= stir.start  # text order binds: they share the pan
    assert fry.optimal


@pytest.mark.parametrize("text,scene", [(POTATO, "paper-potato"), (FRY, "paper-fry")])
def test_one_hand_gives_a_valid_serial_plan_and_two_hands_are_faster(text: str, scene: str) -> None:
    two = plan_recipe(text, scene)
    one = plan_recipe(text, scene, hands=1)
    assert one.hands == ("right",)
    assert {h for u in one.units for h in u.hands} == {"right"}
    ordered = sorted(one.units, key=lambda u: u.start)
    assert all(a.end <= b.start for a, b in zip(ordered, ordered[1:], strict=False))
    assert one.makespan == sum(u.duration for u in one.units)
    assert _motions(one.main_units) == _motions(two.main_units)
    assert two.makespan < one.makespan
    assert one.optimal


def test_final_nodes_match_the_recipe(potato: Plan, fry: Plan) -> None:
    final = {n.name: n for n in potato.final}
    assert final["potato"].place == "bowl" and "cut_half" in final["potato"].state
    assert final["knife"].place == "right_storage"  # released
    final = {n.name: n for n in fry.final}
    assert final["oil"].place == "frying_pan" and final["pork"].place == "frying_pan"
    assert "fried" in final["pork"].state and "on" in final["stove_burner"].state
    assert final["frying_pan"].place == "stove"


def test_plan_json_round_trip(potato: Plan) -> None:
    data = potato.to_json()
    assert data["schema"] == "sous.plan/1"
    assert set(data) >= {"units", "makespan", "optimal", "hands"}
    assert set(data["units"][0]) >= {"id", "motion", "kind", "hand", "start", "end", "inputs", "outputs"}
    assert Plan.from_json(data) == potato


def test_steps_that_share_no_object_may_be_reordered() -> None:
    plan = plan_recipe("Peel the potato. Turn on the stove.", "kitchen")
    peel = next(u for u in plan.units if u.motion.motion == "Peel")
    turn_on = next(u for u in plan.units if u.motion.motion == "TurnOn")
    assert turn_on.start < peel.end  # the second step does not wait for the first
    assert plan.optimal


def test_the_costs_are_grounded_for_every_step_just_before_an_optimising_solve(monkeypatch) -> None:
    """The weak constraints (fewest units, the nearer hand) are planning.lp's cost(t) part: no
    solve that ignores them grounds them, every optimising solve has them for all its steps, and
    the plan is the optimum with them (the hand nearer to each object, Fig. 13)."""
    from reasoner.search import Search

    seen: list[tuple[bool, int, int]] = []
    solve = Search.solve

    def recording(self, assumptions=(), optimise=False, **kwargs):
        result = solve(self, assumptions, optimise, **kwargs)
        seen.append((optimise, self.costed, self.horizon))
        return result

    monkeypatch.setattr(Search, "solve", recording)
    plan = plan_recipe(POTATO, "paper-potato")
    assert plan.optimal and plan.makespan == 19
    assert any(optimise for optimise, _, _ in seen)
    assert all(costed == horizon for optimise, costed, horizon in seen if optimise)
    assert any(costed < horizon for optimise, costed, horizon in seen if not optimise)
    by_object = {u.objects[0]: u.hand for u in plan.sub_units if u.motion.motion == "PickAndPlace"}
    assert by_object == {"potato": "left", "cutting_board": "left", "bowl": "right"}


@pytest.mark.parametrize(("text", "seasoning"), [
    ("Put the tomato in the bowl. Season the tomato with salt.", "salt"),      # the food first
    ("Put the tomato in the bowl. Sprinkle pepper over the tomato.", "pepper"),  # the seasoning first
    ("Put the tomato in the bowl. Season the tomato.", None),                  # a seasoning of the planner's
    ("Put the tomato in the bowl. Season it with pepper.", "pepper"),           # the food referred to
    ("Put the tomato in the bowl. Season it.", None),
])
def test_the_food_named_is_what_gets_seasoned(text: str, seasoning: str | None) -> None:
    """"Season the tomato with salt" seasons the tomato with the salt from its shaker.  The food
    named first once filled the seasoning's role, and the planner seasoned whatever object cost
    least (the stove, a potato)."""
    plan = plan_recipe(text, "kitchen")
    [season] = [u for u in plan.main_units if u.motion.motion == "Season"]
    before = {n.name: n for n in season.inputs if not isinstance(n, HandNode)}
    after = {n.name: n for n in season.outputs if not isinstance(n, HandNode)}
    gained = {name for name, node in after.items() if "seasoned" in node.state and "seasoned" not in before[name].state}
    assert gained == {"tomato"}
    # the seasoning is shaken out of its shaker: it and everything else stays where and as it was
    assert all(after[name] == before[name] for name in after if name != "tomato")
    assert seasoning is None or seasoning in after
    assert any(name in ("salt", "pepper", "oil") for name in after)
    assert plan.optimal


def test_what_is_sprinkled_over_a_dish_need_not_be_a_seasoning() -> None:
    """FOON-111 0050 sprinkles cheese into the pan: the cheese is what is sprinkled, and the pan's
    contents are seasoned with it (no seasoning of the scene's is asked for)."""
    from pathlib import Path

    from kb.foon import read_foon
    from reasoner.foon_plan import plan_foon

    foon_111 = Path(__file__).resolve().parents[2] / "../shared/data/foon/FOON-111"
    recipe = foon_111 / "0050-scrambled_eggs_with_bacon-cheese.txt"
    if not recipe.exists():
        pytest.skip("FOON-111 data not present")
    plan = plan_foon(read_foon(recipe, strict=False), hands=2, options=SolveOptions(time_limit=2.0))
    [season] = [u for u in plan.main_units if u.motion.motion == "Season"]
    before = {n.name: n for n in season.inputs if not isinstance(n, HandNode)}
    after = {n.name: n for n in season.outputs if not isinstance(n, HandNode)}
    cheese = [name for name in after if "cheese" in name]
    assert cheese, season.objects
    assert [name for name in after if "seasoned" in after[name].state and "seasoned" not in before[name].state]


def test_heating_the_pan_with_oil_heats_the_oil_in_the_pan() -> None:
    """"Heat the frying pan with oil" names the vessel first: the oil is poured into the pan and
    heated there (it was heated in its cup, which the planner put on the stove)."""
    plan = plan_recipe("Heat the frying pan with oil.", "kitchen")
    motions = [u.motion.motion for u in sorted(plan.main_units, key=lambda u: u.start)]
    assert motions.index("Pour") < motions.index("Heat")
    [heat] = [u for u in plan.main_units if u.motion.motion == "Heat"]
    after = {n.name: n for n in heat.outputs if not isinstance(n, HandNode)}
    assert after["oil"].place == "frying_pan" and "hot" in after["oil"].state
    assert after["frying_pan"].place == "stove"


def _outputs(unit) -> dict:
    return {n.name: n for n in unit.outputs if not isinstance(n, HandNode)}


def _inputs(unit) -> dict:
    return {n.name: n for n in unit.inputs if not isinstance(n, HandNode)}


@pytest.mark.parametrize(("text", "bowl"), [
    ("Put the egg into the mixing bowl.", "mixing_bowl"),  # the kitchen has a bowl and a mixing bowl
    ("Put the egg into the bowl.", "bowl"),
])
def test_an_object_the_text_names_by_its_name_is_that_object(text: str, bowl: str) -> None:
    """"The mixing bowl" is the scene's mixing bowl: the egg went into the other bowl, since both
    are bowls and that one cost less."""
    plan = plan_recipe(text, "kitchen", options=SolveOptions(time_limit=5))
    [place] = plan.main_units
    assert _outputs(place)["egg"].place == bowl


def test_an_indefinite_object_is_any_object_of_its_class() -> None:
    from kb.recipe import Mention
    from reasoner.plan import _object_name

    assert _object_name(Mention("the mixing bowl", (0, 15), "Bowl", "bowl")) == "mixing_bowl"
    assert _object_name(Mention("cutting board", (0, 13), "CuttingBoard", "board")) == "cutting_board"
    assert _object_name(Mention("2 cups flour", (0, 12), "Flour", "flour", quantity="2 cups")) == "flour"
    assert _object_name(Mention("a bowl", (0, 6), "Bowl", "bowl", quantity="a")) is None


@pytest.mark.parametrize("text", ["Whisk the egg.", "Mix the tomato with the cucumber."])
def test_what_is_mixed_goes_into_an_empty_bowl_when_the_text_names_no_vessel(text: str) -> None:
    """The egg was whisked in the cup of oil, and the tomato mixed in the jug of water: the vessel
    was any container, and those cost least."""
    plan = plan_recipe(text, "kitchen", options=SolveOptions(time_limit=5))
    [mix] = [u for u in plan.main_units if u.motion.motion == "Mix"]
    vessel = mix.objects[-1]
    assert vessel in ("bowl", "mixing_bowl")
    after = _outputs(mix)
    assert {name for name, node in after.items() if node.place == vessel} <= {"egg", "tomato", "cucumber"}


def test_a_mix_of_what_a_container_holds_may_stay_in_it() -> None:
    plan = plan_recipe("Mix the oil.", "kitchen", options=SolveOptions(time_limit=5))
    assert [u.objects[-1] for u in plan.main_units] == ["oil_cup"]


def test_frying_in_oil_fries_in_the_pan_with_the_oil() -> None:
    """"Fry the pork in oil": the oil is what the pork fries in, in the frying pan; the pork was put
    into the oil as its vessel."""
    plan = plan_recipe("Fry the pork in oil.", "kitchen", options=SolveOptions(time_limit=5))
    motions = [u.motion.motion for u in sorted(plan.main_units, key=lambda u: u.start)]
    assert motions.index("Pour") < motions.index("StirFry")
    [fried] = [u for u in plan.main_units if u.motion.motion == "StirFry"]
    after = _outputs(fried)
    assert after["pork"].place == "frying_pan" and "fried" in after["pork"].state
    assert after["oil"].place == "frying_pan" and "fried" not in after["oil"].state


def test_mixing_with_a_seasoning_takes_it_out_of_its_shaker_into_a_bowl() -> None:
    """"Mix the egg with salt": the salt shaker holds one ingredient, not the egg; it is no bowl."""
    plan = plan_recipe("Mix the egg with salt.", "kitchen", options=SolveOptions(time_limit=5))
    [mix] = [u for u in plan.main_units if u.motion.motion == "Mix"]
    assert mix.objects[-1] in ("bowl", "mixing_bowl")
    assert {"egg", "salt"} <= {name for name, node in _outputs(mix).items() if node.place == mix.objects[-1]}


def test_what_is_stirred_is_not_stirred_in_the_jug_of_water() -> None:
    plan = plan_recipe("Stir the tomato with the ladle.", "kitchen", options=SolveOptions(time_limit=5))
    [stir] = plan.main_units
    vessel = stir.objects[-1]
    assert vessel not in ("water_jug", "oil_cup", "salt_shaker", "pepper_shaker")
    assert {name for name, node in _outputs(stir).items() if node.place == vessel} == {"tomato"}


@pytest.mark.parametrize(("text", "motion", "state", "foods"), [
    ("Dice the onion and the garlic.", "Cut", "diced", {"onion", "garlic"}),
    ("Peel the carrot and the cucumber.", "Peel", "peeled", {"carrot", "cucumber"}),
])
def test_every_food_a_motion_names_is_worked_on(text: str, motion: str, state: str, foods: set[str]) -> None:
    """"Dice the onion and the garlic" diced the onion only; both lie on the board and take their
    own time now."""
    plan = plan_recipe(text, "kitchen", options=SolveOptions(time_limit=5))
    [unit] = plan.main_units
    assert unit.motion.motion == motion
    after = _outputs(unit)
    assert {name for name, node in after.items() if state in node.state} == foods
    assert all(after[name].place == "cutting_board" for name in foods)
    assert unit.end - unit.start == 20


def test_putting_two_things_in_a_bowl_puts_both_in() -> None:
    plan = plan_recipe("Put the tomato and the cucumber in the bowl.", "kitchen", options=SolveOptions(time_limit=5))
    [place] = plan.main_units
    assert {name for name, node in _outputs(place).items() if node.place == "bowl"} == {"tomato", "cucumber"}
    assert place.end - place.start == 8


def test_boiling_in_water_boils_in_the_pot_with_the_water() -> None:
    """"Boil the egg in the water": the water is what the egg boils in, in the pot (no plan was
    found: the egg would have had to lie in the water as its vessel)."""
    plan = plan_recipe("Boil the egg in the water.", "kitchen", options=SolveOptions(time_limit=5))
    [boil] = [u for u in plan.main_units if u.motion.motion == "Boil"]
    after = _outputs(boil)
    assert after["egg"].place == after["water"].place == "pot" and "boiled" in after["egg"].state
    assert after["pot"].place == "stove"


@pytest.mark.parametrize(("text", "boiled"), [
    ("Boil the egg.", "egg"),  # the water it boils in is poured into the pot first
    ("Boil the potato in the pot.", "potato"),
    ("Boil the water.", "water"),  # a liquid boils by itself
])
def test_what_boils_boils_in_water(text: str, boiled: str) -> None:
    plan = plan_recipe(text, "kitchen", options=SolveOptions(time_limit=5))
    [boil] = [u for u in plan.main_units if u.motion.motion == "Boil"]
    after = _outputs(boil)
    assert after["water"].place == after[boiled].place == "pot" and "boiled" in after[boiled].state
    [pour] = [u for u in plan.units if u.motion.motion == "Pour"]
    assert pour.objects[:2] == ("water", "water_jug") and pour.end <= boil.start


def test_frying_in_the_oil_heated_before_fries_in_the_pan_it_was_poured_into() -> None:
    """"Heat the oil, then fry the onion in it": "it" is the oil, so the onion fries in the pan with
    the oil (the onion was put into the oil's cup on the stove)."""
    plan = plan_recipe("Heat the oil, then fry the onion in it.", "kitchen", options=SolveOptions(time_limit=5))
    [fried] = [u for u in plan.main_units if u.motion.motion == "StirFry"]
    after = _outputs(fried)
    assert after["onion"].place == after["oil"].place == "frying_pan" and "fried" in after["onion"].state
    assert "hot" in after["oil"].state


def test_frying_what_was_seasoned_leaves_the_seasoning_in_its_shaker() -> None:
    plan = plan_recipe("Season the pork with pepper, then fry it.", "kitchen", options=SolveOptions(time_limit=5))
    assert [u.motion.motion for u in plan.main_units if u.motion.motion == "Pour"] == []
    [fried] = [u for u in plan.main_units if u.motion.motion == "StirFry"]
    after = _outputs(fried)
    assert "fried" in after["pork"].state and "pepper" not in fried.objects


def test_pouring_the_mixture_pours_all_that_was_mixed() -> None:
    plan = plan_recipe("Mix the egg with salt. Pour the mixture into the frying pan.", "kitchen",
                       options=SolveOptions(time_limit=5))
    [pour] = [u for u in plan.main_units if u.motion.motion == "Pour" and "frying_pan" in u.objects]
    assert {name for name, node in _outputs(pour).items() if node.place == "frying_pan"} == {"egg", "salt"}


@pytest.mark.parametrize(("text", "state"), [
    ("Cut the potato into pieces.", "chopped"),  # no cut state of its own: it was cut into nothing
    ("Cut the potato into half.", "cut_half"),
    ("Cut the potato.", "chopped"),
])
def test_a_cut_always_changes_the_food(text: str, state: str) -> None:
    plan = plan_recipe(text, "kitchen", options=SolveOptions(time_limit=5))
    [cut] = plan.main_units
    assert state in _outputs(cut)["potato"].state


def test_what_is_added_goes_into_the_pan_heated_before() -> None:
    plan = plan_recipe("Heat the frying pan over medium heat. Add the onion.", "kitchen",
                       options=SolveOptions(time_limit=5))
    [place] = [u for u in plan.main_units if u.motion.motion == "Place"]
    assert _outputs(place)["onion"].place == "frying_pan"


def test_turning_off_a_stove_that_is_off_does_not_turn_it_on_first() -> None:
    plan = plan_recipe("Turn off the stove.", "kitchen", options=SolveOptions(time_limit=5))
    assert [u.motion.motion for u in plan.units] == ["TurnOff"]
    plan = plan_recipe("Heat the pot, then turn off the stove.", "kitchen", options=SolveOptions(time_limit=5))
    order = [u.motion.motion for u in sorted(plan.main_units, key=lambda u: u.start)]
    assert order.index("TurnOn") < order.index("Heat") < order.index("TurnOff")
    [off] = [u for u in plan.main_units if u.motion.motion == "TurnOff"]
    assert "off" in _outputs(off)["stove_burner"].state


@pytest.mark.parametrize(("text", "motion", "vessel"), [
    ("Add the oil to the frying pan.", "Pour", "oil_cup"),  # a liquid is poured from its cup
    ("Put the water in the pot.", "Pour", "water_jug"),
    ("Add salt to the tomato.", "Season", "salt_shaker"),  # a seasoning is shaken from its shaker
    ("Put the onion in the pot.", "Place", None),  # a solid food is picked up
    ("Put the salt shaker in the bowl.", "Place", None),  # the shaker itself is no seasoning
])
def test_what_is_put_in_is_poured_sprinkled_or_placed_by_what_it_is(text: str, motion: str, vessel) -> None:
    """"Add the oil to the pan" does not take the oil out of its cup by hand (place.lp: a liquid is
    poured, a seasoning sprinkled)."""
    plan = plan_recipe(text, "kitchen", options=SolveOptions(time_limit=5))
    [main] = plan.main_units
    assert main.motion.motion == motion
    if vessel is not None:
        assert vessel in main.objects
    outputs = _outputs(main)
    if motion == "Pour":
        liquid = "oil" if "oil" in text else "water"
        assert outputs[liquid].place == ("frying_pan" if liquid == "oil" else "pot")
    elif motion == "Season":
        assert "seasoned" in outputs["tomato"].state
        assert all(node.place == "salt_shaker" for name, node in outputs.items() if name == "salt")


def test_instructions_that_share_only_instruments_are_not_kept_in_the_text_order() -> None:
    """"Chop the tomato. Peel the carrot. Dice the carrot.": the chop and the peel share only the board
    (and no tool), so the one hand may peel first and then chop and dice with one grasp of the knife
    (planning.lp: instrument/2 of cut.lp and peel.lp); the dice still follows the peel (the carrot)."""
    plan = plan_recipe("Chop the tomato. Peel the carrot. Dice the carrot.", "kitchen", hands=1,
                       options=SolveOptions(time_limit=20))
    assert plan.optimal
    grasped = Counter(u.objects[0] for u in plan.sub_units if u.motion.motion == "Grasp")
    assert grasped == Counter({"peeler": 1, "knife": 1})
    start = {(u.motion.motion, u.objects[0]): u.start for u in plan.main_units}
    assert start[("Peel", "carrot")] < start[("Cut", "tomato")] and start[("Peel", "carrot")] < start[("Cut", "carrot")]


def test_a_food_in_storage_is_never_poured_by_a_unit_the_text_does_not_ask_for() -> None:
    """The tomato the left hand cannot reach is not put on a plate by the right hand to be poured
    onto the board by the left (pour.lp: an implied pour pours only what the scene keeps in a
    container); a hand puts it there."""
    plan = plan_recipe("Chop the tomato. Peel the carrot. Dice the carrot.", "kitchen",
                       options=SolveOptions(time_limit=10))
    assert "Pour" not in {u.motion.motion for u in plan.units}
    [on_board] = [u for u in plan.sub_units if u.motion.motion == "PickAndPlace" and u.objects[0] == "tomato"]
    assert _outputs(on_board)["tomato"].place == "cutting_board"


def test_stages_take_the_instructions_of_one_tool_together() -> None:
    """Nine instructions that alternate between the peeler and the knife are planned stage by stage;
    the stages take the peels together (solve.stages_of), so the tools change hands or are fetched
    at most four times, not at every instruction."""
    text = ("Peel the garlic. Chop the tomato. Peel the carrot. Chop the onion. Peel the potato. "
            "Slice the cucumber. Peel the zucchini. Chop the pork. Peel the egg.")
    plan = plan_recipe(text, "kitchen", options=SolveOptions(time_limit=4))
    assert plan.stats["strategy"].startswith("stages")
    assert Counter(u.motion.motion for u in plan.main_units) == Counter({"Peel": 5, "Cut": 4})
    assert sum(1 for u in plan.sub_units if u.motion.motion in ("Grasp", "HandOver")) <= 4


def test_a_liquid_put_in_beside_a_solid_is_poured_after_what_came_before() -> None:
    """"Put the onion and the oil in the pan": the hand puts the onion in, the oil is poured from its
    cup (place.lp's poured_in/2, an implied pour), and that pour is part of the second instruction,
    so it follows the heat of the pan (planning.lp: implied_for/2)."""
    plan = plan_recipe("Heat the frying pan. Put the onion and the oil in the pan.", "kitchen",
                       options=SolveOptions(time_limit=5))
    by_motion = {u.motion.motion: u for u in plan.main_units}
    assert set(by_motion) == {"Heat", "Pour", "Place", "TurnOn"}
    place, pour, heat = by_motion["Place"], by_motion["Pour"], by_motion["Heat"]
    placed = {name for name, node in _outputs(place).items() if node.place == "frying_pan"}
    assert placed == {"onion", "oil"}
    assert _inputs(place)["oil"].place == "frying_pan"  # already in: the place moved only the onion
    assert place.end - place.start == 4
    assert _inputs(pour)["oil"].place == "oil_cup" and _outputs(pour)["oil"].place == "frying_pan"
    assert heat.end <= pour.start <= place.start


@pytest.mark.parametrize(("text", "vessel"), [
    ("Crack the egg into the frying pan.", "frying_pan"),
    ("Crack the egg.", "bowl"),  # into a bowl when the text names no container
])
def test_a_cracked_egg_ends_in_the_vessel_cracked(text: str, vessel: str) -> None:
    plan = plan_recipe(text, "kitchen", options=SolveOptions(time_limit=5))
    [crack] = plan.main_units
    egg = _outputs(crack)["egg"]
    assert crack.motion.motion == "Crack"
    assert egg.place == vessel and "cracked" in egg.state and "whole" not in egg.state
