"""Fixtures: the paper's two plans (seed 000, Figs. 17 and 19), written by hand in paper_plans.py."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from paper_plans import fry_plan, potato_plan  # noqa: E402


@pytest.fixture()
def paper_potato_plan():
    return potato_plan()


@pytest.fixture()
def paper_fry_plan():
    return fry_plan()
