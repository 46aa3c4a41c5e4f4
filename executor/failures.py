"""Typed execution failures (seed 000, 3.4): each names what went wrong, the object and the unit.

The executor raises these inside a unit; :mod:`executor.run` catches them, records them in the report
and stops (nothing raises out of the command line).
"""

from __future__ import annotations

__all__ = [
    "ExecutionFailure",
    "IKUnsolvable",
    "NoCollisionFreeGrasp",
    "MotionPlanningFailed",
    "GraspFailed",
    "ObjectDropped",
    "ObjectNotPerceived",
    "EffectFailed",
    "UnsupportedMotion",
]


class ExecutionFailure(Exception):
    """A functional unit could not be carried out; ``unit`` is its id once known."""

    kind = "failure"

    def __init__(self, message: str, *, unit: str | None = None, obj: str | None = None) -> None:
        super().__init__(message)
        self.unit = unit
        self.obj = obj

    def to_json(self) -> dict[str, str | None]:
        return {"type": type(self).__name__, "unit": self.unit, "object": self.obj, "message": str(self)}


class IKUnsolvable(ExecutionFailure):
    """No joint configuration reaches a pose (seed 000, 3.4: try the next grasp pose); ``why``: what
    the nearest configuration collides with, when one reaches it ("arm touches pork")."""

    def __init__(self, message: str, *, unit: str | None = None, obj: str | None = None,
                 why: str | None = None) -> None:
        super().__init__(message, unit=unit, obj=obj)
        self.why = why


class NoCollisionFreeGrasp(ExecutionFailure):
    """Every grasp pose of the object is unreachable or in collision."""


class MotionPlanningFailed(ExecutionFailure):
    """RRT-Connect found no collision-free path within its attempts (new seeds, more time)."""


class ArmInTheWay(MotionPlanningFailed):
    """The goal (or start) configuration collides with the other arm where that arm stands now.

    Seed 000, 3.3: the two hands share the work space, so the pose is free again once the other arm
    has gone on; the executor waits for it (up to a bound) rather than failing at once."""


class GraspFailed(ExecutionFailure):
    """The fingers closed but not both touch the object, so it does not count as held."""


class ObjectDropped(ExecutionFailure):
    """A held object left the hand during a motion."""


class ObjectNotPerceived(ExecutionFailure):
    """No camera detects the object's marker (or, for food, its pixels)."""


class EffectFailed(ExecutionFailure):
    """A motion ran but its effect did not happen (the potato was not cut, nothing was poured)."""


class UnsupportedMotion(ExecutionFailure):
    """The executor has no skill for this motion node."""
