"""Motion planning: IK, collision checking, RRT-Connect in joint space and time parameterisation.

Seed 000, 3.4: after the grasp pose is chosen, the robot's trajectory is planned with RRT-Connect.
Here OMPL's RRT-Connect plans in the 7-D joint space of one arm; validity is PyBullet collision
checking in the world's static planning twin (self, other arm, table, props, the held object); the path
is simplified within a time bound and time-parameterised with a trapezoidal velocity profile.  When both
arms move at once, the synchronised trajectories are checked against each other over time.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np
import pybullet as p

from executor.failures import ArmInTheWay, IKUnsolvable, MotionPlanningFailed
from executor.world import ARM_JOINTS, EE_LINK, FINGER_OPEN, FINGERS, ArmModel, Pose, World

__all__ = [
    "Trajectory",
    "CollisionChecker",
    "PlanStats",
    "solve_ik",
    "plan_path",
    "cartesian_path",
    "time_parameterise",
    "trajectories_conflict",
    "compose",
    "offset",
]

_SELF_PAIRS = [(a, b) for a in (-1, 0, 1, 2) for b in (5, 6, 8, 9, 10)] + [(3, 8), (3, 9), (3, 10)]


def compose(a: Pose, b: Pose) -> Pose:
    pos, orn = p.multiplyTransforms(a[0], a[1], b[0], b[1])
    return tuple(pos), tuple(orn)  # type: ignore[return-value]


def invert(a: Pose) -> Pose:
    pos, orn = p.invertTransform(a[0], a[1])
    return tuple(pos), tuple(orn)  # type: ignore[return-value]


def offset(pose: Pose, dz: float = 0.0, dx: float = 0.0, dy: float = 0.0) -> Pose:
    """The pose moved by a world-frame translation."""
    (x, y, z), q = pose
    return (x + dx, y + dy, z + dz), q


@dataclass
class PlanStats:
    """Timing of motion planning, accumulated over a run (for the report and ``bench/``)."""

    queries: list[float] = field(default_factory=list)
    failures: int = 0

    @property
    def total(self) -> float:
        return float(sum(self.queries))


@dataclass
class Trajectory:
    """A time-parameterised joint path of one arm: ``times`` (s, from 0) and ``qs`` (n x 7)."""

    hand: str
    times: np.ndarray
    qs: np.ndarray

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    @property
    def goal(self) -> tuple[float, ...]:
        return tuple(float(v) for v in self.qs[-1])

    def sample(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Position and velocity at time t (clamped to the ends)."""
        if t <= 0:
            return self.qs[0], np.zeros(7)
        if t >= self.times[-1]:
            return self.qs[-1], np.zeros(7)
        i = int(np.searchsorted(self.times, t)) - 1
        t0, t1 = self.times[i], self.times[i + 1]
        a = (t - t0) / (t1 - t0) if t1 > t0 else 1.0
        q = self.qs[i] + a * (self.qs[i + 1] - self.qs[i])
        qd = (self.qs[i + 1] - self.qs[i]) / max(t1 - t0, 1e-6)
        return q, qd


