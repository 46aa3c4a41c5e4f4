"""Running a plan: ground every functional unit in the simulated world, both hands at once.

Seed 000, 3.3-3.4 and 4.2: the two-hand schedule says which units run at the same time; each unit is
grounded by perception (ArUco), grasp choice by priority with IK, and RRT-Connect.  Units are
generators of actions; the scheduler starts a unit once every unit scheduled to end before it has
finished and its hands are free, and steps the physics with the actions of all running units, so both
arms move at the same time.  Before a motion starts, its trajectory is checked against the other arm's
running trajectory over time; on a conflict it waits for that motion to end and is replanned.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

from executor.failures import ArmInTheWay, EffectFailed, ExecutionFailure, UnsupportedMotion
from executor.report import ExecutionReport, UnitReport
from executor.video import Video
from kb.model import FunctionalUnit, HandNode, ObjectNode, Plan
from kb.scene import Robot, Scene

__all__ = ["Executor", "execute"]

_FOOD_STATES = ("cut_half",)


@dataclass
class _Active:
    unit: FunctionalUnit
    gen: Any
    hands: tuple[str, ...]
    action: Any = None
    t0: float = 0.0
    waiting_for: str | None = None
    blocked: _Blocked | None = None


@dataclass
class _Blocked:
    """A move whose goal the other arm occupies (ArmInTheWay): it is planned again once that arm has
    moved (``arms_moved``), until ``until`` (seed 000, 3.3: the hands share the work space)."""

    until: float
    arms: dict[str, tuple[float, ...]]


@dataclass
class Executor:
    """Runs plans in a PyBullet world (``gui`` opens a window; headless by default).

    time_limit/attempts: RRT-Connect's time per query and retries (each retry: new seed, twice the time).
    perturb: (metres, degrees) perturbation of the objects' start poses.
    on_world / on_step: called with the world once it is built / after every physics step (to set up
    obstacles or inject faults in tests).
    """

    scene: Scene
    robot: Robot
    seed: int = 0
    gui: bool = False
    time_limit: float = 1.0
    attempts: int = 3
    perturb: tuple[float, float] | None = None
    max_sim_time: float = 400.0
    video_every: float = 0.25
    on_world: Callable[[Any], None] | None = None
    on_step: Callable[[Any], None] | None = None

    def execute(self, plan: Plan, *, video: str | None = None) -> ExecutionReport:
        """Carry out a plan and return the report; failures are recorded in it, never raised.

        Raises ValueError before anything runs when the plan gives a unit to a hand the robot lacks
        (a plan for two hands on a one-armed robot)."""
        from executor.world import World

        missing = sorted({h for u in plan.units for h in u.occupied} - set(self.robot.hands))
        if missing:
            raise ValueError(
                f"the plan gives units to the {' and '.join(missing)} hand, which the robot {self.robot.name} "
                f"does not have (its hands: {', '.join(self.robot.hands)}); plan for this robot: "
                f"sous plan --robot {self.robot.name}"
            )
        wall0 = time.perf_counter()
        report = ExecutionReport(
            self.scene.name,
            self.seed,
            [
                UnitReport(u.id, u.motion.label, u.occupied, u.start, u.end)
                for u in plan.units
            ],
        )
        try:
            world = World(self.scene, self.robot, seed=self.seed, perturb=self.perturb, gui=self.gui,
                          parents={name: parent for name, _, parent in plan.extension})
        except Exception as exc:  # noqa: BLE001 - the report says why nothing ran
            report.failure = {"type": type(exc).__name__, "unit": None, "object": None, "message": str(exc)}
            return report
        try:
            if self.on_world is not None:
                self.on_world(world)
            frames = Video(self.video_every)
            if video is not None:
                world.watchers.append(frames)
            self._run(world, plan, report)
            self._check(world, plan, report)
            if video is not None:
                report.video = frames.write(video)
        except Exception as exc:  # noqa: BLE001 - a bug must still end in a report
            report.failure = report.failure or {
                "type": type(exc).__name__,
                "unit": None,
                "object": None,
                "message": f"internal error: {exc}",
            }
        finally:
            report.sim_time = world.time
            world.close()
            report.wall_time = time.perf_counter() - wall0
        return report

    # --- the schedule -----------------------------------------------------------------------------

    def _run(self, world: Any, plan: Plan, report: ExecutionReport) -> None:
        from executor.effects import update_heat
        from executor.grasping import ARM_WAIT, Drive, Fingers, Move, Skills, Wait, arms_moved
        from executor.motion import trajectories_conflict
        from executor.world import DT

        skills = Skills(world, seed=self.seed, time_limit=self.time_limit, attempts=self.attempts)
        self._skills = skills
        rep = {u.id: u for u in report.units}
        pending = sorted(plan.units, key=lambda u: (u.start, u.id))
        done: set[str] = set()
        active: dict[str, _Active] = {}
        heat_every = 12
        steps = 0
        failure: ExecutionFailure | None = None

        def fail(a: _Active, exc: ExecutionFailure) -> None:
            nonlocal failure
            exc.unit = exc.unit or a.unit.id
            failure = exc
            rep[a.unit.id].status = "failed"
            rep[a.unit.id].error = exc.to_json()
            rep[a.unit.id].actual_end = world.time

        while (pending or active) and failure is None:
            busy = {h for a in active.values() for h in a.hands}
            for u in list(pending):
                hands = u.occupied
                before = all(v.id in done for v in plan.units if v is not u and v.end <= u.start + 1e-6)
                if before and not (set(hands) & busy):
                    pending.remove(u)
                    active[u.id] = _Active(u, self._unit_gen(skills, u), hands)
                    rep[u.id].actual_start = world.time
                    rep[u.id].status = "running"
                    busy |= set(hands)
            if not active and pending:
                u = pending[0]
                failure = ExecutionFailure(
                    f"unit {u.id} can never start (its predecessors did not run)", unit=u.id
                )
                break
            # advance every unit that has no current action
            for uid, a in list(active.items()):
                while a.action is None and uid in active:
                    try:
                        action = a.gen.send(None)
                    except StopIteration:
                        active.pop(uid)
                        done.add(uid)
                        rep[uid].status = "done"
                        rep[uid].actual_end = world.time
                        break
                    except ExecutionFailure as exc:
                        fail(a, exc)
                        break
                    except (ValueError, KeyError) as exc:
                        fail(a, EffectFailed(f"{type(exc).__name__}: {exc}", unit=uid))
                        break
                    if isinstance(action, Move):
                        a.waiting_for = _blocking_move(
                            a, action, active.values(),
                            lambda mine, theirs, t0: trajectories_conflict(world, mine, world.time, theirs, t0),
                        )
                    a.action, a.t0 = action, world.time
                    if isinstance(action, Fingers):
                        world.set_fingers(action.hand, action.width, action.force)
                if failure is not None:
                    break
            if failure is not None:
                break
            # one physics step with every running action
            for a in active.values():
                act = a.action
                if isinstance(act, Move) and a.waiting_for is None:
                    q, qd = act.traj.sample(world.time - a.t0)
                    world.set_arm_target(act.traj.hand, tuple(q), tuple(qd))
                elif isinstance(act, Drive):  # the platform drives on by one step at its speed
                    step = world.robot.platform.speed * DT
                    world.move_platform(max(-step, min(step, act.x - world.platform_x)))
            world.step()
            if self.on_step is not None:
                self.on_step(world)
            steps += 1
            if steps % heat_every == 0:
                update_heat(world, heat_every * (1 / 240))
            if world.time > self.max_sim_time:
                failure = ExecutionFailure(f"simulated time exceeded {self.max_sim_time:.0f} s")
                break
            for a in active.values():
                act = a.action
                el = world.time - a.t0
                if isinstance(act, Move):
                    if a.blocked is not None and not arms_moved(world, a.blocked.arms):
                        if world.time > a.blocked.until:
                            fail(a, ArmInTheWay(f"the other arm stayed where the {'+'.join(a.hands)} arm goes "
                                                f"for {ARM_WAIT:g} s", unit=a.unit.id))
                            break
                        continue
                    if a.waiting_for is not None and a.blocked is None and (
                        a.waiting_for in active and isinstance(active[a.waiting_for].action, Move)
                    ):
                        continue
                    if a.waiting_for is not None:
                        try:
                            act.traj = act.replan() if act.replan else act.traj
                        except ArmInTheWay:  # the other arm stopped where this one goes: wait for it to go on
                            others = {h: world.arm_q(h) for h in world.arms if h not in a.hands}
                            until = a.blocked.until if a.blocked is not None else world.time + ARM_WAIT
                            a.blocked = _Blocked(until, others)
                            continue
                        except ExecutionFailure as exc:
                            fail(a, exc)
                            break
                        a.waiting_for = a.blocked = None
                        a.t0 = world.time
                    elif el >= act.traj.duration + 0.15:
                        a.action = None
                elif isinstance(act, Fingers | Wait) and el >= act.seconds:
                    a.action = None
                elif isinstance(act, Drive) and abs(act.x - world.platform_x) < 1e-9:
                    a.action = None
        for u in report.units:
            u.planning_time = skills.unit_planning.get(u.id, 0.0)
            u.grasps = skills.grasps.get(u.id, {})
            u.grasps_rejected = skills.rejected.get(u.id, [])
            if u.status in ("pending", "running") and failure is not None:
                u.status = "skipped" if u.status == "pending" else "failed"
        if failure is not None:
            report.failure = failure.to_json()
        report.planning_time = sum(skills.unit_planning.values())
        report.rrt_queries = list(skills.stats.queries)
        report.perception = dict(skills.perceived)

    # --- grounding units into skills ---------------------------------------------------------------

    def _unit_gen(self, skills: Any, u: FunctionalUnit) -> Any:
        from executor.working import WORKS, peel_with, work

        m = u.motion.motion
        params = dict(u.motion.params)
        ins = [n for n in u.inputs if isinstance(n, ObjectNode)]
        outs = [n for n in u.outputs if isinstance(n, ObjectNode)]
        in_place = {n.name: n.place for n in ins}
        moved = [
            n
            for n in outs
            if n.name in in_place and n.place != in_place[n.name] and not n.place.endswith("_hand")
        ]
        hand = u.hand
        w = skills.world
        if m in ("Heat", "Boil"):  # with no hand (heat.lp: a time in the text) the stove heats it by itself
            target = next((n.name for n in ins if n.name in w.bodies and w.bodies[n.name].spec.kind == "container"),
                          None)
            return _heat(skills, target, params.get("heat", "high"), u)
        if hand is None:  # the food cools or rests by itself: nothing for the robot to do
            return _wait(w, u, ins, outs)
        transfer = (m in TRANSFERS and params.get("foon") == "moves") or m in HAND_TRANSFERS
        poured = [n for n in moved if n.name in w.particles and in_place[n.name] in w.bodies]
        if poured and (m in ("PickAndPlace", "Place") or transfer):
            # a liquid goes from its container to the target as the container is poured (seed 000, 4.2)
            return _in_turn(skills.pour(hand, in_place[n.name], n.place, u.id) for n in poured)
        if m in WORKS:  # spread, roll, knead, mash, press, pat dry, scoop: with a tool's end or the fingertips
            return work(skills, u, ins, outs, moved)
        holding = any(isinstance(n, HandNode) and n.hand == hand and n.holding for n in u.inputs)
        if transfer and moved and not holding:
            # the hand takes the food to the target (scoop it, take it, spread it on)
            return _in_turn(skills.pick_and_place(hand, obj.name, obj.place, u.id) for obj in moved)
        if m == "HandOver":
            given = [n for n in ins if n.place.endswith("_hand") and n.place != f"{hand}_hand"]
            if not given:
                return _failing(UnsupportedMotion(f"{u.id}: HandOver names no object in the other hand", unit=u.id))
            giver = given[0].place.removesuffix("_hand")
            return _in_turn(skills.hand_over(giver, hand, n.name, u.id) for n in given)
        if m == "PickAndPlace" or m == "Place":
            if not moved:
                raise_later = UnsupportedMotion(
                    f"{u.id}: PickAndPlace with no object changing place", unit=u.id
                )
                return _failing(raise_later)
            # "put the tomato and the cucumber in the bowl": one after the other
            return _in_turn(skills.pick_and_place(hand, obj.name, obj.place, u.id) for obj in moved)
        if m == "Grasp":
            held = [n.holding for n in u.outputs if isinstance(n, HandNode) and n.hand == hand and n.holding]
            return (
                skills.grasp(hand, held[0], u.id)
                if held
                else _failing(UnsupportedMotion(f"{u.id}: Grasp names no object", unit=u.id))
            )
        if m == "Release":
            held = [n.holding for n in u.inputs if isinstance(n, HandNode) and n.hand == hand and n.holding]
            if not held:
                return _failing(UnsupportedMotion(f"{u.id}: Release names no object", unit=u.id))
            target = next((n.place for n in outs if n.name == held[0]), None)
            return skills.release(hand, held[0], target, u.id)
        if m == "Cut" or m == "Peel":
            foods = [n.name for n in ins if w.bodies.get(n.name) is not None and w.bodies[n.name].spec.kind == "food"]
            if not foods:
                return _failing(UnsupportedMotion(f"{u.id}: nothing to {m.lower()}", unit=u.id))
            if m == "Cut":
                return _in_turn(skills.cut(hand, food, u.id) for food in foods)
            return _in_turn(peel_with(skills, hand, food, u.id) for food in foods)
        if m == "Pour":
            content = next((n for n in outs if n.name in in_place and n.place != in_place[n.name]), None)
            if content is None:
                return _failing(UnsupportedMotion(f"{u.id}: Pour moves nothing", unit=u.id))
            source = in_place[content.name]
            return skills.pour(hand, source, content.place, u.id)
        if m in ("TurnOn", "TurnOff", "AdjustHeat"):  # AdjustHeat: the switch of a stove that is on, to a level
            app = next(
                (n.name for n in ins if n.name in w.bodies and w.bodies[n.name].spec.extra.get("switch")),
                None,
            )
            if app is None:
                return _failing(UnsupportedMotion(f"{u.id}: no appliance with a switch", unit=u.id))
            return skills.press_switch(hand, app, u.id, on=m != "TurnOff", level=params.get("heat"))
        if m in ("StirFry", "Fry", "Stir", "Mix", "Flip"):  # Flip: the spatula turns the food in its pan
            return _stir_fry(skills, u, ins)
        if m == "Crack":  # "crack the eggs into the bowl": one after the other
            eggs = [n for n in moved if n.name in w.bodies]
            if not eggs:
                return _failing(UnsupportedMotion(f"{u.id}: Crack puts no egg into a container", unit=u.id))
            return _in_turn(skills.crack(hand, egg.name, egg.place, u.id) for egg in eggs)
        if m == "Season":
            before = {n.name: n.state for n in ins}  # what the unit seasons: seasoned after it, not before
            seasoned = [n.name for n in outs
                        if "seasoned" in n.state and n.name in before and "seasoned" not in before[n.name]]
            shakers = [n.name for n in ins if n.name in w.bodies and any(c.place == n.name for c in ins)
                       and n.name not in seasoned]
            if not seasoned or not shakers:
                return _failing(UnsupportedMotion(f"{u.id}: Season names no shaker or nothing it seasons", unit=u.id))
            return _in_turn(skills.season(hand, shakers[0], name, u.id) for name in seasoned)
        return _failing(UnsupportedMotion(f"{u.id}: the executor has no skill for {m}", unit=u.id))

    # --- checking --------------------------------------------------------------------------------------

    def _check(self, world: Any, plan: Plan, report: ExecutionReport) -> None:
        from executor.observe import compare_final, observe

        world.settle(0.3)
        seen = observe(world)
        report.observed = [n.to_json() for n in seen.values()]
        mismatches, unverified = compare_final(world, plan, seen)
        report.mismatches = [m.to_json() for m in mismatches]
        report.unverified = unverified

TRANSFERS = frozenset({"Scoop", "Remove", "Take", "Drain", "Fill", "Spread", "Coat"})
"""FOON's motions that move food with a tool or the hand (``kb/foon_units/main/foon_transfer.lp``): with
``foon: moves`` the food lands in the target.  A liquid is poured there from its container; a solid
food is carried there by a free hand, or on the tool's end (scoop, spread: :mod:`executor.working`)."""


