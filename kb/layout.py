"""Laying out a scene: where in its place each object starts, its body apart from the others.

Seed 000, 4.1 and Fig. 15: every object starts in a storage space, within reach of an arm.  A
generated scene (:func:`kb.foon.scene_for`) knows which place an object starts in, not where
(:func:`lay_out`).
:func:`arrange` puts the objects in by their footprints (:mod:`kb.props`), the largest first, each at
the free spot nearest the place's centre, ``GAP`` apart (``MIN_GAP`` where that leaves no room), with
room for the open gripper's fingers at each object's first grasp pose.  Objects that do not fit widen
the place into the room around it that it may take (the table beside the work space), where the arm
reaches comfortably (``COMFORT`` short of its reach and not nearer its base than ``NEAR``), else
anywhere it reaches, where the cameras see them (``VISIBLE``) while there is room; the place returned
holds them all.  What fits nowhere is put where it overlaps least, and the simulation refuses the scene
with the names of both objects (:meth:`executor.world.World._check_apart`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from kb.scene import Place, Robot, SceneObject

__all__ = ["TABLE", "VISIBLE", "GAP", "MIN_GAP", "COMFORT", "NEAR", "Box", "arrange", "lay_out", "table_box"]

Box = tuple[float, float, float, float]
"""(xmin, xmax, ymin, ymax) in metres: a footprint in an object's frame, or a region of the table."""

TABLE: Box = (-0.85, 0.85, 0.01, 0.91)
"""The table top (table frame) that :class:`executor.world.World` builds; the robot stands at y < 0."""

VISIBLE = ((-0.77, 0.02), (0.77, 0.02), (0.54, 0.70), (-0.54, 0.70))
"""The part of the table top the scene cameras see (:func:`executor.perception.default_cameras`, two
cameras facing the robot across the table; checked in tests/executor/test_perception.py): a
trapezoid, narrower towards the cameras.  Objects are laid out inside it, so that they are perceived."""

GAP = 0.05
"""Between two objects' footprints where there is room: the open gripper's fingers reach 4.5 cm beyond
the sides of a thin tool they close around."""

MIN_GAP = 0.02
"""Between two objects' footprints where there is no room for ``GAP``: they start apart, and a grasp
from another side may still fit."""

COMFORT = 0.1
"""How much nearer than its reach an arm's objects stand while there is room: near the reach, a grasp
from above leaves the wrist little freedom."""

NEAR = 0.38
"""How near an arm's base (in the table plane) its objects stand at the nearest while there is room:
nearer, the wrist folds back over the arm to grasp from above and the lift straight up leaves its
range (the shipped scenes' objects stand 0.40 m from the base or further)."""

_STEP = 0.01  # the spots tried: a centimetre grid


def arrange(place: Place, objects: Sequence[tuple[str, Box]], *, room: Box, base: tuple[float, float],
            reach: float, taken: Sequence[Box] = (), fingers: Mapping[str, Box] | None = None
            ) -> tuple[dict[str, tuple[float, float]], Place]:
    """Positions (x, y) for ``objects`` (name, footprint at yaw 0) in ``place``, and the place grown to
    hold them.

    room: the region the place may grow into (it contains the place); base, reach: the arm that works
    the place and how far from its base (in the table plane) it reaches; taken: footprints
    already on the table (in table coordinates), kept clear; fingers: for an object, the room the
    open gripper's fingers take at its first grasp (:meth:`kb.props.PropSpec.finger_room`, object
    frame), kept clear of the other objects' footprints whatever the gap between them.
    """
    (cx, cy), (w, d) = place.center, place.size
    inside = np.array([cx - w / 2, cx + w / 2, cy - d / 2, cy + d / 2])
    xs = np.arange(room[0], room[1] + _STEP / 2, _STEP)
    ys = np.arange(room[2], room[3] + _STEP / 2, _STEP)
    spots = np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1).reshape(-1, 2)
    from_base = np.hypot(spots[:, 0] - base[0], spots[:, 1] - base[1])
    spots, from_base = spots[from_base <= reach], from_base[from_base <= reach]
    # nearest the place's centre first (ties: by x, then y: the same layout on every machine)
    nearest = np.lexsort((spots[:, 1], spots[:, 0], np.round(np.hypot(spots[:, 0] - cx, spots[:, 1] - cy), 6)))
    spots, from_base = spots[nearest], from_base[nearest]
    comfortable = (NEAR <= from_base) & (from_base <= reach - COMFORT)
    order = sorted(objects, key=lambda o: (-(o[1][1] - o[1][0]) * (o[1][3] - o[1][2]), o[0]))
    # room for every grasp's fingers first (GAP), then for the bodies and the first grasp's fingers
    # (MIN_GAP); where that crowds a later object out (into another, or out of sight), the whole place
    # at MIN_GAP, if that crowds fewer
    fills = [_fill(order, fingers or {}, spots, comfortable, inside, np.asarray(room), taken, gaps)
             for gaps in ((GAP, MIN_GAP), (MIN_GAP,))]
    at, placed, _ = min(fills, key=lambda fill: fill[2])
    boxes = np.array([inside, *placed])
    lo = np.floor(boxes[:, [0, 2]].min(axis=0) * 1000 + 1e-6) / 1000  # to the millimetre, outwards: the
    hi = np.ceil(boxes[:, [1, 3]].max(axis=0) * 1000 - 1e-6) / 1000  # place holds them all
    center = (round(float(lo[0] + hi[0]) / 2, 4), round(float(lo[1] + hi[1]) / 2, 4))
    size = (round(float(hi[0] - lo[0]), 3), round(float(hi[1] - lo[1]), 3))
    return ({name: (round(x, 3), round(y, 3)) for name, (x, y) in at.items()},
            Place(place.name, center, size, place.type))


