"""Recorded demonstrations in the PyBullet world (seed 001, section III: the training center).

Seed 001 records human demonstrations with data gloves (hand pose, grasp aperture, tactile force),
magnetic trackers and cameras (object poses).  Here a scripted, human-like demonstrator performs the
tasks of section V in a PyBullet world (``p.DIRECT``, its own client) and the same channels are
recorded, in the ``sous.trace/1`` format of :mod:`kb.demonstration` — the format a real
motion-capture rig would give:

- the **hand** is a free-floating two-finger gripper built from primitives (a palm box without
  collision, two finger boxes on prismatic joints), moved by a fixed constraint whose pivot follows
  the demonstrator's path (minimum-jerk timing, linear or circular-arc paths);
- **aperture** is the measured distance between the inner finger faces; **force** is the summed
  normal force of PyBullet contact points between the fingers and the objects (the tactile glove);
- **objects** (plate, saucer, cup; bottle, glass) are rigid cylinders; an object is lifted only after
  both fingers touch it (a grasp constraint is created at that moment, holding it in the hand), and
  when released it falls and settles on its support under gravity.

Variability comes from a seed: object start and goal positions, the order (table setting), speed per
move, linear or arc paths with random bulge height, pauses, pour angle and duration.  The
demonstrator keeps its own record (:class:`kb.demonstration.DemonstratorRecord`): the simulation times
at which its closing fingers touched the object (grasp) and its opening fingers left it (release),
and the segments it performed, so segmentation (:func:`reasoner.segmentation.segment_trace`) can be
checked against it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pybullet as p

from kb.demonstration import (
    DemonstratorEvent,
    DemonstratorMove,
    DemonstratorRecord,
    DemonstratorSegment,
    HandTrack,
    ObjectTrack,
    PlaceRegion,
    Trace,
)

__all__ = ["RecordingError", "record_table_setting", "record_pouring"]

DT = 1.0 / 240.0  # physics step (s)
_FINGER_HALF = (0.006, 0.012, 0.03)  # finger box half extents (m)
_FINGER_Z = 0.024  # finger centre above the hand point (its bottom is 6 mm below it)
_MAX_HALF_OPEN = 0.16  # each finger's travel (m)
_GRIP_FORCE = 12.0  # finger motor force (N)
_LIFT = 0.12  # approach / dis-approach height (m)
_DROP = 0.004  # release height above the support (m): the object falls this far
_REST = (0.3, 0.05, 0.25)

_PLACES = {
    "storage": PlaceRegion("storage", (0.5, 0.35), (0.3, 0.5)),
    "setting": PlaceRegion("setting", (0.0, 0.45), (0.55, 0.4)),
}


class RecordingError(RuntimeError):
    """The simulated demonstrator could not do what it was scripted to (fingers never touched, ...)."""


@dataclass
class _Object:
    name: str
    type: str
    size: tuple[float, float, float]
    body: int
    props: dict[str, Any]


def _min_jerk(s: float) -> float:
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def _circle_centre(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    ab, ac = b - a, c - a
    n = np.cross(ab, ac)
    return a + (np.dot(ac, ac) * np.cross(n, ab) + np.dot(ab, ab) * np.cross(ac, n)) / (2 * np.dot(n, n))


class _Recorder:
    """The world, the hand, the recorder and the demonstrator's own record, stepped together."""

    def __init__(self, rng: np.random.Generator, rate: float) -> None:
        self.rng = rng
        self.client = p.connect(p.DIRECT)
        c = self.client
        p.setGravity(0, 0, -9.81, physicsClientId=c)
        p.setTimeStep(DT, physicsClientId=c)
        table_shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.6, 0.5, 0.02], physicsClientId=c)
        self.table = p.createMultiBody(0, table_shape, -1, [0.15, 0.4, -0.02], physicsClientId=c)
        p.changeDynamics(self.table, -1, lateralFriction=0.8, physicsClientId=c)
        self.hand = self._build_hand(np.asarray(_REST))
        self.objects: dict[str, _Object] = {}
        self.every = max(1, int(round(1.0 / (rate * DT))))
        self.rate = 1.0 / (self.every * DT)
        self.steps = 0
        self.time = 0.0
        self.target = np.asarray(_REST, float)
        self.tilt = 0.0
        self.half_open = 0.045
        self.hold: tuple[str, int] | None = None
        self.frames: list[tuple[float, np.ndarray, float, float, dict[str, tuple]]] = []
        self.events: list[DemonstratorEvent] = []
        self.moves: list[DemonstratorMove] = []
        self.segments: list[DemonstratorSegment] = []
        self.pours: list[tuple[float, float, str, str]] = []
        self.speed = 0.35

    # --- building ---------------------------------------------------------------------------------

    def _build_hand(self, at: np.ndarray) -> int:
        c = self.client
        palm = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.03, 0.02, 0.01], physicsClientId=c)
        finger = p.createCollisionShape(p.GEOM_BOX, halfExtents=list(_FINGER_HALF), physicsClientId=c)
        t = _FINGER_HALF[0]
        hand = p.createMultiBody(
            baseMass=0.3,
            baseCollisionShapeIndex=palm,
            basePosition=list(at),
            linkMasses=[0.05, 0.05],
            linkCollisionShapeIndices=[finger, finger],
            linkVisualShapeIndices=[-1, -1],
            linkPositions=[[t, 0, _FINGER_Z], [-t, 0, _FINGER_Z]],
            linkOrientations=[[0, 0, 0, 1], [0, 0, 0, 1]],
            linkInertialFramePositions=[[0, 0, 0], [0, 0, 0]],
            linkInertialFrameOrientations=[[0, 0, 0, 1], [0, 0, 0, 1]],
            linkParentIndices=[0, 0],
            linkJointTypes=[p.JOINT_PRISMATIC, p.JOINT_PRISMATIC],
            linkJointAxis=[[1, 0, 0], [-1, 0, 0]],
            physicsClientId=c,
        )
        # the palm is only a connector: it collides with nothing (a human palm would be beside a bottle)
        p.setCollisionFilterGroupMask(hand, -1, 0, 0, physicsClientId=c)
        for j in (0, 1):
            p.changeDynamics(
                hand, j, lateralFriction=1.0, jointLowerLimit=0.0, jointUpperLimit=_MAX_HALF_OPEN, physicsClientId=c
            )
            p.resetJointState(hand, j, 0.045, physicsClientId=c)
        self.drive = p.createConstraint(
            hand, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0], list(at), physicsClientId=c
        )
        return hand

    def add_object(
        self, name: str, type_: str, size: Sequence[float], at: Sequence[float], mass: float, **props: Any
    ) -> None:
        """A cylinder standing with its bottom centre at ``at`` (x, y on the table)."""
        c = self.client
        radius, height = float(size[0]) / 2, float(size[2])
        shape = p.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=height, physicsClientId=c)
        body = p.createMultiBody(mass, shape, -1, [at[0], at[1], at[2] + height / 2], physicsClientId=c)
        p.changeDynamics(
            body, -1, lateralFriction=0.8, spinningFriction=0.002, rollingFriction=0.001, physicsClientId=c
        )
        self.objects[name] = _Object(name, type_, (float(size[0]), float(size[1]), height), body, props)

    # --- stepping and recording -------------------------------------------------------------------

    def _orientation(self) -> list[float]:
        return list(p.getQuaternionFromEuler([self.tilt, 0.0, 0.0]))

    def step(self) -> None:
        c = self.client
        p.changeConstraint(self.drive, list(self.target), self._orientation(), maxForce=3000, physicsClientId=c)
        for j in (0, 1):
            p.setJointMotorControl2(
                self.hand,
                j,
                p.POSITION_CONTROL,
                targetPosition=self.half_open,
                force=_GRIP_FORCE,
                maxVelocity=0.6,
                physicsClientId=c,
            )
        p.stepSimulation(physicsClientId=c)
        self.steps += 1
        self.time = self.steps * DT
        if self.steps % self.every == 0:
            self._record_frame()

    def finger_force(self, name: str | None = None) -> tuple[float, float]:
        """Summed contact normal force of each finger on the objects (or on one object)."""
        forces = [0.0, 0.0]
        for o in self.objects.values():
            if name is not None and o.name != name:
                continue
            for point in p.getContactPoints(self.hand, o.body, physicsClientId=self.client):
                if point[3] in (0, 1):
                    forces[point[3]] += float(point[9])
        return forces[0], forces[1]

    def hand_point(self) -> np.ndarray:
        pos, _ = p.getBasePositionAndOrientation(self.hand, physicsClientId=self.client)
        return np.asarray(pos)

    def aperture(self) -> float:
        return sum(p.getJointState(self.hand, j, physicsClientId=self.client)[0] for j in (0, 1))

    def bottom(self, name: str) -> tuple[np.ndarray, tuple[float, ...]]:
        o = self.objects[name]
        pos, quat = p.getBasePositionAndOrientation(o.body, physicsClientId=self.client)
        rot = np.asarray(p.getMatrixFromQuaternion(quat)).reshape(3, 3)
        return np.asarray(pos) - rot @ np.array([0.0, 0.0, o.size[2] / 2]), quat

    def _record_frame(self) -> None:
        objects = {name: self.bottom(name) for name in self.objects}
        self.frames.append((self.time, self.hand_point(), self.aperture(), sum(self.finger_force()), objects))

    def run(self, seconds: float) -> None:
        for _ in range(max(0, int(round(seconds / DT)))):
            self.step()

    # --- the demonstrator's motions ----------------------------------------------------------------

    def move(self, goal: Sequence[float], kind: str = "linear_move", bulge: float = 0.0) -> None:
        """Move the hand point to goal along a line or an arc bulging up ``bulge`` m (minimum jerk)."""
        p0, p1 = self.target.copy(), np.asarray(goal, float)
        chord = float(np.linalg.norm(p1 - p0))
        if chord < 1e-6:
            return
        centre, length = None, chord
        if kind == "circular_move" and chord > 1e-6:
            mid = (p0 + p1) / 2 + np.array([0.0, 0.0, bulge])
            centre = _circle_centre(p0, mid, p1)
            radius = float(np.linalg.norm(p0 - centre))
            length = radius * 2 * math.asin(min(1.0, chord / (2 * radius)))
            u, w = p0 - centre, mid - centre
            angle_mid = math.acos(float(np.clip(np.dot(u, w) / radius**2, -1, 1)))
            w = w - np.dot(w, u) / np.dot(u, u) * u
            w = w / np.linalg.norm(w) * radius
        duration = max(0.35, length / (self.speed * float(self.rng.uniform(0.8, 1.25))))
        t0 = self.time
        n = int(round(duration / DT))
        for k in range(1, n + 1):
            s = _min_jerk(k / n)
            if centre is not None:
                theta = s * 2 * angle_mid
                self.target = centre + math.cos(theta) * u + math.sin(theta) * w
            else:
                self.target = p0 + s * (p1 - p0)
            self.step()
        self.target = p1
        self.moves.append(DemonstratorMove("right", kind, t0, self.time))

    def grasp(self, name: str) -> float:
        """Close the fingers until both touch the object, then hold it (the grasp constraint)."""
        o = self.objects[name]
        self.half_open = 0.0
        t_contact = None
        for _ in range(int(1.0 / DT)):
            self.step()
            left, right = self.finger_force(name)
            if left > 0 and right > 0:
                t_contact = self.time
                break
        if t_contact is None:
            raise RecordingError(f"the fingers closed without touching {name}; check its grasp height")
        c = self.client
        hand_pos, hand_quat = p.getBasePositionAndOrientation(self.hand, physicsClientId=c)
        obj_pos, obj_quat = p.getBasePositionAndOrientation(o.body, physicsClientId=c)
        inv_pos, inv_quat = p.invertTransform(hand_pos, hand_quat)
        rel_pos, rel_quat = p.multiplyTransforms(inv_pos, inv_quat, obj_pos, obj_quat)
        constraint = p.createConstraint(
            self.hand, -1, o.body, -1, p.JOINT_FIXED, [0, 0, 0], rel_pos, [0, 0, 0], rel_quat, physicsClientId=c
        )
        p.changeConstraint(constraint, maxForce=500, physicsClientId=c)
        self.hold = (name, constraint)
        self.events.append(DemonstratorEvent(t_contact, "right", "grasp", name))
        self.run(float(self.rng.uniform(0.12, 0.25)))  # the grip tightens before the lift
        return t_contact

    def release(self, open_half: float) -> float:
        """Let go of the held object and open the fingers; returns when the fingers left it."""
        if self.hold is None:
            raise RecordingError("release without a held object")
        name, constraint = self.hold
        p.removeConstraint(constraint, physicsClientId=self.client)
        self.hold = None
        self.half_open = open_half
        t_free = None
        for _ in range(int(1.0 / DT)):
            self.step()
            if sum(self.finger_force(name)) == 0.0:
                t_free = self.time
                break
        if t_free is None:
            raise RecordingError(f"the fingers opened but still touch {name}")
        self.events.append(DemonstratorEvent(t_free, "right", "release", name))
        self.run(float(self.rng.uniform(0.1, 0.25)))
        return t_free

    def grasp_height(self, name: str) -> float:
        """Where the fingers close: 0.6 of the height, at least 9 mm up, at most 10 cm (a bottle's body)."""
        return min(max(0.6 * self.objects[name].size[2], 0.009), 0.1)

    def open_half(self, name: str) -> float:
        return min(self.objects[name].size[0] / 2 + 0.025, _MAX_HALF_OPEN)

    def pick(self, name: str) -> float:
        """Open, approach from above (line or arc), lower, grasp, lift (Fig. 2).  Returns the start."""
        start = self.time
        bottom, _ = self.bottom(name)
        point = bottom + np.array([0.0, 0.0, self.grasp_height(name)])
        self.half_open = self.open_half(name)
        kind = "circular_move" if self.rng.random() < 0.5 else "linear_move"
        self.move(point + [0, 0, _LIFT], kind, bulge=float(self.rng.uniform(0.05, 0.12)))
        self.run(float(self.rng.uniform(0.05, 0.2)))
        self.move(point)
        self.grasp(name)
        self.move(point + [0, 0, _LIFT])
        self.run(float(self.rng.uniform(0.1, 0.3)))  # the held object is steadied before transport
        return start

    def place(self, name: str, goal: Sequence[float]) -> None:
        """Transport over the goal (bottom centre), lower to just above it, release, retreat."""
        bottom, _ = self.bottom(name)
        offset = self.target - bottom  # hand point relative to the object's bottom, as held
        point = np.asarray(goal, float) + offset + [0, 0, _DROP]
        kind = "circular_move" if self.rng.random() < 0.6 else "linear_move"
        self.move(point + [0, 0, _LIFT], kind, bulge=float(self.rng.uniform(0.06, 0.15)))
        self.run(float(self.rng.uniform(0.05, 0.2)))
        self.move(point)
        self.release(self.open_half(name))
        self.move(point + [0, 0, _LIFT])

    # --- the trace --------------------------------------------------------------------------------

    def trace(self, name: str, task: str) -> Trace:
        times = np.array([f[0] for f in self.frames])
        hand = HandTrack(
            np.array([f[1] for f in self.frames]),
            np.array([f[2] for f in self.frames]),
            np.array([f[3] for f in self.frames]),
        )
        objects = {
            o: ObjectTrack(
                spec.type,
                spec.size,
                np.array([f[4][o][0] for f in self.frames]),
                np.array([f[4][o][1] for f in self.frames]),
                dict(spec.props),
            )
            for o, spec in self.objects.items()
        }
        return Trace(name, task, self.rate, times, {"right": hand}, objects, dict(_PLACES))

    def record(self) -> DemonstratorRecord:
        return DemonstratorRecord(
            tuple(sorted(self.events, key=lambda e: e.time)),
            tuple(sorted(self.segments, key=lambda s: s.start)),
            tuple(self.moves),
            tuple(self.pours),
        )

    def close(self) -> None:
        p.disconnect(physicsClientId=self.client)


