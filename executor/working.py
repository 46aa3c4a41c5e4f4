"""Working food where it lies, with a held tool or the bare hand (seed 000, 4.2, in kind).

Seed 000 grounds each main motion in a skill: the knife's cut, the peeler's strokes, the spatula's
stirring.  The motions the web recipes' units add (``kb/units/main``: peel, spread, roll, knead,
mash, press, dry, scoop) are grounded here on three movements of the *working end* -- the far end of
a held tool's blade or head (:func:`working_end`), else the closed fingertips:

* :func:`run_along`: the end runs through the top of the food from end to end of its long axis, in
  lanes side by side (peel, spread, roll);
* :func:`press_down`: the end comes down into the top of the food at spots along it and up again
  (mash, press, knead, pat dry);
* :func:`carry_on_end`: the end sinks into a food, which then sticks to it, and sets it down on a
  target (scoop; the stuff a knife spreads).

What the working does to the food (its skin taken off, a spread smoothed, dough flattened, a potato
crushed) is not simulated: the end passes through the top of the food without pushing it, as the
knife goes down its cut.  The food takes the unit's state only when the end reached the last pose of
each path and is then in the food (its distance to it measured), and the food stayed where it was
seen: the final-state check reads a state the geometry earned.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator, Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import pybullet as p

from executor.effects import give_states, peel
from executor.failures import EffectFailed, IKUnsolvable, UnsupportedMotion
from executor.grasping import Fingers, SkillGen, Skills, Wait
from executor.motion import CollisionChecker, cartesian_path, compose, interpolate_poses, invert, offset, solve_ik
from executor.observe import place_of_body, support_of
from executor.world import FINGERS, HOME, Pose, World
from kb.model import FunctionalUnit, HandNode, ObjectNode
from kb.props import PropSpec

__all__ = ["WORKS", "Work", "work", "bodies_of", "working_end", "run_along", "press_down", "carry_on_end", "peel_with"]

#: radians the working end is tilted down (the handle raised behind it) while it works a food
PITCH = math.radians(30.0)
#: metres the peeler's blade runs below the top of the food (the skin it takes off)
PEEL_DEPTH = 0.002
#: metres the closed fingertips reach below the grasp point (the Panda hand, pointing down)
FINGERTIPS = 0.012
#: metres a worked food may be pushed before the working counts as failed
STAY = 0.02
#: metres a tool's end sinks into a food it carries (a spoonful, the butter on a knife)
CARRY_DEPTH = 0.004


@dataclass(frozen=True)
class Work:
    """How a unit works its food: the movement (``along``, ``down`` or ``carry``), how many strokes
    or presses, how far below the food's top the end reaches (m), and what the food is then."""

    movement: str
    times: int
    depth: float
    doing: str


WORKS: dict[str, Work] = {
    "Spread": Work("along", 2, 0.002, "spread on"),
    "Roll": Work("along", 3, 0.004, "rolled"),
    "Knead": Work("down", 4, 0.008, "kneaded"),
    "Mash": Work("down", 3, 0.008, "mashed"),
    "Press": Work("down", 2, 0.006, "pressed"),
    "Dry": Work("down", 2, 0.002, "patted dry"),
    "Scoop": Work("carry", 1, CARRY_DEPTH, "scooped"),
}
"""The units (``kb/units/main``) the movements ground; a unit's hand holds its tool, or works bare."""


def working_end(spec: PropSpec) -> tuple[float, float, float]:
    """The point of a tool that works the food, in the tool's frame: the bottom of the far end of the
    part that reaches furthest along x (a knife's blade, a peeler's, a spatula's head).  Tilted down
    by :data:`PITCH`, it is the tool's lowest point: all the rest lies behind and above it."""
    head = max(spec.parts, key=lambda part: part.footprint()[1])
    return head.footprint()[1], head.at[1], head.at[2] - head.half_height


def _end_pose(world: World, hand: str, at: tuple[float, float, float], yaw: float) -> Pose:
    """The hand's pose that puts its working end at ``at``: a held tool's end with the tool pointing
    along ``yaw`` and tilted down by :data:`PITCH`; the bare hand's fingertips pointing down."""
    hold = world.holds.get(hand)
    if hold is None:
        orn = tuple(p.getQuaternionFromEuler((math.pi, 0.0, yaw)))
        return (at[0], at[1], at[2] + FINGERTIPS), orn  # type: ignore[return-value]
    end = working_end(world.bodies[hold.name].spec)
    orn = tuple(p.getQuaternionFromEuler((0.0, PITCH, yaw)))
    tool = compose((at, orn), invert((end, (0.0, 0.0, 0.0, 1.0))))  # type: ignore[arg-type]
    return compose(tool, invert(hold.in_ee))


