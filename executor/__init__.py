"""The robot side of sous: a PyBullet world, perception, grasping, motion planning and plan execution.

Importing this package is light (no PyBullet, no OMPL): the command line imports it.  The executor API
(DESIGN.md, "Contracts"): ``execute(plan, scene, robot, *, seed) -> ExecutionReport``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

__all__ = ["Executor", "execute", "ExecutionReport"]

if TYPE_CHECKING:
    from executor.report import ExecutionReport
    from executor.run import Executor, execute


def __getattr__(name: str) -> Any:
    if name in ("Executor", "execute"):
        from executor import run

        return getattr(run, name)
    if name == "ExecutionReport":
        from executor.report import ExecutionReport

        return ExecutionReport
    raise AttributeError(f"module 'executor' has no attribute {name!r}")
