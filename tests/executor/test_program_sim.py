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
    gif = tmp_path / "run.gif"
    assert main(["run", str(path), "--json", "--video", str(gif)]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["status"] == "completed" and report["mismatches"] == []
    assert report["video"] == str(gif)
    from PIL import Image

    with Image.open(gif) as frames:  # a frame every 0.25 s of simulated time
        assert frames.n_frames >= 4 * int(report["time"]) - 4, frames.n_frames
    assert report["places"]["plate"] == report["places"]["saucer"] == "setting"
    assert report["places"]["cup"] == "saucer"
    assert main(["run", str(path), "--symbolic"]) == 0
    assert "final state as the program's effect says" in capsys.readouterr().out
    assert main(["run", str(path), "--symbolic", "--video", str(gif)]) == 2
    assert "the symbolic robot has none" in capsys.readouterr().err
    assert main(["run", str(path), "--robot", "panda"]) == 2
    assert "compiled for dual-panda, not panda" in capsys.readouterr().err
    path.write_text('{"schema": "sous.program/1", "robot": "dual-panda"}', encoding="utf-8")
    assert main(["run", str(path)]) == 2
    assert "not a sous program" in capsys.readouterr().err


def test_the_mobile_robot_drives_to_what_its_fixed_twin_cannot_reach(table_setting, tmp_path):
    """Seed 002, VI.B on the paper's kind of robot: albert's program drives its platform before each
    approach.  With everything moved 0.5 m to the left, the one fixed arm (panda) reaches no grasp of
    the plate, while albert drives there, lays the table and passes the final-state check.  Each
    drive takes its distance at the platform's speed; the video shows it."""
    from PIL import Image

    from executor.program_run import run_program
    from executor.program_sim import PyBulletRobot
    from executor.video import Video
    from kb.scene import load_robot, load_scene

    scene = load_scene("table-setting").moved(-0.5)
    assert scene.places["storage"].center == pytest.approx((-0.38, 0.25))
    fixed, places, _ = run_in_simulation(compile_program(table_setting, "panda"), scene, seed=0)
    assert fixed.status == "failed" and "no grasp pose of plate is reachable" in fixed.message
    assert places["plate"] == "storage"

    platform = load_robot("albert").platform
    frames = Video(every=1.0)
    with PyBulletRobot(scene, "albert", seed=0, video=frames) as robot:
        start = robot.world.platform_x
        run = run_program(compile_program(table_setting, "albert"), robot)
        places, end = robot.places(), robot.world.platform_x
    assert run.status == "completed", run.message
    assert run.success and run.mismatches == ()
    assert places == {"plate": "setting", "saucer": "setting", "cup": "saucer"}
    drives = [s for s in run.steps if s.command == "drive"]
    assert [s.name for s in drives] == ["drive to plate", "drive to setting", "drive to saucer", "drive to setting",
                                        "drive to cup", "drive to saucer"]
    # to the plate (at x = -0.5, 0.38 m in front of the rail): the arm stops the standoff from it, on the
    # near side: x = -0.5 + sqrt(0.55^2 - 0.38^2) = -0.10, 0.50 m from where it starts (x = 0.40)
    assert start == 0.40
    first = drives[0].end - drives[0].start
    assert abs(first - 0.50 / platform.speed) < 0.02, first
    assert -0.6 <= end < 0.0
    assert len(frames.frames) >= int(run.time) - 1
    frames.write(str(tmp_path / "albert.gif"))
    with Image.open(tmp_path / "albert.gif") as gif:
        assert gif.n_frames == len(frames.frames)


def test_a_drive_with_the_arm_out_fails_without_safe_arm_before_drive(table_setting):
    """The mandatory rule safe_arm_before_drive (IV.C) folds the arm before every drive; compiled
    without it, albert's simulated drive refuses to move with the arm out over the table."""
    from kb.targets import load_target

    target = load_target("albert")
    rules = {name: path for name, path in target.rule_paths.items() if name != "safe_arm_before_drive"}
    program = compile_program(table_setting, target, rule_files=rules)
    assert "safe_arm_before_drive" not in program.stats["rules"]["applied"]
    assert "safe_arm_before_drive" in compile_program(table_setting, target).stats["rules"]["applied"]
    run, places, _ = run_in_simulation(program, "table-setting", seed=0)
    assert run.status == "failed"
    assert "fold it first (the rule safe_arm_before_drive)" in run.message
    # the first drive starts with the arm at home; the second one carries the plate above the setting
    assert [s.name for s in run.steps if s.command == "drive"] == ["drive to plate"]
    assert places["plate"] == "right_hand"
