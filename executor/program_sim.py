"""Running Flexible Programs in the PyBullet world (seed 002, III.B and VI.B).

:class:`PyBulletRobot` is a :class:`executor.program_run.ProgramRobot` whose hardware abstractions
are the simulated Franka Panda arms of :class:`executor.world.World`: every leaf of a compiled
program is carried out with the executor's public motion and perception functions, and the
facts that preconditions and the final-state check read come from geometry and contact
(:func:`executor.observe.observe`), not from symbols.

Leaf commands (seed 002, III.B: "a command to one of the hardware abstractions"):

- ``localise(O)``: ArUco perception (:meth:`executor.grasping.Skills.perceive`); the pose found is
  the leaf's result (stored in the database slot ``pose_O``).
- ``open_hand``: open the gripper; when it holds an object, the object is let go (released).
- ``move_arm(goal)``: what the goal names, read against what the hand holds and where it is:
  ``above:O`` with an empty hand is the pre-grasp of O's highest-priority collision-free grasp pose
  (:func:`executor.grasping.choose_grasp`, RRT-Connect there); ``O`` then the straight descent to
  the grasp pose; ``above:O`` while holding O is the lift; ``above:P`` while holding another object
  is the spot above its place P or the object P it goes onto (:meth:`Skills.spot_on`); ``P`` the
  straight descent there; ``above:P`` after letting go at P the retreat (straight up, then home, as
  :meth:`Skills.pick_and_place` ends, so that an idle arm never blocks a camera's view); ``safe``/``home`` RRT-Connect
  home.  ``waypoint:...`` goals (demonstrated intermediate moves with no robot meaning) take no time.
- ``close_hand(O)``: close the gripper; O counts as held only when both fingers touch it.
- ``drive(to)``: a robot on a mobile platform (``kb/robots/albert.yaml``) drives along the table's
  front edge until its arm stands the platform's standoff from ``to``; the arm must be folded first.
  A ``move_arm`` to an object or place whose spot above the arm left to drive goes above it again first.
- ``say``, ``display``, ``allocate``, ``release``, ``locking``, ``wait``, ``stop``: no physics; the
  target's duration.

Motion leaves return the simulated seconds they took.  The runner (:func:`run_program`) keeps the
program's clock: seats of a parallel group start together, so a two-armed program's time is the
makespan of its parallel schedule.  The physics carries the leaves out one after the other (an idle
arm holds its configuration meanwhile); ``sim_time`` is that sequential simulated time.  A move
ends when the arm has reached its goal (within 2 mrad, at most 0.15 s after the trajectory's end).
"""

from __future__ import annotations

import math
from collections.abc import Generator, Mapping
from typing import TYPE_CHECKING, Any

from executor.failures import ExecutionFailure
from executor.program_run import Announcing, ProgramFailure, ProgramRun, run_program
from executor.video import Video
from kb.macro import Condition
from kb.program import Program, ProgramNode
from kb.scene import Robot, Scene, load_robot, load_scene
from kb.targets import Target, load_target

if TYPE_CHECKING:
    from executor.grasping import Spot

__all__ = ["PyBulletRobot", "robot_for_target", "run_in_simulation"]

Pose = tuple[tuple[float, float, float], tuple[float, float, float, float]]


def robot_for_target(target: Target) -> Robot:
    """The PyBullet robot of a target: the arms of its robot description that its manipulators name.

    The one-armed ``panda`` target uses only the right arm of ``kb/robots/dual-panda.yaml``; ``albert``
    is one arm on the mobile platform of ``kb/robots/albert.yaml``.
    """
    base = load_robot(target.robot or "dual-panda")
    arms = tuple(a for a in base.arms if a.hand in target.manipulators)
    if not arms:
        raise ValueError(f"target {target.name}: none of its manipulators "
                         f"({', '.join(target.manipulators)}) is an arm of the robot {base.name}")
    return Robot(target.name, arms, base.source, base.platform)


