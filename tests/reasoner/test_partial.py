"""Planning the part of a recipe that can be planned (reasoner.partial), in a stocked scene (kb.stocking)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kb.model import PlanningError
from kb.recipe import RecipeError, read_recipe
from reasoner import SolveOptions
from reasoner.partial import plan_partial, plan_text
from reasoner.plan import plan_recipe

FAST = SolveOptions(time_limit=5)
DATA = Path(__file__).resolve().parents[2] / ".." / "shared" / "data" / "recipes" / "recipe_scrapers_dev.jsonl"


def motions(plan) -> list[str]:
    return [u.motion.motion for u in plan.main_units]


def reasons(plan) -> dict[str, str]:
    return {s["text"]: s["reason"] for s in plan.stats["skipped"]}


def test_strict_planning_refuses_what_partial_planning_leaves_out() -> None:
    text = "Taste the salad. Cut a potato into half, and pour it into a bowl."
    with pytest.raises(PlanningError, match="no functional unit for motion Taste"):
        plan_recipe(text, "paper-potato", options=FAST)
    plan = plan_partial(read_recipe(text), "paper-potato", options=FAST)
    # the paper's plan (Fig. 17) for the rest: "it" still is the potato after the numbers moved
    assert motions(plan) == ["Cut", "Pour"]
    assert plan.makespan == 19 and plan.optimal
    pour = next(u for u in plan.main_units if u.motion.motion == "Pour")
    assert "potato" in pour.objects and "bowl" in pour.objects
    assert reasons(plan) == {"Taste the salad": "no functional unit does Taste (verb 'taste')"}
    assert plan.stats["skipped"][0]["instruction"] == 0
    assert plan.stats["instructions_read"] == 3
    assert pour.source.text == "pour it into a bowl"  # spans still point into the whole text


def test_an_unknown_word_leaves_its_instruction_and_what_acts_on_its_product_out() -> None:
    text = "Chop the gochugaru. Put it in the bowl. Cut a potato into half."
    plan = plan_partial(read_recipe(text), "paper-potato", options=FAST)
    assert motions(plan) == ["Cut"]
    got = reasons(plan)
    assert got["Chop the gochugaru"].startswith("the reader cannot read it: unknown object 'gochugaru'")
    assert got["Put it in the bowl"] == "'it' is what a left-out step made ('Chop the gochugaru')"


def test_what_names_a_left_out_steps_product_names_its_objects_as_they_were() -> None:
    # no unit tastes: the potato is not changed, and "it" is the potato as it was
    plan = plan_partial(read_recipe("Taste the potato. Cut it into half."), "paper-potato", options=FAST)
    assert motions(plan) == ["Cut"]
    cut = plan.main_units[0]
    assert "potato" in cut.objects and cut.source.text == "Cut it into half"
    assert list(reasons(plan)) == ["Taste the potato"]


def test_objects_the_scene_lacks_are_left_out_or_stocked() -> None:
    text = "Melt the butter in a frying pan over medium heat. Cut the tomato into slices."
    plan = plan_partial(read_recipe(text), "kitchen", options=FAST)
    assert motions(plan) == ["Cut"]
    assert reasons(plan) == {"Melt the butter in a frying pan over medium heat":
                             "the scene has no Butter ('the butter')"}
    plan, scene = plan_text(text, "kitchen", options=FAST, partial=True, stock=True)
    assert scene is not None and plan.scene == scene.name == "kitchen+stocked"
    assert {"Heat", "Cut"} <= set(motions(plan))
    heat = next(u for u in plan.main_units if u.motion.motion == "Heat")
    assert "butter" in heat.objects and "frying_pan" in heat.objects
    butter = next(n for n in plan.initial if n.name == "butter")
    assert butter.type == "Butter" and butter.place.endswith("_storage")
    assert plan.stats["skipped"] == []


def test_the_planner_names_what_it_cannot_do_and_the_rest_is_planned() -> None:
    # paper-fry has no knife: the core of "Cut the pork" names it, the heating is planned
    text = "Cut the pork. Heat oil in a frying pan over high heat."
    with pytest.raises(PlanningError, match="needs a Knife as its tool") as err:
        plan_recipe(text, "paper-fry", options=FAST)
    assert err.value.instructions == (0,)
    progress: list[str] = []
    plan = plan_partial(read_recipe(text), "paper-fry", options=FAST, progress=progress.append)
    assert "Cut" not in motions(plan) and "Heat" in motions(plan)
    assert reasons(plan)["Cut the pork"] == ("the planner cannot do it: cut(Pork) needs a Knife as its tool; "
                                             "the scene has none")
    assert len(progress) == 1 and "leaving out 1 instruction" in progress[0]


def test_the_planners_reason_counts_the_readers_instructions() -> None:
    plan = plan_partial(read_recipe("Taste the salad. Cut the tomato into slices. Serve immediately."),
                        "kitchen", options=FAST)
    assert motions(plan) == ["Cut"]
    # the planner saw the serving as its second instruction; the text has it third
    assert reasons(plan)["Serve immediately"].startswith(
        "the planner cannot do it: serve(?) (instruction 3): no unit does it as the text says it "
        "(the unit of serve gives it no duration)")


def test_nothing_left_to_plan_says_why() -> None:
    with pytest.raises(PlanningError, match="nothing to plan: every instruction of the recipe is left out "
                                            r"\('Taste the salad': no functional unit does Taste"):
        plan_partial(read_recipe("Taste the salad. Measure the cake."), "kitchen", options=FAST)
    with pytest.raises(RecipeError):  # strict: the first unknown word stops the plan
        plan_text("Chop the gochugaru. Cut a potato into half.", "paper-potato", options=FAST)


def test_a_real_web_recipe_plans_in_part() -> None:
    """A whole recipe from the web (recipe-scrapers' test data): 30 and more instructions, many of
    them beyond the ontology; its relaxed problem once took minutes (every chain of containers the
    stocked cups make was followed: reasoner.hand_bounds)."""
    if not DATA.is_file():
        pytest.skip(f"recipe data not found: {DATA}")
    recipe = json.loads(DATA.read_text(encoding="utf-8").splitlines()[0])
    assert recipe["title"] == "Ricotta Cookies"
    plan, scene = plan_text(" ".join(recipe["steps"]), "kitchen", options=FAST, partial=True, stock=True)
    stocked = {o.type for o in scene.objects}
    assert {"Flour", "Sugar", "Butter", "Ricotta", "Oven", "BakingSheet"} <= stocked
    assert len(plan.main_units) >= 8 and {"Mix", "Place"} <= set(motions(plan))
    left = plan.stats["skipped"]
    assert any("no functional unit does Prepare" in s["reason"] for s in left)
    # "cover the bowl with some plastic wrap", "frost the cookies by dipping them into the glaze"
    assert {"Cover", "Coat", "Spread"} <= set(motions(plan))
    # every instruction the reader found is planned (the source of a main unit) or left out, not both
    reading = read_recipe(" ".join(recipe["steps"]))
    planned = {u.source.start for u in plan.main_units if u.source is not None}
    left_starts = {s["span"][0] for s in left}
    for ins in reading.instructions:
        start = min([ins.span[0], *(m.span[0] for m in (*ins.objects, ins.tool, ins.target)
                                    if m is not None and m.span[1] > m.span[0])])
        assert (start in planned) != (start in left_starts), reading.text[start:start + 40]
