"""Fixtures: the paper's two plans (seed 000, Figs. 17 and 19) from the real planner, planned once."""

from __future__ import annotations

import pytest

POTATO = "Cut a potato into half, and pour it into a bowl."
FRY = "Heat oil in a frying pan over high heat, and fry pork."


def _plan(text: str, scene: str):
    from reasoner.plan import plan_recipe
    from reasoner.solve import SolveOptions

    return plan_recipe(text, scene, options=SolveOptions(time_limit=10.0))


@pytest.fixture(scope="session")
def paper_potato_plan():
    return _plan(POTATO, "paper-potato")


@pytest.fixture(scope="session")
def paper_fry_plan():
    return _plan(FRY, "paper-fry")
