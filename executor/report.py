"""The execution report: what ran, when, what was observed, what failed and why (DESIGN.md contracts)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

__all__ = ["UnitReport", "ExecutionReport"]


@dataclass
class UnitReport:
    """One functional unit as executed: planned and actual times, planning time, grasp used, status."""

    id: str
    motion: str
    hands: tuple[str, ...]
    planned_start: float
    planned_end: float
    actual_start: float | None = None
    actual_end: float | None = None
    planning_time: float = 0.0
    grasps: dict[str, str] = field(default_factory=dict)
    grasps_rejected: list[str] = field(default_factory=list)
    status: str = "pending"
    error: dict[str, Any] | None = None

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "motion": self.motion,
            "hands": list(self.hands),
            "planned_start": self.planned_start,
            "planned_end": self.planned_end,
            "actual_start": _r(self.actual_start),
            "actual_end": _r(self.actual_end),
            "planning_time": round(self.planning_time, 4),
            "grasps": self.grasps,
            "grasps_rejected": self.grasps_rejected,
            "status": self.status,
            "error": self.error,
        }


def _r(v: float | None) -> float | None:
    return None if v is None else round(v, 3)


@dataclass
class ExecutionReport:
    """The report of one execution (seed 000, 4.2): ``success`` only if every unit ran and the
    observed final state matches the plan's final object nodes."""

    scene: str
    seed: int
    units: list[UnitReport]
    mismatches: list[dict[str, str]] = field(default_factory=list)
    unverified: list[str] = field(default_factory=list)
    observed: list[dict[str, Any]] = field(default_factory=list)
    failure: dict[str, Any] | None = None
    sim_time: float = 0.0
    planning_time: float = 0.0
    rrt_queries: list[float] = field(default_factory=list)
    wall_time: float = 0.0
    perception: dict[str, dict[str, float]] = field(default_factory=dict)
    video: str | None = None

    @property
    def success(self) -> bool:
        return self.failure is None and all(u.status == "done" for u in self.units) and not self.mismatches

    def to_json(self) -> dict[str, Any]:
        return {
            "success": self.success,
            "scene": self.scene,
            "seed": self.seed,
            "units": [u.to_json() for u in self.units],
            "mismatches": self.mismatches,
            "unverified": self.unverified,
            "observed": self.observed,
            "failure": self.failure,
            "sim_time": round(self.sim_time, 3),
            "planning_time": round(self.planning_time, 4),
            "rrt_queries": [round(q, 4) for q in self.rrt_queries],
            "wall_time": round(self.wall_time, 2),
            "perception": self.perception,
            "video": self.video,
        }

    def summary(self) -> str:
        """A readable summary: one line per unit, then the final-state check."""
        lines = [
            f"execution of {self.scene} (seed {self.seed}): {'SUCCESS' if self.success else 'FAILED'}",
            f"  simulated {self.sim_time:.1f} s, motion planning {self.planning_time:.2f} s "
            f"({len(self.rrt_queries)} queries), wall {self.wall_time:.1f} s",
        ]
        width = max([12, *(len(u.motion) for u in self.units)])  # "Heat(2 min, high)" is wider
        for u in self.units:
            act = (
                f"{u.actual_start:6.2f}-{u.actual_end:6.2f}"
                if u.actual_start is not None and u.actual_end is not None
                else "      -      "
            )
            grasp = ", ".join(f"{k}:{v}" for k, v in u.grasps.items())
            lines.append(
                f"  {u.id:>4} {u.motion:<{width}} {'+'.join(u.hands) or 'no hand':<11} planned {u.planned_start:5.1f}-"
                f"{u.planned_end:5.1f}  actual {act}  plan {u.planning_time:5.2f}s  {u.status}"
                + (f"  [{grasp}]" if grasp else "")
            )
            if u.error:
                lines.append(f"       {u.error['type']}: {u.error['message']}")
        if self.failure:
            unit = self.failure.get("unit")
            started = any(u.status != "pending" for u in self.units)
            where = f"in {unit}" if unit else "while running" if started else "before any unit ran"
            lines.append(f"  stopped: {self.failure['type']} {where}: {self.failure['message']}")
        if self.mismatches:
            for m in self.mismatches:
                lines.append(
                    f"  mismatch {m['object']}.{m['field']}: planned {m['planned']}, observed {m['observed']}"
                )
        else:
            lines.append("  final state matches the plan" if self.failure is None else "")
        if self.unverified:
            lines.append(f"  unverified states: {', '.join(self.unverified)}")
        return "\n".join(line for line in lines if line)
