"""Running compiled Flexible Programs (seed 002, III.B and VI.B): the table-setting demonstration
on the two-armed robot and on one-armed configurations, with the final state checked."""

from __future__ import annotations

import json

import pytest

from executor.program_run import SymbolicRobot, run_program
from kb.demonstration import demonstrate_table_setting
from kb.macro import Condition
from kb.targets import load_target
from reasoner.program_compile import compile_program, generated_macro
from reasoner.segmentation import segment_trace


@pytest.fixture(scope="module")
def two_hand_table_setting():
    # seed 001, VI: a two-hand demonstration; the plate (left hand) is laid while the right hand
    # lays the saucer, then the cup onto it
    trace, _ = demonstrate_table_setting(("plate", "saucer", "cup"), seed=1,
                                         hands={"plate": "left", "saucer": "right", "cup": "right"})
    return segment_trace(trace).macro


@pytest.fixture(scope="module")
def table_setting_graph():
    from reasoner.precedence import learn_precedence_graph

    orders = [("plate", "saucer", "cup"), ("saucer", "plate", "cup"), ("saucer", "cup", "plate")]
    return learn_precedence_graph(
        [segment_trace(demonstrate_table_setting(o, seed=i)[0]).macro for i, o in enumerate(orders)])


def test_table_setting_runs_on_two_arms_and_one_arm_and_two_arms_are_faster(two_hand_table_setting):
    mo = two_hand_table_setting
    expected = {Condition("at", ("plate", "setting")), Condition("at", ("saucer", "setting")),
                Condition("on", ("cup", "saucer"))}
    runs = {}
    for robot in ("dual-panda", "panda", "albert"):
        program = compile_program(mo, robot)
        run = run_program(program)
        assert run.status == "completed", run.message
        assert run.mismatches == () and run.success
        assert expected <= set(run.facts)
        assert not any(c.predicate == "holding" for c in run.facts)
        runs[robot] = run
    assert runs["dual-panda"].time < runs["panda"].time < runs["albert"].time
    # on two arms the plate's arm moves while the saucer's does
    dual = runs["dual-panda"].steps
    left = [s for s in dual if "left_arm" in s.resources]
    right = [s for s in dual if "right_arm" in s.resources]
    assert left and right and left[0].start < right[-1].end and right[0].start < left[-1].end
    # one arm does everything on the one-armed robot, and the mobile one drives
    assert not any("left_arm" in s.resources for s in runs["panda"].steps)
    assert sum(1 for s in runs["albert"].steps if s.command == "drive") == 6


def test_precedence_graph_program_chooses_an_ordering_by_rating(table_setting_graph):
    program = compile_program(table_setting_graph, "dual-panda")
    run = run_program(program)
    assert run.success, run.message
    ordering = [n for n in program.nodes() if n.kind == "ordering"]
    assert ordering and all(n.rating.function == "constant" for n in ordering)
    chosen = {cid for ids in run.chosen.values() for cid in ids}
    picked = [n for n in ordering if n.id in chosen]
    best = max(n.rating.value for n in ordering if program.parents()[n.id] is program.parents()[picked[0].id])
    assert picked[0].rating.value == best


def test_a_hidden_object_triggers_feedback_and_safe_termination():
    program = compile_program(generated_macro("pick and place", 38), "dual-panda")
    run = run_program(program, hidden={"cup"})
    assert run.status == "terminated" and not run.success
    assert run.message == "cannot localise cup"
    assert [s.command for s in run.steps[-2:]] == ["say", "stop"]
    assert Condition("at", ("cup", "storage")) in run.facts


def test_without_the_mandatory_rules_the_robot_fails():
    target = load_target("dual-panda")
    program = compile_program(generated_macro("pick", 19), target, rule_files={})
    run = run_program(program)
    assert run.status == "failed" and "pose_cup, which is not in the database" in run.message
    only_localise = {"localise_before_grasp": target.rule_paths["localise_before_grasp"]}
    run = run_program(compile_program(generated_macro("pick", 19), target, rule_files=only_localise))
    assert run.status == "failed" and "right hand is closed: it cannot grasp cup" in run.message


def test_parallel_use_of_one_component_is_caught():
    from dataclasses import replace

    program = compile_program(generated_macro("approach", 5), "dual-panda", rules=False)
    approach = program.root.seats[0].candidates[0]
    same_group = replace(approach, seats=tuple(replace(s, group=0) for s in approach.seats))
    program = replace(program, root=replace(program.root, seats=(replace(program.root.seats[0],
                                                                          candidates=(same_group,)),)))
    run = run_program(program, SymbolicRobot("dual-panda"))
    assert run.status == "failed" and "right_arm is used by" in run.message


def test_cli_compile_then_run_program(tmp_path, capsys):
    from executor.cli import main

    assert main(["compile", "table-setting", "--robot", "panda", "--out", str(tmp_path), "--no-image"]) == 0
    capsys.readouterr()
    path = tmp_path / "table-setting-panda.json"
    assert main(["run-program", str(path), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["status"] == "completed" and report["mismatches"] == []
    assert main(["run-program", str(path), "--robot", "dual-panda"]) == 2
    assert "compiled for panda, not dual-panda" in capsys.readouterr().err
    assert main(["run-program", str(path), "--hide", "plate"]) == 1


def test_a_call_leaf_runs_another_flexible_program():
    # seed 002, III.B: a leaf holds an action or "the execution command and parameters for another
    # flexible program"; the caller ends when the called program's notification returns
    from kb.program import Action, Program, ProgramNode, Seat

    callee = compile_program(generated_macro("pick and place", 38), "dual-panda")
    call = ProgramNode("c1", f"run {callee.name}", "call",
                       action=Action("call", (("program", callee.name),), callee.name))
    say = ProgramNode("c2", "say 'done'", "say", action=Action("say", (("text", "done"),)), resources=("speaker",))
    root = ProgramNode("c0", "caller", "program", seats=(Seat((call,), 0), Seat((say,), 1)))
    caller = Program("caller", "dual-panda", root, pre=callee.pre, post=callee.post)
    alone = run_program(callee)
    run = run_program(caller, SymbolicRobot("dual-panda", callee.pre), library={callee.name: callee})
    assert run.success, run.message
    assert Condition("at", ("cup", "setting")) in run.facts
    # every leaf of the called program ran, then the caller's next seat
    called = [s for s in run.steps if s.node not in ("c1", "c2")]
    assert [s.node for s in called] == [s.node for s in alone.steps]
    by_node = {s.node: s for s in run.steps}
    assert by_node["c1"].start == 0.0 and by_node["c1"].end == pytest.approx(alone.time)
    assert by_node["c2"].start == pytest.approx(alone.time)
    # an unknown program is a failure of the call leaf, not a crash
    missing = run_program(caller, SymbolicRobot("dual-panda", callee.pre))
    assert missing.status == "failed" and missing.failed_node == "c1"