HAND_TRANSFERS = frozenset({"Fill", "Garnish", "Divide", "Cover"})
"""Text motions whose unit moves what it names with a free hand (``kb/units/main``: fill the bowl with
oil, garnish a plate with basil, divide the salad among plates, cover the pot with its lid): done as a
transfer, a liquid poured from its container, anything else picked and placed; the states they give
(``covered``, ``divided``) the final-state check reports unverified."""


def _blocking_move(a: _Active, move: Any, active: Iterable[_Active],
                   conflict: Callable[[Any, Any, float], float | None]) -> str | None:
    """The unit whose moving arm the new ``move`` of unit ``a`` must wait for, or None (seed 000,
    3.3: the two arms' synchronised trajectories must not collide).

    It waits for a move under way that its trajectory comes too near (``conflict(mine, theirs,
    their start)`` gives the first time, or None).  A move that is itself waiting stands still, and
    ``move`` was planned around that arm where it stands: waiting for it would keep both arms
    waiting for each other for ever."""
    from executor.grasping import Move

    for other in active:
        theirs = other.action
        if other is a or other.waiting_for is not None or not isinstance(theirs, Move):
            continue
        if conflict(move.traj, theirs.traj, other.t0) is not None:
            return other.unit.id
    return None


def _in_turn(skills: Iterable[Any]) -> Any:
    """One skill after the other, as one unit's skill (a unit that names two foods cuts both)."""
    for skill in skills:
        yield from skill