def bodies_of(world: World, name: str) -> list[str]:
    """The bodies a unit works when it names ``name``: the food itself, or each of its pieces once it
    is cut (the halves of a potato are mashed one after the other)."""
    if name in world.bodies:
        return [name]
    pieces = [n for n in world.pieces.get(name, ()) if n in world.bodies]
    if not pieces:
        raise EffectFailed(f"{name} is not in the simulation", obj=name)
    return pieces


def _surface(world: World, name: str, pose: Pose) -> tuple[tuple[float, float, float, float],
                                                            Callable[[float, float], float]]:
    """The area to work, in the object's frame (xmin, xmax, ymin, ymax), and the height of its top at
    a point of that frame, from the object's model (``kb/props.yaml``) at its perceived pose: a
    food's top (an ellipsoid's falls away from its middle, a slice's is flat), or the floor of a
    container (a batter spread in its pan)."""
    spec = world.bodies[name].spec
    base = pose[0][2]
    if spec.kind == "container" and spec.inner_radius:
        r = 0.5 * spec.inner_radius
        sx, sy, sz = spec.support or (0.0, 0.0, 0.006)
        return (sx - r, sx + r, sy - r, sy + r), lambda x, y: base + sz

    def height(x: float, y: float) -> float:
        tops = [t for part in spec.parts if (t := _part_top(part, x, y)) is not None]
        return base + (max(tops) if tops else spec.height)

    return spec.footprint(), height


def _part_top(part: Any, x: float, y: float) -> float | None:
    """The height of one part's top above (x, y) of the object's frame, or None off the part."""
    (ax, ay, az), shape, d = part.at, part.shape, part.dims
    if shape == "ellipsoid":
        u = ((x - ax) / d[0]) ** 2 + ((y - ay) / d[1]) ** 2
        return az + d[2] * math.sqrt(1.0 - u) if u < 1.0 else None
    if shape == "box":
        return az + d[2] / 2 if abs(x - ax) <= d[0] / 2 and abs(y - ay) <= d[1] / 2 else None
    if shape == "cylinder":
        return az + d[1] / 2 if math.hypot(x - ax, y - ay) <= d[0] else None
    return None  # a ring is a wall: nothing is worked on it


def _on_which(world: World, name: str) -> set[str]:
    """What a food lies on or in (its board, its bowl): the working end may come near it."""
    below = support_of(world, world.bodies[name].id)
    return {below} if below else set()


@contextmanager
def _passing_through(world: World, hand: str, names: Iterable[str]) -> Iterator[None]:
    """The working end passes through the foods it works (their deformation is not simulated)."""
    tool = world.holds[hand].name if hand in world.holds else None
    names = [n for n in names if n in world.bodies or n in world.pieces]

    def contact(enable: bool) -> None:
        for n in names:
            if tool is not None:
                world.pair_collisions(tool, n, enable)
            else:
                world.finger_collisions(hand, n, enable)

    contact(False)
    try:
        yield
    finally:
        contact(True)


def _bare(skills: Skills, hand: str) -> SkillGen:
    """A hand that works with no tool closes its fingers: the fingertips are its working end."""
    if skills.held(hand) is None:
        yield Fingers(hand, 0.0, 0.3)


def _touching(world: World, hand: str, name: str) -> bool:
    """Whether the working tool, or a fingertip of the bare hand, is in ``name`` or within 2 mm of it
    (the pair does not collide while it is worked, but its distance is still measured)."""
    tool = world.holds[hand].name if hand in world.holds else None
    ids = world.ids_of(name)
    if tool is not None:
        return any(p.getClosestPoints(world.bodies[tool].id, i, 0.002, physicsClientId=world.sim) for i in ids)
    arm = world.arms[hand].body
    return any(p.getClosestPoints(arm, i, 0.002, linkIndexA=j, physicsClientId=world.sim) for j in FINGERS for i in ids)


