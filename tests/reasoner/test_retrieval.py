"""FOON task tree retrieval (FOON, Paulius et al.; seed 000, 3.1) over the course's universal FOON."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from executor.cli import main
from kb.foon import FoonObject, parse_foon
from reasoner.retrieval import (
    RetrievalError,
    UniversalFoon,
    check_task_tree,
    load_goals,
    load_kitchen,
    retrieve_task_tree,
)

COURSE = Path(__file__).resolve().parents[2] / "../shared/data/foon/course"
GOALS = json.loads((COURSE / "goal_nodes.json").read_text()) if (COURSE / "goal_nodes.json").exists() else []


@pytest.fixture(scope="module")
def course() -> tuple[UniversalFoon, list[FoonObject]]:
    if not (COURSE / "FOON.txt").exists():
        pytest.skip(f"course FOON data not found under {COURSE}")
    return UniversalFoon.load([COURSE / "FOON.txt"]), load_kitchen(COURSE / "kitchen.json")


def _valid(tree, kitchen: list[FoonObject]) -> None:
    """Every input is in the kitchen (or declared assumed) or made by an earlier unit; the goal is made."""
    have = {o.key for o in kitchen} | {o.key for o in tree.assumed}
    for unit in tree.units:
        for obj in unit.inputs:
            assert obj.key in have, (unit.motion.label, obj.key)
        have |= {o.key for o in unit.outputs}
    assert tree.goal.key in {o.key for u in tree.units for o in u.outputs}


@pytest.mark.parametrize("index", range(len(GOALS)), ids=[g["label"] for g in GOALS])
def test_course_goal_is_retrieved_as_a_valid_task_tree(course, index: int) -> None:
    foon, kitchen = course
    goal = load_goals(COURSE / "goal_nodes.json")[index]
    tree = retrieve_task_tree(foon, goal, kitchen)
    assert tree.goal.key == goal.key
    _valid(tree, kitchen)
    assert check_task_tree(tree, kitchen) == []
    assert len({id(u) for u in tree.units}) == len(tree.units)  # no unit twice
    have = {o.key for o in kitchen}
    if tree.assumed:  # only when the kitchen alone cannot make it, and only objects the FOON makes itself
        with pytest.raises(RetrievalError):
            retrieve_task_tree(foon, goal, kitchen, strict=True)
        for obj in tree.assumed:
            assert obj.key not in have
            assert foon.producers[foon.index[obj.key]]
    else:
        assert {o.key for o in tree.used} <= have


def test_all_course_goals_are_in_the_foon(course) -> None:
    foon, _ = course
    assert len(GOALS) == 25
    assert all(foon.goal_nodes(g) for g in load_goals(COURSE / "goal_nodes.json"))


CHOICE = """//
O\tonion
S\twhole
O\tknife
M\tchop
O\tonion
S\tchopped
//
O\tonion
S\twhole
M\tpeel
O\tonion
S\tpeeled
//
O\tonion
S\tpeeled
O\tknife
M\tchop
O\tonion
S\tchopped
//
O\tonion
S\tchopped
O\tbowl
S\tempty
M\tpour
O\tbowl
S\tcontains\t{onion}
O\tonion
S\tchopped
S\tin\t[bowl]
//
O\tonion
S\tchopped
O\tbowl
S\tempty
M\tpour
O\tbowl
S\tcontains\t{onion}
O\tonion
S\tchopped
S\tin\t[bowl]
//
"""


def test_retrieval_takes_the_shorter_way_and_merges_duplicates() -> None:
    foon = UniversalFoon(parse_foon(CHOICE).units)
    assert len(foon.units) == 4  # the pour unit is written twice
    kitchen = [FoonObject.make("onion", ["whole"]), FoonObject.make("knife"),
               FoonObject.make("bowl", ["empty"])]
    tree = retrieve_task_tree(foon, FoonObject.make("onion", ["chopped"], container="bowl"), kitchen)
    assert [u.motion.label for u in tree.units] == ["chop", "pour"]
    assert sorted(o.label for o in tree.used) == ["bowl", "knife", "onion"]
    assert tree.assumed == ()


def test_retrieval_without_a_needed_object_names_it() -> None:
    foon = UniversalFoon(parse_foon(CHOICE).units)
    with pytest.raises(RetrievalError, match=r"missing starting objects: .*knife"):
        retrieve_task_tree(foon, "onion", [FoonObject.make("onion", ["whole"]),
                                           FoonObject.make("bowl", ["empty"])])
    with pytest.raises(RetrievalError, match="nearest labels: onion"):
        retrieve_task_tree(foon, "onoin", [])


BOTTLE = """//
O\tbottle
S\tcontains\t{water}
M\topen
O\tbottle
S\topened
S\tcontains\t{water}
//
O\tbottle
S\topened
S\tcontains\t{water}
O\tbowl
S\tempty
M\tpour
O\tbottle
S\tcontains\t{water}
O\tbowl
S\tcontains\t{water}
//
"""


def test_cycle_object_is_assumed_only_when_needed_and_reported() -> None:
    """A bottle of water that is opened, poured from, and is a bottle of water again: FOON's cycle."""
    foon = UniversalFoon(parse_foon(BOTTLE).units)
    goal = FoonObject.make("bowl", ingredients=["water"])
    with pytest.raises(RetrievalError):
        retrieve_task_tree(foon, goal, [FoonObject.make("bowl", ["empty"])], strict=True)
    tree = retrieve_task_tree(foon, goal, [FoonObject.make("bowl", ["empty"])])
    # the opened bottle is what its own sub-tree (open <- pour <- opened bottle) needs again
    assert [o.key for o in tree.assumed] == [FoonObject.make("bottle", ["opened"], ["water"]).key]
    assert [u.motion.label for u in tree.units] == ["pour"]
    with_bottle = [FoonObject.make("bowl", ["empty"]), FoonObject.make("bottle", ingredients=["water"])]
    assert retrieve_task_tree(foon, goal, with_bottle).assumed == ()


