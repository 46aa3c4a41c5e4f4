"""A generated scene lays its objects out by their props' footprints (seed 000, 4.1: every object
starts apart in a storage space, within reach of an arm)."""

from __future__ import annotations

import math
from pathlib import Path

from kb.foon import map_to_ontology, read_foon, scene_for
from kb.layout import MIN_GAP, VISIBLE, arrange
from kb.props import prop_for
from kb.scene import Place, load_robot

FOON = Path(__file__).resolve().parents[2] / "../shared/data/foon" / "FOON-111"


def _box(at: tuple[float, float], footprint: tuple[float, float, float, float]) -> tuple[float, ...]:
    return (at[0] + footprint[0], at[0] + footprint[1], at[1] + footprint[2], at[1] + footprint[3])


def _apart(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    eps = 1e-9
    g = MIN_GAP
    return a[1] + g <= b[0] + eps or b[1] + g <= a[0] + eps or a[3] + g <= b[2] + eps or b[3] + g <= a[2] + eps


def _in_view(box: tuple[float, ...]) -> bool:
    """All four corners of the box inside the VISIBLE polygon (convex, counter-clockwise)."""
    corners = [(box[i], box[j]) for i in (0, 1) for j in (2, 3)]
    edges = list(zip(VISIBLE, (*VISIBLE[1:], VISIBLE[0]), strict=True))
    return all((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]) >= -1e-9
               for x, y in corners for a, b in edges)


def _holds(place: Place, box: tuple[float, ...]) -> bool:
    (cx, cy), (w, d), eps = place.center, place.size, 1e-9
    return cx - w / 2 - eps <= box[0] and box[1] <= cx + w / 2 + eps and cy - d / 2 - eps <= box[2] \
        and box[3] <= cy + d / 2 + eps


def test_objects_fill_their_place_from_its_centre_apart_and_the_place_grows_to_hold_what_does_not_fit() -> None:
    place = Place("left_storage", (-0.5, 0.4), (0.3, 0.5))
    pan = (-0.22, 0.15, -0.1, 0.1)  # a frying pan with its handle
    cup = (-0.035, 0.035, -0.035, 0.035)
    objects = [("pan", pan), *((f"cup{k}", cup) for k in range(12))]
    at, grown = arrange(place, objects, room=(-0.83, -0.26, 0.03, 0.89), base=(-0.4, -0.1), reach=0.85)
    boxes = {name: _box(at[name], fp) for name, fp in objects}
    # the largest first, near the centre: where the cameras see all of it (its handle, to the left of the
    # centre, would not be; the view narrows towards the back of the table)
    assert math.hypot(at["pan"][0] + 0.5, at["pan"][1] - 0.4) < 0.15 and at["pan"][0] > -0.5
    assert all(_in_view(box) for box in boxes.values())
    assert all(_apart(boxes[a], boxes[b]) for a in boxes for b in boxes if a < b)
    assert all(_holds(grown, b) for b in boxes.values())
    assert grown.size[0] * grown.size[1] > 0.3 * 0.5  # thirteen objects did not fit the place as it was
    assert all(math.hypot(x + 0.4, y + 0.1) <= 0.85 for x, y in at.values())
    assert arrange(place, objects, room=(-0.83, -0.26, 0.03, 0.89), base=(-0.4, -0.1), reach=0.85) == (at, grown)


def test_a_foon_scene_starts_its_objects_apart_in_places_that_hold_them() -> None:
    graph = read_foon(FOON / "0002-bacon_macaroni_and_cheese.txt", strict=False)
    mapping = map_to_ontology(graph)
    scene = scene_for(graph, mapping)
    robot = load_robot(scene.robot)
    standing = [o for o in scene.objects if o.place in ("left_storage", "right_storage")]
    assert len(standing) >= 12
    # the props of the classes the import adds are their parents' (as the simulation builds them)
    boxes = {o.name: _box(o.at, prop_for(o, mapping.parents).footprint()) for o in standing}
    assert all(_apart(boxes[a], boxes[b]) for a in boxes for b in boxes if a < b)
    for o in standing:
        assert _holds(scene.places[o.place], boxes[o.name])
        arm = robot.arm(o.place.split("_")[0])  # each storage space is worked by the arm on its side
        assert math.hypot(o.at[0] - arm.base[0], o.at[1] - arm.base[1]) <= arm.reach
    work = scene.places["work_space"]
    for side in ("left_storage", "right_storage"):  # the storage spaces grew beside the work space, not into it
        (cx, _), (w, _) = scene.places[side].center, scene.places[side].size
        assert cx + w / 2 <= work.center[0] - work.size[0] / 2 or cx - w / 2 >= work.center[0] + work.size[0] / 2


def _overlaps(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    return min(a[1], b[1]) > max(a[0], b[0]) and min(a[3], b[3]) > max(a[2], b[2])


def test_the_open_fingers_at_an_objects_first_grasp_stay_clear_of_the_others() -> None:
    """Seed 000, 3.4: a knife has one grasp pose, on its handle, the fingers closing across it. Crowded
    in among spoons, bodies 2 cm apart, its fingers' room (6 cm to each side of the handle) stays
    free, and no spoon's fingers close on the knife either."""
    from kb.scene import SceneObject

    knife = prop_for(SceneObject("knife", "Knife", "right_storage"))
    spoon = prop_for(SceneObject("spoon", "Spoon", "right_storage"))
    fingers = knife.finger_room()
    grasp = knife.grasps_by_priority()[0]
    assert fingers is not None and fingers[0] < grasp.at[0] < fingers[1]
    assert fingers[3] - fingers[2] > knife.footprint()[3] - knife.footprint()[2] + 0.05  # wider than the knife
    place = Place("right_storage", (0.5, 0.4), (0.3, 0.3))
    objects = [("knife", knife.footprint()), *((f"spoon{k}", spoon.footprint()) for k in range(6))]
    rooms = {"knife": fingers, **{f"spoon{k}": spoon.finger_room() for k in range(6)}}
    kwargs = {"room": (0.3, 0.83, 0.03, 0.89), "base": (0.4, -0.1), "reach": 0.85}
    at, _ = arrange(place, objects, fingers=rooms, **kwargs)
    boxes = {name: _box(at[name], fp) for name, fp in objects}
    for name in boxes:
        room = _box(at[name], rooms[name])
        assert not any(_overlaps(room, boxes[other]) for other in boxes if other != name), name
    # without the finger rooms the same crowd leaves some spoon in the way of the knife's fingers
    at, _ = arrange(place, objects, **kwargs)
    room = _box(at["knife"], fingers)
    assert any(_overlaps(room, _box(at[n], fp)) for n, fp in objects if n != "knife")


def test_objects_stand_no_nearer_the_arm_than_it_grasps_from_above_while_there_is_room() -> None:
    from kb.layout import NEAR

    place = Place("right_storage", (0.5, 0.3), (0.3, 0.5))  # reaching down to 5 cm from the table's front
    cup = (-0.035, 0.035, -0.035, 0.035)
    objects = [(f"cup{k}", cup) for k in range(10)]
    at, _ = arrange(place, objects, room=(0.26, 0.83, 0.03, 0.89), base=(0.4, -0.1), reach=0.85)
    assert all(math.hypot(x - 0.4, y + 0.1) >= NEAR for x, y in at.values())