def _failing(exc: ExecutionFailure) -> Any:
    raise exc
    yield  # pragma: no cover - makes this a generator


WAIT_CLOCK = 60.0
"""Seconds of a wait (a unit that takes no hand: Rest, Cool) per simulated second: the simulation runs
a compressed kitchen clock, as its heat model does (:func:`executor.effects.update_heat`)."""


def _wait(world: Any, u: FunctionalUnit, ins: list[ObjectNode], outs: list[ObjectNode]) -> Any:
    """A unit that takes no hand (planning.lp's handless/1): the simulation runs on for the unit's
    duration on the compressed clock (:data:`WAIT_CLOCK`, from 0.5 s to 10 s) while the hands work,
    then the objects take the states the unit gives them; the simulation does not model those
    (``cooled``, ``rested``: the final-state check reports them unverified)."""
    from executor.effects import give_states
    from executor.grasping import Wait

    yield Wait(min(max(u.duration / WAIT_CLOCK, 0.5), 10.0))
    give_states(world, ins, outs)  # what the unit undoes (hot no more) and gives (cooled, rested)


def _heat(skills: Any, target: str | None, level: str, u: FunctionalUnit) -> Any:
    """Heat (seed 000, 4.2): wait with the target on a burner that is on until it is hot; a heat for
    the text's time (no hand) lasts at least that time on the compressed clock (:data:`WAIT_CLOCK`)."""
    from executor.grasping import Wait

    w = skills.world
    if target is None:
        raise EffectFailed(f"{u.id}: nothing to heat", unit=u.id)
    for name, b in w.bodies.items():
        if b.spec.kind == "appliance":
            w.state.heat_level[name] = level
    # a heat for the text's time (no hand: heat.lp) lasts at least that time on the compressed clock
    least = w.time + (min(max(u.duration / WAIT_CLOCK, 0.5), 10.0) if u.hand is None else 0.0)
    limit = max(least, w.time + max(4.0, min(15.0, u.duration)))
    while w.time < limit:
        if "hot" in w.state.states.get(target, ()) and w.time >= least:
            return
        yield Wait(0.2)
    raise EffectFailed(f"{target} did not get hot (is it on a burner that is on?)", unit=u.id, obj=target)