class CollisionChecker:
    """Validity of one arm's configuration in the planning twin (seed 000, 3.4: collision-free paths).

    Checks the arm against itself, the other arm (at its current configuration), the table and every
    prop, and the held object (carried at its grasp) against all of those.  ``allow`` names objects the
    arm and the held object may touch (the object being grasped, the surface being placed on); what
    lay in a held container when it was grasped (``Hold.contents``: the egg in the bowl) goes with it
    and is no obstacle.
    ``upright``: the most the held object may tilt, in degrees (a container carried with its
    contents: what is in it stays in); None for no bound.
    """

    def __init__(
        self,
        world: World,
        hand: str,
        *,
        held: str | None = None,
        allow: Iterable[str] = (),
        margin: float = 0.004,
        other_q: dict[str, tuple[float, ...]] | None = None,
        upright: float | None = None,
    ) -> None:
        self.world = world
        self.c = world.plan
        self.arm = world.arms[hand]
        self.hand = hand
        self.margin = margin
        world.sync_twin()
        for h, q in (other_q or {}).items():
            self.set_q(h, q)
        self.held = held
        # the least z component of the held object's up axis (cos of the greatest tilt)
        self.up_z = math.cos(math.radians(upright)) if upright is not None else None
        self.upright = upright
        self.held_rel: Pose | None = None
        if held is not None and hand in world.holds:
            self.held_rel = world.holds[hand].in_ee
        allow = set(allow)
        if held is not None and hand in world.holds and world.holds[hand].name == held:
            allow |= set(world.holds[hand].contents)
        self.others = [a.twin for h, a in world.arms.items() if h != hand]
        self.obstacles = [
            b.twin
            for n, b in world.bodies.items()
            if b.twin >= 0
            and n != held
            and n not in allow
            and (b.piece_of or n) not in allow
            and not self._held_by_other(n)
        ]
        self.held_twin = world.bodies[held].twin if held is not None and held in world.bodies else -1
        self.table_allowed = "table" in allow
        self.checks = 0
        self.by_other_arm = False  # set by each check (see why)
        # Broad phase: the obstacles, the other arm and the table stand still while this checker plans
        # (a snapshot of the twin taken above), so their bounding boxes are computed once; an exact
        # distance query runs only for the pairs whose boxes come within the margin.
        self.table_box = _body_box(world.table[1], self.c)
        self.other_boxes = [(o, _body_box(o, self.c)) for o in self.others]
        self.obstacle_boxes = [(ob, _body_box(ob, self.c)) for ob in self.obstacles]
        self.base_box = p.getAABB(self.arm.twin, -1, physicsClientId=self.c)

    def _held_by_other(self, name: str) -> bool:
        h = self.world.holder_of(name)
        return h is not None and h != self.hand

    def set_q(self, hand: str, q: Iterable[float]) -> None:
        body = self.world.arms[hand].twin
        for j, v in zip(ARM_JOINTS, q, strict=True):
            p.resetJointState(body, j, float(v), physicsClientId=self.c)

    def ee(self) -> Pose:
        s = p.getLinkState(self.arm.twin, EE_LINK, computeForwardKinematics=True, physicsClientId=self.c)
        return tuple(s[4]), tuple(s[5])  # type: ignore[return-value]

    def _near(self, a: int, b: int, margin: float, link_a: int | None = None) -> list:
        if link_a is None:
            return p.getClosestPoints(a, b, margin, physicsClientId=self.c)
        return p.getClosestPoints(a, b, margin, linkIndexA=link_a, physicsClientId=self.c)

    def why(self, q: Iterable[float]) -> str:
        """What a configuration collides with (for failure messages); ``by_other_arm`` then says whether
        that is the other arm (or what it holds touching it) where it stands now."""
        self.reason = ""
        self.valid(q, explain=True)
        return self.reason

    def _name(self, body: int) -> str:
        if body == self.world.table[1]:
            return "table"
        for n, b in self.world.bodies.items():
            if b.twin == body:
                return n
        for h, a in self.world.arms.items():
            if a.twin == body:
                return f"{h} arm"
        return str(body)

    def valid(self, q: Iterable[float], explain: bool = False) -> bool:
        self.checks += 1
        ok = self._valid(q)
        if not ok and explain:
            self.reason = self._last
        return ok

    def _valid(self, q: Iterable[float]) -> bool:
        self._last = ""
        self.by_other_arm = False
        self.set_q(self.hand, q)
        arm, c, m = self.arm.twin, self.c, self.margin
        held = self.held_twin
        if held >= 0 and self.held_rel is not None:
            pos, orn = compose(self.ee(), self.held_rel)
            if self.up_z is not None and 1.0 - 2.0 * (orn[0] ** 2 + orn[1] ** 2) < self.up_z:
                self._last = f"held {self.held} tilts more than {self.upright:g} degrees"
                return False
            p.resetBasePositionAndOrientation(held, pos, orn, physicsClientId=c)
        boxes = {-1: self.base_box}
        for link in range(_ARM_LINKS):
            boxes[link] = p.getAABB(arm, link, physicsClientId=c)
        arm_box = _union(boxes.values())
        if not self.table_allowed and _overlap(arm_box, self.table_box, m):
            for pt in self._near(arm, self.world.table[1], m):
                if pt[3] not in (-1, 0, 1):
                    self._last = f"arm link {pt[3]} touches the table"
                    return False
        for a, b in _SELF_PAIRS:
            if _overlap(boxes[a], boxes[b], 0.0) and p.getClosestPoints(
                arm, arm, 0.0, linkIndexA=a, linkIndexB=b, physicsClientId=c
            ):
                self._last = f"self collision of links {a} and {b}"
                return False
        for other, box in self.other_boxes:
            if _overlap(arm_box, box, m + 0.01) and self._near(arm, other, m + 0.01):
                self._last = "the other arm"
                self.by_other_arm = True
                return False
        for ob, box in self.obstacle_boxes:
            if _overlap(arm_box, box, m) and self._near(arm, ob, m):
                self._last = f"arm touches {self._name(ob)}"
                return False
        if held >= 0:
            held_box = _body_box(held, c)
            if (
                not self.table_allowed
                and _overlap(held_box, self.table_box, 0.0)
                and self._near(held, self.world.table[1], 0.0)
            ):
                self._last = f"held {self.held} touches the table"
                return False
            for other, box in self.other_boxes:
                if _overlap(held_box, box, m) and self._near(held, other, m):
                    self._last = f"held {self.held} touches the other arm"
                    self.by_other_arm = True
                    return False
            for ob, box in self.obstacle_boxes:
                if _overlap(held_box, box, 0.0) and self._near(held, ob, 0.0):
                    self._last = f"held {self.held} touches {self._name(ob)}"
                    return False
            for pt in self._near(held, arm, 0.0):
                if pt[4] not in (8, 9, 10, 6):
                    self._last = f"held {self.held} touches its arm's link {pt[4]}"
                    return False
        return True


