"""Executing plans (seed 000, 3.4 and 4.2): the paper's recipes end to end from the real planner's
plans, `sous cook` / `sous run`, the API example, grasp fallback, drop detection and typed failures."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from executor import execute
from executor.cli import main
from executor.report import ExecutionReport
from executor.run import WAIT_CLOCK, Executor
from kb.model import FunctionalUnit, HandNode, MotionNode, ObjectNode, Plan
from kb.scene import Scene, SceneObject, load_robot, load_scene

from .conftest import FRY


def test_paper_potato_recipe_end_to_end(paper_potato_plan) -> None:
    """Fig. 17/18: cut the potato in half and pour it into the bowl; both halves end in the bowl."""
    plan = paper_potato_plan
    motions = [u.motion.motion for u in plan.units]
    assert motions.count("PickAndPlace") == 3 and {"Cut", "Pour", "Grasp", "Release"} <= set(motions)
    report = execute(plan, load_scene("paper-potato"), load_robot("dual-panda"), seed=0, time_limit=0.5)
    assert report.failure is None, report.summary()
    assert report.mismatches == []
    assert report.success
    assert [u.status for u in report.units] == ["done"] * len(plan.units)
    observed = {n["name"]: n for n in report.observed}
    assert observed["potato"]["place"] == "bowl" and observed["potato"]["state"] == ["cut_half"]
    assert observed["cutting_board"]["place"] == "work_space"
    assert observed["knife"]["place"] == "right_storage"
    units = {u.id: u for u in report.units}
    # the two pick-and-places the schedule puts first ran at the same time, one per hand
    first = [u for u in plan.units if u.start == 0.0]
    assert {u.hand for u in first} == {"left", "right"}
    assert len({units[u.id].actual_start for u in first}) == 1
    grasp = next(u for u in plan.units if u.motion.motion == "Grasp")
    assert units[grasp.id].grasps[grasp.hand] == "knife:g0(p1)"  # the knife's single grasp pose (4.1)
    assert len(report.rrt_queries) >= 5
    seen = [v for v in report.perception.values() if v["marker"] >= 0]  # food is symmetric: no yaw check
    assert seen and all(v["error_cm"] < 1.0 and v["error_deg"] < 5.0 for v in seen)


def test_a_wait_runs_while_the_hands_work_on() -> None:
    """A unit that takes no hand (Rest): the simulation runs on while the hands work, and the potato
    takes the state the plan gives it (one the simulation cannot observe: unverified)."""
    from reasoner.plan import plan_recipe
    from reasoner.solve import SolveOptions

    plan = plan_recipe("Cut a potato into half. Let it rest for 5 minutes. Pour it into a bowl.", "paper-potato",
                       options=SolveOptions(time_limit=10.0))
    rest = next(u for u in plan.units if u.motion.motion == "Rest")
    assert rest.hand is None and rest.duration == 300
    report = execute(plan, load_scene("paper-potato"), load_robot("dual-panda"), seed=0, time_limit=0.5)
    assert report.success, report.summary()
    units = {u.id: u for u in report.units}
    ran = units[rest.id]
    assert ran.hands == () and ran.status == "done"
    assert ran.actual_end - ran.actual_start == pytest.approx(300 / WAIT_CLOCK, abs=0.05)
    beside = [u for u in report.units if u.id != rest.id and u.hands
              and u.actual_start < ran.actual_end and ran.actual_start < u.actual_end]
    assert beside, "no hand worked while the potato rested"
    assert "potato:rested" in report.unverified
    assert {n["name"]: n for n in report.observed}["potato"]["place"] == "bowl"


def test_cook_fry_recipe_end_to_end_with_video(tmp_path, capsys) -> None:
    """Fig. 19/20 through `sous cook --json --video`: oil and pork in the pan on the stove, the
    stove on, the pork fried, the spatula put back; the GIF has many frames."""
    from PIL import Image

    gif = tmp_path / "fry.gif"
    code = main(["cook", FRY, "--scene", "paper-fry", "--json", "--video", str(gif), "--seed", "0"])
    data = json.loads(capsys.readouterr().out)
    assert data["failure"] is None, data["failure"]
    assert code == 0 and data["success"] is True
    assert data["mismatches"] == []
    motions = [u["motion"].split("(")[0] for u in data["units"]]
    assert len(data["plan"]["units"]) == len(motions)
    assert {"PickAndPlace", "Pour", "TurnOn", "Heat", "StirFry", "Release"} <= set(motions)
    assert [u["status"] for u in data["units"]] == ["done"] * len(motions)
    observed = {n["name"]: n for n in data["observed"]}
    assert observed["oil"]["place"] == "frying_pan"
    assert observed["pork"]["place"] == "frying_pan" and "fried" in observed["pork"]["state"]
    assert observed["frying_pan"]["place"] == "stove_burner"  # on the stove standing in `stove`
    assert observed["stove_burner"]["state"] == ["on"]
    assert observed["spatula"]["place"] == "right_storage"
    assert observed["oil_cup"]["place"] == "left_storage"
    stir = next(u for u in data["units"] if u["motion"] == "StirFry")
    assert len(stir["hands"]) == 2 and stir["grasps"]  # the second hand held the pan
    with Image.open(gif) as im:
        assert im.n_frames > 1


def _example_code() -> str:
    """The README's executor example (the Python block that imports ``execute``)."""
    text = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    return next(b for b in blocks if "from executor import execute" in b)


def test_readme_api_example_runs(capsys) -> None:
    exec(compile(_example_code(), "README.md", "exec"), {})
    out = capsys.readouterr().out
    assert "SUCCESS" in out
    assert "bowl:g" in out


def _moved(uid: str, hand: str, before: ObjectNode, after: ObjectNode, start: float = 0.0,
           end: float = 4.0) -> FunctionalUnit:
    """A PickAndPlace unit of ``hand`` taking an object from ``before`` to ``after``."""
    return FunctionalUnit(uid, MotionNode("PickAndPlace"), "sub", hand, start, end,
                          (before, HandNode(hand)), (after, HandNode(hand)))


def _bowl_plan(extra: bool = False) -> Plan:
    a, b = ObjectNode("bowl", "Bowl", "right_storage"), ObjectNode("bowl", "Bowl", "work_space")
    units = (_moved("u1", "right", a, b, 0.0, 10.0),)
    if extra:
        units += (FunctionalUnit("u2", MotionNode("Season"), "main", "right", 10.0, 12.0, (b,), (b,)),)
    return Plan(units, ("left", "right"), 12.0, True, 12.0, initial=(a,), final=(b,), scene="paper-potato")


def test_grasp_falls_back_to_next_priority_when_blocked() -> None:
    """Seed 000, 3.4: an obstacle over the bowl's top-priority grasp pose; the next pose is used and
    the passed-over one is reported with its reason."""
    from dataclasses import replace

    from executor.grasping import grasp_world_pose
    from kb.props import Part, load_props

    def block(world) -> None:
        bowl = world.bodies["bowl"].spec
        top = bowl.grasps_by_priority()[0]
        (x, y, z), _ = grasp_world_pose(world.pose("bowl"), top)
        spec = replace(
            load_props()["_tool"],
            type="Obstacle",
            fixed=True,
            grasps=(),
            marker=None,
            parts=(Part("box", (0.04, 0.04, 0.04), (0.0, 0.0, 0.02)),),
        )
        world.build_body("obstacle", spec, (x, y, z + 0.08), (0, 0, 0, 1))

    ex = Executor(load_scene("paper-potato"), load_robot("dual-panda"), seed=0, time_limit=1.0, on_world=block)
    report = ex.execute(_bowl_plan())
    assert report.success, report.summary()
    unit = report.units[0]
    assert unit.grasps["right"] == "bowl:g1(p4)"
    assert len(unit.grasps_rejected) == 1 and unit.grasps_rejected[0].startswith("bowl:g0(p5): ")


