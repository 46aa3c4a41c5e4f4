"""Working food with a tool's end or the fingertips (executor/working.py): spread, mash, roll, knead,
press, pat dry and scoop, planned from text in the paper-potato scene and run in the simulation."""

from __future__ import annotations

import math
from dataclasses import replace

import pybullet as p
import pytest

from executor import Executor
from executor.working import PITCH, working_end
from kb.props import prop_for
from kb.scene import SceneObject, load_robot, load_scene
from reasoner import plan_recipe


def _scene(*extra: SceneObject, without: tuple[str, ...] = ()):
    scene = load_scene("paper-potato")
    return replace(scene, objects=(*(o for o in scene.objects if o.name not in without), *extra))


def _cook(text: str, scene, on_step=None):
    plan = plan_recipe(text, scene)
    executor = Executor(scene, load_robot("dual-panda"), seed=0, time_limit=0.5, on_step=on_step)
    return plan, executor.execute(plan)


def _seen(report) -> dict[str, dict]:
    return {o["name"]: o for o in report.observed}


def _end_of(world, tool: str) -> tuple[float, float, float]:
    """Where the held tool's working end is in the world."""
    pos, orn = world.pose(tool)
    return p.multiplyTransforms(pos, orn, working_end(world.bodies[tool].spec), (0, 0, 0, 1))[0]


BREAD = SceneObject("bread", "Bread", "left_storage", (), (-0.52, 0.50))
BUTTER = SceneObject("butter", "Butter", "left_storage", (), (-0.38, 0.52))


def test_the_working_end_of_a_tool_is_the_far_end_of_its_blade_or_head() -> None:
    """The knife's end is the tip of its blade (not the blade's middle, which cuts), the peeler's the
    front of its blade, a spoon's (a tool with no props of its own) the end of its head: each at the
    bottom of that part, so that tilted down by PITCH it is the tool's lowest point."""
    def end(type_: str) -> tuple[float, ...]:
        return tuple(round(v, 4) for v in working_end(prop_for(SceneObject(type_.lower(), type_, "table"))))

    assert end("Knife") == (0.13, 0.0, 0.0015)
    assert end("Peeler") == (0.05, 0.0, 0.0)
    assert end("Spatula") == (0.13, 0.0, 0.0)
    assert end("Spoon") == (0.06, 0.0, 0.0)
    knife = prop_for(SceneObject("knife", "Knife", "table"))
    x, _, z = working_end(knife)
    lowest = min(  # every part's corners, tilted down by PITCH about the end
        (px - x) * -math.sin(PITCH) + (pz - z) * math.cos(PITCH)
        for part in knife.parts
        for px in (part.footprint()[0], part.footprint()[1])
        for pz in (part.at[2] - part.half_height, part.at[2] + part.half_height)
    )
    assert lowest >= -1e-9


def test_spreading_butter_carries_it_on_the_knife_onto_the_bread_and_spreads_it_there() -> None:
    """"Spread the butter on the bread": the right hand takes the knife; the left sets out the bread
    and the butter; the knife's end sinks into the butter, which sticks to it and is lifted (no hand
    grasps it) and set down on the bread; the blade then runs along the bread through the butter.
    The butter lies on the bread, spread, the bread is coated, and the knife goes back."""
    rose = {"butter": 0.0}
    lowest = {"end": math.inf}

    def watch(world) -> None:
        if "butter" in world.stuck:  # on the knife's end
            rose["butter"] = max(rose["butter"], world.pose("butter")[0][2])
        hold = world.holds.get("right")
        if hold is not None and hold.name == "knife" and not world.stuck:
            bx, by, bz = world.pose("bread")[0]
            ex, ey, ez = _end_of(world, "knife")
            if abs(ex - bx) < 0.05 and abs(ey - by) < 0.035:  # over the bread
                lowest["end"] = min(lowest["end"], ez - (bz + 0.025))

    plan, report = _cook("Spread the butter on the bread.", _scene(BREAD, BUTTER, without=("potato",)), watch)
    [spread] = plan.main_units
    assert spread.motion.motion == "Spread" and spread.hand == "right"
    assert report.success, report.summary()
    seen = _seen(report)
    assert seen["butter"]["place"] == "bread" and "spread" in seen["butter"]["state"]
    assert "coated" in seen["bread"]["state"] and seen["knife"]["place"] == "right_storage"
    assert report.mismatches == []
    unit = next(u for u in report.units if u.motion == "Spread")
    assert "butter" not in " ".join(unit.grasps.values())  # carried on the knife, not in a hand
    assert rose["butter"] > 0.05  # lifted off the work space on the knife
    assert -0.004 <= lowest["end"] <= 0.0  # the blade ran through the top of the bread


