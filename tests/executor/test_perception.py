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


def test_the_cameras_see_the_table_top_that_generated_scenes_are_laid_out_in() -> None:
    """kb.layout.VISIBLE (where generated scenes put their objects) lies in the scene cameras' view:
    every point of its edge, a few centimetres up, projects into some camera's image, clear of the
    border; the table's far corners, under the cameras, do not."""
    import numpy as np

    from executor.perception import default_cameras
    from kb.layout import TABLE, VISIBLE

    def seen(x: float, y: float, z: float = 0.03, margin: int = 20) -> bool:
        for cam in default_cameras():
            point = np.linalg.inv(cam.world_from_cv) @ np.array([x, y, z, 1.0])
            if point[2] > 0:
                u, v, _ = cam.intrinsics @ (point[:3] / point[2])
                if margin <= u <= cam.width - margin and margin <= v <= cam.height - margin:
                    return True
        return False

    edge = [(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)
            for a, b in zip(VISIBLE, (*VISIBLE[1:], VISIBLE[0]), strict=True) for t in np.linspace(0.0, 1.0, 11)]
    assert all(seen(x, y) for x, y in edge)
    assert not seen(TABLE[0] + 0.02, TABLE[3] - 0.02) and not seen(TABLE[1] - 0.02, TABLE[3] - 0.02)