def test_drop_mid_transport_is_reported() -> None:
    """Releasing the hand's hold while the bowl is carried: ObjectDropped naming the bowl and unit."""
    import pybullet as p

    state: dict[str, float] = {}

    def slip(world) -> None:
        hold = world.holds.get("right")
        if hold is None or "done" in state:
            return
        state.setdefault("t", world.time)
        if world.time - state["t"] > 1.5:  # lifted and on its way
            p.removeConstraint(hold.constraint, physicsClientId=world.sim)
            world.set_fingers("right", 0.08, 40.0)
            state["done"] = world.time

    ex = Executor(load_scene("paper-potato"), load_robot("dual-panda"), seed=0, time_limit=0.5, on_step=slip)
    report = ex.execute(_bowl_plan())
    assert "done" in state
    assert not report.success
    assert report.failure["type"] == "ObjectDropped"
    assert report.failure["unit"] == "u1" and report.failure["object"] == "bowl"
    assert report.units[0].status == "failed"


def test_cli_run_real_plan_file_reports_typed_failure(tmp_path, capsys) -> None:
    """`sous run --json` on a plan file: the first unit runs, the unsupported one fails typed; exit 1."""
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(_bowl_plan(extra=True).to_json()))
    code = main(["run", str(path), "--json", "--seed", "1"])
    data = json.loads(capsys.readouterr().out)
    assert code == 1
    assert data["success"] is False
    assert [u["status"] for u in data["units"]] == ["done", "failed"]
    assert data["failure"]["type"] == "UnsupportedMotion" and data["failure"]["unit"] == "u2"
    assert data["mismatches"] == []  # the bowl did reach the work space
    assert data["units"][0]["grasps"]["right"].startswith("bowl:")


def test_real_plan_round_trips_through_a_plan_file(paper_fry_plan, tmp_path) -> None:
    """The planner's plan written as JSON loads back as the same plan for `sous run`."""
    from executor.commands.run import load_plan_file

    path = tmp_path / "plan.json"
    path.write_text(json.dumps(paper_fry_plan.to_json()))
    assert load_plan_file(path) == paper_fry_plan


def test_cli_rejects_bad_input(tmp_path, capsys) -> None:
    path = tmp_path / "plan.json"
    path.write_text("{not json")
    assert main(["run", str(path)]) == 2
    assert "not valid JSON" in capsys.readouterr().err
    path.write_text('{"units": 3}')
    assert main(["run", str(path)]) == 2
    assert f"{path}: plan schema" in capsys.readouterr().err
    path.write_text('{"schema": "sous.plan/1", "units": 3}')
    assert main(["run", str(path)]) == 2
    assert "not a sous plan" in capsys.readouterr().err
    assert main(["run", str(tmp_path / "missing.json")]) == 2
    assert "cannot read" in capsys.readouterr().err
    assert main(["cook", "Cut a potato into half.", "--scene", "no-such-scene"]) == 2
    assert capsys.readouterr().err.startswith("sous: ")


