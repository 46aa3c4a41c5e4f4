"""Flexible Program model and target descriptions (seed 002, III.B and V)."""

from __future__ import annotations

import json

import pytest

from kb.macro import Condition
from kb.program import Action, Precondition, Program, ProgramError, ProgramNode, Rating, Seat
from kb.targets import TargetError, load_target, target_names


def _leaf(i: str, command: str, **kw) -> ProgramNode:
    return ProgramNode(i, command, command, action=Action(command, tuple(sorted(kw.items()))))


def test_precondition_and_its_inverse_guard():
    pre = Precondition((Condition("at", ("cup", "storage")), Condition("on", ("cup", "saucer"), False)))
    facts = {Condition("at", ("cup", "storage"))}
    assert pre.holds(facts)
    assert not Precondition(pre.conditions, inverse=True).holds(facts)
    assert not pre.holds(facts | {Condition("on", ("cup", "saucer"))})
    assert Precondition(pre.conditions, inverse=True).holds(set())
    assert Precondition().holds(set()) and Precondition(inverse=True).nil is not False


def test_nodes_need_seats_or_an_action():
    with pytest.raises(ProgramError, match="inner node needs at least one seat"):
        ProgramNode("n0", "empty", "task")
    with pytest.raises(ProgramError, match="at least one candidate"):
        ProgramNode("n0", "x", "task", seats=(Seat(()),))


def test_groups_are_consecutive_seats_of_equal_number_and_json_round_trips():
    a, b, c = _leaf("a", "say", text="hi"), _leaf("b", "move_arm", goal="cup"), _leaf("c", "open_hand")
    alt = ProgramNode("h", "handler", "handler", seats=(Seat((_leaf("s", "stop"),)),),
                      pre=Precondition((Condition("visible", ("cup",)),), inverse=True), rating=Rating("constant", -1))
    root = ProgramNode("r", "root", "program", seats=(Seat((a,), 0), Seat((b,), 0), Seat((c, alt), 1)),
                       reads=(("target", "pose_cup"),))
    program = Program("p", "dual-panda", root, database=(("pose_setting", "place:setting"),),
                      post=(Condition("at", ("cup", "setting")),))
    assert [[s.candidates[0].id for s in g] for g in root.groups] == [["a", "b"], ["c"]]
    assert program.size == 6
    again = Program.from_json(json.loads(json.dumps(program.to_json())))
    assert again == program
    assert again.node("h").pre.inverse and again.parents()["s"].id == "h"
    with pytest.raises(ProgramError, match="schema"):
        Program.from_json({"schema": "other"})


def test_shipped_targets_load_with_their_resources():
    assert {"albert", "dual-panda", "panda"} <= set(target_names())
    dual, albert = load_target("dual-panda"), load_target("albert")
    assert sorted(dual.manipulators) == ["left", "right"]
    assert dual.resources_of("move_arm", dual.manipulators["left"]) == ("left_arm",)
    assert "camera" not in dual.exclusive and "head" in albert.exclusive
    assert albert.mobile and albert.manipulator_for("left").name == "right"
    assert albert.components["arm"].dof == 7 and albert.components["hand"].dof == 4


def test_target_errors_name_file_and_key(tmp_path):
    text = (load_target("panda").source and open(load_target("panda").source).read())
    bad = tmp_path / "targets" / "bad.yaml"
    bad.parent.mkdir()
    bad.write_text(text.replace("right: {arm: right_arm, hand: right_hand}", "right: {arm: elbow, hand: right_hand}"))
    with pytest.raises(TargetError, match=r"bad.yaml: manipulators.right.arm: 'elbow' is not a component"):
        load_target(bad)
    bad.write_text(text.replace("grasp:         {command: close_hand}", "grasp:         {command: squeeze}"))
    with pytest.raises(TargetError, match=r"mapping.elementary.grasp.command: 'squeeze' is not a command"):
        load_target(bad)
    with pytest.raises(TargetError, match="no target robot named 'r2d2'"):
        load_target("r2d2")


def test_fast_constructors_equal_the_dataclass_ones_and_check_the_same():
    # ProgramNode.make / Seat.make / Action.make: what the compiler builds programs with (seed 002, VI.A)
    action = Action.make("open_hand", (("hand", "right"),), None)
    fields = {"id": "p1", "name": "open", "kind": "open_hand", "action": action, "seats": (), "pre": Precondition(),
              "rating": Rating(), "reads": (), "writes": (), "resources": ("right_hand",), "effects": (),
              "origin": "structure", "source": None, "follows": (), "wraps": None}
    leaf = ProgramNode.make(fields)
    assert leaf == ProgramNode("p1", "open", "open_hand", action=Action("open_hand", (("hand", "right"),)),
                               resources=("right_hand",))
    assert hash(leaf.action) == hash(Action("open_hand", (("hand", "right"),)))
    inner = ProgramNode.make(fields | {"id": "p0", "action": None, "seats": (Seat.make((leaf,), 0),)})
    assert inner == ProgramNode("p0", "open", "open_hand", seats=(Seat((leaf,)),), resources=("right_hand",))
    with pytest.raises(ProgramError, match="inner node needs at least one seat"):
        ProgramNode.make(fields | {"action": None})
    with pytest.raises(ProgramError, match="every seat needs at least one candidate"):
        ProgramNode.make(fields | {"action": None, "seats": (Seat.make((), 0),)})
