"""Grasping and the manipulation skills built on it: pick, place, pour, cut, press, stir
(working food with a tool's end -- peel, spread, mash -- is :mod:`executor.working`).

Seed 000, 3.4: several grasp poses per tool with priorities (Fig. 14); the executor perceives the tool,
takes the highest-priority grasp pose whose IK solves without collision, then plans with RRT-Connect.
An object counts as held only after both fingers touch it; a fixed constraint then keeps it in the hand
until it is released.

Skills are generators: they plan (IK, RRT-Connect) when they run and yield actions (:class:`Move`,
:class:`Fingers`, :class:`Wait`) that the scheduler in :mod:`executor.run` carries out in the physics
simulation, interleaving the actions of both arms so that they move at the same time.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pybullet as p

from executor.effects import crack, cut_in_half, in_container, season, switch_stove
from executor.failures import (
    ArmInTheWay,
    EffectFailed,
    GraspFailed,
    IKUnsolvable,
    MotionPlanningFailed,
    NoCollisionFreeGrasp,
    ObjectDropped,
    ObjectNotPerceived,
    UnsupportedMotion,
)
from executor.motion import (
    CollisionChecker,
    PlanStats,
    Trajectory,
    cartesian_path,
    compose,
    interpolate_poses,
    invert,
    offset,
    plan_path,
    solve_ik,
    time_parameterise,
)
from executor.observe import support_of
from executor.perception import perceive_object
from executor.world import FINGERS, HOME, Pose, World
from kb.props import FINGERS_OPEN, GraspPose

#: ``marker`` of a perception record whose pose came from the scene (a fixed appliance, marker occluded)
FROM_SCENE = -2
#: degrees a container carried with something in it may tilt on the way (:meth:`Skills.goto`)
UPRIGHT = 30.0
#: simulated seconds an arm waits, at most, for the other arm to leave the pose it must reach
ARM_WAIT = 25.0


def arms_moved(world: World, before: dict[str, tuple[float, ...]]) -> bool:
    """Whether some arm of ``before`` (hand -> joint configuration) has moved since, by 0.05 rad in some
    joint: only then is a pose it blocked worth trying again (the same world gives the same answer)."""
    return any(float(np.max(np.abs(np.subtract(world.arm_q(h), q)))) > 0.05 for h, q in before.items())

__all__ = ["ARM_WAIT", "FROM_SCENE", "Drive", "Move", "Fingers", "Wait", "Skills", "choose_grasp", "grasp_world_pose"]


@dataclass
class Move:
    """Follow a trajectory; ``replan`` rebuilds it from the arm's current state (after waiting)."""

    traj: Trajectory
    replan: Callable[[], Trajectory] | None = None


@dataclass
class Fingers:
    hand: str
    width: float
    seconds: float = 0.6
    force: float = 40.0


@dataclass
class Wait:
    seconds: float


@dataclass
class Drive:
    """Drive the mobile platform along the table's edge until its centre stands at ``x`` (seed 002,
    VI.B), at the platform's speed; the arms ride on it as they are."""

    x: float


Action = Move | Fingers | Wait | Drive
SkillGen = Generator[Action, Any, Any]


def grasp_world_pose(obj_pose: Pose, grasp: GraspPose) -> Pose:
    """The grasp point's world pose for an object pose and a grasp pose in the object frame."""
    q = p.getQuaternionFromEuler(tuple(math.radians(a) for a in grasp.rpy))
    return compose(obj_pose, (grasp.at, tuple(q)))  # type: ignore[arg-type]


def choose_grasp(
    world: World,
    hand: str,
    name: str,
    obj_pose: Pose,
    *,
    unit: str | None = None,
    rng: np.random.Generator | None = None,
    held: str | None = None,
    approach: float = 0.1,
    rejected: list[str] | None = None,
) -> tuple[GraspPose, tuple[float, ...], tuple[float, ...], Pose]:
    """Highest-priority grasp pose whose IK solves and is collision free (seed 000, 3.4).

    Returns the grasp, the pre-grasp and grasp configurations and the grasp pose.  Raises
    NoCollisionFreeGrasp (some IK solved, all collided) or IKUnsolvable (no IK at all).  The poses
    passed over are appended to ``rejected`` with the reason (``bowl:g0(p5): pre-grasp: arm touches x``).
    """
    rejected = rejected if rejected is not None else []
    first = len(rejected)
    spec = world.bodies[name].spec
    support = support_of(world, world.bodies[name].id)
    allow = {name} | ({support} if support else set()) | {"table"}
    touch = CollisionChecker(world, hand, allow=allow, held=held)
    free = CollisionChecker(world, hand, held=held)
    any_ik = False
    for g in spec.grasps_by_priority():
        pose = grasp_world_pose(obj_pose, g)
        pre = offset(pose, dz=approach)
        q_pre = solve_ik(world, hand, pre, HOME, checker=free, rng=rng)
        if q_pre is None:
            free_q = solve_ik(world, hand, pre, HOME, rng=rng, restarts=2)
            any_ik = any_ik or free_q is not None
            why = free.why(free_q) if free_q is not None else "out of reach"
            rejected.append(f"{name}:{g.label}: pre-grasp: {why}")
            continue
        any_ik = True
        # the straight descent the pick makes (IK step by step from the pre-grasp) decides: IK of the
        # grasp pose alone may land on another branch of the arm, or on one the descent cannot follow;
        # the planning twin's fingers open as the pick opens them before it comes down
        with _twin_fingers(world, hand, g.opening):
            try:
                q_grasp = cartesian_path(world, hand, q_pre, interpolate_poses(pre, pose, 0.01), checker=touch)[-1]
            except IKUnsolvable as exc:
                rejected.append(f"{name}:{g.label}: grasp: no collision-free straight descent from the pre-grasp"
                                + (f" ({exc.why})" if exc.why else ""))
                continue
        hit = _approach_hits(world, hand, name, pose, q_grasp, approach, held, allow, g.opening)
        if hit:
            rejected.append(f"{name}:{g.label}: approach: {hit}")
            continue
        return g, q_pre, q_grasp, pose
    if any_ik:
        why = "; ".join(r.removeprefix(f"{name}:") for r in rejected[first:])
        raise NoCollisionFreeGrasp(
            f"every grasp pose of {name} for the {hand} hand is in collision ({why})", unit=unit, obj=name
        )
    raise IKUnsolvable(f"no grasp pose of {name} is reachable by the {hand} hand", unit=unit, obj=name)


def _near_box(point: tuple[float, float, float], box: tuple[np.ndarray, np.ndarray], margin: float) -> bool:
    """Whether a point lies within ``margin`` of an axis-aligned box."""
    lo, hi = box
    return all(lo[i] - margin <= point[i] <= hi[i] + margin for i in range(3))


def _approach_hits(
    world: World,
    hand: str,
    name: str,
    pose: Pose,
    q_grasp: tuple[float, ...],
    approach: float,
    held: str | None,
    allow: set[str],
    opening: float = FINGERS_OPEN,
) -> str:
    """What the open hand hits on its way down to a grasp pose, above the pose itself ("" if nothing).

    The descent onto a grasp may touch the support and the table but not the object itself: a finger
    landing on a cup's marker plate tips the cup over in the hand.  The planning twin's fingers are
    opened as they are in the descent (``opening``, the grasp's); checked 2 to 8 cm above the grasp pose.
    """
    snug = CollisionChecker(world, hand, allow=allow - {name}, held=held, margin=0.001)
    q = q_grasp
    with _twin_fingers(world, hand, opening):  # after the checker copied the simulation into the twin
        for k in (1, 2, 3, 4):
            q_k = solve_ik(world, hand, offset(pose, dz=approach * k / 5), q, restarts=0)
            if q_k is None:
                continue
            q = q_k
            if not snug.valid(q_k):
                return snug.why(q_k)
    return ""


