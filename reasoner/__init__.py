"""The reasoner: clingo programs that complete, schedule and compile task knowledge.

Public entry points (each takes and returns :mod:`kb` model objects; clingo never leaks out):

- :func:`plan_recipe` / :func:`plan_reading` / :func:`plan_instructions` -- seed 000, 3.2-3.3:
  a recipe to an optimal two-hand plan.
"""

from reasoner.plan import plan_instructions, plan_reading, plan_recipe
from reasoner.solve import SolveOptions

__all__ = ["plan_recipe", "plan_reading", "plan_instructions", "SolveOptions"]