def _worked(world: World, hand: str, goal: Pose, what: str, unit: str) -> None:
    """The working end reached the last pose of its path, and there it is in the food: else the food
    is not where it was seen, or the arm could not go on."""
    off = math.dist(world.ee_pose(hand)[0], goal[0])
    if off > 0.01:
        raise EffectFailed(f"the working end stopped {off * 100:.0f} cm short of its path on {what}",
                           unit=unit, obj=what)
    if not _touching(world, hand, what):
        raise EffectFailed(f"the working end is not in {what} at the end of its path (it is not where it was seen)",
                           unit=unit, obj=what)


def _stayed(world: World, name: str, before: tuple[float, ...], unit: str, doing: str) -> None:
    moved = math.dist(before[:2], world.pose(name)[0][:2])
    if moved > STAY:
        raise EffectFailed(f"{name} was pushed {moved * 100:.0f} cm while it was {doing}", unit=unit, obj=name)


def _above(skills: Skills, hand: str, candidates: Iterable[tuple[Pose, Any]], what: str, unit: str,
           allow: Iterable[str] = ()) -> tuple[tuple[float, ...], Any]:
    """The first candidate hand pose (with what it stands for) whose IK solves without collision."""
    w = skills.world
    checker = CollisionChecker(w, hand, held=skills.held(hand), allow=allow)
    for pose, meaning in candidates:
        q = solve_ik(w, hand, pose, HOME, checker=checker, rng=skills.rng, restarts=3)
        if q is not None:
            return q, meaning
    raise IKUnsolvable(f"the {hand} hand cannot bring its working end above {what}", unit=unit, obj=what)


def _look_at(skills: Skills, hand: str, body: str, unit: str) -> Generator[Any, Any, tuple[Any, ...]]:
    """Come within reach of ``body`` and perceive it: its pose as seen, where it truly lay then (to
    tell later whether it was pushed), the area to work and its top (:func:`_surface`), its yaw."""
    w = skills.world
    yield from skills.come_within_reach(hand, body, unit)
    pose = yield from skills.look_again_from_home(hand, unit, lambda: skills.perceive(body, unit))
    area, height = _surface(w, body, pose)
    return pose, w.pose(body)[0], area, height, p.getEulerFromQuaternion(pose[1])[2]


def _set_off(skills: Skills, hand: str, q: tuple[float, ...], unit: str) -> SkillGen:
    """To the configuration above the first stroke, press or spoonful; a held tool must still be held."""
    yield from skills.goto(hand, q, unit)
    tool = skills.held(hand)
    if tool is not None:
        skills.check_held(hand, tool, unit)


def _done(skills: Skills, hand: str, before: dict[str, tuple[float, ...]], unit: str, doing: str) -> SkillGen:
    """After the working: the tool still in the hand, and every worked food where it lay."""
    yield Wait(0.05)  # contacts (the fingers' on the tool) are found again at the next steps
    tool = skills.held(hand)
    if tool is not None:
        skills.check_held(hand, tool, unit)
    for n, at in before.items():
        _stayed(skills.world, n, at, unit, doing)


def _over(skills: Skills, hand: str, pose: Pose, allow: set[str], what: str, unit: str) -> SkillGen:
    """To ``pose``, above the next lane or spot: in a straight line, else (where the arm cannot go
    straight there: a mobile arm near the edge of its reach) by RRT-Connect to its IK solution."""
    w = skills.world
    if math.dist(w.ee_pose(hand)[0], pose[0]) < 0.002:
        return
    try:
        yield from skills.straight(hand, interpolate_poses(w.ee_pose(hand), pose, 0.01), unit, allow=allow)
    except IKUnsolvable:
        q, _ = yield from skills.until_free(
            hand, unit, lambda: _above(skills, hand, [(pose, None)], what, unit, allow=allow))
        yield from skills.goto(hand, q, unit, allow=allow)