@contextmanager
def _twin_fingers(world: World, hand: str, width: float) -> Iterator[None]:
    """The planning twin's fingers of ``hand`` opened to ``width`` (the gripper's opening, m) meanwhile."""
    from executor.world import FINGERS

    twin = world.arms[hand].twin
    saved = [p.getJointState(twin, j, physicsClientId=world.plan)[0] for j in FINGERS]
    try:
        for j in FINGERS:
            p.resetJointState(twin, j, width / 2, physicsClientId=world.plan)
        yield
    finally:
        for j, v in zip(FINGERS, saved, strict=True):
            p.resetJointState(twin, j, v, physicsClientId=world.plan)


def _turned_box(footprint: tuple[float, float, float, float], yaw: float) -> tuple[float, float, float, float]:
    """A footprint (xmin, xmax, ymin, ymax in the object frame) turned by ``yaw``, as the axis-aligned
    box that holds it: its centre's offset from the object's origin and its half extents."""
    x0, x1, y0, y1 = footprint
    c, s = math.cos(yaw), math.sin(yaw)
    hx = (x1 - x0) / 2 * abs(c) + (y1 - y0) / 2 * abs(s)
    hy = (x1 - x0) / 2 * abs(s) + (y1 - y0) / 2 * abs(c)
    return (x0 + x1) / 2 * c - (y0 + y1) / 2 * s, (x0 + x1) / 2 * s + (y0 + y1) / 2 * c, hx, hy


@dataclass(frozen=True)
class Spot:
    """Where a held object may be put down: its frame's pose, and on a place the box it then takes
    (centre x, y and half extents; None on another object's support), reserved while it goes there."""

    pose: Pose
    footprint: tuple[float, float, float, float] | None = None