_ARM_LINKS = 12
"""Links of a Panda from ``pybullet_data`` (seven arm links, flange, hand, two fingers, grasp point)."""

Box = tuple[tuple[float, float, float], tuple[float, float, float]]


def _body_box(body: int, client: int) -> Box:
    """The axis-aligned bounding box of a body with all its links."""
    boxes = [p.getAABB(body, -1, physicsClientId=client)]
    for link in range(p.getNumJoints(body, physicsClientId=client)):
        boxes.append(p.getAABB(body, link, physicsClientId=client))
    return _union(boxes)


def _union(boxes: Iterable[Box]) -> Box:
    boxes = list(boxes)
    lo = tuple(min(b[0][i] for b in boxes) for i in range(3))
    hi = tuple(max(b[1][i] for b in boxes) for i in range(3))
    return lo, hi  # type: ignore[return-value]


def _overlap(a: Box, b: Box, margin: float) -> bool:
    """Whether two boxes come within ``margin`` of each other (a conservative broad phase)."""
    return all(a[0][i] - margin <= b[1][i] and b[0][i] - margin <= a[1][i] for i in range(3))


def solve_ik(
    world: World,
    hand: str,
    pose: Pose,
    seed_q: Iterable[float] | None = None,
    *,
    checker: CollisionChecker | None = None,
    restarts: int = 6,
    rng: np.random.Generator | None = None,
    tol: float = 0.004,
    tol_deg: float = 3.0,
) -> tuple[float, ...] | None:
    """A joint configuration of ``hand`` putting its grasp point at ``pose`` (and valid, if checked)."""
    arm = world.arms[hand]
    c = world.plan
    # PyBullet's null-space IK finds nothing while a finger stands outside the limits it is given: a
    # finger pressed against a held plate's rim reads a little below 0 (copied into the twin by
    # World.sync_twin); it stands at its limit while the IK runs
    fingers = [p.getJointState(arm.twin, j, physicsClientId=c)[0] for j in FINGERS]
    inside = [min(max(f, 0.0), FINGER_OPEN) for f in fingers]
    if inside == fingers:
        return _solve_ik(world, arm, pose, seed_q, hand, checker, restarts, rng, tol, tol_deg)
    for j, f in zip(FINGERS, inside, strict=True):
        p.resetJointState(arm.twin, j, f, physicsClientId=c)
    try:
        return _solve_ik(world, arm, pose, seed_q, hand, checker, restarts, rng, tol, tol_deg)
    finally:
        for j, f in zip(FINGERS, fingers, strict=True):
            p.resetJointState(arm.twin, j, f, physicsClientId=c)