def test_mashing_with_a_spatula_presses_its_end_into_the_potato_which_is_then_mashed() -> None:
    """"Mash the potato with the spatula": the spatula's end comes down into the top of the potato at
    spots along it; the potato is mashed where it lay and the spatula goes back."""
    spatula = SceneObject("spatula", "Spatula", "right_storage", ("clean",), (0.42, 0.30))  # where the knife lay
    deepest = {"end": math.inf}

    def watch(world) -> None:
        if world.holds.get("right") is not None and world.holds["right"].name == "spatula":
            top = world.pose("potato")[0][2] + 0.05
            ex, ey, ez = _end_of(world, "spatula")
            px, py, _ = world.pose("potato")[0]
            if math.hypot(ex - px, ey - py) < 0.01:  # the middle press, under the potato's top
                deepest["end"] = min(deepest["end"], ez - top)

    plan, report = _cook("Mash the potato with the spatula.", _scene(spatula, without=("knife",)), watch)
    assert report.success, report.summary()
    seen = _seen(report)
    assert "mashed" in seen["potato"]["state"] and seen["potato"]["place"] == "work_space"
    assert seen["spatula"]["place"] == "right_storage" and seen["bowl"]["place"] == "right_storage"
    assert -0.012 < deepest["end"] < -0.004  # 8 mm into the top (perception's error aside)


@pytest.mark.parametrize(("text", "food", "state"), [
    ("Roll the dough.", "dough", "rolled"),
    ("Knead the dough.", "dough", "kneaded"),
    ("Pat the potato dry.", "potato", "dried"),
])
def test_a_bare_hand_works_the_food_with_its_closed_fingertips(text: str, food: str, state: str) -> None:
    """With no tool (none in the scene or the text), the hand closes its fingers and works the food
    with the fingertips where it lies on the work space: it takes the unit's state, which the
    final-state check reads back."""
    dough = SceneObject("dough", "Dough", "left_storage", (), (-0.45, 0.52))
    scene = _scene(dough, without=("potato",)) if food == "dough" else _scene()
    closed = {"width": 1.0}

    def watch(world) -> None:
        if world.holds.get("right") is None:
            arm = world.arms["right"]
            width = sum(p.getJointState(arm.body, j, physicsClientId=world.sim)[0] for j in (9, 10))
            closed["width"] = min(closed["width"], width)

    plan, report = _cook(text, scene, watch)
    assert report.success, report.summary()
    seen = _seen(report)
    assert state in seen[food]["state"] and seen[food]["place"] == "work_space"
    assert report.mismatches == [] and f"{food}:{state}" not in report.unverified
    assert closed["width"] < 0.01  # the fingers closed to work it


def test_scooping_carries_the_food_on_the_spoon_into_the_bowl() -> None:
    """"Scoop the potato into the bowl": the potato goes into the bowl on the spoon's end; no hand
    grasps it in the Scoop unit."""
    spoon = SceneObject("spoon", "Spoon", "right_storage", ("clean",), (0.42, 0.30))
    plan, report = _cook("Scoop the potato into the bowl.", _scene(spoon, without=("knife",)))
    assert report.success, report.summary()
    seen = _seen(report)
    assert seen["potato"]["place"] == "bowl" and seen["spoon"]["place"] == "right_storage"
    scoop = next(u for u in report.units if u.motion == "Scoop")
    assert set(scoop.grasps.values()) <= {""} or "potato" not in " ".join(scoop.grasps.values())


