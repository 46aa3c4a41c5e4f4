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