def _fill(order: Sequence[tuple[str, Box]], fingers: Mapping[str, Box], spots: np.ndarray, comfortable: np.ndarray,
          inside: np.ndarray, room: np.ndarray, taken: Sequence[Box], gaps: Sequence[float]
          ) -> tuple[dict[str, tuple[float, float]], list[np.ndarray], tuple[int, int]]:
    """Each object at the first free spot, in ``order``: the positions, the footprints placed, and how
    many objects found no free spot (each is where it overlaps least) and how many no free spot in sight.
    A spot is free when the footprint keeps the gap to the footprints placed, and its finger room
    and theirs (``fingers``) stay out of the other footprints."""
    placed = [np.asarray(b, dtype=float) for b in taken]
    rooms: list[np.ndarray] = []  # the finger rooms placed (table coordinates)
    at: dict[str, tuple[float, float]] = {}
    inside_others = out_of_sight = 0
    for name, footprint in order:
        spread = np.repeat(spots, 2, axis=1)
        boxes = spread + np.asarray(footprint)  # each spot's footprint on the table
        seen = _visible(boxes)
        in_place, in_room = _within(boxes, inside), _within(boxes, room)
        others = np.array(placed).reshape(-1, 4)
        room_here = spread + np.asarray(fingers[name]) if name in fingers else None
        fingers_clash = _overlap(boxes, np.array(rooms).reshape(-1, 4), 0.0)  # into others' finger rooms
        if room_here is not None:
            fingers_clash = fingers_clash + _overlap(room_here, others, 0.0)  # its fingers into others
        clash = {gap: _overlap(boxes, others, gap) + fingers_clash for gap in gaps}
        k = None
        # in its place, else beside it, where the arm reaches comfortably, else where it reaches;
        # at each of these the wider gap first
        for where in (comfortable & in_place & seen, comfortable & in_room & seen, in_room & seen):
            for gap in gaps:
                if k is None:
                    k = _first(where & (clash[gap] == 0.0))
        if k is None:  # out of the cameras' sight rather than inside another object
            k = _first((clash[gaps[-1]] == 0.0) & in_room)
            out_of_sight += k is not None
        if k is None:  # nowhere free: where it overlaps least (the world names the pair)
            inside_others += 1
            k = int(np.argmin(np.where(in_room, clash[gaps[-1]], np.inf)))
        at[name] = (float(spots[k, 0]), float(spots[k, 1]))
        placed.append(boxes[k])
        if room_here is not None:
            rooms.append(room_here[k])
    return at, placed[len(taken):], (inside_others, out_of_sight)


def table_box(footprint: Box, obj: SceneObject) -> Box:
    """The footprint of an object standing at its ``at`` and ``yaw`` (degrees), as a box on the table that
    holds it."""
    x0, x1, y0, y1 = footprint
    c, s = np.cos(np.radians(obj.yaw)), np.sin(np.radians(obj.yaw))
    corners = np.array([(x, y) for x in (x0, x1) for y in (y0, y1)])
    xs = corners[:, 0] * c - corners[:, 1] * s + obj.at[0]
    ys = corners[:, 0] * s + corners[:, 1] * c + obj.at[1]
    return (float(xs.min()), float(xs.max()), float(ys.min()), float(ys.max()))