def test_pressing_into_a_bowl_puts_the_food_there_then_presses_it() -> None:
    """"Press the potato into the bowl": a bare hand puts the potato into the bowl, then presses it."""
    plan, report = _cook("Press the potato into the bowl.", _scene())
    assert report.success, report.summary()
    seen = _seen(report)
    assert seen["potato"]["place"] == "bowl" and "pressed" in seen["potato"]["state"]


def test_a_food_pushed_away_while_it_is_mashed_is_not_mashed() -> None:
    """The state is earned: a potato shoved 5 cm aside as the hand comes down on it (as if it rolled
    away) is not where the hand presses, which fails the unit; the final-state check finds it not
    mashed."""
    shoved = {}

    def shove(world) -> None:
        if "at" in shoved or world.holds.get("left") is not None:
            return
        arm_z = world.ee_pose("right")[0][2]
        if world.pose("potato")[0][0] > -0.2 and arm_z < 0.1:  # on the work space, the hand coming down
            (x, y, z), orn = world.pose("potato")
            p.resetBasePositionAndOrientation(world.bodies["potato"].id, (x + 0.05, y, z), orn,
                                              physicsClientId=world.sim)
            shoved["at"] = world.time

    plan, report = _cook("Mash the potato.", _scene(), shove)
    assert "at" in shoved
    assert not report.success
    assert report.failure["type"] == "EffectFailed" and report.failure["object"] == "potato"
    assert report.failure["unit"] == next(u.id for u in plan.main_units)
    assert {"object": "potato", "field": "state", "planned": "mashed", "observed": "none"} in report.mismatches


def test_a_cut_potato_is_mashed_half_by_half() -> None:
    """"Cut the potato into half, then mash it": the Mash unit names the potato, which is two pieces by
    then; the fingertips come down into each half, and the potato is mashed (and still cut in half)."""
    pressed: dict[str, float] = {}

    def watch(world) -> None:
        pieces = world.pieces.get("potato", [])
        if not pieces or world.holds.get("left") is not None:
            return
        arm = world.arms["left"].body
        for piece in pieces:
            pts = p.getClosestPoints(arm, world.bodies[piece].id, 0.01, linkIndexA=9, physicsClientId=world.sim)
            if pts:
                pressed[piece] = min(pressed.get(piece, 1.0), min(pt[8] for pt in pts))

    plan, report = _cook("Cut the potato into half, then mash it.", _scene(), watch)
    assert [u.motion.motion for u in plan.main_units] == ["Cut", "Mash"]
    assert report.success, report.summary()
    assert "mashed" in _seen(report)["potato"]["state"] and "cut_half" in _seen(report)["potato"]["state"]
    assert len(pressed) == 2 and all(d < 0.0 for d in pressed.values())  # a fingertip in each half


def test_a_mobile_robot_spreads_where_it_put_the_bread() -> None:
    """On albert (one arm on a platform) the bread is put on the work space before the butter is
    spread on it: the robot drives back to where it put the bread (not where it last saw it, in the
    storage, 65 cm off), and the knife spreads the butter there."""
    scene = _scene(BREAD, BUTTER, without=("potato",))
    albert = load_robot("albert")
    plan = plan_recipe("Spread the butter on the bread.", scene, albert)
    report = Executor(scene, albert, seed=1, perturb=(0.03, 15.0), time_limit=1.0).execute(plan)
    assert report.success, report.summary()
    seen = _seen(report)
    assert seen["butter"]["place"] == "bread" and "coated" in seen["bread"]["state"]