def test_a_plan_for_two_hands_is_refused_on_a_one_armed_robot_and_cook_plans_for_the_robot_it_runs_on(
        paper_potato_plan, tmp_path, capsys) -> None:
    """`sous run PLAN --robot albert` with the paper's two-hand plan stopped inside the run with
    "KeyError: 'left'"; it is refused before anything runs, naming the hand and what to do.  `sous cook
    --robot albert` planned for the scene's robot (two hands) too; it now plans for albert's one."""
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(paper_potato_plan.to_json()))
    assert main(["run", str(path), "--robot", "albert"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("sous: the plan gives units to the left hand, which the robot albert does not have")
    assert "sous plan --robot albert" in err and "Traceback" not in err
    with pytest.raises(ValueError, match="left hand"):
        execute(paper_potato_plan, load_scene("paper-potato"), load_robot("albert"))
    main(["cook", "Cut a potato into half.", "--scene", "paper-potato", "--robot", "albert", "--json"])
    data = json.loads(capsys.readouterr().out)
    assert data["plan"]["hands"] == ["right"]
    assert {tuple(u["hands"]) for u in data["units"]} == {("right",)}


def _heat_for(world, seconds: float) -> None:
    from executor.effects import update_heat
    from executor.world import DT

    for _ in range(int(seconds / (12 * DT))):
        world.step(12)
        update_heat(world, 12 * DT)


def _pan_on_the_burner(world) -> tuple[float, float, float]:
    """Stand the frying pan on the stove's burner; returns the burner's x, y and the pan's bottom z."""
    import pybullet as p

    (sx, sy, sz), _ = world.pose("stove_burner")
    bx, by, bz = world.bodies["stove_burner"].spec.support
    pan = world.bodies["frying_pan"]
    p.resetBasePositionAndOrientation(pan.id, (sx + bx, sy + by, sz + bz), (0, 0, 0, 1), physicsClientId=world.sim)
    return sx + bx, sy + by, sz + bz + pan.spec.support[2]


def test_food_fries_only_touching_the_hot_pan_or_its_oil() -> None:
    """Seed 000, 4.2 (Fry/StirFry): pork held above the oil in a 240 C pan does not fry; lying on the
    pan's bottom in the oil it fries within its frying time."""
    import pybullet as p

    from executor.effects import switch_stove
    from executor.world import World

    world = World(load_scene("paper-fry"), load_robot("dual-panda"), seed=0)
    try:
        x, y, bottom = _pan_on_the_burner(world)
        for k, i in enumerate(world.particles["oil"]):
            at = (x + 0.05 * (k % 3 - 1), y + 0.03 * (k // 3 - 0.5), bottom + 0.009)
            p.resetBasePositionAndOrientation(i, at, (0, 0, 0, 1), physicsClientId=world.sim)
        pork = world.bodies["pork"]
        p.changeDynamics(pork.id, -1, mass=0.0, physicsClientId=world.sim)  # held still, 4 cm up
        p.resetBasePositionAndOrientation(
            pork.id, (x, y, bottom + 0.04), (0, 0, 0, 1), physicsClientId=world.sim
        )
        switch_stove(world, "stove_burner", True, "high")
        _heat_for(world, 6.0)
        assert world.state.temperature["frying_pan"] > 220.0
        assert world.state.temperature["pork"] < world.state.temperature["frying_pan"] - 40  # slowly
        assert world.state.cooked.get("pork", 0.0) == 0.0
        assert "fried" not in world.state.states["pork"]
        # let it down onto the pan's bottom, among the oil
        p.changeDynamics(pork.id, -1, mass=pork.spec.mass, physicsClientId=world.sim)
        p.resetBasePositionAndOrientation(
            pork.id, (x, y, bottom + 0.002), (0, 0, 0, 1), physicsClientId=world.sim
        )
        _heat_for(world, 5.0)
        assert world.state.cooked["pork"] >= pork.spec.extra["fry"]["done"]
        assert "fried" in world.state.states["pork"] and "raw" not in world.state.states["pork"]
    finally:
        world.close()


def test_planning_backs_off_when_the_start_touches_a_prop() -> None:
    """Seed 000, 3.4: an arm resting with its fingers around the bowl (as after letting go) still
    plans home: it first lifts clear, then RRT-Connect runs from a collision-free start."""
    import numpy as np
    import pybullet as p

    from executor.grasping import Move, Skills, grasp_world_pose
    from executor.motion import CollisionChecker, solve_ik
    from executor.world import ARM_JOINTS, FINGERS, HOME, World

    world = World(load_scene("paper-potato"), load_robot("dual-panda"), seed=0)
    try:
        bowl = world.bodies["bowl"].spec
        gpose = grasp_world_pose(world.pose("bowl"), bowl.grasps_by_priority()[0])
        low = ((gpose[0][0], gpose[0][1], gpose[0][2] - 0.01), gpose[1])  # fingers reach into the wall
        q = solve_ik(world, "right", low, HOME, rng=np.random.default_rng(0))
        assert q is not None
        for j, v in zip(ARM_JOINTS, q, strict=True):
            p.resetJointState(world.arms["right"].body, j, v, physicsClientId=world.sim)
        for j in FINGERS:  # closed on the wall, not holding it
            p.resetJointState(world.arms["right"].body, j, 0.0, physicsClientId=world.sim)
        checker = CollisionChecker(world, "right")
        assert not checker.valid(world.arm_q("right")) and "bowl" in checker.why(world.arm_q("right"))
        skills = Skills(world, seed=0)
        move = next(skills.go_home("right", "u1"))
        assert isinstance(move, Move)
        start, _ = move.traj.sample(0.0)
        assert max(abs(a - b) for a, b in zip(start, q, strict=True)) < 1e-6
        # the first collision-free configuration along it lies above the start
        t = 0.0
        while not checker.valid(tuple(move.traj.sample(t)[0])):
            t += 0.02
            assert t < move.traj.duration
        for j, v in zip(ARM_JOINTS, move.traj.sample(t)[0], strict=True):
            p.resetJointState(world.arms["right"].body, j, float(v), physicsClientId=world.sim)
        assert world.ee_pose("right")[0][2] > low[0][2] + 0.01
        end, _ = move.traj.sample(move.traj.duration)
        assert max(abs(a - b) for a, b in zip(end, HOME, strict=True)) < 1e-3
    finally:
        world.close()


def test_grasp_whose_descent_hits_the_cup_is_passed_over() -> None:
    """Seed 000, 3.4: with the fingers open, the side grasp closing across the cup's marker plate would
    land a finger on the plate on its way down (tipping the cup in the hand); the one closing across the
    plate's axis descends freely."""
    import numpy as np

    from executor.grasping import _approach_hits, grasp_world_pose
    from executor.motion import solve_ik
    from executor.world import HOME, World

    world = World(load_scene("paper-fry"), load_robot("dual-panda"), seed=0)
    try:
        others = {n for n in world.bodies if n != "oil_cup"} | {"table"}
        grasps = {g.label: g for g in world.bodies["oil_cup"].spec.grasps_by_priority()}
        hits = {}
        for label in ("g0(p6)", "g1(p5)"):
            pose = grasp_world_pose(world.pose("oil_cup"), grasps[label])
            q = solve_ik(world, "left", pose, HOME, rng=np.random.default_rng(0))
            assert q is not None
            hits[label] = _approach_hits(world, "left", "oil_cup", pose, q, 0.1, None, others)
        assert hits == {"g0(p6)": "", "g1(p5)": "arm touches oil_cup"}
    finally:
        world.close()


def test_in_container_means_within_footprint_above_floor_below_rim() -> None:
    """Seed 000, 3.1.1 (an object node's place): a body is in a container only inside its wall, resting
    on or above its floor and starting below its rim; a body under it (the plate under a cup standing on
    it) or above it (a drop held over the pan) is not."""
    import pybullet as p

    from executor.effects import in_container, rim_height
    from executor.observe import support_of
    from executor.world import World

    world = World(load_scene("paper-fry"), load_robot("dual-panda"), seed=0)
    try:
        sim = world.sim
        drops = world.particles["oil"]
        assert all(in_container(world, i, "oil_cup") for i in drops)
        assert not any(in_container(world, i, "frying_pan") for i in drops)
        # the cup stands on the plate (the pork put aside): the plate is under the cup, not in it
        (px, py, pz), _ = world.pose("plate")
        p.resetBasePositionAndOrientation(world.bodies["pork"].id, (0.3, 0.1, 0.001), (0, 0, 0, 1), physicsClientId=sim)
        cup = world.bodies["oil_cup"].id
        floor = world.bodies["plate"].spec.support[2]
        p.resetBasePositionAndOrientation(cup, (px, py, pz + floor + 0.001), (0, 0, 0, 1), physicsClientId=sim)
        for k, i in enumerate(drops):
            at = (px + 0.01 * (k % 2), py + 0.01 * (k // 2 - 1), pz + floor + 0.02)
            p.resetBasePositionAndOrientation(i, at, (0, 0, 0, 1), physicsClientId=sim)
        world.settle(0.5)
        plate = world.bodies["plate"].id
        assert not in_container(world, plate, "oil_cup")
        assert support_of(world, cup) == "plate"
        assert all(in_container(world, i, "oil_cup") for i in drops)
        # a drop over the pan's opening, 3 cm above its rim, is not in it; on its floor it is
        (fx, fy, fz), _ = world.pose("frying_pan")
        pan = world.bodies["frying_pan"].spec
        drop = drops[0]
        above = (fx, fy, fz + rim_height(pan) + 0.03)
        p.resetBasePositionAndOrientation(drop, above, (0, 0, 0, 1), physicsClientId=sim)
        assert not in_container(world, drop, "frying_pan")
        on_floor = (fx, fy, fz + pan.support[2] + 0.008)
        p.resetBasePositionAndOrientation(drop, on_floor, (0, 0, 0, 1), physicsClientId=sim)
        assert in_container(world, drop, "frying_pan")
        # beside the pan at the height of its floor: outside its footprint
        p.resetBasePositionAndOrientation(
            drop, (fx + pan.inner_radius + 0.03, fy, fz + pan.support[2] + 0.008), (0, 0, 0, 1), physicsClientId=sim
        )
        assert not in_container(world, drop, "frying_pan")
        # a cup lying on its side holds nothing upright; what is still in it counts with upright=False
        p.resetBasePositionAndOrientation(drop, on_floor, (0, 0, 0, 1), physicsClientId=sim)
        side = p.getQuaternionFromEuler((1.6, 0, 0))
        p.resetBasePositionAndOrientation(world.bodies["frying_pan"].id, (fx, fy, fz), side, physicsClientId=sim)
        assert not in_container(world, drop, "frying_pan")
        inside = p.multiplyTransforms((fx, fy, fz), side, (0, 0, pan.support[2] + 0.01), (0, 0, 0, 1))[0]
        p.resetBasePositionAndOrientation(drop, inside, (0, 0, 0, 1), physicsClientId=sim)
        assert in_container(world, drop, "frying_pan", upright=False)
    finally:
        world.close()


def test_arms_moving_at_once_are_checked_with_what_they_hold() -> None:
    """Seed 000, 3.3: two hands acting at once must not collide -- the arms and what each holds. Both
    arms keep still, apart; a board held out towards the other hand makes the two collide."""
    import numpy as np
    import pybullet as pb

    from executor.motion import Trajectory, trajectories_conflict
    from executor.world import Hold, World

    world = World(load_scene("paper-potato"), load_robot("dual-panda"), seed=0)
    try:
        still = {h: Trajectory(h, np.array([0.0, 1.0]), np.array([world.arm_q(h)] * 2)) for h in ("left", "right")}
        assert trajectories_conflict(world, still["left"], 0.0, still["right"], 0.0) is None
        left, right = world.ee_pose("left"), world.ee_pose("right")
        inv = pb.invertTransform(*left)
        towards_right = pb.multiplyTransforms(inv[0], inv[1], *right)  # the board at the right hand's grip
        world.holds["left"] = Hold("cutting_board", -1, (tuple(towards_right[0]), tuple(towards_right[1])))
        assert trajectories_conflict(world, still["left"], 0.0, still["right"], 0.0) == 0.0
        # the twin is left as the world is: the board back on its place
        twin = world.bodies["cutting_board"].twin
        assert np.allclose(pb.getBasePositionAndOrientation(twin, physicsClientId=world.plan)[0],
                           world.pose("cutting_board")[0])
    finally:
        world.close()


def test_a_held_object_goes_to_the_next_free_spot_when_the_first_is_out_of_reach() -> None:
    """Seed 000, 4.2: a place is a region.  The free spots of the work space come nearest the
    acting side first, clear of what stands there, as the object lies and turned; a spot the arm
    cannot come down on gives way to the next (FOON 0001's bowl stopped on one such spot)."""
    import math
    from dataclasses import replace

    import numpy as np
    import pybullet as p

    from executor.failures import IKUnsolvable
    from executor.grasping import Skills, Spot, grasp_world_pose
    from executor.motion import solve_ik
    from executor.world import ARM_JOINTS, EE_LINK, HOME, World

    scene = load_scene("paper-potato")
    board = replace(scene.object("cutting_board"), place="work_space", at=(0.08, 0.40))
    scene = replace(scene, objects=tuple(board if o.name == "cutting_board" else o for o in scene.objects))
    world = World(scene, load_robot("dual-panda"), seed=0)
    try:
        grasp = world.bodies["bowl"].spec.grasps_by_priority()[0]
        gpose = grasp_world_pose(world.pose("bowl"), grasp)
        q = solve_ik(world, "right", gpose, HOME, rng=np.random.default_rng(0))
        assert q is not None
        for j, v in zip(ARM_JOINTS, q, strict=True):
            p.resetJointState(world.arms["right"].body, j, v, physicsClientId=world.sim)
        world.attach("right", "bowl", grasp.label)
        skills = Skills(world, seed=0)

        spots = skills.free_spots("bowl", "work_space", 0.0)
        assert len(spots) == 10
        region = world.scene.places["work_space"]
        (ox, oy, _), _ = world.pose("cutting_board")
        a0, a1, b0, b1 = world.bodies["cutting_board"].spec.footprint()
        for spot in spots:  # in the region (the object's frame within its margin), clear of the board
            x, y, _ = spot.pose[0]
            assert abs(x - region.center[0]) <= region.size[0] / 2 + 0.05
            assert abs(y - region.center[1]) <= region.size[1] / 2 + 0.05
            bx, by, hx, hy = spot.footprint
            assert abs(bx - ox) >= hx + (a1 - a0) / 2 or abs(by - oy) >= hy + (b1 - b0) / 2
        # the right hand's side first, which the board takes: the nearest free spot beside it
        assert spots[0].pose[0][0] > region.center[0] and math.dist(spots[0].pose[0][:2], (ox, oy)) > 0.1
        yaws = {round(p.getEulerFromQuaternion(s.pose[1])[2], 2) for s in spots}
        assert len(yaws) > 1  # turned spots are among the choices

        far = Spot(((1.6, 1.4, 0.001), (0.0, 0.0, 0.0, 1.0)))
        try:
            skills.reach_spot("right", [far], {"table"}, "u1")
        except IKUnsolvable as exc:
            assert "cannot reach above the spot for bowl" in str(exc)
        else:
            raise AssertionError("a spot 1.7 m from the arm was reached")
        q_pre, chosen, ee_goal = skills.reach_spot("right", [far, *spots], {"table"}, "u1")
        assert chosen == spots[0]
        for j, v in zip(ARM_JOINTS, q_pre, strict=True):
            p.resetJointState(world.arms["right"].twin, j, v, physicsClientId=world.plan)
        above = p.getLinkState(world.arms["right"].twin, EE_LINK, computeForwardKinematics=True,
                               physicsClientId=world.plan)[4]
        assert math.dist(above[:2], ee_goal[0][:2]) < 0.01 and above[2] > ee_goal[0][2] + 0.03
    finally:
        world.close()


def test_a_grasp_is_reached_by_the_straight_descent_the_pick_makes() -> None:
    """Seed 000, 3.4: IK for the grasp pose, seeded at the pre-grasp, may land on another branch
    of the arm (a jump of the joints); the straight descent the pick then makes, IK step by step,
    decides.  The bowl near the right arm's base, seen 5 mm off by the camera, had no grasp."""
    import math
    from dataclasses import replace

    import numpy as np
    import pybullet as p

    from executor.grasping import choose_grasp
    from executor.motion import cartesian_path, interpolate_poses, offset
    from executor.world import ARM_JOINTS, EE_LINK, World

    scene = load_scene("paper-potato")
    scene = replace(scene, objects=tuple(replace(o, at=(0.64, 0.14)) if o.name == "bowl" else o
                                         for o in scene.objects))
    world = World(scene, load_robot("dual-panda"), seed=0)
    try:
        seen = ((0.64273, 0.13511, -0.00265), (0.0052359, -0.0035784, 0.0038579, 0.9999724))
        rejected: list[str] = []
        grasp, q_pre, q_grasp, pose = choose_grasp(world, "right", "bowl", seen, unit="u1",
                                                   rng=np.random.default_rng(0), rejected=rejected)
        # the highest-priority grasp whose descent exists (g2 had none when the IK of the grasp pose decided)
        order = [g.label for g in world.bodies["bowl"].spec.grasps_by_priority()]
        assert grasp.label in order[: order.index("g2(p3)") + 1]
        assert {r.split(":")[1] for r in rejected} == set(order[: order.index(grasp.label)])
        # the straight descent the pick makes reaches the grasp pose, and the grasp configuration puts
        # the grasp point there
        descent = cartesian_path(world, "right", q_pre, interpolate_poses(offset(pose, dz=0.1), pose, 0.01))
        for q in (descent[-1], q_grasp):
            for j, v in zip(ARM_JOINTS, q, strict=True):
                p.resetJointState(world.arms["right"].twin, j, v, physicsClientId=world.plan)
            at = p.getLinkState(world.arms["right"].twin, EE_LINK, computeForwardKinematics=True,
                                physicsClientId=world.plan)[4]
            assert math.dist(at, pose[0]) < 0.005
    finally:
        world.close()


def test_a_fixed_appliance_is_observed_where_it_stands_with_a_pan_on_it() -> None:
    """Seed 000, 3.4 (the final-state check): the frying pan standing on the stove is on the stove;
    the stove is not in the pan, whatever their frames' heights say."""
    from dataclasses import replace

    from executor.observe import observe
    from executor.world import World

    scene = load_scene("paper-fry")
    burner = scene.object("stove_burner")
    scene = replace(scene, objects=tuple(replace(o, place="stove", at=burner.at) if o.name == "frying_pan" else o
                                         for o in scene.objects))
    world = World(scene, load_robot("dual-panda"), seed=0)
    try:
        seen = observe(world)
        assert seen["stove_burner"].place == "stove"
        assert seen["frying_pan"].place in ("stove", "stove_burner")
    finally:
        world.close()


def _cooked_in_paper_potato(text: str, *extra: SceneObject) -> tuple[Plan, ExecutionReport]:
    """Plan ``text`` in the paper-potato scene with ``extra`` objects added, run it, and return both."""
    from dataclasses import replace

    from reasoner import plan_recipe

    scene = load_scene("paper-potato")
    scene = replace(scene, objects=(*scene.objects, *extra))
    plan = plan_recipe(text, scene)
    return plan, execute(plan, scene, load_robot("dual-panda"), seed=0, time_limit=0.5)


def test_a_unit_that_puts_two_foods_in_a_bowl_moves_both() -> None:
    """"Put the potato and the tomato in the bowl" is one Place unit of two objects: the hand puts
    one in, then the other, and the final state check finds both in the bowl."""
    tomato = SceneObject("tomato", "Tomato", "left_storage", ("whole",), (-0.36, 0.44))
    plan, report = _cooked_in_paper_potato("Put the potato and the tomato in the bowl.", tomato)
    [place] = plan.main_units
    assert place.motion.motion == "Place" and {"potato", "tomato"} <= set(place.objects)
    assert report.success, report.failure
    assert report.mismatches == []


def test_an_egg_cracked_into_the_bowl_lands_in_it_cracked() -> None:
    """Crack (kb/units/main/crack.lp): the left hand takes the egg over the bowl the right hand set out
    and lets it in; the final state check finds it in the bowl and cracked (no longer whole)."""
    egg = SceneObject("egg", "Egg", "left_storage", ("whole",), (-0.36, 0.44))
    plan, report = _cooked_in_paper_potato("Crack the egg into the bowl.", egg)
    [crack] = plan.main_units
    assert crack.motion.motion == "Crack"
    assert report.success, report.failure
    assert report.mismatches == [] and not any(s.startswith("egg:") for s in report.unverified)
    planned = next(n for n in plan.final if n.name == "egg")
    seen = next(o for o in report.observed if o["name"] == "egg")
    assert planned.place == seen["place"] == "bowl"
    assert "cracked" in seen["state"] and "whole" not in seen["state"] and "cracked" in planned.state


def test_seasoning_shakes_the_shaker_over_the_food_and_puts_it_back() -> None:
    """Season (kb/units/main/season.lp): the right hand holds the salt shaker upright over the potato
    the left hand set out, shakes it and puts it back; the potato is seasoned, the salt still in its
    shaker, as the plan says."""
    shaker = SceneObject("salt_shaker", "SaltShaker", "right_storage", (), (0.36, 0.42))
    plan, report = _cooked_in_paper_potato("Season the potato with salt.", shaker,
                                           SceneObject("salt", "Salt", "salt_shaker", ("raw",)))
    [season] = plan.main_units
    assert season.motion.motion == "Season"
    assert report.success, report.failure
    assert report.mismatches == [] and not any(s.startswith("potato:") for s in report.unverified)
    seen = {o["name"]: o for o in report.observed}
    assert "seasoned" in seen["potato"]["state"] and seen["salt"]["place"] == "salt_shaker"
    assert seen["salt_shaker"]["place"] == "right_storage"


def test_a_move_does_not_wait_for_an_arm_that_is_waiting_itself() -> None:
    """Seed 000, 3.3: a move waits for the other arm's move when their trajectories come too near.
    A move that is waiting stands still, and the new move was planned around it: waiting for it in
    turn kept both arms still for ever (400 s of simulated time, in a crowded kitchen)."""
    from executor.grasping import Fingers, Move
    from executor.run import _Active, _blocking_move

    def unit(uid: str, hand: str) -> FunctionalUnit:
        return FunctionalUnit(uid, MotionNode("PickAndPlace"), "sub", hand, 0.0, 4.0, (), ())

    def conflict(mine, theirs, start):  # every pair of trajectories comes too near
        return 0.0

    left = _Active(unit("u1", "left"), None, ("left",), action=Move(traj="left path"))
    right = _Active(unit("u2", "right"), None, ("right",))
    new = Move(traj="right path")
    assert _blocking_move(right, new, [left, right], conflict) == "u1"  # the left arm is moving
    assert _blocking_move(right, new, [left, right], lambda *_: None) is None  # apart
    left.waiting_for = "u2"  # the left arm waits for the right one
    assert _blocking_move(right, new, [left, right], conflict) is None
    left.waiting_for, left.action = None, Fingers("left", 0.08)
    assert _blocking_move(right, new, [left, right], conflict) is None  # fingers move no arm


def test_a_grasp_failure_says_why_each_grasp_pose_was_passed_over() -> None:
    """Seed 000, 3.4: with an obstacle standing over the knife's one grasp pose, the pick fails with
    NoCollisionFreeGrasp, and its message gives the pose and the reason."""
    from dataclasses import replace

    import numpy as np

    from executor.failures import NoCollisionFreeGrasp
    from executor.grasping import choose_grasp, grasp_world_pose
    from executor.world import World
    from kb.props import Part, load_props

    world = World(load_scene("paper-potato"), load_robot("dual-panda"), seed=0)
    try:
        grasp = world.bodies["knife"].spec.grasps_by_priority()[0]
        (x, y, z), _ = grasp_world_pose(world.pose("knife"), grasp)
        spec = replace(load_props()["_tool"], type="Obstacle", fixed=True, grasps=(), marker=None,
                       parts=(Part("box", (0.04, 0.04, 0.04), (0.0, 0.0, 0.02)),))
        world.build_body("obstacle", spec, (x, y, z + 0.05), (0, 0, 0, 1))
        with pytest.raises(NoCollisionFreeGrasp) as failed:
            choose_grasp(world, "right", "knife", world.pose("knife"), rng=np.random.default_rng(0))
        assert re.search(r"knife for the right hand is in collision \(g0\(p1\): \S", str(failed.value))
    finally:
        world.close()


def test_two_arms_fetching_into_the_work_space_at_once_both_get_there() -> None:
    """Seed 000, 3.3: the board (left hand) and the bowl (right hand) go to the work space at once.
    From these starting poses each arm's move came too near the other's while that one waited, and
    both waited for ever (the run stopped at its time limit); now both units finish."""
    from kb.scene import Place, Scene

    places = {"left_storage": Place("left_storage", (-0.48, 0.3675), (0.44, 0.635)),
              "work_space": Place("work_space", (0.0, 0.3), (0.45, 0.25)),
              "stove": Place("stove", (0.0, 0.6), (0.4, 0.2)),
              "right_storage": Place("right_storage", (0.545, 0.3975), (0.56, 0.695))}
    objects = (SceneObject("cutting_board", "CuttingBoard", "left_storage", at=(-0.49, 0.13)),
               SceneObject("bowl", "Bowl", "right_storage", at=(0.495, 0.21)),
               SceneObject("frying_pan", "FryingPan", "left_storage", at=(-0.41, 0.33)),
               SceneObject("spatula", "Spatula", "right_storage", ("clean",), at=(0.495, 0.08)))
    scene = Scene("two-fetches", "dual-panda", places, objects)

    def fetch(uid: str, name: str, cls: str, hand: str, source: str):
        before, after = ObjectNode(name, cls, source), ObjectNode(name, cls, "work_space")
        return _moved(uid, hand, before, after), before, after

    bowl, bowl_before, bowl_after = fetch("u1", "bowl", "Bowl", "right", "right_storage")
    board, board_before, board_after = fetch("u2", "cutting_board", "CuttingBoard", "left", "left_storage")
    plan = Plan((bowl, board), ("left", "right"), 4.0, True, 4.0, initial=(bowl_before, board_before),
                final=(bowl_after, board_after), scene=scene.name)
    executor = Executor(scene, load_robot("dual-panda"), seed=0)
    executor.max_sim_time = 60.0
    report = executor.execute(plan)
    assert report.success, report.summary()
    assert [u.status for u in report.units] == ["done", "done"]
    assert report.sim_time < 30.0


def test_a_foon_transfer_of_a_liquid_pours_its_container_into_the_target() -> None:
    """FOON's transfers (kb/foon_units/main/foon_transfer.lp) with ``foon: moves``: the oil lands in
    the pan. A liquid is not carried by hand: its cup is poured (seed 000, 4.2) and put back."""
    pan_before = ObjectNode("frying_pan", "FryingPan", "left_storage")
    pan = ObjectNode("frying_pan", "FryingPan", "stove")
    oil_before, oil = ObjectNode("oil", "Oil", "oil_cup", ("raw",)), ObjectNode("oil", "Oil", "frying_pan", ("raw",))
    cup = ObjectNode("oil_cup", "Cup", "left_storage")
    units = (
        _moved("u1", "left", pan_before, pan),
        FunctionalUnit("u2", MotionNode("Fill", (("foon", "moves"),)), "main", "left", 4.0, 9.0,
                       (oil_before, cup, pan, HandNode("left")), (oil, cup, pan, HandNode("left"))),
    )
    plan = Plan(units, ("left", "right"), 9.0, True, 9.0, initial=(pan_before, oil_before, cup),
                final=(pan, oil, cup), scene="paper-fry")
    report = execute(plan, load_scene("paper-fry"), load_robot("dual-panda"), seed=0)
    assert report.success, report.summary()
    observed = {n["name"]: n["place"] for n in report.observed}
    assert observed["oil"] == "frying_pan" and observed["oil_cup"] == "left_storage"


def test_after_stirring_the_arm_takes_the_tool_out_and_home() -> None:
    """Seed 000, 4.2: the right hand stirs in the pan the left hand put in the work space; then it lifts
    the spatula out and goes home holding it, and the left hand takes the pan back. (An arm left
    over the vessel kept the other hand from it: FOON's scrambled eggs stopped there.)"""
    import numpy as np

    from executor.world import HOME

    pan_stored = ObjectNode("frying_pan", "FryingPan", "left_storage")
    pan_out = ObjectNode("frying_pan", "FryingPan", "work_space")
    spatula, held = ObjectNode("spatula", "Spatula", "right_storage", ("clean",)), \
        ObjectNode("spatula", "Spatula", "right_hand", ("clean",))
    units = (
        _moved("u1", "left", pan_stored, pan_out),
        FunctionalUnit("u2", MotionNode("Grasp"), "sub", "right", 0.0, 2.0,
                       (spatula, HandNode("right")), (held, HandNode("right", "spatula"))),
        FunctionalUnit("u3", MotionNode("Stir"), "main", "right", 4.0, 10.0,
                       (pan_out, HandNode("right", "spatula")), (pan_out, HandNode("right", "spatula"))),
        _moved("u4", "left", pan_out, pan_stored, 10.0, 14.0),
    )
    plan = Plan(units, ("left", "right"), 14.0, True, 14.0, initial=(pan_stored, spatula),
                final=(pan_stored, held), scene="paper-fry")
    arm: list[tuple[float, tuple[float, ...]]] = []
    executor = Executor(load_scene("paper-fry"), load_robot("dual-panda"), seed=0,
                        on_step=lambda world: arm.append((world.time, world.arm_q("right"))))
    report = executor.execute(plan)
    assert report.success, report.summary()
    stirred = next(u for u in report.units if u.id == "u3")
    at_end = min(arm, key=lambda s: abs(s[0] - stirred.actual_end))[1]
    assert float(np.max(np.abs(np.subtract(at_end, HOME)))) < 0.1
    observed = {n["name"]: n["place"] for n in report.observed}
    assert observed["frying_pan"] == "left_storage" and observed["spatula"] == "right_hand"


def test_a_foon_transfer_of_a_solid_food_by_a_free_hand_is_a_pick_and_place() -> None:
    """FOON's ``take`` with ``foon: moves`` and nothing in the hand: the hand carries the potato onto
    the cutting board beside it. Held up over the board, the arm and the potato hide its marker from
    the cameras; the arm goes home with the potato and looks again."""
    before = ObjectNode("potato", "Potato", "left_storage", ("whole",))
    after = ObjectNode("potato", "Potato", "cutting_board", ("whole",))
    board = ObjectNode("cutting_board", "CuttingBoard", "left_storage")
    take = FunctionalUnit("u1", MotionNode("Take", (("foon", "moves"),)), "main", "left", 0.0, 5.0,
                          (before, board, HandNode("left")), (after, board, HandNode("left")))
    plan = Plan((take,), ("left", "right"), 5.0, True, 5.0, initial=(before, board), final=(after, board),
                scene="paper-potato")
    report = execute(plan, load_scene("paper-potato"), load_robot("dual-panda"), seed=0)
    assert report.success, report.summary()
    assert {n["name"]: n["place"] for n in report.observed}["potato"] == "cutting_board"
    assert report.perception["u1:cutting_board"]["marker"] == 1  # seen, the second time


def _pour_scene(cup: SceneObject, content: SceneObject, pan_at: tuple[float, float]) -> Scene:
    """The paper-potato table with only a cup of something and a frying pan in the work space."""
    places = load_scene("paper-potato").places
    pan = SceneObject("frying_pan", "FryingPan", "work_space", (), pan_at)
    return Scene("pour", "dual-panda", places, (cup, content, pan))


def _pour_plan(hand: str, cup: SceneObject, content: SceneObject) -> Plan:
    before = ObjectNode(content.name, content.type, cup.name)
    after = ObjectNode(content.name, content.type, "frying_pan")
    source, pan = ObjectNode(cup.name, cup.type, cup.place), ObjectNode("frying_pan", "FryingPan", "work_space")
    unit = FunctionalUnit("u1", MotionNode("Pour"), "main", hand, 0.0, 5.0, (before, source, pan, HandNode(hand)),
                          (after, source, pan, HandNode(hand)))
    return Plan((unit,), ("left", "right"), 5.0, True, 5.0, initial=(before, source, pan), final=(after, source, pan),
                scene="pour")


def _poured(hand: str, cup: SceneObject, content: SceneObject, pan_at: tuple[float, float]) -> dict[str, str]:
    """Pour ``content`` from ``cup`` into the frying pan at ``pan_at`` with ``hand``: every object's
    observed place after the run, which must succeed."""
    scene = _pour_scene(cup, content, pan_at)
    report = execute(_pour_plan(hand, cup, content), scene, load_robot("dual-panda"), seed=0)
    assert report.success, report.summary()
    return {n["name"]: n["place"] for n in report.observed}


def test_a_cup_at_the_far_corner_of_its_storage_is_poured_and_put_back() -> None:
    """Seed 000, 4.2 (Pour): the wrist can tilt the cup through the whole pour from some of the many
    ways a seven-joint arm holds it level; the cup 0.69 m from the left arm's base was held in one
    that could not ("the wrist cannot tilt").  The sugar lands in the pan and the cup goes back."""
    cup = SceneObject("sugar_cup", "Cup", "left_storage", (), (-0.5, 0.58))
    observed = _poured("left", cup, SceneObject("sugar", "Sugar", "sugar_cup"), (0.12, 0.30))
    assert observed["sugar"] == "frying_pan" and observed["sugar_cup"] == "left_storage"
    assert observed["frying_pan"] == "work_space"


def test_a_cup_of_milk_that_hides_the_pan_is_carried_home_upright_and_poured() -> None:
    """The arm lifting the milk cup in the far corner of the right storage hides the pan from
    every camera: it takes the cup home to look again (seed 000, 3.4), the cup upright all the way
    (HOME points the fingers down: a cup held from the side would lie on its side there), and the
    milk lands in the pan."""
    cup = SceneObject("milk_cup", "Cup", "right_storage", (), (0.495, 0.53))
    observed = _poured("right", cup, SceneObject("milk", "Milk", "milk_cup"), (0.111, 0.299))
    assert observed["milk"] == "frying_pan" and observed["milk_cup"] == "right_storage"


def test_a_container_with_contents_is_kept_upright_on_the_way_home() -> None:
    """The bound on the held object's tilt (CollisionChecker ``upright``): at HOME a cup held from
    the side lies on its side; the configuration the arm takes home instead holds it upright where
    HOME holds the hand."""
    import math

    import numpy as np
    import pybullet as p

    from executor.grasping import UPRIGHT, Skills, grasp_world_pose
    from executor.motion import CollisionChecker, offset, solve_ik
    from executor.world import ARM_JOINTS, EE_LINK, HOME, World

    cup = SceneObject("milk_cup", "Cup", "right_storage", (), (0.45, 0.3))
    scene = _pour_scene(cup, SceneObject("milk", "Milk", "milk_cup"), (0.111, 0.299))
    world = World(scene, load_robot("dual-panda"), seed=0)
    try:
        side = world.bodies["milk_cup"].spec.grasps_by_priority()[0]  # from the side
        q = solve_ik(world, "right", grasp_world_pose(world.pose("milk_cup"), side), HOME,
                     rng=np.random.default_rng(0))
        assert q is not None
        for j, v in zip(ARM_JOINTS, q, strict=True):
            p.resetJointState(world.arms["right"].body, j, v, physicsClientId=world.sim)
        world.attach("right", "milk_cup", side.label)
        skills = Skills(world, seed=0)

        checker = CollisionChecker(world, "right", held="milk_cup", upright=UPRIGHT)
        lifted = solve_ik(world, "right", offset(grasp_world_pose(world.pose("milk_cup"), side), dz=0.15), q)
        assert lifted is not None and checker.valid(lifted), checker.why(lifted)
        assert not checker.valid(HOME) and "tilts more than 30 degrees" in checker.why(HOME)
        home = skills._home_holding("right")
        assert home != HOME and checker.valid(home)

        def ee_at(config: tuple[float, ...]) -> tuple[float, ...]:
            checker.set_q("right", config)
            return p.getLinkState(world.arms["right"].twin, EE_LINK, computeForwardKinematics=True,
                                  physicsClientId=world.plan)[4]

        assert math.dist(ee_at(home), ee_at(HOME)) < 0.01
    finally:
        world.close()


def test_a_hand_over_passes_the_knife_to_the_other_hand() -> None:
    """HandOver (kb/units/sub/hand_over.lp), which the planner inserts when the hand that holds a
    tool is not the one to use it: the right hand takes the knife, gives it to the left, which then
    holds it; the right hand ends empty."""
    knife = ObjectNode("knife", "Knife", "right_storage", ("clean",))
    in_right, in_left = (ObjectNode("knife", "Knife", f"{h}_hand", ("clean",)) for h in ("right", "left"))
    units = (
        FunctionalUnit("u1", MotionNode("Grasp"), "sub", "right", 0.0, 2.0,
                       (knife, HandNode("right")), (in_right, HandNode("right", "knife"))),
        FunctionalUnit("u2", MotionNode("HandOver"), "sub", "left", 2.0, 5.0,
                       (in_right, HandNode("left"), HandNode("right", "knife")),
                       (in_left, HandNode("left", "knife"), HandNode("right")), hands=("left", "right")),
    )
    plan = Plan(units, ("left", "right"), 5.0, True, 5.0, initial=(knife,), final=(in_left,), scene="paper-potato")
    report = execute(plan, load_scene("paper-potato"), load_robot("dual-panda"), seed=0)
    assert report.success, report.summary()
    observed = {n["name"]: n["place"] for n in report.observed}
    assert observed["knife"] == "left_hand"
    assert report.units[1].grasps["left"].startswith("knife:")


def test_peeling_runs_the_peeler_along_the_potato_which_is_then_peeled_and_whole() -> None:
    """Peel (kb/units/main/peel.lp): the right hand takes the peeler, the left sets out the board
    and the potato, the peeler's blade runs along the top of the potato; the potato is peeled and
    still whole where it lay (Peel once cut it in half), and the peeler goes back."""
    from dataclasses import replace

    from reasoner import plan_recipe

    scene = load_scene("paper-potato")
    peeler = SceneObject("peeler", "Peeler", "right_storage", ("clean",), (0.42, 0.30))  # where the knife lay
    scene = replace(scene, objects=(*(o for o in scene.objects if o.name != "knife"), peeler))
    plan = plan_recipe("Peel the potato.", scene)
    report = execute(plan, scene, load_robot("dual-panda"), seed=0, time_limit=0.5)
    [peel] = plan.main_units
    assert peel.motion.motion == "Peel" and peel.hand == "right"
    assert report.success, report.summary()
    seen = {o["name"]: o for o in report.observed}
    assert "peeled" in seen["potato"]["state"] and "whole" in seen["potato"]["state"]
    assert seen["potato"]["place"] == "cutting_board" and seen["peeler"]["place"] == "right_storage"
    assert report.mismatches == []


def test_a_bowl_with_an_egg_in_it_is_grasped_at_its_wall_clear_of_the_egg() -> None:
    """FOON-111's omelette takes the bowl the egg was cracked into to pour it.  Opened all the way,
    the inner finger of a grasp on the bowl's wall came down on the egg at every wall grasp the arm
    could reach; opened 4 cm (the bowl's grasp poses' ``opening``), it comes down beside it."""
    from kb.scene import Place, Scene

    places = {"left_storage": Place("left_storage", (-0.5, 0.4), (0.3, 0.5)),
              "work_space": Place("work_space", (0.0, 0.3), (0.45, 0.25)),
              "stove": Place("stove", (0.0, 0.6), (0.4, 0.2)),
              "right_storage": Place("right_storage", (0.5, 0.4), (0.3, 0.5))}
    objects = (SceneObject("bowl", "Bowl", "work_space", at=(0.12, 0.30)),
               SceneObject("egg", "Egg", "bowl"),
               SceneObject("second_bowl", "Bowl", "work_space", at=(-0.12, 0.30)))
    scene = Scene("egg-in-bowl", "dual-panda", places, objects)
    before, after = ObjectNode("bowl", "Bowl", "work_space"), ObjectNode("bowl", "Bowl", "right_storage")
    egg = ObjectNode("egg", "Egg", "bowl")
    plan = Plan((_moved("u1", "right", before, after, 0.0, 6.0),), ("left", "right"), 6.0, True, 6.0,
                initial=(before, egg), final=(after, egg), scene=scene.name)
    report = execute(plan, scene, load_robot("dual-panda"), seed=0)
    assert report.success, report.summary()
    assert report.units[0].grasps["right"].startswith("bowl:")
    observed = {o["name"]: o["place"] for o in report.to_json()["observed"]}
    assert observed["bowl"] == "right_storage" and observed["egg"] == "bowl"  # carried with the bowl


def test_lowering_the_heat_turns_the_burner_down_in_simulation() -> None:
    """AdjustHeat (kb/units/main/adjust_heat.lp): after heating the oil over high heat, a hand presses the
    switch of the stove that is on again, and the burner heats at the level the text names; the pan
    then cools toward the level's temperature and the stove stays on."""
    from reasoner.plan import plan_recipe
    from reasoner.solve import SolveOptions

    plan = plan_recipe("Heat oil in a frying pan over high heat. Lower the heat to low.", "paper-fry",
                       options=SolveOptions(time_limit=10.0))
    adjust = next(u for u in plan.units if u.motion.motion == "AdjustHeat")
    worlds = []
    ex = Executor(load_scene("paper-fry"), load_robot("dual-panda"), seed=0, time_limit=1.0, on_world=worlds.append)
    report = ex.execute(plan)
    assert report.success, report.summary()
    assert {u.id: u for u in report.units}[adjust.id].status == "done"
    state = worlds[0].state
    assert state.heat_level["stove_burner"] == "low"
    assert "on" in state.states["stove_burner"]
    levels = worlds[0].bodies["stove_burner"].spec.extra["heat"]
    assert levels["low"] < levels["high"]


def test_heating_for_the_texts_time_runs_on_the_stove_without_a_hand() -> None:
    """Heat with a time (heat.lp: no hand): the simulation heats the oil on the burner for at least the
    time on the compressed clock (2 minutes: 2 s), then the pork fries in it."""
    from reasoner.plan import plan_recipe
    from reasoner.solve import SolveOptions

    plan = plan_recipe("Heat oil in a frying pan over high heat for 2 minutes, and fry pork.", "paper-fry",
                       options=SolveOptions(time_limit=10.0))
    heat = next(u for u in plan.units if u.motion.motion == "Heat")
    assert heat.hand is None
    report = execute(plan, load_scene("paper-fry"), load_robot("dual-panda"), seed=0, time_limit=1.0)
    assert report.success, report.summary()
    ran = {u.id: u for u in report.units}[heat.id]
    assert ran.hands == () and ran.status == "done"
    assert ran.actual_end - ran.actual_start >= 120 / WAIT_CLOCK - 0.01
    assert "no hand" in report.summary()
    assert "fried" in {n["name"]: n for n in report.observed}["pork"]["state"]


def test_fry_the_pork_then_flip_it_moves_the_plate_with_the_pork_and_waits_for_the_arm_in_the_way() -> None:
    """"Fry the pork, then flip it." in the paper's kitchen: the planner has the right hand bring the
    plate with the pork to the work space for the left hand (seed 000, 3.3).  Opened all the way, the
    fingers came down on the pork at both of the plate's grasp poses; opened 4 cm (the plate's
    ``opening``) they grip the rim beside it.  The left hand's move to the pan then met the right arm
    at the stove's switch and failed; it now waits for the arm to go on (ArmInTheWay).  The pan holds
    no oil, and the pork fries on its dry, hot bottom; the spatula then turns it (Flip)."""
    from reasoner.plan import plan_recipe
    from reasoner.solve import SolveOptions

    plan = plan_recipe("Fry the pork, then flip it.", "paper-fry", options=SolveOptions(time_limit=10.0))
    plate_move = next(u for u in plan.units if any(n.name == "plate" for n in u.outputs if isinstance(n, ObjectNode)))
    assert plate_move.hand == "right"
    report = execute(plan, load_scene("paper-fry"), load_robot("dual-panda"), seed=0, time_limit=1.0)
    assert report.success, report.summary()
    assert report.mismatches == []
    observed = {o["name"]: o for o in report.to_json()["observed"]}
    assert observed["plate"]["place"] == "work_space"
    assert observed["pork"]["place"] == "frying_pan" and "fried" in observed["pork"]["state"]
    assert observed["oil"]["place"] == "oil_cup"  # no oil in the pan
    assert next(u for u in report.units if u.id == plate_move.id).grasps["right"].startswith("plate:")
    flip = next(u for u in report.units if u.motion == "Flip")
    assert flip.status == "done" and flip.actual_start >= max(
        u.actual_end for u in report.units if u.motion == "StirFry")
    assert "pork:flipped" in report.summary()  # the turning itself is not simulated: unverified


def test_a_goal_the_other_arm_occupies_is_told_apart_from_one_that_is_in_collision() -> None:
    """plan_path raises ArmInTheWay, which the executor waits out, only when the other arm where it
    stands now is what the goal collides with; a goal in the table is a plain MotionPlanningFailed."""
    import numpy as np
    import pybullet as p

    from executor.failures import ArmInTheWay, MotionPlanningFailed
    from executor.motion import CollisionChecker, plan_path, solve_ik
    from executor.world import ARM_JOINTS, HOME, World

    world = World(load_scene("paper-fry"), load_robot("dual-panda"), seed=0)
    try:
        ahead = ((0.0, 0.45, 0.25), (1.0, 0.0, 0.0, 0.0))  # both hands can reach the middle of the table
        q_right = solve_ik(world, "right", ahead, HOME, checker=CollisionChecker(world, "right"),
                           rng=np.random.default_rng(0))
        q_left = solve_ik(world, "left", ahead, HOME, checker=CollisionChecker(world, "left"),
                          rng=np.random.default_rng(0))
        assert q_right is not None and q_left is not None
        for j, v in zip(ARM_JOINTS, q_right, strict=True):  # the right arm stands there now
            p.resetJointState(world.arms["right"].body, j, v, physicsClientId=world.sim)
        checker = CollisionChecker(world, "left")
        with pytest.raises(ArmInTheWay, match="the other arm"):
            plan_path(checker, HOME, q_left, seed=0, time_limit=0.2, attempts=1)
        down = ((-0.3, 0.45, -0.05), (1.0, 0.0, 0.0, 0.0))  # below the table's top
        q_down = solve_ik(world, "left", down, HOME, rng=np.random.default_rng(0))
        assert q_down is not None
        with pytest.raises(MotionPlanningFailed) as caught:
            plan_path(CollisionChecker(world, "left"), HOME, q_down, seed=0, time_limit=0.2, attempts=1)
        assert not isinstance(caught.value, ArmInTheWay)
    finally:
        world.close()


def test_food_fries_on_the_bottom_of_a_dry_hot_pan() -> None:
    """A pan with no oil in it on a burner at high heat: the pork lying on its bottom fries once hot
    (seed 000, 4.2; "fry the pork" names no oil)."""
    import pybullet as p

    from executor.effects import in_container, switch_stove
    from executor.world import World

    world = World(load_scene("paper-fry"), load_robot("dual-panda"), seed=0)
    try:
        x, y, bottom = _pan_on_the_burner(world)
        pork = world.bodies["pork"]
        p.resetBasePositionAndOrientation(
            pork.id, (x, y, bottom + 0.002), (0, 0, 0, 1), physicsClientId=world.sim
        )
        assert not any(in_container(world, i, "frying_pan") for i in world.particles["oil"])  # dry
        switch_stove(world, "stove_burner", True, "high")
        _heat_for(world, 1.0)
        assert "fried" not in world.state.states["pork"]  # not hot yet
        _heat_for(world, 6.0)
        assert "fried" in world.state.states["pork"] and "raw" not in world.state.states["pork"]
    finally:
        world.close()


def test_albert_drives_its_platform_to_cook_the_paper_potato_recipe() -> None:
    """The one-armed mobile robot runs a recipe's plan, not only programs: before it works on an
    object or a place out of its arm's reach it folds the arm and drives along the table
    (``Skills.come_within_reach``).  On its fixed start the arm reaches no grasp of the cutting board
    in the left storage (the first unit failed); now every unit is done and the final state matches."""
    from reasoner.plan import plan_recipe
    from reasoner.solve import SolveOptions

    albert = load_robot("albert")
    plan = plan_recipe("Cut a potato into half, and pour it into a bowl.", "paper-potato", albert,
                       options=SolveOptions(time_limit=10.0))
    assert plan.hands == ("right",)
    stands: list[float] = []  # where the platform stood, each time it had moved a centimetre

    def watch(world) -> None:
        if not stands or abs(world.platform_x - stands[-1]) > 0.01:
            stands.append(world.platform_x)

    executor = Executor(load_scene("paper-potato"), albert, seed=0, time_limit=1.0, on_step=watch)
    report = executor.execute(plan)
    assert report.success, report.summary()
    assert report.mismatches == []
    start = albert.arms[0].base[0]
    assert min(stands) < start - 0.5  # it drove to the left storage and back
    board = load_scene("paper-potato").object("cutting_board")
    assert board.place == "left_storage"
    observed = {o["name"]: o for o in report.to_json()["observed"]}
    assert observed["potato"]["place"] == "bowl" and "cut_half" in observed["potato"]["state"]


def test_filling_a_bowl_with_oil_pours_it_and_a_garnish_is_put_on_by_hand() -> None:
    """Fill and Garnish (kb/units/main/fill.lp, garnish.lp) move what they name with a free hand: the
    oil is poured from its cup into the bowl the other hand set out, and the potato is carried
    onto the bowl; the final-state check finds both where the plan has them."""
    cup = SceneObject("oil_cup", "Cup", "right_storage", (), (0.36, 0.42))
    plan, report = _cooked_in_paper_potato("Fill the bowl with oil.", cup, SceneObject("oil", "Oil", "oil_cup", ()))
    [fill] = plan.main_units
    assert fill.motion.motion == "Fill"
    assert report.success, report.failure
    seen = {o["name"]: o for o in report.observed}
    assert seen["oil"]["place"] == "bowl" and seen["oil_cup"]["place"] == "right_storage"
    plan, report = _cooked_in_paper_potato("Garnish the bowl with the potato.")
    assert [u.motion.motion for u in plan.main_units] == ["Garnish"]
    assert report.success, report.failure
    assert {o["name"]: o["place"] for o in report.observed}["potato"] == "bowl"
