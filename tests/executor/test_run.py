"""Executing plans (seed 000, 3.4 and 4.2): the paper's potato recipe end to end, the API example,
the command line and typed failures."""

from __future__ import annotations

import json
import re
from pathlib import Path

from executor import execute
from executor.cli import main
from kb.model import FunctionalUnit, HandNode, MotionNode, ObjectNode, Plan
from kb.scene import load_robot, load_scene


def test_paper_potato_recipe_end_to_end(paper_potato_plan) -> None:
    """Fig. 17/18: cut the potato in half and pour it into the bowl; both halves end in the bowl."""
    plan = paper_potato_plan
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
    # the two pick-and-places of the schedule's first step ran at the same time with two hands
    assert units["u1"].actual_start == units["u2"].actual_start
    assert units["u1"].grasps["left"].startswith("cutting_board:")
    assert units["u4"].grasps["right"] == "knife:g0(p1)"  # the knife's single grasp pose (4.1)
    assert len(report.rrt_queries) >= 5
    seen = [v for v in report.perception.values() if v["marker"] >= 0]  # food is symmetric: no yaw check
    assert seen and all(v["error_cm"] < 1.0 and v["error_deg"] < 5.0 for v in seen)


def _example_code() -> str:
    text = (Path(__file__).resolve().parents[2] / "executor" / "README-api.md").read_text(encoding="utf-8")
    return re.search(r"```python\n(.*?)```", text, re.S).group(1)


def test_readme_api_example_runs(capsys) -> None:
    exec(compile(_example_code(), "README-api.md", "exec"), {})
    out = capsys.readouterr().out
    assert "SUCCESS" in out
    assert "bowl:g" in out


def _bowl_plan() -> Plan:
    a, b = ObjectNode("bowl", "Bowl", "right_storage"), ObjectNode("bowl", "Bowl", "work_space")
    unit = FunctionalUnit(
        "u1",
        MotionNode("PickAndPlace"),
        "sub",
        "right",
        0.0,
        10.0,
        (a, HandNode("right")),
        (b, HandNode("right")),
    )
    stir = FunctionalUnit("u2", MotionNode("Season"), "main", "right", 10.0, 12.0, (b,), (b,))
    return Plan(
        (unit, stir), ("left", "right"), 12.0, True, 12.0, initial=(a,), final=(b,), scene="paper-potato"
    )


def test_cli_run_json_reports_typed_failure(tmp_path, capsys) -> None:
    """`sous run --json`: the first unit runs, the unsupported one fails with a typed error; exit 1."""
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(_bowl_plan().to_json()))
    code = main(["run", str(path), "--json", "--seed", "1"])
    data = json.loads(capsys.readouterr().out)
    assert code == 1
    assert data["success"] is False
    assert [u["status"] for u in data["units"]] == ["done", "failed"]
    assert data["failure"]["type"] == "UnsupportedMotion" and data["failure"]["unit"] == "u2"
    assert data["mismatches"] == []  # the bowl did reach the work space
    assert data["units"][0]["grasps"]["right"].startswith("bowl:")


def test_cli_rejects_bad_plan_file(tmp_path, capsys) -> None:
    path = tmp_path / "plan.json"
    path.write_text("{not json")
    assert main(["run", str(path)]) == 2
    assert "not valid JSON" in capsys.readouterr().err