def record_table_setting(
    order: Sequence[str] = ("plate", "saucer", "cup"),
    *,
    seed: int = 0,
    rate: float = 60.0,
    name: str | None = None,
) -> tuple[Trace, DemonstratorRecord]:
    """Record a simulated demonstrator laying the table: plate, saucer, cup on the saucer (seed 001, V.A).

    order: any permutation with the saucer before the cup.  One (right) hand; the objects start in the
    ``storage`` region and go to the ``setting`` region.  Returns the recorded trace (``rate`` Hz,
    rounded to a divisor of the 240 Hz physics) and the demonstrator's own record.
    """
    order = list(order)
    if sorted(order) != ["cup", "plate", "saucer"]:
        raise ValueError(f"order {','.join(order)!r}: the table is set with plate, saucer and cup, each once")
    if order.index("saucer") > order.index("cup"):
        raise ValueError("the cup goes on the saucer: the saucer must be placed before the cup")
    rng = np.random.default_rng(seed)
    sim = _Recorder(rng, rate)
    try:
        j = lambda: rng.uniform(-0.03, 0.03)  # noqa: E731 - a one-line local
        sim.add_object("plate", "Plate", (0.24, 0.24, 0.02), (0.45 + j(), 0.2 + j(), 0.0), 0.4)
        sim.add_object("saucer", "Saucer", (0.14, 0.14, 0.015), (0.55 + j(), 0.42 + j(), 0.0), 0.15)
        sim.add_object("cup", "Cup", (0.08, 0.08, 0.09), (0.5 + j(), 0.55 + j(), 0.0), 0.2)
        goals = {
            "plate": [-0.13 + rng.uniform(-0.02, 0.02), 0.42 + rng.uniform(-0.02, 0.02), 0.0],
            "saucer": [0.14 + rng.uniform(-0.02, 0.02), 0.47 + rng.uniform(-0.02, 0.02), 0.0],
        }
        sim.run(0.3 + float(rng.uniform(0, 0.3)))  # the objects settle; the demonstrator starts
        for obj in order:
            sim.speed = 0.35 * float(rng.uniform(0.85, 1.2))
            start = sim.pick(obj)
            if obj == "cup":
                saucer, _ = sim.bottom("saucer")
                goal = [saucer[0], saucer[1], saucer[2] + sim.objects["saucer"].size[2]]
                label, target = "place_cup_onto_saucer", "saucer"
            else:
                goal, label, target = goals[obj], f"place_{obj}_at_setting", None
            sim.place(obj, goal)
            sim.segments.append(DemonstratorSegment(label, obj, target, "right", start, sim.time))
            sim.run(float(rng.uniform(0.1, 0.6)))
        sim.run(0.5)
        return sim.trace(name or f"record-table-{'-'.join(order)}-{seed}", "set table"), sim.record()
    finally:
        sim.close()