def test_cli_retrieve_json_goal(course, capsys: pytest.CaptureFixture, tmp_path: Path) -> None:
    foon, kitchen = course
    goal = GOALS[3]
    out = tmp_path / "tree.txt"
    assert main(["foon", "retrieve", "--foon", str(COURSE / "FOON.txt"), "--kitchen",
                 str(COURSE / "kitchen.json"), "--goal", json.dumps(goal), "--json", "--out", str(out)]) == 0
    report = json.loads(capsys.readouterr().out)
    tree = retrieve_task_tree(foon, load_goals(COURSE / "goal_nodes.json")[3], kitchen)
    assert [u["motion"] for u in report["units"]] == [u.motion.label for u in tree.units]
    assert report["goal"] == tree.goal.to_json()
    assert parse_foon(out.read_text()).units == tree.units


def test_cli_retrieve_unknown_goal_exits_2(course, capsys: pytest.CaptureFixture) -> None:
    assert main(["foon", "retrieve", "--foon", str(COURSE / "FOON.txt"), "--kitchen",
                 str(COURSE / "kitchen.json"), "--goal", "whiped cream"]) == 2
    err = capsys.readouterr().err
    assert "whipped cream" in err and "Traceback" not in err


def test_cli_retrieve_plan_completes_the_tree_for_two_hands(course, capsys: pytest.CaptureFixture) -> None:
    foon, kitchen = course
    goal = GOALS[3]  # sweet potato, chopped, on the cutting board: peel, put on the board, cut
    assert main(["foon", "retrieve", "--foon", str(COURSE / "FOON.txt"), "--kitchen",
                 str(COURSE / "kitchen.json"), "--goal", json.dumps(goal), "--json", "--plan",
                 "--time-limit", "8"]) == 0
    report = json.loads(capsys.readouterr().out)
    tree = retrieve_task_tree(foon, load_goals(COURSE / "goal_nodes.json")[3], kitchen)
    plan = report["plan"]
    # the tree's units are the plan's main units, less FOON's pick-and-place, which the planner inserts
    wanted = [u.motion.label for u in tree.units if u.motion.label != "pick-and-place"]
    main_units = [u for u in plan["units"] if u["kind"] == "main"]
    assert [u["motion"].lower() for u in main_units] == wanted
    assert plan["sub_units"] == len([u for u in plan["units"] if u["kind"] == "sub"]) > 0
    assert sorted(plan["hands"]) == ["left", "right"]
    assert plan["makespan"] == max(u["end"] for u in plan["units"])
    cut = main_units[-1]
    assert any(n.get("name") == "sweet_potato" and "chopped" in n.get("state", []) for n in cut["outputs"])
