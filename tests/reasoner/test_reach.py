"""An arm reaches only so far (kb.scene.Arm.reach): the planner gives the far hand no object it cannot
reach where the scene has it, nor a place or home beyond its reach to put one down, when the other
hand reaches it (seed 000, 3.3 Fig. 13: the nearer hand; here a hard limit, not only a cost)."""

from __future__ import annotations

from pathlib import Path

import pytest

from kb.foon import read_foon
from kb.model import ObjectNode, Plan
from kb.scene import Scene, load_robot, load_scene, out_of_reach
from reasoner import plan_recipe
from reasoner.foon_plan import plan_foon, planned_scene
from reasoner.solve import SolveOptions

FOON_111 = Path(__file__).resolve().parents[2] / "../shared/data/foon/FOON-111"


def _reach_violations(plan: Plan, scene: Scene) -> list[str]:
    """Units whose hand takes an object from its scene place, or puts one back there, beyond its reach."""
    far = out_of_reach(scene, load_robot(scene.robot))
    homes = {o.name: o.place for o in scene.objects}
    found = []
    for unit in plan.units:
        if unit.motion.motion not in ("PickAndPlace", "Grasp", "Release"):
            continue
        obj = unit.objects[0]
        nodes = unit.inputs if unit.motion.motion != "Release" else unit.outputs
        at_home = any(isinstance(n, ObjectNode) and n.name == obj and n.place == homes.get(obj) for n in nodes)
        if at_home and (unit.hand, obj) in far:
            found.append(f"{unit.id} {unit.motion.motion} {obj} by {unit.hand}")
    return found


def test_what_each_arm_of_the_paper_robot_reaches() -> None:
    scene = load_scene("paper-potato")
    robot = load_robot("dual-panda")
    far = out_of_reach(scene, robot)
    assert {("left", "knife"), ("left", "bowl"), ("left", "right_storage")} <= far
    assert {("right", "potato"), ("right", "cutting_board"), ("right", "left_storage")} <= far
    assert not {p for p in far if p[1] == "work_space"}  # the work space between them: both reach
    # a robot's only arm is taken to reach its whole table: nothing is out of reach of "another" hand
    assert out_of_reach(scene, robot.with_hands(1)) == set()


@pytest.mark.parametrize(("text", "scene_name"), [
    ("Cut a potato into half, and pour it into a bowl.", "paper-potato"),
    ("Heat oil in a frying pan over high heat, and fry pork.", "paper-fry"),
])
def test_the_paper_plans_stay_optimal_within_reach(text: str, scene_name: str) -> None:
    plan = plan_recipe(text, scene_name)
    assert plan.optimal and plan.makespan == {"paper-potato": 19, "paper-fry": 30}[scene_name]
    assert _reach_violations(plan, load_scene(scene_name)) == []


def _fetched(unit, homes: dict[str, str]) -> list[str]:
    """The objects a unit takes from where the scene has them (its input node there, its output
    node elsewhere)."""
    before = {n.name: n.place for n in unit.inputs if isinstance(n, ObjectNode)}
    after = {n.name: n.place for n in unit.outputs if isinstance(n, ObjectNode)}
    return [o for o, place in before.items() if place == homes.get(o) and after.get(o, place) != place]


def test_a_foon_plan_gives_no_hand_what_it_cannot_reach() -> None:
    """FOON-111 0001: with a bowl in the right storage, the fastest plan once had the left hand
    fetch it (1.04 m from the left arm's base; the arm reaches 0.85 m).  Whatever the plan takes
    from beyond the left arm's reach, the right hand takes."""
    recipe = FOON_111 / "0001-whipped_cream.txt"
    if not recipe.exists():
        pytest.skip("FOON-111 data not present")
    graph = read_foon(recipe, strict=False)
    plan = plan_foon(graph, hands=2, options=SolveOptions(time_limit=2.0))
    scene = planned_scene(graph, plan)
    far = out_of_reach(scene, load_robot(scene.robot))
    assert ("left", "bowl_1") in far
    assert _reach_violations(plan, scene) == []
    homes = {o.name: o.place for o in scene.objects}
    from_far = [u for u in plan.units if any(("left", o) in far for o in _fetched(u, homes))]
    assert from_far and all(u.hand == "right" for u in from_far)