@dataclass
class Skills:
    """The robot's skills in one world; planning statistics and the grasps used are recorded."""

    world: World
    seed: int = 0
    time_limit: float = 1.0
    attempts: int = 3
    speed: float = 0.6
    stats: PlanStats = field(default_factory=PlanStats)
    grasps: dict[str, dict[str, str]] = field(default_factory=dict)
    unit_planning: dict[str, float] = field(default_factory=dict)
    pours: dict[str, dict[str, Any]] = field(default_factory=dict)
    rejected: dict[str, list[str]] = field(default_factory=dict)
    perceived: dict[str, dict[str, float]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.seed)
        self.queries = 0
        self.known: dict[str, tuple[float, float, float]] = {}
        # object -> where it stood when it was last picked up, as perceived
        self.picked: dict[str, Pose] = {}

    # --- primitives ---------------------------------------------------------------------------------

    def _timed(self, unit: str, fn: Callable[[], Any]) -> Any:
        import time

        t0 = time.perf_counter()
        try:
            return fn()
        finally:
            self.unit_planning[unit] = self.unit_planning.get(unit, 0.0) + time.perf_counter() - t0

    def held(self, hand: str) -> str | None:
        hold = self.world.holds.get(hand)
        return hold.name if hold else None

    def perceive(self, name: str, unit: str) -> Pose:
        from executor.perception import default_cameras, head_camera

        # look first with the camera over where the object was last seen (or stands in the scene)
        at = self._believed_at(name)
        x = at[0]
        cams = sorted(default_cameras(), key=lambda c: abs(c.target[0] - x))
        head = head_camera(self.world, at)  # a mobile robot's own camera: when neither scene camera sees it
        det = (perceive_object(self.world, name, cams[:1]) or perceive_object(self.world, name, cams[1:])
               or (perceive_object(self.world, name, (head,)) if head is not None else None))
        if det is not None:
            self.known[name] = det.pose[0]
            pose, marker = det.pose, det.marker
        elif name in self.world.fixed_poses:
            # A fixed-base appliance (the stove is fixed to the table, not a movable prop) keeps the
            # pose the scene gives it: when an arm occludes its marker in every camera, use that pose.
            pose, marker = self.world.fixed_poses[name], FROM_SCENE
        else:
            raise ObjectNotPerceived(f"no camera sees {name}", unit=unit, obj=name)
        true_pos, true_orn = self.world.pose(name)
        d = abs(float(np.dot(true_orn, pose[1])))
        self.perceived[f"{unit}:{name}"] = {
            "error_cm": round(100 * math.dist(true_pos, pose[0]), 3),
            "error_deg": round(math.degrees(2 * math.acos(min(1.0, d))), 2),
            "marker": marker,
        }
        return pose

    def _believed_at(self, name: str) -> tuple[float, float, float]:
        """Where the robot believes an object is: where it was last seen, else where the scene lays it
        (a piece of a cut food where its whole was; the table's middle for an object the scene lacks)."""
        seen = self.known.get(name)
        if seen is not None:
            return seen
        base = name.split("#")[0]
        x, y = self.world.scene.position(base) if base in {o.name for o in self.world.scene.objects} else (0.0, 0.0)
        return x, y, 0.0

    def goto(
        self, hand: str, q_goal: tuple[float, ...], unit: str, *, allow: set[str] | None = None
    ) -> SkillGen:
        """RRT-Connect to a configuration with whatever the hand holds (seed 000, 3.4).

        A held container with something in it (a liquid's particles, cut pieces) is kept within
        UPRIGHT degrees of upright all the way, when the start and the goal have it so and such a
        path is found; a joint-space path is otherwise free to tip it over and spill it on the way."""
        held = self.held(hand)
        upright = UPRIGHT if held is not None and self._carried_in(held) else None

        def plan() -> Trajectory:
            if upright is not None:
                try:
                    return _plan(upright)
                except MotionPlanningFailed:
                    pass
            return _plan(None)

        def _plan(tilt: float | None) -> Trajectory:
            self.queries += 1
            checker = CollisionChecker(self.world, hand, held=held, allow=allow or (), upright=tilt)
            start = self.world.arm_q(hand)
            if tilt is not None and not (checker.valid(start) and checker.valid(q_goal)):
                raise MotionPlanningFailed("the start or the goal is not upright", unit=unit)
            prefix = self._back_off(hand, held, checker, start, unit) if not checker.valid(start) else []
            path = plan_path(
                checker,
                prefix[-1] if prefix else start,
                q_goal,
                seed=self.seed * 1000 + self.queries,
                time_limit=self.time_limit,
                attempts=self.attempts if tilt is None else 1,  # upright: one try, then without the bound
                stats=self.stats,
                unit=unit,
            )
            path = prefix[:-1] + path
            return time_parameterise(hand, path, self.world.arms[hand].max_velocity, speed=self.speed)

        traj = yield from self.until_free(hand, unit, plan)
        yield Move(traj, replan=lambda: self._timed(unit, plan))

    def _back_off(
        self, hand: str, held: str | None, checker: CollisionChecker, start: tuple[float, ...], unit: str
    ) -> list[tuple[float, ...]]:
        """Joint waypoints retreating from what the start configuration touches (seed 000, 3.4).

        A hand that has just let go of (or pressed against) a prop may start touching it, a perturbed
        prop may lean on the resting arm, and the other arm may have stopped within the safety margin;
        RRT-Connect needs a collision-free start.  When the start is in collision only with props or
        within the margin of the other arm (not touching it, the table or itself), retreat in 1 cm steps
        (straight up, back towards the arm's base, or both; up to 12 cm), touching those props only and
        never the other arm, to the first configuration the full check accepts.  Returns [] when no
        such retreat exists (planning then reports the start in collision).
        """
        w = self.world
        props = {n for n in w.bodies if n != held}
        loose = CollisionChecker(w, hand, held=held, allow=props, margin=0.0)
        loose.others = []  # the other arm: only actual contact is refused, below
        others = [a.twin for h, a in w.arms.items() if h != hand]

        def ok(q: tuple[float, ...]) -> bool:
            if not loose.valid(q):
                return False
            return not any(p.getClosestPoints(loose.arm.twin, o, 0.0, physicsClientId=w.plan) for o in others)

        if not ok(start):
            return []
        ee = w.ee_pose(hand)
        base = w.arms[hand].base
        dx, dy = base[0] - ee[0][0], base[1] - ee[0][1]
        n = math.hypot(dx, dy) or 1.0
        dirs = ((0.0, 0.0, 1.0), (dx / n, dy / n, 0.0), (0.7 * dx / n, 0.7 * dy / n, 0.7))
        for d in dirs:
            for dist in (0.02, 0.04, 0.06, 0.09, 0.12):
                goal = offset(ee, dx=d[0] * dist, dy=d[1] * dist, dz=d[2] * dist)
                try:
                    path = cartesian_path(w, hand, start, interpolate_poses(ee, goal, 0.01), unit=unit)
                except IKUnsolvable:
                    break
                if not all(ok(q) for q in path[1:]):
                    break
                if checker.valid(path[-1]):
                    return path
        return []

    def straight(
        self,
        hand: str,
        poses: list[Pose],
        unit: str,
        *,
        allow: set[str],
        speed: float = 0.25,
        check: bool = True,
    ) -> SkillGen:
        """A straight-line (Cartesian) motion of the grasp point through ``poses``.  One that the other
        arm stands in the way of waits for it to move on and is planned again (:meth:`until_free`; seed
        000, 3.3: the two hands share the work space, as two arms setting things out there at once)."""
        held = self.held(hand)

        def plan() -> Trajectory:
            checker = CollisionChecker(self.world, hand, held=held, allow=allow) if check else None
            path = cartesian_path(self.world, hand, self.world.arm_q(hand), poses, checker=checker, unit=unit)
            return time_parameterise(hand, path, self.world.arms[hand].max_velocity, speed=speed)

        try:
            traj = self._timed(unit, plan)
        except IKUnsolvable as e:
            if "other arm" not in (e.why or ""):
                raise
            traj = yield from self.until_free(hand, unit, plan)
        yield Move(traj)

    def go_home(self, hand: str, unit: str) -> SkillGen:
        """To HOME; holding a container with something in it, to where HOME holds the hand, the
        container kept upright (at HOME the fingers point down: a cup held from the side would
        lie on its side there and spill)."""
        yield from self.goto(hand, self._home_holding(hand), unit)

    def _home_holding(self, hand: str) -> tuple[float, ...]:
        held = self.held(hand)
        if held is None or not self._carried_in(held):
            return HOME
        w = self.world
        checker = CollisionChecker(w, hand, held=held, upright=UPRIGHT)
        if checker.valid(HOME):
            return HOME
        checker.set_q(hand, HOME)
        at_home = (checker.ee()[0], w.ee_pose(hand)[1])  # the hand's orientation now: the container upright
        q = solve_ik(w, hand, at_home, HOME, checker=checker, rng=self.rng)
        return q if q is not None else HOME

    def come_within_reach(self, hand: str, name: str, unit: str) -> SkillGen:
        """On a mobile robot, drive to where the arm stands ``standoff`` from ``name`` (a place's centre,
        an object where it was last seen, else where the scene lays it), the arm folded home first as
        safe_arm_before_drive folds it in a program (seed 002, IV.C and VI.B); a fixed robot stays.

        Only a platform under one arm drives here: under two, the other arm's unit would be carried off
        in the middle of its motion."""
        w = self.world
        if w.robot.platform is None:
            return
        if len(w.arms) > 1:
            raise UnsupportedMotion(f"the platform of {w.robot.name} carries {len(w.arms)} arms; plans drive "
                                    "a platform under one arm only", unit=unit)
        at = w.scene.places[name].center if name in w.scene.places else self._believed_at(name)[:2]
        goal = w.stand_for(at)
        if abs(goal - w.platform_x) < 0.02:
            return
        yield from self.go_home(hand, unit)
        yield Drive(goal)
        held = self.held(hand)
        if held is not None:
            self.check_held(hand, held, unit)

    def look_again_from_home(self, hand: str, unit: str, look: Callable[[], Any]) -> Generator[Any, Any, Any]:
        """``look()`` (a perception), and if no camera sees the object, again with the arm home:
        the arm and what it carries can hide an object from the cameras (seed 000, 3.4: poses from
        the markers, so a hidden marker is no pose)."""
        try:
            return look()
        except ObjectNotPerceived:
            yield from self.go_home(hand, unit)
            return look()

    def check_held(self, hand: str, name: str, unit: str) -> None:
        """Detect a dropped object: the fingers must still touch it and it must be near the hand."""
        w = self.world
        if w.holds.get(hand) is None or w.holds[hand].name != name:
            raise ObjectDropped(f"{name} is no longer in the {hand} hand", unit=unit, obj=name)
        expected = compose(w.ee_pose(hand), w.holds[hand].in_ee)
        dist = math.dist(expected[0], w.pose(name)[0])
        fingers = w.finger_contacts(hand, name)
        if dist > 0.03 or not any(fingers):
            w.detach(hand)
            raise ObjectDropped(f"{name} slipped out of the {hand} hand", unit=unit, obj=name)

    def _other_away(self, hand: str) -> bool:
        """Whether the other arm is away from its home configuration (so it may be in the way)."""
        for h in self.world.arms:
            if h != hand and float(np.max(np.abs(np.subtract(self.world.arm_q(h), HOME)))) > 0.05:
                return True
        return False

    def until_free(self, hand: str, unit: str, fn: Callable[[], Any], timeout: float = ARM_WAIT) -> Any:
        """Solve ``fn`` (grasp choice, IK or a path); while it fails and the other arm is away, wait and retry.

        Seed 000, 3.3: two hands share the work space; a pose blocked by the other arm is free again
        once that arm has gone on.  It is tried again only once the other arm has moved (by 0.05 rad
        in some joint; checked every 0.25 s): the same world would give the same answer.  Up to
        ``timeout`` simulated seconds.
        """
        w = self.world
        end = w.time + timeout
        while True:
            try:
                return self._timed(unit, fn)
            except (IKUnsolvable, NoCollisionFreeGrasp, ArmInTheWay):
                if not self._other_away(hand) or w.time > end:
                    raise
            others = {h: w.arm_q(h) for h in w.arms if h != hand}
            yield Wait(0.5)
            while w.time <= end and not arms_moved(w, others):
                yield Wait(0.25)

    # --- skills --------------------------------------------------------------------------------------

    def pick(self, hand: str, name: str, unit: str, *, lift: float = 0.12) -> SkillGen:
        """Perceive, choose a grasp by priority, approach, close, verify both fingers, lift."""
        w = self.world
        yield from self.come_within_reach(hand, name, unit)
        pose = self.perceive(name, unit)
        rejected: list[str] = []
        grasp, q_pre, q_grasp, gpose = yield from self.until_free(
            hand,
            unit,
            lambda: choose_grasp(
                w, hand, name, pose, unit=unit, rng=self.rng, held=self.held(hand), rejected=rejected
            ),
        )
        self.grasps.setdefault(unit, {})[hand] = f"{name}:{grasp.label}"
        self.picked[name] = pose
        self.rejected.setdefault(unit, []).extend(rejected)
        yield Fingers(hand, grasp.opening, 0.3)
        yield from self.goto(hand, q_pre, unit)
        support = support_of(w, w.bodies[name].id)
        allow = {name, "table"} | ({support} if support else set())
        yield from self.straight(
            hand, interpolate_poses(offset(gpose, dz=0.1), gpose, 0.01), unit, allow=allow
        )
        yield Fingers(hand, 0.0, 0.7)
        left, right = w.finger_contacts(hand, name)
        if not (left and right):
            raise GraspFailed(
                f"{name}: fingers of the {hand} hand touch it: {left}, {right}", unit=unit, obj=name
            )
        hold = w.attach(hand, name, grasp.label)
        # plan with the perceived relation of object and hand, not the simulator's
        hold.in_ee = compose(invert(gpose), pose)
        hold.contents = tuple(self._carried_in(name))  # grasped upright: what is in it now stays in
        if lift > 0:
            up = interpolate_poses(w.ee_pose(hand), offset(w.ee_pose(hand), dz=lift), 0.02)
            yield from self.straight(hand, up, unit, allow=allow | {"table"}, check=False)
            self.check_held(hand, name, unit)

    def reach_down(
        self, hand: str, goal: Pose, dzs: Sequence[float], checker: CollisionChecker, down: CollisionChecker,
        unit: str, what: str,
    ) -> tuple[float, ...]:
        """A configuration ``dz`` above ``goal`` (the first of ``dzs`` that works) from which the
        straight descent to it exists; IK from near a joint limit may have none, so it is seeded
        from HOME, the arm's configuration and random ones in turn."""
        w = self.world
        arm = w.arms[hand]
        seeds = [HOME, w.arm_q(hand)] + [tuple(self.rng.uniform(arm.lower, arm.upper)) for _ in range(8)]
        for dz in dzs:
            for seed in seeds:
                q = solve_ik(w, hand, offset(goal, dz=dz), seed, checker=checker, restarts=0)
                if q is None:
                    continue
                try:
                    cartesian_path(w, hand, q, interpolate_poses(offset(goal, dz=dz), goal, 0.01), checker=down)
                except IKUnsolvable:
                    continue
                return q
        raise IKUnsolvable(
            f"cannot reach above {what} with the {hand} hand (or not straight down from there)", unit=unit, obj=what
        )

    def reach_spot(
        self, hand: str, spots: Sequence[Spot], allow: set[str], unit: str
    ) -> tuple[tuple[float, ...], Spot, Pose]:
        """The first of ``spots`` that the held object can be lowered onto (:meth:`reach_down`):
        the configuration above it, the spot, and the hand's pose there."""
        w = self.world
        hold = w.holds[hand]
        checker = CollisionChecker(w, hand, held=hold.name)
        down = CollisionChecker(w, hand, held=hold.name, allow=allow)
        for spot in spots:
            ee_goal = compose(spot.pose, invert(hold.in_ee))
            try:
                q = self.reach_down(hand, offset(ee_goal, dz=0.008), (0.112, 0.072, 0.042), checker, down, unit,
                                    hold.name)
            except IKUnsolvable:
                continue
            return q, spot, ee_goal
        where = "the spot" if len(spots) == 1 else f"any of {len(spots)} free spots"
        raise IKUnsolvable(
            f"cannot reach above {where} for {hold.name} with the {hand} hand (or not straight down from there)",
            unit=unit, obj=hold.name,
        )

    def place_at(
        self, hand: str, spots: Sequence[Spot], unit: str, *, onto: str | None, retreat: bool = True
    ) -> SkillGen:
        """Put the held object down with its frame at the first of ``spots`` (in order of
        preference) that the arm reaches above and straight down from.

        Seed 000, 4.2: a place is a region, not a point; a spot the arm cannot come down on with the
        grasp it holds gives way to the next free one (or the object turned on it), so that a
        plan's place is not lost for one awkward pose."""
        w = self.world
        hold = w.holds[hand]
        name = hold.name
        allow = {"table"} | ({onto} if onto else set()) | set(self.contents(onto))
        q_pre, spot, ee_goal = yield from self.until_free(
            hand, unit, lambda: self.reach_spot(hand, spots, allow, unit)
        )
        if spot.footprint is not None:  # the spot is taken while the object goes there
            w.reserved[name] = spot.footprint
        yield from self.goto(hand, q_pre, unit)
        self.check_held(hand, name, unit)
        down = interpolate_poses(w.ee_pose(hand), offset(ee_goal, dz=0.008), 0.01)
        yield from self.straight(hand, down, unit, allow=allow)
        self.check_held(hand, name, unit)
        yield from self._open_hand(hand, name, 0.5)
        self.known[name] = spot.pose[0]  # where it was put: a mobile robot comes back to it there
        yield Wait(0.3)
        try:
            if retreat:
                up = interpolate_poses(w.ee_pose(hand), offset(w.ee_pose(hand), dz=0.1), 0.02)
                yield from self.straight(hand, up, unit, allow=allow | {name}, check=False)
        finally:
            w.finger_collisions(hand, name, True)

    def _open_hand(self, hand: str, name: str | None, seconds: float) -> SkillGen:
        """Open the hand and let go of the held object (the constraint is removed).

        Fingers that a PyBullet contact lock keeps shut on the object (see ``World.fingers_stuck``)
        stop colliding with it until the hand has retreated, as the fingers of a real gripper open.
        """
        w = self.world
        yield Fingers(hand, 0.08, seconds)
        w.detach(hand)
        if name is not None and w.fingers_stuck(hand, name):
            w.finger_collisions(hand, name, False)
            yield Wait(0.2)

    def contents(self, container: str | None) -> list[str]:
        """What lies in a container now (the potato in the bowl); nothing for None."""
        if container is None:
            return []
        w = self.world
        return [n for n, b in w.bodies.items() if n != container and in_container(w, b.id, container)]

    def spot_on(self, name: str, target: str, unit: str) -> tuple[list[Spot], str | None]:
        """Where an object goes: the support spot of a target object, or the free spots of a place
        in order of preference (:meth:`free_spots`)."""
        w = self.world
        yaw = p.getEulerFromQuaternion(w.pose(name)[1])[2]
        if target in w.scene.places:
            # a place with a fixed appliance that things stand on (the stove): put it on the appliance
            for obj in w.scene.objects:
                b = w.bodies.get(obj.name)
                if (
                    obj.place == target
                    and b is not None
                    and b.spec.fixed
                    and b.spec.support
                    and obj.name != name
                ):
                    target = obj.name
                    break
        if target in w.bodies:
            tpose = self.perceive(target, unit) if w.bodies[target].spec.marker else w.pose(target)
            spec = w.bodies[target].spec
            sx, sy, sz = spec.support or (0.0, 0.0, spec.height)
            at = compose(tpose, ((sx, sy, sz + 0.004), (0, 0, 0, 1)))
            tyaw = p.getEulerFromQuaternion(tpose[1])[2]
            keep = yaw if w.bodies[name].spec.kind != "food" else tyaw
            return [Spot((at[0], tuple(p.getQuaternionFromEuler((0, 0, keep)))))], target  # type: ignore[arg-type]
        if target in w.scene.places:
            spots = self.free_spots(name, target, yaw)
            if not spots:
                raise EffectFailed(f"no free spot for {name} in {target}", obj=name)
            return spots, None
        raise EffectFailed(f"{target!r} is neither an object nor a place of the scene", unit=unit, obj=name)

    def free_spots(
        self, name: str, place: str, yaw: float, count: int = 10, side: str | None = None
    ) -> list[Spot]:
        """Free spots of a place for an object, up to ``count``: the nearest to the place's centre on
        the acting side (``side``'s, else the holding hand's) first, as the object lies (``yaw``), and,
        taking turns with the further ones, the nearest with the object turned a quarter or half
        round -- where the arm cannot come down with its grasp, a turn of the object often lets it."""
        w = self.world
        region = w.scene.places[place]
        footprint = self._footprint_in_hand(name)
        boxes = []
        for other, b in w.bodies.items():
            if other == name or w.holder_of(other) is not None:
                continue
            (ox, oy, _), oorn = w.pose(other)
            dx, dy, ohx, ohy = _turned_box(b.spec.footprint(), p.getEulerFromQuaternion(oorn)[2])
            boxes.append((ox + dx, oy + dy, ohx, ohy))
        boxes += [box for other, box in w.reserved.items() if other != name]
        (cx, cy), (sw, sd) = region.center, region.size
        prefer = (cx + (-1.0 if (side or w.holder_of(name)) == "left" else 1.0) * sw / 4, cy)
        found: list[tuple[int, int, Spot]] = []
        for order, (turn, later) in enumerate(((0.0, 0), (math.pi / 2, 1), (-math.pi / 2, 1), (math.pi, 2))):
            at_yaw = yaw + turn
            off_x, off_y, hx, hy = _turned_box(footprint, at_yaw)
            free: list[tuple[float, float, float]] = []
            for i in range(-12, 13):
                for j in range(-12, 13):
                    x, y = cx + i * 0.02, cy + j * 0.02
                    bx, by = x + off_x, y + off_y
                    if abs(x - cx) > sw / 2 + 0.05 or abs(y - cy) > sd / 2 + 0.05:
                        continue
                    if any(
                        abs(bx - ox) < hx + ohx + 0.02 and abs(by - oy) < hy + ohy + 0.02
                        for ox, oy, ohx, ohy in boxes
                    ):
                        continue
                    free.append((math.hypot(x - prefer[0], y - prefer[1]), x, y))
            # the nearest few, at least 6 cm apart: a spot the arm cannot reach has near ones it cannot either
            kept: list[tuple[float, float, float]] = []
            for d, x, y in sorted(free):
                if all(math.hypot(x - kx, y - ky) >= 0.06 for _, kx, ky in kept):
                    kept.append((d, x, y))
                if len(kept) == count:
                    break
            orn = tuple(p.getQuaternionFromEuler((0, 0, at_yaw)))
            found += [(rank + later, order, Spot(((x, y, 0.001), orn), (x + off_x, y + off_y, hx, hy)))  # type: ignore[arg-type]
                      for rank, (_, x, y) in enumerate(kept)]
        found.sort(key=lambda item: item[:2])
        return [spot for _, _, spot in found[:count]]

    def _footprint_in_hand(self, name: str) -> tuple[float, float, float, float]:
        """An object's footprint in its frame (xmin, xmax, ymin, ymax), and, while a hand holds it, the
        fingers' around it: a spot beside another food must leave room for the fingers that come down
        with it (a pat of butter is narrower than the fingers holding it)."""
        w = self.world
        x0, x1, y0, y1 = w.bodies[name].spec.footprint()
        hand = w.holder_of(name)
        if hand is None:
            return x0, x1, y0, y1
        inv = p.invertTransform(*w.pose(name))
        for j in FINGERS:
            lo, hi = p.getAABB(w.arms[hand].body, j, physicsClientId=w.sim)
            for corner in ((a, b, c) for a in (lo[0], hi[0]) for b in (lo[1], hi[1]) for c in (lo[2], hi[2])):
                x, y, _ = p.multiplyTransforms(*inv, corner, (0, 0, 0, 1))[0]
                x0, x1, y0, y1 = min(x0, x), max(x1, x), min(y0, y), max(y1, y)
        return x0, x1, y0, y1

    def pick_and_place(self, hand: str, name: str, target: str, unit: str) -> SkillGen:
        """PickAndPlace (seed 000, 4.2): pick an object and put it on a place or into/onto an object."""
        if self.held(hand) != name:
            yield from self.pick(hand, name, unit)
        yield from self.come_within_reach(hand, target, unit)
        spot, onto = yield from self.look_again_from_home(hand, unit, lambda: self.spot_on(name, target, unit))
        yield from self.place_at(hand, spot, unit, onto=onto)
        self.world.reserved.pop(name, None)
        yield from self.go_home(hand, unit)

    def hand_over(self, giver: str, receiver: str, name: str, unit: str) -> SkillGen:
        """HandOver (kb/units/sub/hand_over.lp): the giver's tool goes to the receiving hand, through
        the work space between the arms: the giver sets it down on the receiver's side and goes home,
        the receiver picks it up and holds it ready (as Grasp does).  A handover in the air needs a
        second grasp pose on the handle that the giver's fingers leave free; the props give most
        tools one (seed 000, 4.1: one grasp pose for the knife)."""
        w = self.world
        if self.held(giver) == name:
            yaw = p.getEulerFromQuaternion(w.pose(name)[1])[2]
            between = "work_space" if "work_space" in w.scene.places else w.scene.object(name).place
            spots = self.free_spots(name, between, yaw, side=receiver)
            yield from self.place_at(giver, spots, unit, onto=None)
            w.reserved.pop(name, None)
            yield from self.go_home(giver, unit)
        yield from self.grasp(receiver, name, unit)

    def crack(self, hand: str, egg: str, target: str, unit: str) -> SkillGen:
        """Crack (kb/units/main/crack.lp): take the egg, carry it over the target container and let it
        in; once it lies in the target it is cracked (:func:`executor.effects.crack`).  The tap on the
        rim that breaks the shell is not simulated: a shell and its contents stay one body."""
        yield from self.pick_and_place(hand, egg, target, unit)
        if not self._on_or_in(egg, target):
            raise EffectFailed(f"{egg} did not land in {target}, so it was not cracked into it", unit=unit, obj=egg)
        crack(self.world, egg)

    def season(self, hand: str, shaker: str, target: str, unit: str, *, shakes: int = 3) -> SkillGen:
        """Season (kb/units/main/season.lp): take the shaker, hold it upright above the food (or the
        dish), shake it up and down, and put it back where it stood; the target is then seasoned
        (:func:`executor.effects.season`) if the shaker was over it.  The grains are not simulated."""
        w = self.world
        contents = self._carried_in(shaker)
        if self.held(hand) != shaker:
            yield from self.pick(hand, shaker, unit, lift=0.1)
        yield from self.come_within_reach(hand, target, unit)
        tpose = yield from self.look_again_from_home(hand, unit, lambda: self.perceive(target, unit))
        top = tpose[0][2] + w.bodies[target].spec.height if target in w.bodies else tpose[0][2]
        hold = w.holds[hand]
        sorn = w.pose(shaker)[1]
        clear = top + 0.08  # the shaker's bottom this far above the target's top
        over = ((tpose[0][0], tpose[0][1], clear), sorn)
        goal = compose(over, invert(hold.in_ee))
        checker = CollisionChecker(w, hand, held=shaker, allow=contents)
        q_over = self._timed(unit, lambda: solve_ik(w, hand, goal, w.arm_q(hand), checker=checker, rng=self.rng,
                                                     restarts=3))
        if q_over is None:
            raise IKUnsolvable(f"cannot hold {shaker} above {target} with the {hand} hand", unit=unit, obj=shaker)
        yield from self.goto(hand, q_over, unit, allow=set(contents))
        allow = set(contents) | {target}
        for _ in range(shakes):
            here = w.ee_pose(hand)
            down = interpolate_poses(here, offset(here, dz=-0.025), 0.005)
            yield from self.straight(hand, down, unit, allow=allow, speed=0.5)
            yield from self.straight(hand, list(reversed(down)), unit, allow=allow, speed=0.5)
        self.check_held(hand, shaker, unit)
        (sx, sy, _), _ = w.pose(shaker)
        if target in w.bodies:
            x0, x1, y0, y1 = w.bodies[target].spec.footprint()
            within = max(x1 - x0, y1 - y0) / 2 + 0.02
        else:
            within = 0.05
        if math.hypot(sx - tpose[0][0], sy - tpose[0][1]) > within:
            raise EffectFailed(f"{shaker} was not shaken over {target}", unit=unit, obj=target)
        season(w, target)
        yield from self._put_back(hand, unit)

    def _put_back(self, hand: str, unit: str) -> SkillGen:
        """Set the held object down where it stood and go home: the end of a pour or a seasoning,
        whose source goes back to its place.

        The pick is undone: the object goes to the pose it was perceived in when the hand took it
        (the robot's own knowledge, not the simulator's), so the hand comes down to where it closed."""
        name = self.world.holds[hand].name
        stood = self.picked[name]
        yield from self.come_within_reach(hand, name, unit)
        back = ((stood[0][0], stood[0][1], stood[0][2] + 0.002), stood[1])
        yield from self.place_at(hand, [Spot(back)], unit, onto=None)
        yield from self.go_home(hand, unit)

    def grasp(self, hand: str, name: str, unit: str) -> SkillGen:
        """Grasp (seed 000, 4.2): pick up a tool and hold it ready above the table."""
        if self.held(hand) != name:
            yield from self.pick(hand, name, unit, lift=0.15)

    def release(self, hand: str, name: str, target: str | None, unit: str) -> SkillGen:
        """Release (seed 000, 4.2): put the held tool down in a place (its storage) and open the hand."""
        if self.held(hand) != name:
            raise ObjectDropped(f"the {hand} hand does not hold {name} to release", unit=unit, obj=name)
        place = (
            target if target and target in self.world.scene.places else self.world.scene.object(name).place
        )
        yield from self.come_within_reach(hand, place, unit)
        spot, onto = self.spot_on(name, place, unit)
        yield from self.place_at(hand, spot, unit, onto=onto)
        self.world.reserved.pop(name, None)
        yield from self.go_home(hand, unit)

    def cut(self, hand: str, food: str, unit: str) -> SkillGen:
        """Cut(half) (seed 000, 4.2): bring the held knife's blade across the food and cut down through it."""
        w = self.world
        knife = self.held(hand)
        if knife is None:
            raise EffectFailed(f"the {hand} hand holds no knife to cut {food}", unit=unit, obj=food)
        yield from self.come_within_reach(hand, food, unit)
        fpose = yield from self.look_again_from_home(hand, unit, lambda: self.perceive(food, unit))
        fyaw = p.getEulerFromQuaternion(fpose[1])[2]
        spec = w.bodies[knife].spec
        blade = spec.extra.get("blade", {"at": [0.065, 0, 0.0]})
        top = fpose[0][2] + w.bodies[food].spec.height
        bottom = fpose[0][2]
        best = None
        for flip in (0.0, math.pi):
            kyaw = fyaw + math.pi / 2 + flip
            korn = p.getQuaternionFromEuler((0, 0, kyaw))
            bx, by, bz = blade["at"]
            c, s = math.cos(kyaw), math.sin(kyaw)
            kpos = (fpose[0][0] - (c * bx - s * by), fpose[0][1] - (s * bx + c * by), top + 0.03 - bz)
            ee = compose((kpos, tuple(korn)), invert(w.holds[hand].in_ee))  # type: ignore[arg-type]
            q = solve_ik(w, hand, ee, HOME, checker=CollisionChecker(w, hand, held=knife), rng=self.rng)
            if q is not None:
                best = (q, ee)
                break
        if best is None:
            raise IKUnsolvable(f"the {hand} hand cannot hold the knife above {food}", unit=unit, obj=food)
        q_above, ee_above = best
        yield from self.goto(hand, q_above, unit)
        self.check_held(hand, knife, unit)
        board = support_of(w, w.bodies[food].id)
        allow = {food, "table"} | ({board} if board else set())
        touch = ee_above[0][2] - (top + 0.03) + top + 0.004
        yield from self.straight(
            hand,
            interpolate_poses(ee_above, offset(ee_above, dz=touch - ee_above[0][2]), 0.01),
            unit,
            allow=allow,
            speed=0.15,
        )
        # the knife cuts where its blade is: the blade's centre along the food's long axis
        blade_at = compose(w.pose(knife), (tuple(blade["at"]), (0, 0, 0, 1)))[0]  # type: ignore[arg-type]
        fpos, forn = w.pose(food)
        m = p.getMatrixFromQuaternion(forn)
        along = sum((blade_at[i] - fpos[i]) * m[3 * i] for i in range(3))
        cut_in_half(w, food, along)
        # the blade goes on down in the cut it makes: it does not push the pieces (which, freshly
        # apart, lean into the gap) until it is out of them again
        w.pair_collisions(knife, food, False)
        try:
            yield Wait(0.2)
            depth = (top - bottom) - 0.004  # down through the food, stopping short of the board
            cur = w.ee_pose(hand)
            yield from self.straight(
                hand,
                interpolate_poses(cur, offset(cur, dz=-depth), 0.01),
                unit,
                allow=allow | set(w.pieces.get(food, [])),
                speed=0.1,
                check=False,
            )
            cur = w.ee_pose(hand)
            yield from self.straight(
                hand,
                interpolate_poses(cur, offset(cur, dz=0.1), 0.02),
                unit,
                allow=allow | set(w.pieces.get(food, [])),
                check=False,
            )
        finally:
            w.pair_collisions(knife, food, True)
        yield Wait(0.05)  # contacts (the fingers' on the knife) are found again at the next steps
        self.check_held(hand, knife, unit)

    def pour(
        self, hand: str, source: str, target: str, unit: str, *, tilt_deg: float | None = None
    ) -> SkillGen:
        """Pour (seed 000, 4.2): tilt the source above the target so its contents fall in; put it back."""
        w = self.world
        contents = self._carried_in(source)
        if self.held(hand) != source:
            yield from self.pick(hand, source, unit, lift=0.1)
        yield from self.come_within_reach(hand, target, unit)
        tpose = yield from self.look_again_from_home(hand, unit, lambda: self.perceive(target, unit))
        tspec = w.bodies[target].spec
        sspec = w.bodies[source].spec
        rim = tpose[0][2] + tspec.height
        spout = sspec.extra.get("spout")
        (sx, sy, _), sorn = w.pose(source)
        syaw = p.getEulerFromQuaternion(sorn)[2]
        level = ((0.0, 0.0, 0.0), tuple(p.getQuaternionFromEuler((0, 0, syaw))))
        checker = CollisionChecker(w, hand, held=source, allow=contents)
        # the top of what is already in the target (pork in the pan): the level source must clear it
        top = rim
        for n in self.contents(target):
            for i in w.ids_of(n):
                top = max(top, p.getAABB(i, physicsClientId=w.sim)[1][2])
        radius = tspec.inner_radius or 0.05
        # the side of the target nearer the arm's base (seed 000, 4.2: the arm reaches less far)
        bx, by, _ = w.arms[hand].base
        near = np.array([tpose[0][0] - bx, tpose[0][1] - by])
        near = near / (np.linalg.norm(near) + 1e-9)
        if spout:
            # a round source pours over any point of its rim: try pouring away from the arm first,
            # then sideways, whichever the wrist can tilt to
            base_ang = math.atan2(near[1], near[0])
            dirs = [base_ang + math.radians(a) for a in (0.0, 45.0, -45.0, 90.0, -90.0, 180.0, 135.0, -135.0)]
            # tilting about one of the gripper's own horizontal axes is one wrist joint's motion (the
            # roll of a side grasp, the flex of a slanted one): try those directions first
            m = p.getMatrixFromQuaternion(w.ee_pose(hand)[1])
            wrist = []
            for ax in ((m[2], m[5]), (m[1], m[4]), (m[0], m[3])):
                if math.hypot(*ax) > 0.5:
                    a0 = math.atan2(ax[1], ax[0])
                    wrist += [a0 + math.pi / 2, a0 - math.pi / 2] if ax == (m[2], m[5]) else [a0, a0 + math.pi]
            dirs = wrist + dirs
            # past 90 degrees: at 90 the wall lies level and the drops stay in the cup
            angles = [tilt_deg] if tilt_deg is not None else [115.0, 100.0]
        else:
            away = np.array([tpose[0][0] - sx, tpose[0][1] - sy])
            dirs = [math.atan2(away[1], away[0])]
            angles = [tilt_deg] if tilt_deg is not None else [55.0, 45.0]
        main = sspec.parts[0]
        finger_boxes = self._finger_boxes(hand, source)
        found, poses, tried = None, [], 0
        for over in self._pour_points(hand, tpose, near, radius, rim, top, sspec, bool(spout)):
            for ang_w in dirs:
                d = np.array([math.cos(ang_w), math.sin(ang_w)])
                c, s = math.cos(syaw), math.sin(syaw)
                dl = np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])  # in the source frame
                if spout:
                    a_l = math.atan2(dl[1], dl[0])
                    r = math.hypot(spout[0], spout[1])
                    edge = (r * math.cos(a_l), r * math.sin(a_l), spout[2])
                    if any(_near_box(edge, box, 0.012) for box in finger_boxes):
                        continue  # a finger lies over this part of the rim and would dam the pour
                else:
                    x0, x1, y0, y1 = main.footprint()
                    tx = (x1 if dl[0] > 0 else x0) / dl[0] if abs(dl[0]) > 1e-6 else math.inf
                    ty = (y1 if dl[1] > 0 else y0) / dl[1] if abs(dl[1]) > 1e-6 else math.inf
                    t = min(abs(tx), abs(ty))
                    edge = (dl[0] * t, dl[1] * t, main.top)
                axis = (-d[1], d[0], 0.0)  # tilting about this axis lowers the edge towards d
                for deg in angles:
                    tried += 1
                    poses = self._tilt_poses(hand, over, edge, level, axis, deg)
                    got = self._timed(unit, lambda poses=poses: self._tilt_path(hand, poses, checker, unit))
                    if got is None:
                        break  # the level pose is out of reach: a smaller tilt will not help
                    if got:
                        found = got
                        break
                if found is not None:
                    break
            if found is not None:
                break
        if found is None:
            free = solve_ik(w, hand, poses[0], HOME, rng=self.rng) if poses else None
            why = checker.why(free) if free is not None else "out of reach"
            raise IKUnsolvable(
                f"cannot tilt {source} above {target} with the {hand} hand ({why or 'the wrist cannot tilt'}; "
                f"{tried} pour poses tried)",
                unit=unit,
                obj=source,
            )
        self.pours[unit] = {"edge_over": tuple(round(v, 3) for v in over), "tilt_deg": deg}
        q_level, tilt = found
        yield from self.goto(hand, q_level, unit, allow=set(contents))
        vmax = w.arms[hand].max_velocity
        yield Move(time_parameterise(hand, tilt, vmax, speed=0.3))
        # hold the tilt until the contents have left the source (drops roll slowly off a shallow
        # slope), at least 1.2 s and at most 4 s
        ids = [i for n in contents for i in w.ids_of(n)]
        yield Wait(1.2)
        for _ in range(14):
            if not any(in_container(w, i, source, upright=False) for i in ids):
                break
            yield Wait(0.2)
        yield Move(time_parameterise(hand, list(reversed(tilt)), vmax, speed=0.3))
        self.check_held(hand, source, unit)
        ids = [i for n in contents for i in w.ids_of(n)]
        poured = sum(in_container(w, i, target) or support_of(w, i) == target for i in ids)
        if ids and poured * 2 <= len(ids):
            raise EffectFailed(
                f"pouring {source} moved {poured} of {len(ids)} parts of its contents into {target}",
                unit=unit,
                obj=source,
            )
        yield from self._put_back(hand, unit)

    def _tilt_path(
        self, hand: str, poses: list[Pose], checker: CollisionChecker, unit: str
    ) -> tuple[tuple[float, ...], list[tuple[float, ...]]] | tuple[()] | None:
        """The level configuration and the joint path tilting the source through ``poses``; None
        when the level pose is out of reach, ``()`` when no tilt from it is.

        Seed 000, 4.2 (Pour): a seven-joint arm holds the level source in many ways (its elbow
        swings about the shoulder-wrist line), and whether the wrist can still turn through the
        whole tilt depends on which.  The level configurations tried are the IK solution from HOME
        and, while none can tilt, ones seeded from configurations that hold the source fully tilted
        (the end the wrist's joint limits decide), each followed forward, step by step."""
        w = self.world
        arm = w.arms[hand]
        q_level = solve_ik(w, hand, poses[0], HOME, checker=checker, rng=self.rng, restarts=3)
        if q_level is None:
            return None
        tried: list[tuple[float, ...]] = []

        def levels() -> Iterator[tuple[float, ...]]:
            yield q_level
            for _ in range(3):  # the next only when the one before cannot tilt
                q_end = solve_ik(w, hand, poses[-1], tuple(self.rng.uniform(arm.lower, arm.upper)),
                                 checker=checker, restarts=0)
                q = solve_ik(w, hand, poses[0], q_end, checker=checker, restarts=0) if q_end else None
                if q is not None and all(float(np.max(np.abs(np.subtract(q, t)))) > 0.2 for t in tried):
                    yield q

        for q in levels():
            tried.append(q)
            try:
                return q, cartesian_path(w, hand, q, poses[1:], checker=checker, unit=unit)
            except IKUnsolvable:
                continue
        return ()

    def _finger_boxes(self, hand: str, source: str) -> list[tuple[np.ndarray, np.ndarray]]:
        """The bounding boxes of the hand's fingers in the held source's frame (they move with it)."""
        from executor.world import FINGERS

        w = self.world
        inv = p.invertTransform(*w.pose(source))
        boxes = []
        for j in FINGERS:
            lo, hi = p.getAABB(w.arms[hand].body, j, physicsClientId=w.sim)
            corners = [
                p.multiplyTransforms(inv[0], inv[1], (x, y, z), (0, 0, 0, 1))[0]
                for x in (lo[0], hi[0])
                for y in (lo[1], hi[1])
                for z in (lo[2], hi[2])
            ]
            boxes.append((np.min(corners, axis=0), np.max(corners, axis=0)))
        return boxes

    def _pour_points(
        self,
        hand: str,
        tpose: Pose,
        near: np.ndarray,
        radius: float,
        rim: float,
        top: float,
        sspec: Any,
        spout: bool,
    ) -> list[tuple[float, float, float]]:
        """Where the pouring edge goes, best first (seed 000, 4.2: Pour).

        Over the target's opening on the side nearer the pouring arm's base, from near the centre to
        near the wall, at the lowest height where the level source clears the target's rim and what is
        already in it, then higher.
        """
        height = sspec.height
        clear = max(rim, top) + 0.015 + height
        if not spout:
            clear = max(clear, rim + 0.07)  # a board: what lies on it must clear the rim too
        pts = []
        for lift in (0.0, 0.04):
            for frac in (0.4, 0.65, 0.15):
                r = frac * radius
                pts.append(
                    (float(tpose[0][0] - near[0] * r), float(tpose[0][1] - near[1] * r), float(clear + lift))
                )
        return pts

    def _tilt_poses(
        self, hand: str, over: tuple[float, float, float], edge: tuple, level: Pose, axis: tuple, deg: float
    ) -> list[Pose]:
        """Grasp-point poses tilting the held source about its pouring edge kept at ``over``."""
        hold = self.world.holds[hand]
        poses = []
        for k in range(0, 9):
            rot = tuple(p.getQuaternionFromAxisAngle(axis, math.radians(deg) * k / 8))
            orn = p.multiplyTransforms((0, 0, 0), rot, (0, 0, 0), level[1])[1]
            e = p.multiplyTransforms((0, 0, 0), orn, edge, (0, 0, 0, 1))[0]
            src = ((over[0] - e[0], over[1] - e[1], over[2] - e[2]), tuple(orn))
            poses.append(compose(src, invert(hold.in_ee)))  # type: ignore[arg-type]
        return poses

    def _carried_in(self, source: str) -> list[str]:
        """What lies on or in a source that a hand carries (a cut food's pieces, a liquid's particles,
        bodies): the motion planner lets them touch it."""
        w = self.world
        return [n for n in list(w.pieces) + list(w.particles) + list(w.bodies)
                if n != source and self._on_or_in(n, source)]

    def _on_or_in(self, name: str, container: str) -> bool:
        w = self.world
        ids = w.ids_of(name)
        if not ids or name == container:
            return False
        for i in ids:
            if in_container(w, i, container) or support_of(w, i) == container:
                return True
        return False

    def press_switch(
        self, hand: str, appliance: str, unit: str, *, on: bool, level: str | None = None
    ) -> SkillGen:
        """TurnOn / TurnOff (seed 000, 4.2): press the appliance's switch with the closed fingers."""
        w = self.world
        yield from self.come_within_reach(hand, appliance, unit)
        spose = self.perceive(appliance, unit)
        sw = w.bodies[appliance].spec.extra.get("switch")
        if not sw:
            raise EffectFailed(f"{appliance} has no switch", unit=unit, obj=appliance)
        top = compose(spose, ((sw["at"][0], sw["at"][1], sw["at"][2] + sw["box"][2] / 2), (0, 0, 0, 1)))
        down = tuple(p.getQuaternionFromEuler((math.pi, 0, 0)))
        press = ((top[0][0], top[0][1], top[0][2] + 0.004), down)
        above = offset(press, dz=0.08)
        yield Fingers(hand, 0.0, 0.3)

        def reach() -> tuple[float, ...]:
            q = solve_ik(w, hand, above, HOME, checker=CollisionChecker(w, hand), rng=self.rng)
            if q is None:
                raise IKUnsolvable(f"cannot reach the switch of {appliance}", unit=unit, obj=appliance)
            return q

        q = yield from self.until_free(hand, unit, reach)
        yield from self.goto(hand, q, unit)
        yield from self.straight(
            hand,
            interpolate_poses(above, offset(press, dz=-0.006), 0.01),
            unit,
            allow={appliance},
            speed=0.15,
        )
        arm = w.arms[hand]
        touched = bool(p.getContactPoints(arm.body, w.bodies[appliance].id, physicsClientId=w.sim))
        if not touched:
            raise EffectFailed(
                f"the {hand} hand did not touch the switch of {appliance}", unit=unit, obj=appliance
            )
        switch_stove(w, appliance, on, level)
        yield from self.straight(
            hand, interpolate_poses(w.ee_pose(hand), above, 0.02), unit, allow={appliance}, check=False
        )
        yield from self.go_home(hand, unit)

    def hold_in_place(self, hand: str, name: str, unit: str) -> SkillGen:
        """Grasp an object where it stands and keep holding it (the pan during stir-frying)."""
        yield from self.pick(hand, name, unit, lift=0.0)

    def let_go(self, hand: str, unit: str) -> SkillGen:
        w = self.world
        name = self.held(hand)
        yield from self._open_hand(hand, name, 0.4)
        up = interpolate_poses(w.ee_pose(hand), offset(w.ee_pose(hand), dz=0.1), 0.02)
        try:
            yield from self.straight(hand, up, unit, allow={name or "", "table"}, check=False)
        finally:
            if name is not None:
                w.finger_collisions(hand, name, True)
        yield from self.go_home(hand, unit)

    def stir(self, hand: str, pan: str, unit: str, *, loops: int = 2) -> SkillGen:
        """StirFry / Stir (seed 000, 4.2): move the held spatula's blade around inside the pan, then
        lift it out and take it home in the hand."""
        w = self.world
        tool = self.held(hand)
        if tool is None:
            raise EffectFailed(f"the {hand} hand holds no spatula to stir {pan}", unit=unit, obj=pan)
        yield from self.come_within_reach(hand, pan, unit)
        ppose = yield from self.look_again_from_home(hand, unit, lambda: self.perceive(pan, unit))
        bottom = ppose[0][2] + (w.bodies[pan].spec.support or (0, 0, 0.006))[2]
        blade = w.bodies[tool].spec.extra.get("blade", {"at": [0.095, 0, 0]})["at"]
        arm_base = w.arms[hand].base
        yaw0 = math.atan2(ppose[0][1] - arm_base[1], ppose[0][0] - arm_base[0])
        toward = (-math.cos(yaw0), -math.sin(yaw0))
        allow = {pan} | set(self.contents(pan))

        def stir_poses(shift: float, pitch_deg: float, dyaw: float) -> list[Pose]:
            orn = tuple(p.getQuaternionFromEuler((0, math.radians(pitch_deg), yaw0 + math.radians(dyaw))))
            bw = p.multiplyTransforms((0, 0, 0), orn, blade, (0, 0, 0, 1))[0]
            pts = []
            for k in range(loops * 4 + 1):
                a = 2 * math.pi * k / 4
                cx = ppose[0][0] + toward[0] * shift + 0.035 * math.cos(a)
                cy = ppose[0][1] + toward[1] * shift + 0.035 * math.sin(a)
                src = ((cx - bw[0], cy - bw[1], bottom + 0.03 - bw[2]), orn)
                pts.append(compose(src, invert(w.holds[hand].in_ee)))  # type: ignore[arg-type]
            return pts

        def plan_stir() -> tuple[tuple[float, ...], list[tuple[float, ...]], list[Pose]]:
            """The first reachable stirring pose: blade tilted down, near the pan's side nearer the arm."""
            checker = CollisionChecker(w, hand, held=tool)
            for shift in (0.0, 0.03):
                for pitch_deg in (30.0, 15.0, 0.0):
                    for dyaw in (0.0, 30.0, -30.0):
                        pts = stir_poses(shift, pitch_deg, dyaw)
                        above = offset(pts[0], dz=0.08)
                        q = solve_ik(w, hand, above, HOME, checker=checker, rng=self.rng, restarts=3)
                        if q is None:
                            continue
                        path = interpolate_poses(above, pts[0], 0.01)
                        for a, b in zip(pts, pts[1:], strict=False):
                            path += interpolate_poses(a, b, 0.01)
                        path += interpolate_poses(pts[-1], above, 0.02)
                        try:
                            cartesian_path(w, hand, q, path, unit=unit)
                        except IKUnsolvable:
                            continue
                        return q, path, pts
            raise IKUnsolvable(
                f"cannot stir in {pan} with {tool} in the {hand} hand (out of reach)", unit=unit, obj=tool
            )

        q, path, pts = yield from self.until_free(hand, unit, plan_stir)
        yield from self.goto(hand, q, unit)
        yield from self.straight(hand, path, unit, allow=allow, speed=0.2, check=False)
        # the tool out of the vessel and the arm home, the tool still in the hand: an arm left over
        # the vessel keeps the other hand from it until its next unit
        up = interpolate_poses(w.ee_pose(hand), offset(w.ee_pose(hand), dz=0.12), 0.02)
        yield from self.straight(hand, up, unit, allow=allow, check=False)
        yield from self.go_home(hand, unit)