def run_along(skills: Skills, hand: str, body: str, unit: str, *, strokes: int, depth: float,
              doing: str = "worked", over: Iterable[str] = ()) -> SkillGen:
    """Run the working end through the top of ``body``, ``depth`` below it, from end to end of its
    long axis (the middle 60 %), ``strokes`` times side by side; either way along, whichever the arm
    holds (seed 000, 4.2, as the peeler runs along a potato).  ``over``: bodies that lie on it and are
    worked too (the butter the knife spreads over the bread): the end passes through them, and they
    too must stay where they lay."""
    w = skills.world
    over = list(over)
    before = {n: w.pose(n)[0] for n in over}  # where they lay when the body was seen
    pose, before[body], (x0, x1, y0, y1), height, fyaw = yield from _look_at(skills, hand, body, unit)
    c, s = math.cos(fyaw), math.sin(fyaw)

    def end_at(x: float, y: float, yaw: float, dz: float) -> Pose:
        """The hand's pose with the end ``dz`` above the top at (x, y) of the object's frame."""
        at = (pose[0][0] + c * x - s * y, pose[0][1] + s * x + c * y, height(x, y) + dz)
        return _end_pose(w, hand, at, yaw)

    lanes = [y0 + (y1 - y0) * (k + 1) / (strokes + 1) for k in range(strokes)]
    start, end = x0 + 0.2 * (x1 - x0), x1 - 0.2 * (x1 - x0)
    # one end to the other or back, the tool pointing along the stroke or turned up to a quarter round
    # from it (a mobile arm near the edge of its reach can follow the stroke only so)
    turns = [math.radians(d) for d in (0, 30, -30, 60, -60, 90, -90)]
    ways = [(a, b, fyaw + back + turn) for turn in turns for a, b, back in ((start, end, 0.0), (end, start, math.pi))]

    def lane(sx: float, ex: float, y: float, yaw: float) -> list[Pose]:
        """Down from above the lane's start into the food, then along the top, ``depth`` under it all
        the way (it falls away from a round food's middle)."""
        down = interpolate_poses(end_at(sx, y, yaw, 0.03), end_at(sx, y, yaw, -depth), 0.005)
        n = max(2, math.ceil(abs(ex - sx) / 0.005))
        return down + [end_at(sx + (ex - sx) * k / n, y, yaw, -depth) for k in range(1, n + 1)]

    def first_lane() -> tuple[tuple[float, ...], tuple[float, float, float]]:
        """The way along (one end to the other, or back) whose whole first lane the arm can follow."""
        failure: IKUnsolvable | None = None
        for sx, ex, yaw in ways:
            try:
                q, _ = _above(skills, hand, [(end_at(sx, lanes[0], yaw, 0.03), None)], body, unit)
                cartesian_path(w, hand, q, lane(sx, ex, lanes[0], yaw), unit=unit)
            except IKUnsolvable as e:
                failure = e
                continue
            return q, (sx, ex, yaw)
        assert failure is not None
        raise failure

    yield from _bare(skills, hand)
    q, (sx, ex, yaw) = yield from skills.until_free(hand, unit, first_lane)
    yield from _set_off(skills, hand, q, unit)
    allow = {body, "table", *over} | _on_which(w, body) | set(skills.contents(body))
    with _passing_through(w, hand, {body, *over} | set(skills.contents(body))):
        for y in lanes:
            yield from _over(skills, hand, end_at(sx, y, yaw, 0.03), allow, body, unit)
            path = lane(sx, ex, y, yaw)
            yield from skills.straight(hand, path, unit, allow=allow, speed=0.1, check=False)
            _worked(w, hand, path[-1], body, unit)
            up = interpolate_poses(w.ee_pose(hand), offset(w.ee_pose(hand), dz=0.04), 0.01)
            yield from skills.straight(hand, up, unit, allow=allow, check=False)
    yield from _done(skills, hand, before, unit, doing)


