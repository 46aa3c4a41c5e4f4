"""The simulated world refuses a scene whose objects start inside each other (seed 000, 4.1: every
object starts apart in a storage space), naming the file and the objects, before anything runs."""

from __future__ import annotations

from dataclasses import replace

import pybullet as p
import pytest

from executor.run import execute
from executor.world import World
from kb.scene import SceneError, SceneObject, load_robot, load_scene
from reasoner.plan import plan_recipe


def test_objects_that_start_inside_each_other_are_named_with_the_scene_file() -> None:
    scene = load_scene("paper-potato")  # the bowl stands at (0.45, 0.52)
    crowded = replace(scene, objects=(*scene.objects, SceneObject("cup", "Cup", "right_storage", at=(0.47, 0.52))))
    with pytest.raises(SceneError) as err:
        World(crowded, load_robot("dual-panda"))
    message = str(err.value)
    assert message.startswith(f"{scene.source}: scene paper-potato cannot be simulated")
    assert "bowl and cup (" in message and "cutting_board" not in message


def test_what_stands_in_or_on_another_object_and_a_perturbed_start_are_not_overlaps() -> None:
    # the potato lies on the board, the oil in its cup; the perturbation moves objects by up to 3 cm
    scene = load_scene("paper-potato")
    on_board = replace(scene, objects=tuple(replace(o, place="cutting_board", at=None) if o.name == "potato" else o
                                            for o in scene.objects))
    with World(on_board, load_robot("dual-panda"), seed=5, perturb=(0.03, 15.0)) as world:
        # the twin the check moved is back where the simulation has each object
        for name in ("cutting_board", "knife", "bowl"):
            body = world.bodies[name]
            sim = p.getBasePositionAndOrientation(body.id, physicsClientId=world.sim)[0]
            twin = p.getBasePositionAndOrientation(body.twin, physicsClientId=world.plan)[0]
            assert abs(sim[0] - twin[0]) < 0.02 and abs(sim[1] - twin[1]) < 0.02
    World(load_scene("paper-fry"), load_robot("dual-panda")).close()  # oil in its cup, pork on its plate


def test_cooking_in_the_crowded_default_kitchen_stops_before_any_unit_runs() -> None:
    plan = plan_recipe("Cut a potato into half, and pour it into a bowl.", "kitchen")
    scene = load_scene("kitchen")
    report = execute(plan, scene, load_robot(scene.robot))
    assert not report.success and report.failure["type"] == "SceneError"
    assert "kitchen.yaml: scene kitchen cannot be simulated" in report.failure["message"]
    assert all(u.status == "pending" for u in report.units)
    assert "stopped: SceneError before any unit ran" in report.summary()


def test_a_generated_foon_scene_starts_in_the_simulation_with_every_object_apart() -> None:
    from pathlib import Path

    from kb.foon import map_to_ontology, read_foon, scene_for

    foon = Path(__file__).resolve().parents[2] / "../shared/data/foon/FOON-111/0002-bacon_macaroni_and_cheese.txt"
    graph = read_foon(foon, strict=False)
    mapping = map_to_ontology(graph)
    scene = scene_for(graph, mapping)  # 21 objects in the storage spaces
    # the classes the import adds are built as their parents are, as a run of the plan builds them
    with World(scene, load_robot(scene.robot), parents=mapping.parents) as world:  # no SceneError
        stored = {o.name for o in scene.objects if o.place.endswith("storage")}
        assert len(stored) == 21 and stored <= set(world.bodies) | set(world.particles)


def test_ik_holds_with_a_finger_pressed_below_its_limit() -> None:
    """A finger squeezed against a held plate's rim reads a little below its lower limit (0), and the
    planning twin copies it; PyBullet's null-space IK then found no configuration at all (issue 7, the
    mobile robot's place after a drive).  The finger stands at its limit for the IK, and is put back."""
    from executor.motion import _solve_ik, offset, solve_ik
    from executor.world import FINGERS

    with World(load_scene("table-setting"), load_robot("dual-panda")) as world:
        arm = world.arms["right"]
        goal = offset(world.ee_pose("right"), dx=-0.1, dy=0.25, dz=-0.2)
        for j in FINGERS:
            p.resetJointState(arm.twin, j, -0.0009 if j == FINGERS[0] else 0.04, physicsClientId=world.plan)
        assert _solve_ik(world, arm, goal, None, "right", None, 2, None, 0.004, 3.0) is None
        q = solve_ik(world, "right", goal, restarts=2)
        assert q is not None
        for j in range(7):
            p.resetJointState(arm.twin, j, q[j], physicsClientId=world.plan)
        reached = p.getLinkState(arm.twin, 11, computeForwardKinematics=True, physicsClientId=world.plan)[4]
        assert max(abs(a - b) for a, b in zip(reached, goal[0], strict=True)) < 0.005
        assert p.getJointState(arm.twin, FINGERS[0], physicsClientId=world.plan)[0] == pytest.approx(-0.0009)
