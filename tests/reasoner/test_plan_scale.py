"""Longer recipes: every plan, however it was found (directly or stage by stage, seed 000's Fig. 9
loop), replays without contradiction, and both hands work at once."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from kb.validate import plan_problems
from reasoner import SolveOptions, plan_recipe

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
from bench_plan import generated_recipe  # noqa: E402


@pytest.fixture(scope="module")
def paper_plans():
    return [plan_recipe("Cut a potato into half, and pour it into a bowl.", "paper-potato"),
            plan_recipe("Heat oil in a frying pan over high heat, and fry pork.", "paper-fry"),
            plan_recipe("Heat oil in a frying pan over high heat, and fry pork.", "paper-fry", hands=1)]


def test_paper_plans_replay_without_contradiction(paper_plans) -> None:
    for plan in paper_plans:
        assert plan_problems(plan) == []


@pytest.mark.parametrize("size", [5, 12])
def test_generated_recipes_give_sound_two_hand_plans(size: int) -> None:
    text = generated_recipe(size)
    plan = plan_recipe(text, "kitchen", options=SolveOptions(time_limit=12))
    assert plan_problems(plan) == []
    assert len([u for u in plan.main_units if u.source is not None]) == size  # one per text step
    assert plan.lower_bound <= plan.makespan
    # the two hands overlap somewhere: the schedule is not serial
    assert plan.makespan < sum(u.duration for u in plan.units)
    assert {h for u in plan.units for h in u.hands} == {"left", "right"}
    # nothing is left in a hand
    assert all(n.place not in ("left_hand", "right_hand") for n in plan.final)


def test_validator_finds_a_broken_plan(paper_plans) -> None:
    from dataclasses import replace

    plan = paper_plans[0]
    cut = next(u for u in plan.units if u.motion.motion == "Cut")
    early = replace(cut, start=0.0, end=cut.duration)  # cut before the potato is on the board
    broken = replace(plan, units=tuple(early if u is cut else u for u in plan.units))
    problems = plan_problems(broken)
    assert any("(Cut(half)) needs ObjectNode(name='potato'" in p for p in problems)
    assert any("overlap" in p for p in problems)


def test_a_long_recipe_is_improved_from_its_stages_never_worsened() -> None:
    """Twelve main motions go stage by stage (Fig. 9's loop); with time left the full program
    revises the stages' plan a window of steps at a time: the result replays soundly and is never
    longer than what the stages built."""
    plan = plan_recipe(generated_recipe(12, seed=1), "kitchen", options=SolveOptions(time_limit=10))
    assert plan.stats["strategy"] in ("stages", "stages+search")
    assert plan_problems(plan) == []
    assert plan.lower_bound <= plan.makespan <= plan.stats["stages_makespan"]
    assert len([u for u in plan.main_units if u.source is not None]) == 12


def test_a_stage_that_cannot_follow_the_earlier_ones_says_what_they_changed(tmp_path) -> None:
    """A long recipe whose last instruction needs a whole potato after an earlier one cut it: the
    explanation names the instruction and what the earlier instructions changed about its objects."""
    from kb.model import PlanningError
    from kb.scene import load_robot, load_scene
    from reasoner.facts import InstructionFacts
    from reasoner.library import load_library
    from reasoner.plan import plan_instructions

    (tmp_path / "carve.lp").write_text(
        "% Main motion Carve: a knife cuts a pattern into a whole food on the cutting board.\n"
        "main_motion(carve).\n"
        "default_needs(I,object,food) :- instruction(I,carve).\n"
        "default_needs(I,tool,knife) :- instruction(I,carve).\n"
        "default_needs(I,target,cutting_board) :- instruction(I,carve).\n"
        "pre(I,held(tool)) :- instruction(I,carve).\n"
        "pre(I,on(object,target)) :- instruction(I,carve).\n"
        "pre(I,state(object,whole)) :- instruction(I,carve).\n"
        "effect(I,state(object,carved)) :- instruction(I,carve).\n"
        "duration(I,8) :- instruction(I,carve).\n")
    vegetables = ["Carrot", "Onion", "Garlic", "Cucumber", "Tomato", "Zucchini"]
    steps = [InstructionFacts(k, "peel" if k % 2 else "cut", (("object", v),)) for k, v in enumerate(vegetables)]
    steps += [InstructionFacts(6, "cut", (("object", "Potato"),), params=(("manner", "half"),)),
              InstructionFacts(7, "peel", (("object", "Carrot"),)),
              InstructionFacts(8, "peel", (("object", "Onion"),)),
              InstructionFacts(9, "carve", (("object", "Potato"),))]  # a stage after the cut's
    with pytest.raises(PlanningError) as error:
        plan_instructions(steps, load_scene("kitchen"), load_robot("dual-panda"), library=load_library([tmp_path]),
                          options=SolveOptions(time_limit=10))
    message = str(error.value)
    assert "carve(Potato) (instruction 10) cannot be carried out" in message
    assert "not after the earlier instructions, which left " in message
    assert "potato cut_half" in message and "no longer potato whole" in message
