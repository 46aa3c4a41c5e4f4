"""Props of classes without an entry of their own (seed 000, 3.4): an object of such a class is a
body of its kind in the ontology -- a FOON import's carton a container, its sugar a poured seasoning
-- and every generic tool and container carries an ArUco marker, so that the cameras find it."""

from __future__ import annotations

import math
from dataclasses import replace

from executor.perception import perceive
from executor.world import World
from kb.props import load_props, prop_for, scene_props
from kb.scene import SceneObject, load_robot, load_scene


def _spec(type_: str, parents: dict[str, str] | None = None):
    return prop_for(SceneObject(type_.lower(), type_, "work_space"), parents)


def test_a_class_without_props_takes_its_nearest_superclass_or_its_kind() -> None:
    entries = load_props()
    assert _spec("Glass").parts == entries["Cup"].parts  # a Glass is a Cup
    assert _spec("Onion").kind == "food" and _spec("Salt").kind == "liquid"
    assert _spec("Cream").kind == "liquid"  # a dairy food that pours
    # the classes a FOON import adds, by the parents the plan records for them
    assert _spec("RefinedSugar", {"RefinedSugar": "Sugar"}).kind == "liquid"
    # a yolk pours, an egg does not
    assert _spec("Egg").kind == "food"
    assert _spec("EggWhiteAndYolk", {"EggWhiteAndYolk": "EggYolk"}).kind == "liquid"
    carton = _spec("Carton", {"Carton": "Container"})
    assert carton.kind == "container" and carton.marker is not None
    assert _spec("Carton").kind == "tool"  # without the plan's word, nothing says it is a container
    whisk = _spec("Whisk")
    assert whisk.kind == "tool" and whisk.marker is not None


def test_generic_tools_and_containers_are_perceived_by_their_markers() -> None:
    scene = load_scene("paper-potato")
    scene = replace(scene, objects=(
        *scene.objects,
        SceneObject("carton", "Carton", "left_storage", at=(-0.40, 0.42)),
        SceneObject("whisk", "Whisk", "right_storage", at=(0.50, 0.41)),
    ))
    parents = {"Carton": "Container"}
    specs = scene_props(scene, parents)
    ids = [s.marker.id for s in specs.values() if s.marker is not None]
    assert len(ids) == len(set(ids)) == 5  # board, knife, bowl, carton, whisk: one id each
    world = World(scene, load_robot("dual-panda"), parents=parents)
    try:
        seen = perceive(world, ["carton", "whisk"])
        for name in ("carton", "whisk"):
            assert seen[name].marker == world.bodies[name].spec.marker.id
            assert math.dist(seen[name].pose[0], world.pose(name)[0]) < 0.01, name
        assert world.bodies["carton"].spec.kind == "container"
    finally:
        world.close()


def test_a_container_without_an_entry_is_held_and_poured_as_a_cup() -> None:
    """Seed 000, 4.2 (Pour): a jug has no props of its own, so it is the generic container -- a
    cup's body -- and it is grasped from the side and tilted over the bowl as a cup is, until its
    water is in the bowl (it was grasped at its mouth from above, and no pour pose could tilt it)."""
    from executor import execute
    from reasoner import plan_recipe

    scene = load_scene("paper-potato")
    scene = replace(scene, objects=(
        *scene.objects,
        SceneObject("water_jug", "Jug", "work_space", at=(-0.05, 0.32)),
        SceneObject("water", "Water", "water_jug", ("raw",)),
    ))
    assert prop_for(scene.object("water_jug")).parts == load_props()["_container"].parts
    plan = plan_recipe("Pour the water into the bowl.", scene)
    assert [u.motion.motion for u in plan.units] == ["PickAndPlace", "Pour"]
    report = execute(plan, scene, load_robot("dual-panda"))
    assert [u.status for u in report.units] == ["done", "done"], report.units
    assert report.success and report.mismatches == []


def test_a_grasp_pose_opens_the_gripper_as_wide_as_it_says_and_no_wider_than_the_gripper() -> None:
    import pytest

    from kb.props import FINGERS_OPEN, PropError, _parse, _raw_props

    bowl = load_props()["Bowl"]
    assert {g.opening for g in bowl.grasps} == {0.04}  # on the wall, clear of what lies in the bowl
    assert all(g.opening == FINGERS_OPEN for g in load_props()["Knife"].grasps)  # the default: all the way
    # the layout keeps room to open the fingers all the way, whatever the grasp opens them to
    wide = _parse("Bowl", {**_raw_props()["Bowl"], "grasps": [{"at": [0.0, -0.077, 0.05]}]}, "t: Bowl")
    assert bowl.finger_room() == wide.finger_room()
    with pytest.raises(PropError, match=r"t: Bowl\.grasps\[0\]\.opening: expected a width .* got 0\.2"):
        _parse("Bowl", {**_raw_props()["Bowl"], "grasps": [{"at": [0, 0, 0], "opening": 0.2}]}, "t: Bowl")