def press_down(skills: Skills, hand: str, body: str, unit: str, *, presses: int, depth: float,
               doing: str = "worked") -> SkillGen:
    """Bring the working end down into the top of ``body``, ``depth`` below it, at ``presses`` spots
    along its long axis, and up again between them (a masher's or the fingertips' presses)."""
    w = skills.world
    pose, lay, (x0, x1, y0, y1), height, fyaw = yield from _look_at(skills, hand, body, unit)
    c, s = math.cos(fyaw), math.sin(fyaw)
    ym = (y0 + y1) / 2
    spots = [x0 + (x1 - x0) * (0.5 if presses == 1 else 0.25 + 0.5 * k / (presses - 1)) for k in range(presses)]

    def end_at(x: float, yaw: float, dz: float) -> Pose:
        at = (pose[0][0] + c * x - s * ym, pose[0][1] + s * x + c * ym, height(x, ym) + dz)
        return _end_pose(w, hand, at, yaw)

    yaws = [fyaw, fyaw + math.pi, fyaw + math.pi / 2, fyaw - math.pi / 2]
    yield from _bare(skills, hand)
    q, yaw = yield from skills.until_free(
        hand, unit, lambda: _above(skills, hand, ((end_at(spots[0], yaw, 0.03), yaw) for yaw in yaws), body, unit))
    yield from _set_off(skills, hand, q, unit)
    allow = {body, "table"} | _on_which(w, body) | set(skills.contents(body))
    with _passing_through(w, hand, {body} | set(skills.contents(body))):
        for x in spots:
            yield from _over(skills, hand, end_at(x, yaw, 0.03), allow, body, unit)
            path = interpolate_poses(w.ee_pose(hand), end_at(x, yaw, -depth), 0.004)
            yield from skills.straight(hand, path, unit, allow=allow, speed=0.15, check=False)
            _worked(w, hand, path[-1], body, unit)
            up = interpolate_poses(w.ee_pose(hand), end_at(x, yaw, 0.03), 0.01)
            yield from skills.straight(hand, up, unit, allow=allow, check=False)
    yield from _done(skills, hand, {body: lay}, unit, doing)


def carry_on_end(skills: Skills, hand: str, body: str, target: str, unit: str, *,
                 depth: float = CARRY_DEPTH) -> SkillGen:
    """The held tool's end sinks ``depth`` into the top of the food ``body``, which then sticks to it
    (a spoonful, the butter on a knife), and sets it down on ``target`` (an object's support, or a
    free spot of a place), turned as the arm can; the food must then lie on or in the target."""
    w = skills.world
    tool = skills.held(hand)
    if tool is None:
        raise EffectFailed(f"the {hand} hand holds no tool to carry {body} on", unit=unit, obj=body)
    pose, _, (x0, x1, y0, y1), height, fyaw = yield from _look_at(skills, hand, body, unit)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    mid = compose(pose, ((cx, cy, 0.0), (0.0, 0.0, 0.0, 1.0)))[0]
    top = height(cx, cy)

    def end_at(yaw: float, dz: float) -> Pose:
        return _end_pose(w, hand, (mid[0], mid[1], top + dz), yaw)

    yaws = [fyaw + k * math.pi / 2 for k in range(4)]
    q, yaw = yield from skills.until_free(
        hand, unit, lambda: _above(skills, hand, ((end_at(yaw, 0.04), yaw) for yaw in yaws), body, unit))
    yield from _set_off(skills, hand, q, unit)
    allow = {body, "table"} | _on_which(w, body)
    with _passing_through(w, hand, [body]):
        down = interpolate_poses(w.ee_pose(hand), end_at(yaw, -depth), 0.005)
        yield from skills.straight(hand, down, unit, allow=allow, speed=0.15, check=False)
        _worked(w, hand, down[-1], body, unit)
        w.stick(body, tool)
        try:
            up = interpolate_poses(w.ee_pose(hand), offset(w.ee_pose(hand), dz=0.08), 0.01)
            yield from skills.straight(hand, up, unit, allow=allow, check=False)
            yield from _set_down(skills, hand, body, target, unit)
        finally:
            w.unstick(body)
        yield Wait(0.4)  # the food settles where it was let go
        up = interpolate_poses(w.ee_pose(hand), offset(w.ee_pose(hand), dz=0.06), 0.01)
        yield from skills.straight(hand, up, unit, allow={body, target, "table"}, check=False)
    yield Wait(0.2)  # and comes to rest there
    if place_of_body(w, w.bodies[body].id) != target:
        raise EffectFailed(f"{body} did not land on {target}", unit=unit, obj=body)