def _visible(boxes: np.ndarray) -> np.ndarray:
    """Which boxes lie in ``VISIBLE`` (a trapezoid symmetric about x = 0, narrowing with y)."""
    (_, near), (half_near, _), (half_far, far), _ = VISIBLE
    half_width = half_near - (half_near - half_far) * (boxes[:, 3] - near) / (far - near)  # at the box's back
    return ((near <= boxes[:, 2]) & (boxes[:, 3] <= far)
            & (np.maximum(np.abs(boxes[:, 0]), np.abs(boxes[:, 1])) <= half_width))


def _within(boxes: np.ndarray, region: np.ndarray) -> np.ndarray:
    return ((region[0] <= boxes[:, 0]) & (boxes[:, 1] <= region[1])
            & (region[2] <= boxes[:, 2]) & (boxes[:, 3] <= region[3]))


def _overlap(boxes: np.ndarray, placed: np.ndarray, gap: float) -> np.ndarray:
    """For each box, the area it shares with the placed ones, every box widened by half the gap."""
    if not len(placed):
        return np.zeros(len(boxes))
    g = gap / 2
    dx = np.minimum(boxes[:, None, 1], placed[None, :, 1]) - np.maximum(boxes[:, None, 0], placed[None, :, 0]) + 2 * g
    dy = np.minimum(boxes[:, None, 3], placed[None, :, 3]) - np.maximum(boxes[:, None, 2], placed[None, :, 2]) + 2 * g
    return (np.clip(dx, 0.0, None) * np.clip(dy, 0.0, None)).sum(axis=1)


def _first(mask: np.ndarray) -> int | None:
    hits = np.flatnonzero(mask)
    return int(hits[0]) if len(hits) else None


def lay_out(places: Mapping[str, Place], standing: Mapping[str, Sequence[SceneObject]], robot: Robot,
            parents: Mapping[str, str] | None = None, *, kept: Sequence[SceneObject] = ()
            ) -> tuple[dict[str, tuple[float, float]], dict[str, Place]]:
    """Where each object standing in a place starts (:func:`arrange`, by its prop's footprint and
    finger room), and the places grown to hold them.

    standing: place -> the objects that stand in it.  A place beside the ``work_space`` (a storage
    space) grows into the table on its side of it, within the reach of the arm nearest it; the work
    space, a place in line with it (the stove behind it), places without objects, and all places
    when there is no work space to grow beside keep their size.  ``parents``: the parent class of
    each class the ontology lacks (a FOON import's), for the props (:func:`kb.props.prop_for`).
    ``kept``: objects that stand where they are (their ``at``): the others keep clear of them."""
    from kb.props import prop_for

    taken = [table_box(prop_for(o, parents).footprint(), o) for o in kept if o.at is not None]
    work = places.get("work_space")
    at: dict[str, tuple[float, float]] = {}
    grown = dict(places)
    for name, objects in standing.items():
        place = places[name]
        if not objects:
            continue
        center, size = place.center, place.size
        arm = min(robot.arms, key=lambda a: float(np.hypot(a.base[0] - center[0], a.base[1] - center[1])))
        own = (center[0] - size[0] / 2, center[0] + size[0] / 2, center[1] - size[1] / 2, center[1] + size[1] / 2)
        if work is None or abs(center[0] - work.center[0]) < work.size[0] / 2:  # the work space, the stove
            room = own
        elif center[0] < work.center[0]:  # the table left of the work space
            room = (TABLE[0] + 0.02, work.center[0] - work.size[0] / 2 - 0.03, TABLE[2] + 0.02, TABLE[3] - 0.02)
        else:
            room = (work.center[0] + work.size[0] / 2 + 0.03, TABLE[1] - 0.02, TABLE[2] + 0.02, TABLE[3] - 0.02)
        props = {o.name: prop_for(o, parents) for o in objects}
        fingers = {n: box for n, spec in props.items() if (box := spec.finger_room()) is not None}
        spots, grown[name] = arrange(place, [(n, spec.footprint()) for n, spec in props.items()], room=room,
                                     base=arm.base[:2], reach=arm.reach, fingers=fingers, taken=taken)
        at.update(spots)
    return at, grown