class PyBulletRobot(Announcing):
    """A :class:`~executor.program_run.ProgramRobot` in a PyBullet world (see the module docstring).

    scene: the scene (name or Scene) the world is built from; target: the compiled program's target.
    seed: the world's and the motion planner's seed; time_limit: RRT-Connect's time per query.
    """

    def __init__(self, scene: Scene | str, target: Target | str, *, seed: int = 0, time_limit: float = 1.0,
                 gui: bool = False, video: Video | None = None) -> None:
        from executor.grasping import Skills
        from executor.world import World

        self.target = load_target(target) if isinstance(target, str) else target
        self.scene = load_scene(scene) if isinstance(scene, str) else scene
        self.world = World(self.scene, robot_for_target(self.target), seed=seed, gui=gui)
        if video is not None:
            self.world.watchers.append(video)
        self.skills = Skills(self.world, seed=seed, time_limit=time_limit)
        self.seen: dict[str, Pose] = {}
        self.put: dict[str, tuple[float, float]] = {}  # object -> where (x, y) a hand let go of it
        self.at: dict[str, str] = {h: "home" for h in self.world.arms}
        self._grasp: dict[str, tuple[str, Any, Pose, Pose]] = {}  # hand -> (object, grasp, pose, grasp pose)
        # hand -> (place, ee goal, onto, spot)
        self._place: dict[str, tuple[str, Pose, str | None, Spot]] = {}
        self._let_go: dict[str, tuple[str, str | None]] = {}  # hand -> (object, onto) just released
        self._facts: frozenset[Condition] | None = None
        self.unit = "program"
        self.log: list[str] = []

    # --- state read from geometry -----------------------------------------------------------------

    @property
    def sim_time(self) -> float:
        """Simulated seconds the physics ran (leaves one after the other)."""
        return self.world.time

    def places(self) -> dict[str, str]:
        """Where every object is, read from geometry and contact: a place, the object under it, or a hand."""
        from executor.observe import observe

        return {name: node.place for name, node in observe(self.world).items()}

    def facts(self) -> frozenset[Condition]:
        """``at(O, place)``, ``on(O, object)``, ``holding(hand, O)`` from geometry; ``visible(O)`` for every
        object no hand holds (the cameras see the whole table)."""
        if self._facts is None:
            out: set[Condition] = set()
            for obj, where in self.places().items():
                if where.endswith("_hand"):
                    out.add(Condition("holding", (where[: -len("_hand")], obj)))
                    continue
                rel = "at" if where in self.scene.places else "on"
                out.add(Condition(rel, (obj, where)))
                out.add(Condition("visible", (obj,)))
            self._facts = frozenset(out)
        return self._facts

    def uses(self, node: ProgramNode) -> None:
        self.unit = node.id

    def done(self, node: ProgramNode) -> None:
        self._facts = None

    # --- carrying out skill generators in the physics --------------------------------------------

    def _carry(self, gen: Generator[Any, Any, Any]) -> Any:
        """Run a skill generator to its end, stepping the physics for each action it yields."""
        from executor.grasping import Fingers, Move, Wait

        w = self.world
        try:
            action = gen.send(None)
            while True:
                t0 = w.time
                if isinstance(action, Move):
                    traj = action.traj
                    while w.time - t0 < traj.duration:
                        q, qd = traj.sample(w.time - t0)
                        w.set_arm_target(traj.hand, tuple(q), tuple(qd))
                        w.step()
                    # settle at the goal until the arm is there (at most 0.15 s, as executor.run waits)
                    goal = traj.goal
                    w.set_arm_target(traj.hand, goal, (0.0,) * len(goal))
                    end = w.time + 0.15
                    while w.time < end and max(abs(a - b) for a, b in zip(w.arm_q(traj.hand), goal,
                                                                          strict=True)) > 2e-3:
                        w.step()
                elif isinstance(action, Fingers):
                    w.set_fingers(action.hand, action.width, action.force)
                    w.settle(action.seconds)
                elif isinstance(action, Wait):
                    w.settle(action.seconds)
                action = gen.send(None)
        except StopIteration as stop:
            return stop.value
        except ExecutionFailure as exc:
            raise ProgramFailure(f"{type(exc).__name__}: {exc}", self.unit) from None

    def _timed(self, gen: Generator[Any, Any, Any]) -> float:
        t0 = self.world.time
        self._carry(gen)
        return self.world.time - t0

    # --- the hardware abstractions (ProgramRobot) -----------------------------------------------------

    def localise(self, obj: str, params: Mapping[str, str]) -> tuple[float, str]:
        if obj not in self.world.bodies:
            raise ProgramFailure(f"{obj} is not an object of the scene {self.scene.name}", self.unit)
        try:
            pose = self.skills.perceive(obj, self.unit)
        except ExecutionFailure as exc:
            raise ProgramFailure(f"{type(exc).__name__}: {exc}", self.unit) from None
        self.seen[obj] = pose
        self.put.pop(obj, None)
        x, y, z = pose[0]
        return self.target.duration("localise"), f"{obj}@{x:.3f},{y:.3f},{z:.3f}"

    def open_hand(self, hand: str, params: Mapping[str, str]) -> float:
        from executor.grasping import Fingers, Wait

        held = self.skills.held(hand)

        def gen() -> Generator[Any, Any, None]:
            if held is None:
                yield Fingers(hand, 0.08, 0.3)
                return
            # let go as Skills.place_at does: fingers a contact lock keeps shut stop touching the object
            # until the retreat (_retreat) has lifted the hand off it
            yield from self.skills._open_hand(hand, held, 0.5)
            self.world.reserved.pop(held, None)
            yield Wait(0.3)

        if held:
            place = self._place.pop(hand, None)
            self._let_go[hand] = (held, place[2] if place else None)
            # the robot knows where it put the object down: the spot its frame went to (else under the hand)
            (x, y, _), _ = place[3].pose if place else self.world.ee_pose(hand)
            self.put[held] = (x, y)
        return self._timed(gen())

    def close_hand(self, hand: str, params: Mapping[str, str]) -> float:
        from executor.grasping import Fingers
        from executor.motion import compose, invert

        obj = params.get("object", "")
        pending = self._grasp.get(hand)
        if pending is None or pending[0] != obj or self.at[hand] != obj:
            raise ProgramFailure(f"the {hand} hand is at {self.at[hand]}, not at the grasp pose of {obj}",
                                 self.unit)
        def gen() -> Generator[Any, Any, None]:
            yield Fingers(hand, 0.0, 0.7)

        d = self._timed(gen())
        left, right = self.world.finger_contacts(hand, obj)
        if not (left and right):
            raise ProgramFailure(f"GraspFailed: fingers of the {hand} hand touch {obj}: {left}, {right}", self.unit)
        _, grasp, pose, gpose = pending
        hold = self.world.attach(hand, obj, grasp.label)
        hold.in_ee = compose(invert(gpose), pose)  # plan with the perceived relation, as Skills.pick does
        self.skills.grasps.setdefault(self.unit, {})[hand] = f"{obj}:{grasp.label}"
        return d

    def move_arm(self, hand: str, goal: str, params: Mapping[str, str]) -> float:
        if hand not in self.world.arms:
            raise ProgramFailure(f"the robot {self.target.name} has no {hand} arm", self.unit)
        if goal.startswith("waypoint:"):
            return 0.0
        if goal in ("safe", "home"):
            d = self._timed(self.skills.go_home(hand, self.unit))
            self.at[hand] = goal
            return d
        above = goal.startswith("above:")
        name = goal.split(":", 1)[1] if above else goal
        held = self.skills.held(hand)
        if above:
            if held is None and hand in self._let_go and self.at[hand] == name:
                d = self._retreat(hand)
            elif held is None:
                d = self._pre_grasp(hand, name)
            elif held == name:
                d = self._lift(hand, held)
            else:
                d = self._above_spot(hand, held, name)
            self.at[hand] = goal
            return d
        if held is None:
            d = self._descend_to_grasp(hand, name)
        else:
            d = self._descend_to_spot(hand, held, name)
        self.at[hand] = name
        return d

    def _pre_grasp(self, hand: str, obj: str) -> float:
        from executor.grasping import choose_grasp
        from executor.motion import CollisionChecker
        from executor.observe import support_of

        if obj not in self.seen:
            raise ProgramFailure(f"the {hand} arm approaches {obj}, which nobody localised", self.unit)
        pose = self.seen[obj]
        rejected: list[str] = []
        w = self.world

        def gen() -> Generator[Any, Any, None]:
            grasp, q_pre, _q, gpose = yield from self.skills.until_free(
                hand, self.unit,
                lambda: choose_grasp(w, hand, obj, pose, unit=self.unit, rng=self.skills.rng, rejected=rejected))
            self._grasp[hand] = (obj, grasp, pose, gpose)
            support = support_of(w, w.bodies[obj].id)
            allow = {obj, "table"} | ({support} if support else set())
            q_pre = self.skills.reach_down(hand, gpose, (0.1,), CollisionChecker(w, hand),
                                           CollisionChecker(w, hand, allow=allow), self.unit, obj)
            yield from self.skills.goto(hand, q_pre, self.unit)

        self._let_go.pop(hand, None)
        return self._timed(gen())

    def _descend_to_grasp(self, hand: str, obj: str) -> float:
        from executor.motion import interpolate_poses, offset
        from executor.observe import support_of

        pending = self._grasp.get(hand)
        if pending is None or pending[0] != obj:
            raise ProgramFailure(f"the {hand} arm moves to {obj} without a grasp chosen for it "
                                 f"(move above:{obj} first)", self.unit)
        w = self.world
        d = 0.0
        if self.at[hand] != f"above:{obj}":
            d = self._pre_grasp(hand, obj)  # the arm left the pre-grasp pose: back there first
        gpose = self._grasp[hand][3]
        support = support_of(w, w.bodies[obj].id)
        allow = {obj, "table"} | ({support} if support else set())
        return d + self._timed(self.skills.straight(
            hand, interpolate_poses(offset(gpose, dz=0.1), gpose, 0.01), self.unit, allow=allow))

    def _lift(self, hand: str, obj: str, dz: float = 0.12) -> float:
        from executor.motion import interpolate_poses, offset

        w = self.world
        up = interpolate_poses(w.ee_pose(hand), offset(w.ee_pose(hand), dz=dz), 0.02)
        d = self._timed(self.skills.straight(hand, up, self.unit, allow={obj, "table"}, check=False))
        try:
            self.skills.check_held(hand, obj, self.unit)
        except ExecutionFailure as exc:
            raise ProgramFailure(f"{type(exc).__name__}: {exc}", self.unit) from None
        self._grasp.pop(hand, None)
        return d

    def _above_spot(self, hand: str, held: str, where: str, first: Spot | None = None) -> float:
        """Above where ``held`` goes at ``where``: the spot ``first`` (one chosen before), else the first free
        spot the arm reaches above and straight down from (:meth:`Skills.reach_spot`)."""
        s = self.skills
        try:
            spots, onto = s.spot_on(held, where, self.unit)
        except ExecutionFailure as exc:
            raise ProgramFailure(f"{type(exc).__name__}: {exc}", self.unit) from None
        if first is not None:
            spots = [first, *spots]
        allow = {"table"} | ({onto} if onto else set())

        def gen() -> Generator[Any, Any, None]:
            q_pre, spot, ee_goal = yield from s.until_free(hand, self.unit,
                                                            lambda: s.reach_spot(hand, spots, allow, self.unit))
            self._place[hand] = (where, ee_goal, onto, spot)
            yield from s.goto(hand, q_pre, self.unit)
            s.check_held(hand, held, self.unit)

        return self._timed(gen())

    def _descend_to_spot(self, hand: str, held: str, where: str) -> float:
        from executor.motion import interpolate_poses, offset

        pending = self._place.get(hand)
        if pending is None or pending[0] != where:
            raise ProgramFailure(f"the {hand} arm holds {held} down at {where} without a spot above it "
                                 f"(move above:{where} first)", self.unit)
        w = self.world
        d = 0.0
        if self.at[hand] != f"above:{where}":
            # the arm left the spot above (a mobile robot folds it to drive there): back above it first,
            # planned from where the platform stands now
            d = self._above_spot(hand, held, where, first=pending[3])
        _, ee_goal, onto, _ = self._place[hand]
        allow = {"table"} | ({onto} if onto else set())
        down = interpolate_poses(w.ee_pose(hand), offset(ee_goal, dz=0.008), 0.01)
        return d + self._timed(self.skills.straight(hand, down, self.unit, allow=allow))

    def _retreat(self, hand: str) -> float:
        from executor.motion import interpolate_poses, offset

        w = self.world
        obj, onto = self._let_go.pop(hand)
        up = interpolate_poses(w.ee_pose(hand), offset(w.ee_pose(hand), dz=0.1), 0.02)
        allow = {"table", obj} | ({onto} if onto else set())
        t0 = self.world.time
        try:
            self._carry(self.skills.straight(hand, up, self.unit, allow=allow, check=False))
        finally:
            w.finger_collisions(hand, obj, True)
        self._carry(self.skills.go_home(hand, self.unit))
        return self.world.time - t0

    def drive(self, to: str, params: Mapping[str, str]) -> float:
        """Drive the mobile platform along the table's front edge until the arms' centre faces ``to``
        (seed 002, VI.B), at the platform's speed, as far as its rail goes.

        ``to`` is a place (its centre), or an object where the robot last saw it or put it down (or,
        before either, where the scene lays it).  The arms must be folded to their safe configuration
        first: the rule safe_arm_before_drive adds that move; an arm out fails the drive.
        """
        from executor.world import DT, HOME

        w = self.world
        platform = w.robot.platform
        if platform is None:
            raise ProgramFailure(f"the robot {self.target.name} in the simulation stands on a fixed base: "
                                 f"it cannot drive to {to}", self.unit)
        for hand in w.arms:
            out = max(abs(a - b) for a, b in zip(w.arm_q(hand), HOME, strict=True))
            if out > 0.05:
                raise ProgramFailure(f"the {hand} arm is out ({out:.2f} rad from its safe configuration) "
                                     f"when the platform drives to {to}: fold it first "
                                     f"(the rule safe_arm_before_drive)", self.unit)
        goal = w.stand_for(self._where(to))
        t0 = w.time
        step = platform.speed * DT
        while abs(goal - w.platform_x) > 1e-9:
            w.move_platform(max(-step, min(step, goal - w.platform_x)))
            w.step()
        for hand, held in ((h, self.skills.held(h)) for h in w.arms):
            if held is not None:
                try:
                    self.skills.check_held(hand, held, self.unit)
                except ExecutionFailure as exc:
                    raise ProgramFailure(f"{type(exc).__name__}: {exc} while the platform drove", self.unit) from None
        return w.time - t0

    def _where(self, name: str) -> tuple[float, float]:
        """Where the robot believes a place or an object is (x, y): a place's centre; an object where it
        was last put down or seen; else where the scene lays it (the robot's map of the table)."""
        if name in self.scene.places:
            return self.scene.places[name].center
        if name in self.put:
            return self.put[name]
        if name in self.seen:
            return self.seen[name][0][0], self.seen[name][0][1]
        try:
            return self.scene.position(name)
        except KeyError:
            raise ProgramFailure(f"{name} is neither a place nor an object of the scene {self.scene.name}: "
                                 f"the robot cannot drive to it", self.unit) from None

    def allocate(self, resources: tuple[str, ...]) -> float:
        return self.target.duration("allocate")

    def release(self, resources: tuple[str, ...]) -> float:
        return self.target.duration("release")

    def locking(self, automatic: bool) -> float:
        return self.target.duration("locking")

    def wait(self, params: Mapping[str, str]) -> float:
        return self.target.duration("wait")

    def stop(self) -> float:
        return self.target.duration("stop")

    def close(self) -> None:
        self.world.close()

    def __enter__(self) -> PyBulletRobot:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def run_in_simulation(program: Program, scene: Scene | str, *, seed: int = 0, time_limit: float = 1.0,
                      library: Mapping[str, Program] | None = None, video: str | None = None,
                      ) -> tuple[ProgramRun, dict[str, str], float]:
    """Run a compiled program on its target in a PyBullet world of ``scene`` (seed 002, VI.B).

    Returns the run (its ``mismatches`` compare the program's ``post`` with facts read from
    geometry), where every object ends up (from geometry) and the simulated seconds the physics ran.
    ``video``: a GIF file to write frames of the scene camera to (:class:`executor.video.Video`).
    """
    frames = Video() if video is not None else None
    with PyBulletRobot(scene, program.robot, seed=seed, time_limit=time_limit, video=frames) as robot:
        run = run_program(program, robot, library=library)
        if video is not None and frames is not None:
            frames.write(video)
        return run, robot.places(), robot.sim_time


def _distance(a: Pose, b: Pose) -> float:
    return math.dist(a[0], b[0])