def record_pouring(*, seed: int = 0, rate: float = 60.0, name: str | None = None) -> tuple[Trace, DemonstratorRecord]:
    """Record a simulated demonstrator pouring a glass of water (seed 001, IV): pick the bottle,
    transport it beside the glass, tilt it (mouth over the glass), hold, tilt back, put it back."""
    rng = np.random.default_rng(seed)
    sim = _Recorder(rng, rate)
    try:
        home = [0.5 + rng.uniform(-0.03, 0.03), 0.3, 0.0]
        sim.add_object("bottle", "Bottle", (0.07, 0.07, 0.26), home, 0.6, contains="water")
        glass_at = [0.05 + rng.uniform(-0.03, 0.03), 0.45, 0.0]
        sim.add_object("glass", "Glass", (0.07, 0.07, 0.12), glass_at, 0.25, role="container")
        sim.run(0.3 + float(rng.uniform(0, 0.3)))
        start = sim.pick("bottle")
        glass, _ = sim.bottom("glass")
        pour_at = glass + np.array([0.0, -0.10, sim.objects["glass"].size[2] + 0.12])
        sim.move(pour_at, "circular_move", bulge=float(rng.uniform(0.05, 0.1)))
        t0 = sim.time
        angle = -math.radians(float(rng.uniform(100, 120)))  # negative about x: the mouth tips to +y
        tilt_time = float(rng.uniform(0.9, 1.4))
        _tilt_in_place(sim, angle, tilt_time)
        sim.run(float(rng.uniform(0.8, 1.5)))
        _tilt_in_place(sim, 0.0, tilt_time)
        sim.pours.append((t0, sim.time, "bottle", "glass"))
        sim.place("bottle", home)
        sim.segments.append(DemonstratorSegment("pour_bottle_into_glass", "bottle", "glass", "right", start, sim.time))
        sim.run(0.5)
        return sim.trace(name or f"record-pour-{seed}", "pour a glass of water"), sim.record()
    finally:
        sim.close()


def _tilt_in_place(sim: _Recorder, angle: float, seconds: float) -> None:
    """Rotate the hand (and what it holds) about the world x axis through the hand point."""
    a0 = sim.tilt
    n = int(round(seconds / DT))
    for k in range(1, n + 1):
        sim.tilt = a0 + _min_jerk(k / n) * (angle - a0)
        sim.step()
