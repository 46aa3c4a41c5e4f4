"""Seed 000, 4.1 / Fig. 16: ArUco markers on every tool and container give their poses.

Perceived poses (camera images, cv2.aruco, solvePnP with the cameras' intrinsics) must lie within
1 cm and 5 degrees of the simulator's truth, for every marked object of both paper scenes, with the
objects' start poses perturbed.
"""

from __future__ import annotations

import math

import pytest

from executor.perception import perceive
from executor.world import World, quat_angle
from kb.scene import load_robot, load_scene


@pytest.mark.parametrize("scene_name", ["paper-potato", "paper-fry"])
def test_marker_poses_within_1cm_5deg(scene_name: str) -> None:
    world = World(load_scene(scene_name), load_robot("dual-panda"), seed=7, perturb=(0.03, 15.0))
    try:
        detections = perceive(world)
        marked = [n for n, b in world.bodies.items() if b.spec.marker is not None]
        assert len(marked) >= 3
        for name in marked:
            assert name in detections, f"{name}'s marker was not detected"
            det = detections[name]
            assert det.marker == world.bodies[name].spec.marker.id
            true_pos, true_orn = world.pose(name)
            assert math.dist(true_pos, det.pose[0]) < 0.01, name
            assert quat_angle(true_orn, det.pose[1]) < 5.0, name
        # food has no marker; it is located from depth within a centimetre too
        for name, body in world.bodies.items():
            if body.spec.kind == "food":
                assert math.dist(world.pose(name)[0], detections[name].pose[0]) < 0.01, name
    finally:
        world.close()


def test_occluded_fixed_appliance_keeps_its_scene_pose() -> None:
    """A plate over the stove's marker hides it from both cameras: the stove, fixed to the table, keeps
    the pose the scene gives it (reported as marker FROM_SCENE); a hidden movable cup is not perceived."""
    from dataclasses import replace

    from executor.failures import ObjectNotPerceived
    from executor.grasping import FROM_SCENE, Skills
    from executor.perception import perceive_object
    from kb.props import Part, load_props

    world = World(load_scene("paper-fry"), load_robot("dual-panda"), seed=3, perturb=(0.03, 15.0))
    try:
        assert perceive_object(world, "stove_burner") is not None
        plate = replace(
            load_props()["_tool"],
            type="Obstacle",
            fixed=True,
            grasps=(),
            marker=None,
            parts=(Part("box", (0.14, 0.14, 0.01), (0.0, 0.0, 0.005)),),
        )
        for name in ("stove_burner", "oil_cup"):
            spec = world.bodies[name].spec
            (x, y, z), _ = world.pose(name)
            mx, my, mz = spec.marker.at
            world.build_body(f"cover_{name}", plate, (x + mx, y + my, z + mz + 0.06), (0, 0, 0, 1))
        assert perceive_object(world, "stove_burner") is None
        skills = Skills(world, seed=0)
        pose = skills.perceive("stove_burner", "u3")
        true_pos, true_orn = world.pose("stove_burner")
        assert math.dist(pose[0], true_pos) < 1e-3 and quat_angle(pose[1], true_orn) < 0.1
        assert skills.perceived["u3:stove_burner"]["marker"] == FROM_SCENE
        with pytest.raises(ObjectNotPerceived):
            skills.perceive("oil_cup", "u2")
    finally:
        world.close()
