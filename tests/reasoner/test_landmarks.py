"""The least number of units worth trying (planning.lp's landmarks, seed 000 Fig. 9 C-2): objects
that only a sub-unit of their own can bring where a text unit needs them.  The bound must never
exceed the units of a real plan (the driver does not try shorter plans), and it must count."""

from __future__ import annotations

from pathlib import Path

import pytest

from reasoner import plan_recipe
from reasoner.search import Search

FOON_111 = Path(__file__).resolve().parents[2] / "../shared/data/foon/FOON-111"


def _problems(monkeypatch, plan) -> list[tuple]:
    """Every search the planner builds while ``plan()`` runs: (library, facts, keyword arguments)."""
    found: list[tuple] = []
    init = Search.__init__

    def recording(self, library, facts, **kwargs):
        found.append((library, list(facts), dict(kwargs)))
        init(self, library, facts, **kwargs)

    monkeypatch.setattr(Search, "__init__", recording)
    plan()
    monkeypatch.undo()
    return found


def _grounded(library, facts, kwargs) -> Search:
    search = Search(library, facts, **kwargs)
    search.ground_base()
    search.settle("filled")
    return search


def _plans_within(search: Search, units: int) -> bool:
    search.add_step(units - search.horizon)
    status, _, _ = search.solve(search.assumptions("done"), budget=20)
    assert status != "timeout"
    return status in ("sat", "optimal")


def test_the_potato_needs_a_sub_unit_for_the_knife_the_potato_the_board_and_the_bowl(monkeypatch) -> None:
    plan = None

    def run():
        nonlocal plan
        plan = plan_recipe("Cut a potato into half, and pour it into a bowl.", "paper-potato")

    (library, facts, kwargs), *_ = _problems(monkeypatch, run)
    search = _grounded(library, facts, kwargs)
    # the knife must be grasped, and the potato, the cutting board and the bowl brought out (Fig. 17)
    assert search.least_sub_units() == 4
    brought = {u.objects[0] for u in plan.sub_units if u.motion.motion in ("PickAndPlace", "Grasp")}
    assert brought == {"knife", "potato", "cutting_board", "bowl"}
    assert not _plans_within(search, 2 + 4 - 1)


def test_no_stage_of_a_foon_recipe_has_a_plan_shorter_than_its_landmarks(monkeypatch) -> None:
    path = FOON_111 / "ACT-0095-cooked_broccoli.txt"
    if not path.exists():
        pytest.skip(f"FOON-111 data not found at {path}")
    from kb.foon import read_foon
    from reasoner.foon_plan import plan_foon
    from reasoner.solve import SolveOptions

    graph = read_foon(path, strict=False)
    problems = _problems(monkeypatch, lambda: plan_foon(graph, hands=2, options=SolveOptions(time_limit=0.01)))
    stages = [p for p in problems[1:] if any(f.startswith("text(") for f in p[1])]
    assert len(stages) >= 5
    counted = 0
    for library, facts, kwargs in stages:
        search = _grounded(library, facts, kwargs)
        least = search.least_sub_units()
        if least:
            counted += 1
            texts = sum(1 for f in facts if f.startswith("text("))
            assert not _plans_within(search, texts + least - 1)
    assert counted >= len(stages) // 2  # the bound counts in most stages


def _marks(monkeypatch, text: str, hands: int):
    from reasoner.bounds import Landmarks
    from reasoner.search import GroundAtoms

    plan = None

    def run():
        nonlocal plan
        plan = plan_recipe(text, "kitchen", hands=hands)

    (library, facts, kwargs), *_ = _problems(monkeypatch, run)
    search = _grounded(library, facts, kwargs)
    return plan, Landmarks(GroundAtoms(search.ctl))


def test_a_food_set_on_the_cutting_board_is_out_of_storage(monkeypatch) -> None:
    # the tomato is seasoned where it is cut: setting it on the board (an object, at the work space
    # by then) makes it accessible, and no landmark may ask for another unit to bring it out
    plan, marks = _marks(monkeypatch, "Cut the tomato. Season the tomato with salt.", 1)
    assert "pick_and_place(tomato,cutting_board,right)" in marks.adders_of("accessible(tomato)")
    moved = [u for u in plan.sub_units if u.motion.motion == "PickAndPlace" and u.objects[0] == "tomato"]
    assert len(moved) == 1 and moved[0].outputs[0].place == "cutting_board"


def test_a_one_armed_robot_does_all_its_work_with_one_hand(monkeypatch) -> None:
    from reasoner.bounds import work_lower_bound

    plan, marks = _marks(monkeypatch, "Cut the tomato. Season the tomato with salt.", 1)
    bound = work_lower_bound(marks, 1)
    assert plan.optimal
    # the cut and the season, and the board, the tomato and the knife: every plan has them
    assert sum(marks.text_duration.values()) + 4 + 4 + 2 <= bound <= plan.makespan
    assert plan.lower_bound == plan.makespan