def _stir_fry(skills: Any, u: FunctionalUnit, ins: list[ObjectNode]) -> Any:
    """StirFry (seed 000, 4.2): the other hand holds the pan while the tool hand stirs in it."""
    from executor.grasping import Wait

    w = skills.world
    hand = u.hand
    hands = tuple(u.hands or (hand,))
    pan = next(
        (
            n.name
            for n in ins
            if n.name in w.bodies
            and w.bodies[n.name].spec.kind == "container"
            and w.bodies[n.name].spec.inner_radius
        ),
        None,
    )
    food = [
        n.name
        for n in ins
        if (n.name in w.bodies or n.name in w.pieces)
        and (w.bodies.get(n.name) is None or w.bodies[n.name].spec.kind == "food")
    ]
    if pan is None:
        raise EffectFailed(f"{u.id}: no pan to stir in", unit=u.id)
    other = next((h for h in hands if h != hand), None)
    if skills.held(hand) is None:
        tool = next(
            (n.holding for n in u.inputs if isinstance(n, HandNode) and n.hand == hand and n.holding), None
        )
        if tool is None:
            raise EffectFailed(f"{u.id}: the {hand} hand holds no tool to stir with", unit=u.id)
        yield from skills.grasp(hand, tool, u.id)
    if other is not None and skills.held(other) != pan:
        yield from skills.hold_in_place(other, pan, u.id)
    yield from skills.stir(hand, pan, u.id)
    limit = w.time + 8.0
    while w.time < limit and any("fried" not in w.state.states.get(f, ()) for f in food):
        yield Wait(0.2)
    if other is not None:
        yield from skills.let_go(other, u.id)
    for f in food:
        if "fried" not in w.state.states.get(f, ()) and u.motion.motion in ("StirFry", "Fry"):
            raise EffectFailed(
                f"{f} did not fry (pan {math.floor(w.state.temperature.get(pan, 0))} C)", unit=u.id, obj=f
            )


def execute(
    plan: Plan,
    scene: Scene,
    robot: Robot,
    *,
    seed: int = 0,
    video: str | None = None,
    gui: bool = False,
    **options: Any,
) -> ExecutionReport:
    """Ground and run a plan in simulation and check the final state (seed 000, 3.4 and 4.2)."""
    return Executor(scene, robot, seed=seed, gui=gui, **options).execute(plan, video=video)
