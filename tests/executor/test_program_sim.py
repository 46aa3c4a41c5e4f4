"""Flexible Programs in the PyBullet world (seed 002, VI.B): the table-setting program compiled from
a two-hand demonstration runs on the two-armed robot and on the one-armed configuration; the final
state is read from geometry and contact."""

from __future__ import annotations

import pytest

from executor.program_sim import run_in_simulation
from kb.demonstration import demonstrate_table_setting
from reasoner.program_compile import compile_program
from reasoner.segmentation import segment_trace


@pytest.fixture(scope="module")
def table_setting():
    trace, _ = demonstrate_table_setting(("plate", "saucer", "cup"), seed=1,
                                         hands={"plate": "left", "saucer": "right", "cup": "right"})
    return segment_trace(trace).macro


def test_table_setting_runs_in_pybullet_on_two_arms_and_one_arm(table_setting):
    runs = {}
    for robot in ("dual-panda", "panda"):
        program = compile_program(table_setting, robot)
        run, places, sim_time = run_in_simulation(program, "table-setting", seed=0)
        # the plate and the saucer are laid before the cup: read from geometry
        assert places["plate"] == "setting" and places["saucer"] == "setting", (robot, places, run.message)
        assert run.status == "completed", (robot, run.message)
        assert places["cup"] == "saucer"
        assert run.success and run.mismatches == ()
        runs[robot] = run
    assert runs["dual-panda"].time < runs["panda"].time


def test_cli_runs_a_compiled_program_in_the_simulation(tmp_path, capsys):
    """``sous run PROGRAM`` (issue 7): a program file from ``sous compile`` runs on its robot's arms in
    PyBullet and its effect is checked against geometry; ``--symbolic`` runs it on the symbolic robot."""
    import json

    from executor.cli import main

    assert main(["compile", "table-setting", "--robot", "dual-panda", "--out", str(tmp_path), "--no-image"]) == 0
    capsys.readouterr()
    path = tmp_path / "table-setting-dual-panda.json"
    assert main(["run", str(path), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["status"] == "completed" and report["mismatches"] == []
    assert report["places"]["plate"] == report["places"]["saucer"] == "setting"
    assert report["places"]["cup"] == "saucer"
    assert main(["run", str(path), "--symbolic"]) == 0
    assert "final state as the program's effect says" in capsys.readouterr().out
    assert main(["run", str(path), "--robot", "panda"]) == 2
    assert "compiled for dual-panda, not panda" in capsys.readouterr().err
    path.write_text('{"schema": "sous.program/1", "robot": "dual-panda"}', encoding="utf-8")
    assert main(["run", str(path)]) == 2
    assert "not a sous program" in capsys.readouterr().err