def _solve_ik(world: World, arm: ArmModel, pose: Pose, seed_q: Iterable[float] | None, hand: str,
              checker: CollisionChecker | None, restarts: int, rng: np.random.Generator | None, tol: float,
              tol_deg: float) -> tuple[float, ...] | None:
    c = world.plan
    rng = rng or np.random.default_rng(0)
    lower, upper = np.array(arm.lower), np.array(arm.upper)
    seeds = [np.array(list(seed_q))] if seed_q is not None else []
    seeds.append(np.array(world.arm_q(hand)))
    for _ in range(restarts):
        seeds.append(rng.uniform(lower, upper))
    ranges = list(upper - lower)
    for s in seeds:
        q = np.clip(s, lower, upper)
        close = False
        for _ in range(4):
            for j, v in zip(ARM_JOINTS, q, strict=True):
                p.resetJointState(arm.twin, j, float(v), physicsClientId=c)
            # null-space IK needs limits for every movable joint: seven arm joints and two fingers
            sol = p.calculateInverseKinematics(
                arm.twin,
                EE_LINK,
                pose[0],
                pose[1],
                lowerLimits=list(lower) + [0.0, 0.0],
                upperLimits=list(upper) + [FINGER_OPEN, FINGER_OPEN],
                jointRanges=ranges + [0.04, 0.04],
                restPoses=list(q) + [0.04, 0.04],
                maxNumIterations=200,
                residualThreshold=1e-6,
                physicsClientId=c,
            )
            q = np.clip(np.array(sol[:7]), lower, upper)
            for j, v in zip(ARM_JOINTS, q, strict=True):
                p.resetJointState(arm.twin, j, float(v), physicsClientId=c)
            # refine from the solution until the grasp point is there (usually one call from a near seed)
            st = p.getLinkState(arm.twin, EE_LINK, computeForwardKinematics=True, physicsClientId=c)
            err = math.dist(st[4], pose[0])
            d = abs(float(np.dot(st[5], pose[1])))
            ang = math.degrees(2 * math.acos(min(1.0, d)))
            if err < tol / 4 and ang < tol_deg / 4:
                close = True
                break
        if not close and not (err < tol and ang < tol_deg):
            continue
        if checker is None or checker.valid(q):
            return tuple(float(v) for v in q)
    return None


def plan_path(
    checker: CollisionChecker,
    start: tuple[float, ...],
    goal: tuple[float, ...],
    *,
    seed: int,
    time_limit: float = 1.0,
    attempts: int = 3,
    simplify_time: float = 0.2,
    stats: PlanStats | None = None,
    unit: str | None = None,
) -> list[tuple[float, ...]]:
    """RRT-Connect (OMPL) from start to goal in joint space (seed 000, 3.4), simplified within a bound.

    A failure retries with a new seed and twice the time; after ``attempts`` it raises
    MotionPlanningFailed naming the unit.
    """
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    for end, q in (("goal", goal), ("start", start)):
        if not checker.valid(q):
            why = checker.why(q)
            failure = ArmInTheWay if checker.by_other_arm else MotionPlanningFailed
            raise failure(f"{end} configuration of the {checker.hand} arm is in collision ({why})", unit=unit)
    if _segment_valid(checker, start, goal):
        if stats is not None:
            stats.queries.append(0.0)
        return [start, goal]
    arm = checker.arm
    limit = time_limit
    ou.setLogLevel(ou.LogLevel.LOG_ERROR)
    for _attempt in range(attempts):
        t0 = time.perf_counter()
        _seed_ompl_once()
        space = ob.RealVectorStateSpace(7)
        bounds = ob.RealVectorBounds(7)
        for i in range(7):
            bounds.setLow(i, arm.lower[i])
            bounds.setHigh(i, arm.upper[i])
        space.setBounds(bounds)
        ss = og.SimpleSetup(space)

        def is_valid(state, space=space) -> bool:
            return checker.valid([state[i] for i in range(7)])

        ss.setStateValidityChecker(is_valid)
        ss.getSpaceInformation().setStateValidityCheckingResolution(0.004)
        s, g = space.allocState(), space.allocState()
        for i in range(7):
            s[i] = min(max(float(start[i]), arm.lower[i]), arm.upper[i])
            g[i] = min(max(float(goal[i]), arm.lower[i]), arm.upper[i])
        ss.setStartAndGoalStates(s, g)
        ss.setPlanner(og.RRTConnect(ss.getSpaceInformation()))
        ss.solve(limit)
        if ss.haveExactSolutionPath():
            path = ss.getSolutionPath()
            out = [tuple(float(path.getState(k)[i]) for i in range(7)) for k in range(path.getStateCount())]
            out = shortcut_path(checker, out, np.random.default_rng(seed), simplify_time)
            if stats is not None:
                stats.queries.append(time.perf_counter() - t0)
            return out
        if stats is not None:
            stats.failures += 1
            stats.queries.append(time.perf_counter() - t0)
        limit *= 2
    raise MotionPlanningFailed(
        f"RRT-Connect found no path for the {checker.hand} arm after {attempts} attempts "
        f"(up to {limit / 2:.1f} s)",
        unit=unit,
    )


