"""Ground programs are freed on the reaper's thread once a search is done with
(:meth:`reasoner.search.Search.release`): the plan stays the same, every Control the planner made
is freed, and a released search cannot be used by mistake."""

from __future__ import annotations

import threading
import time
import weakref
from pathlib import Path

import clingo
import pytest

from kb.foon import read_foon
from reasoner.foon_plan import plan_foon
from reasoner.library import load_library
from reasoner.search import Search
from reasoner.solve import SolveOptions

FOON_111 = Path(__file__).resolve().parents[2] / "../shared/data/foon/FOON-111"


def _wait_until(condition, seconds: float = 10.0) -> bool:
    deadline = time.monotonic() + seconds
    while not condition():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.01)
    return True


def test_every_control_of_a_staged_plan_is_freed_on_the_reaper_thread(monkeypatch) -> None:
    controls: list[weakref.ref] = []
    freed_on: list[str] = []
    ours: set[int] = set()  # the Controls this plan made (an earlier test's may be collected meanwhile)
    make, free = clingo.Control.__init__, clingo.Control.__del__

    def made(self, *args, **kwargs):
        make(self, *args, **kwargs)
        controls.append(weakref.ref(self))
        ours.add(id(self))

    def freed(self):
        if id(self) in ours:
            freed_on.append(threading.current_thread().name)
        free(self)

    monkeypatch.setattr(clingo.Control, "__init__", made)
    monkeypatch.setattr(clingo.Control, "__del__", freed)
    recipe = FOON_111 / "ACT-0013-rosemary_biscuits.txt"
    if not recipe.exists():
        pytest.skip("FOON-111 data not present")
    plan = plan_foon(read_foon(recipe, strict=False), hands=2, options=SolveOptions(time_limit=1.0))
    assert plan.stats["strategy"].startswith("stages")  # ten instructions: planned stage by stage
    assert len(controls) >= 4
    assert _wait_until(lambda: all(ref() is None for ref in controls))
    assert freed_on and set(freed_on) == {"sous-clingo-reaper"}


def test_a_released_search_cannot_be_used() -> None:
    search = Search(load_library(), ["object(potato)."], time_limit=1.0)
    search.ground_base()
    held = weakref.ref(search.ctl)
    search.release()
    with pytest.raises(AttributeError):
        search.solve()
    assert _wait_until(lambda: held() is None)