def _set_down(skills: Skills, hand: str, body: str, target: str, unit: str) -> SkillGen:
    """Take the food stuck on the tool's end over the target and lower it to just above its spot."""
    w = skills.world
    yield from skills.come_within_reach(hand, target, unit)  # a mobile robot drives there, the food on the end
    spots, onto = yield from skills.look_again_from_home(hand, unit, lambda: skills.spot_on(body, target, unit))
    ee = w.ee_pose(hand)
    food_in_ee = compose(invert(ee), w.pose(body))
    food_orn = w.pose(body)[1]

    def hand_for(spot: Pose, a: float, dz: float) -> Pose:
        """The hand's pose with the food's frame ``dz`` above ``spot``, the whole turned by ``a``."""
        turned = p.multiplyTransforms((0, 0, 0), p.getQuaternionFromEuler((0.0, 0.0, a)), (0, 0, 0), food_orn)[1]
        return compose(((spot[0][0], spot[0][1], spot[0][2] + dz), tuple(turned)), invert(food_in_ee))

    candidates = [(hand_for(s.pose, a, 0.06), (s, a)) for s in spots for a in (0.0, math.pi / 2, -math.pi / 2, math.pi)]
    q, (spot, a) = yield from skills.until_free(
        hand, unit, lambda: _above(skills, hand, candidates, target, unit, allow={body}))
    yield from skills.goto(hand, q, unit, allow={body})
    allow = {body, "table"} | ({onto} if onto else set()) | set(skills.contents(onto))
    down = interpolate_poses(w.ee_pose(hand), hand_for(spot.pose, a, 0.004), 0.01)
    yield from skills.straight(hand, down, unit, allow=allow, speed=0.15, check=False)
    skills.known[body] = spot.pose[0]  # where it is let go: a mobile robot comes back to it there


def peel_with(skills: Skills, hand: str, food: str, unit: str, *, strokes: int = 2) -> SkillGen:
    """Peel (kb/units/main/peel.lp): the held peeler's blade runs along the top of the food
    (:func:`run_along`, :data:`PEEL_DEPTH` below it), and the food is then peeled
    (:func:`executor.effects.peel`)."""
    if skills.held(hand) is None:
        raise EffectFailed(f"the {hand} hand holds no peeler to peel {food}", unit=unit, obj=food)
    for body in bodies_of(skills.world, food):
        yield from run_along(skills, hand, body, unit, strokes=strokes, depth=PEEL_DEPTH, doing="peeled")
    peel(skills.world, food)


# --- units -----------------------------------------------------------------------------------------


def work(skills: Skills, u: FunctionalUnit, ins: list[ObjectNode], outs: list[ObjectNode],
         moved: list[ObjectNode]) -> SkillGen:
    """Ground one unit of :data:`WORKS`.  Its hand takes up the tool the plan has it hold (else it
    works bare).  What the unit moves goes on the tool's end to its target (the spoonful; the butter
    the knife then spreads along the bread), or, with a bare hand, is put there first (pressed into
    the pan); then each food whose state the unit changes is worked.  The foods then take the
    states the unit gives them (:func:`executor.effects.give_states`)."""
    w = skills.world
    hand = u.hand
    assert hand is not None
    how = WORKS[u.motion.motion]
    tool = next((n.holding for n in u.inputs if isinstance(n, HandNode) and n.hand == hand and n.holding), None)
    if tool is not None and skills.held(hand) is None:
        yield from skills.grasp(hand, tool, u.id)
    if any(n.name in w.particles for n in moved):
        raise UnsupportedMotion(f"{u.id}: a liquid is not {how.doing} with a tool in the simulation", unit=u.id)
    for n in moved:
        if skills.held(hand) is not None:  # on the tool's end, piece by piece
            for body in bodies_of(w, n.name):
                yield from carry_on_end(skills, hand, body, n.place, u.id)
        else:
            yield from skills.pick_and_place(hand, n.name, n.place, u.id)
    worked = _changed(ins, outs)
    if how.movement == "along":
        # the surface a stuff was spread onto, with the stuff on it; else each food where it lies
        onto = {n.place: [b for m in moved if m.place == n.place for b in bodies_of(w, m.name)]
                for n in moved if n.place in w.bodies}
        for name, over in (onto.items() if onto else ((n, []) for n in worked)):
            for body in bodies_of(w, name):
                yield from run_along(skills, hand, body, u.id, strokes=how.times, depth=how.depth,
                                     doing=how.doing, over=over)
    elif how.movement == "down":
        for body in (b for name in worked for b in bodies_of(w, name)):
            yield from press_down(skills, hand, body, u.id, presses=how.times, depth=how.depth, doing=how.doing)
    if skills.held(hand) is None:
        yield Fingers(hand, 0.08, 0.3)
    give_states(w, ins, outs)
    yield from skills.go_home(hand, u.id)


def _changed(ins: list[ObjectNode], outs: list[ObjectNode]) -> list[str]:
    """The objects whose states the unit changes (what it works), in the unit's order."""
    before = {n.name: set(n.state) for n in ins}
    return [n.name for n in outs if n.name in before and set(n.state) != before[n.name]]