_OMPL_SEEDED = False


def _seed_ompl_once(seed: int = 1) -> None:
    """Seed OMPL's global generator once per process (it cannot be re-seeded after first use).

    RRT-Connect's samples then depend on the queries run before in the same process; the
    simplification below is seeded per query, so a fresh process gives the same run for a seed.
    """
    global _OMPL_SEEDED
    if not _OMPL_SEEDED:
        from ompl import util as ou

        ou.RNG.setSeed(seed)
        _OMPL_SEEDED = True


def shortcut_path(
    checker: CollisionChecker,
    path: list[tuple[float, ...]],
    rng: np.random.Generator,
    time_limit: float = 0.2,
) -> list[tuple[float, ...]]:
    """Shorten a joint path by random shortcuts within a wall-time bound (seed 000, 3.4).

    Takes two waypoints at random and drops the ones between them when the straight segment is
    collision free; the bound is checked before every shortcut, so it overruns by one segment check
    at most.  First the longest shortcuts from the start are tried greedily.
    """
    out = list(path)
    t_end = time.perf_counter() + time_limit
    # greedy pass: from each kept waypoint, jump to the farthest one reachable in a straight line
    i = 0
    while i < len(out) - 2 and time.perf_counter() < t_end:
        for j in range(len(out) - 1, i + 1, -1):
            if _segment_valid(checker, out[i], out[j]):
                out = out[: i + 1] + out[j:]
                break
            if time.perf_counter() >= t_end:
                break
        i += 1
    misses = 0
    while len(out) > 2 and misses < 3 * len(out) and time.perf_counter() < t_end:
        i, j = sorted(int(v) for v in rng.choice(len(out), 2, replace=False))
        if j - i > 1 and _segment_valid(checker, out[i], out[j]):
            out = out[: i + 1] + out[j:]
            misses = 0
        else:
            misses += 1
    return out


def _segment_valid(
    checker: CollisionChecker, a: Iterable[float], b: Iterable[float], step: float = 0.04
) -> bool:
    a, b = np.asarray(list(a)), np.asarray(list(b))
    n = max(1, int(np.max(np.abs(b - a)) / step))
    return all(checker.valid(a + (b - a) * k / n) for k in range(n + 1))


def cartesian_path(
    world: World,
    hand: str,
    start_q: tuple[float, ...],
    poses: list[Pose],
    *,
    checker: CollisionChecker | None = None,
    unit: str | None = None,
    max_jump: float = 0.35,
) -> list[tuple[float, ...]]:
    """Joint waypoints following a list of grasp-point poses (approach, lift, cut, tilt), IK step by step."""
    out = [start_q]
    q = start_q
    for pose in poses:
        nq = solve_ik(world, hand, pose, q, checker=checker, restarts=0)
        if nq is None or float(np.max(np.abs(np.subtract(nq, q)))) > max_jump:
            nq2 = solve_ik(
                world, hand, pose, q, checker=checker, restarts=4, rng=np.random.default_rng(len(out))
            )
            if nq2 is None or float(np.max(np.abs(np.subtract(nq2, q)))) > max_jump:
                free = solve_ik(world, hand, pose, q, restarts=0)
                why = checker.why(free) if free is not None and checker is not None else None
                raise IKUnsolvable(
                    f"no IK along the straight-line motion of the {hand} hand ({why or 'unreachable'})",
                    unit=unit, why=why,
                )
            nq = nq2
        out.append(nq)
        q = nq
    return out


def interpolate_poses(a: Pose, b: Pose, step: float = 0.02, step_deg: float = 8.0) -> list[Pose]:
    """Poses from a (excluded) to b (included), at most ``step`` metres and ``step_deg`` apart."""
    dist = math.dist(a[0], b[0])
    ang = math.degrees(2 * math.acos(min(1.0, abs(float(np.dot(a[1], b[1]))))))
    n = max(1, int(math.ceil(max(dist / step, ang / step_deg))))
    out = []
    for k in range(1, n + 1):
        t = k / n
        pos = tuple(a[0][i] + (b[0][i] - a[0][i]) * t for i in range(3))
        orn = p.getQuaternionSlerp(a[1], b[1], t)
        out.append((pos, tuple(orn)))
    return out  # type: ignore[return-value]


def time_parameterise(
    hand: str, path: list[tuple[float, ...]], vmax: Iterable[float], *, speed: float = 0.5, accel: float = 1.5
) -> Trajectory:
    """Trapezoidal velocity profile along the piecewise-linear joint path (scaled joint limits)."""
    qs = np.asarray(path, dtype=float)
    v = np.asarray(list(vmax)) * speed
    seg = np.max(np.abs(np.diff(qs, axis=0)) / v, axis=1) if len(qs) > 1 else np.zeros(0)
    s = np.concatenate([[0.0], np.cumsum(seg)])  # path length in "time at full speed"
    total = float(s[-1])
    if total <= 1e-9:
        return Trajectory(hand, np.array([0.0, 0.05]), np.vstack([qs[0], qs[-1]]))
    # trapezoid in the normalised path parameter: unit speed, acceleration ``accel``
    ta = min(1.0 / accel, math.sqrt(total / accel))
    vpk = accel * ta
    tc = max(0.0, (total - vpk * ta) / vpk)
    duration = 2 * ta + tc
    ts = np.linspace(0.0, duration, max(2, int(duration / 0.02) + 1))

    def s_of(t: float) -> float:
        if t < ta:
            return 0.5 * accel * t * t
        if t < ta + tc:
            return 0.5 * accel * ta * ta + vpk * (t - ta)
        r = duration - t
        return total - 0.5 * accel * r * r

    out = []
    for t in ts:
        sv = min(total, max(0.0, s_of(float(t))))
        i = min(int(np.searchsorted(s, sv, side="right")) - 1, len(seg) - 1)
        a = (sv - s[i]) / seg[i] if seg[i] > 0 else 1.0
        out.append(qs[i] + a * (qs[i + 1] - qs[i]))
    return Trajectory(hand, ts, np.asarray(out))


def trajectories_conflict(
    world: World,
    a: Trajectory,
    a_start: float,
    b: Trajectory,
    b_start: float,
    dt: float = 0.05,
) -> float | None:
    """The first time the two arms, with what each holds, come closer than 1 cm, or None.

    Seed 000, 3.3: two hands acting at once; their synchronised trajectories must not collide.
    A held object follows its hand at the pose it was grasped in (``World.holds``).
    """
    c = world.plan
    world.sync_twin()
    t0, t1 = max(a_start, b_start), min(a_start + a.duration, b_start + b.duration)
    arms = {a.hand: world.arms[a.hand].twin, b.hand: world.arms[b.hand].twin}
    carried = {}
    for hand in arms:
        hold = world.holds.get(hand)
        twin = world.bodies[hold.name].twin if hold is not None and hold.name in world.bodies else -1
        if twin >= 0:
            carried[hand] = (twin, hold.in_ee)
    # what can touch what: each arm and its load against the other arm and its load
    parts = {hand: [arms[hand]] + ([carried[hand][0]] if hand in carried else []) for hand in arms}
    pairs = [(x, y) for x in parts[a.hand] for y in parts[b.hand]]
    t = t0
    while t <= t1 + 1e-9:
        for tr, st in ((a, a_start), (b, b_start)):
            q, _ = tr.sample(t - st)
            for j, v in zip(ARM_JOINTS, q, strict=True):
                p.resetJointState(arms[tr.hand], j, float(v), physicsClientId=c)
            if tr.hand in carried:
                body, (rel_pos, rel_orn) = carried[tr.hand]
                ee = p.getLinkState(arms[tr.hand], EE_LINK, computeForwardKinematics=True, physicsClientId=c)
                pos, orn = p.multiplyTransforms(ee[4], ee[5], rel_pos, rel_orn)
                p.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=c)
        if any(p.getClosestPoints(x, y, 0.01, physicsClientId=c) for x, y in pairs):
            world.sync_twin()  # the twin back as the world is
            return t
        t += dt
    world.sync_twin()
    return None
