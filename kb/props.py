"""Props: the physical description of every object, read from ``kb/props.yaml`` and the scene.

Seed 000, 4.1: the paper's tools (cutting board, knife, spatula, stove) carry ArUco markers and have
grasp poses with priorities (3.4, Fig. 14).  Every prop is made of primitives (pybullet_data has no
kitchen props); this module turns a class entry, overridden per object by the scene's extra keys,
into a :class:`PropSpec`: its parts and their footprint, markers, grasp poses and support.  The
executor builds the simulated bodies from it (:mod:`executor.world`); a generated scene lays its
objects out by their footprints (:mod:`kb.layout`).
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from typing import Any

import yaml

from kb.scene import Scene, SceneObject

__all__ = [
    "PropError",
    "Part",
    "MarkerSpec",
    "GraspPose",
    "PropSpec",
    "load_props",
    "prop_for",
    "scene_props",
    "marker_ids",
]

FINGERS_OPEN = 0.08
"""How far apart the gripper's fingers open before a grasp (the Panda hand's full opening)."""

FINGER_THICKNESS = 0.02
"""How far a finger reaches beyond its pad, along the closing direction (the Panda finger, low part)."""

FINGER_WIDTH = 0.021
"""A finger's width across the closing direction (the Panda finger)."""

MARKER_BORDER = 0.25
"""White quiet zone around a marker, as a fraction of its edge on every side."""


class PropError(ValueError):
    """``kb/props.yaml`` or a scene override is invalid; the message names the class and key."""


@dataclass(frozen=True)
class Part:
    """One primitive of a prop: ``shape`` in box/cylinder/ellipsoid/ring, ``dims`` as in props.yaml."""

    shape: str
    dims: tuple[float, ...]
    at: tuple[float, float, float]
    color: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)

    @property
    def top(self) -> float:
        return self.at[2] + self.half_height

    @property
    def half_height(self) -> float:
        if self.shape == "box":
            return self.dims[2] / 2
        if self.shape == "cylinder":
            return self.dims[1] / 2
        if self.shape == "ellipsoid":
            return self.dims[2]
        return self.dims[1] / 2  # ring

    def footprint(self) -> tuple[float, float, float, float]:
        """(xmin, xmax, ymin, ymax) in the object frame."""
        if self.shape == "box":
            hx, hy = self.dims[0] / 2, self.dims[1] / 2
        elif self.shape == "ellipsoid":
            hx, hy = self.dims[0], self.dims[1]
        else:
            hx = hy = self.dims[0]
        return (self.at[0] - hx, self.at[0] + hx, self.at[1] - hy, self.at[1] + hy)


@dataclass(frozen=True)
class MarkerSpec:
    """An ArUco marker on a prop (seed 000, 4.1, Fig. 16): id in DICT_4X4_50, edge length, face centre."""

    id: int
    size: float
    at: tuple[float, float, float]


@dataclass(frozen=True, order=True)
class GraspPose:
    """A grasp pose of the gripper in the object frame, with its priority (seed 000, 3.4, Fig. 14).

    opening: how wide the gripper opens to come down onto the pose (m, at most ``FINGERS_OPEN``): a
    bowl's wall needs less than the whole width, and its inner finger then stays clear of the food
    in the bowl.
    """

    priority: int
    at: tuple[float, float, float]
    rpy: tuple[float, float, float]
    index: int = 0
    opening: float = FINGERS_OPEN

    @property
    def label(self) -> str:
        return f"g{self.index}(p{self.priority})"


@dataclass(frozen=True)
class PropSpec:
    """Everything the executor needs to build and handle one object."""

    type: str
    kind: str
    mass: float
    friction: float
    parts: tuple[Part, ...]
    marker: MarkerSpec | None = None
    grasps: tuple[GraspPose, ...] = ()
    fixed: bool = False
    support: tuple[float, float, float] | None = None
    inner_radius: float | None = None
    extra: dict[str, Any] = field(default_factory=dict, compare=False, hash=False)

    @property
    def height(self) -> float:
        return max(p.top for p in self.parts)

    def footprint(self) -> tuple[float, float, float, float]:
        boxes = [p.footprint() for p in self.parts]
        return (
            min(b[0] for b in boxes),
            max(b[1] for b in boxes),
            min(b[2] for b in boxes),
            max(b[3] for b in boxes),
        )

    def grasps_by_priority(self) -> list[GraspPose]:
        """Grasp poses, highest priority first (seed 000, 3.4)."""
        return sorted(self.grasps, key=lambda g: (-g.priority, g.index))

    def finger_room(self) -> tuple[float, float, float, float] | None:
        """(xmin, xmax, ymin, ymax) in the object frame that the open gripper's fingers take at the
        highest-priority grasp pose (seed 000, 3.4: the grasp the executor tries first), None for a
        prop without grasp poses.  A grasp from above (roll 180) or from the side (pitch 90) closes
        the fingers along the object's y turned by the grasp's yaw; the box bounds the two fingers,
        each ``FINGER_THICKNESS`` thick and ``FINGER_WIDTH`` wide, open to ``FINGERS_OPEN`` whatever
        the grasp's ``opening``: the layout keeps the room to open them all the way."""
        if not self.grasps:
            return None
        g = self.grasps_by_priority()[0]
        yaw = math.radians(g.rpy[2])
        along, across = FINGERS_OPEN / 2 + FINGER_THICKNESS, FINGER_WIDTH / 2
        # the rectangle's half extents, turned by the yaw (closing along y at yaw 0)
        hx = abs(across * math.cos(yaw)) + abs(along * math.sin(yaw))
        hy = abs(across * math.sin(yaw)) + abs(along * math.cos(yaw))
        return (g.at[0] - hx, g.at[0] + hx, g.at[1] - hy, g.at[1] + hy)


def _floats(value: Any, n: int | None, where: str) -> tuple[float, ...]:
    if (
        not isinstance(value, list | tuple)
        or (n is not None and len(value) != n)
        or not all(isinstance(v, int | float) for v in value)
    ):
        raise PropError(f"{where}: expected {n or 'some'} numbers, got {value!r}")
    return tuple(float(v) for v in value)


def _parse(cls: str, data: dict[str, Any], where: str) -> PropSpec:
    if not isinstance(data, dict):
        raise PropError(f"{where}: expected a mapping")
    parts = []
    for i, raw in enumerate(data.get("parts") or []):
        shape = next((s for s in ("box", "cylinder", "ellipsoid", "ring") if s in raw), None)
        if shape is None:
            raise PropError(f"{where}.parts[{i}]: expected one of box, cylinder, ellipsoid, ring")
        n = {"box": 3, "cylinder": 2, "ellipsoid": 3, "ring": 4}[shape]
        dims = _floats(raw[shape], n, f"{where}.parts[{i}].{shape}")
        at = _floats(raw.get("at", [0, 0, 0]), 3, f"{where}.parts[{i}].at")
        color = _floats(raw.get("color", [0.7, 0.7, 0.7, 1]), 4, f"{where}.parts[{i}].color")
        parts.append(Part(shape, dims, at, color))  # type: ignore[arg-type]
    shapes = sum(int(p.dims[3]) if p.shape == "ring" else 1 for p in parts)
    if shapes > 16:
        raise PropError(f"{where}: {shapes} primitives (ring segments count one each); PyBullet allows 16")
    if not parts:
        raise PropError(f"{where}: a prop needs at least one part (box, cylinder, ellipsoid or ring)")
    marker = None
    if data.get("marker") is not None:
        m = data["marker"]
        marker = MarkerSpec(
            int(m.get("id", 0)),
            float(m.get("size", 0.035)),
            _floats(m.get("at", [0, 0, parts[0].top]), 3, f"{where}.marker.at"),
        )  # type: ignore[arg-type]
        if not 0 <= marker.id < 50:
            raise PropError(f"{where}.marker.id: {marker.id} is not in DICT_4X4_50 (0..49)")
    grasps = []
    for i, g in enumerate(data.get("grasps") or []):
        opening = g.get("opening", FINGERS_OPEN)
        if not isinstance(opening, int | float) or isinstance(opening, bool) or not 0.0 < opening <= FINGERS_OPEN:
            raise PropError(f"{where}.grasps[{i}].opening: expected a width in metres above 0 and at most "
                            f"{FINGERS_OPEN} (the gripper's), got {opening!r}")
        grasps.append(
            GraspPose(
                int(g.get("priority", 1)),
                _floats(g["at"], 3, f"{where}.grasps[{i}].at"),  # type: ignore[arg-type]
                _floats(g.get("rpy", [180, 0, 0]), 3, f"{where}.grasps[{i}].rpy"),
                i,
                float(opening),
            )
        )  # type: ignore[arg-type]
    support = None
    if data.get("support"):
        s = data["support"]
        xy = _floats(s.get("at", [0, 0]), 2, f"{where}.support.at")
        support = (xy[0], xy[1], float(s.get("z", parts[0].top)))
    known = {"kind", "mass", "friction", "parts", "marker", "grasps", "fixed", "support", "inner_radius"}
    return PropSpec(
        type=cls,
        kind=str(data.get("kind", "tool")),
        mass=float(data.get("mass", 0.1)),
        friction=float(data.get("friction", 0.6)),
        parts=tuple(parts),
        marker=marker,
        grasps=tuple(grasps),
        fixed=bool(data.get("fixed", False)),
        support=support,
        inner_radius=float(data["inner_radius"]) if data.get("inner_radius") else None,
        extra={k: v for k, v in data.items() if k not in known},
    )


@lru_cache(maxsize=1)
def _raw_props() -> dict[str, Any]:
    text = (resources.files("kb") / "props.yaml").read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    if not isinstance(data, dict):
        raise PropError("kb/props.yaml: expected a mapping from class names to props")
    return data


def load_props() -> dict[str, PropSpec]:
    """Every class entry of ``kb/props.yaml`` as a validated PropSpec."""
    return {cls: _parse(cls, raw, f"kb/props.yaml: {cls}") for cls, raw in _raw_props().items()}


_LIQUID_FOODS = {"Milk", "Cream", "Broth", "Juice", "Wine", "Vinegar", "EggWhite", "EggYolk"}
"""Foods the ontology files under Food that pour like a seasoning (as particles, the Oil entry)."""


def _lineage(type_: str, parents: Mapping[str, str]) -> list[str]:
    """``type_`` and its superclasses, nearest first: the plan's own classes (a FOON import's
    ``RefinedSugar`` under ``Sugar``) lead into the ontology's."""
    from ontology.vocabulary import Vocabulary

    vocabulary = Vocabulary.default()
    chain = [type_]
    while chain[-1] in parents and parents[chain[-1]] not in chain:
        chain.append(parents[chain[-1]])
    try:
        chain += [c for c in vocabulary.superclasses(chain[-1]) if c not in chain]
    except KeyError:
        pass
    return chain


def _default_class(type_: str, parents: Mapping[str, str] | None = None) -> str:
    """The props entry of a class that has none of its own (seed 000, 3.4: every scene object is
    a body the cameras can find): its nearest superclass's (a ``Glass`` is a ``Cup``), else the
    generic entry of its kind in the ontology.  A Seasoning or a liquid food pours as particles
    (the ``Oil`` entry), a Food is a solid food, a Container a container, anything else a tool;
    the generic container and tool carry an ArUco marker like the classes' own."""
    raw = _raw_props()
    chain = _lineage(type_, parents or {})
    for k, cls in enumerate(chain):
        if cls in _LIQUID_FOODS:  # before a solid ancestor's entry: an egg yolk pours, an egg does not
            return "Oil"
        if k and cls in raw:
            return cls
    kinds = set(chain)
    if "Seasoning" in kinds:
        return "Oil"
    if "Food" in kinds:
        return "_food"
    if "Container" in kinds:
        return "_container"
    return "_tool"


def _merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = _merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def prop_for(obj: SceneObject, parents: Mapping[str, str] | None = None) -> PropSpec:
    """The props of one scene object: its class entry (or its superclass's, or a generic one,
    :func:`_default_class`; ``parents`` names the parent of each class the ontology lacks) with
    the scene's overrides."""
    raw = _raw_props()
    cls = obj.type if obj.type in raw else _default_class(obj.type, parents)
    data = _merge(raw[cls], obj.props) if obj.props else raw[cls]
    spec = _parse(obj.type, data, f"{obj.name} ({obj.type})")
    return spec


def marker_ids(specs: dict[str, PropSpec]) -> dict[str, int]:
    """Marker id per object, unique within the scene: the class's id, else the next free one."""
    used: set[int] = set()
    out: dict[str, int] = {}
    for name, spec in specs.items():
        if spec.marker is None:
            continue
        mid = spec.marker.id
        while mid in used:
            mid = (mid + 1) % 50
        used.add(mid)
        out[name] = mid
    return out


def scene_props(scene: Scene, parents: Mapping[str, str] | None = None) -> dict[str, PropSpec]:
    """PropSpec for every object of a scene, marker ids made unique (``parents``: see :func:`prop_for`)."""
    specs = {o.name: prop_for(o, parents) for o in scene.objects}
    ids = marker_ids(specs)
    for name, mid in ids.items():
        spec = specs[name]
        if spec.marker is not None and spec.marker.id != mid:
            specs[name] = PropSpec(
                **{**spec.__dict__, "marker": MarkerSpec(mid, spec.marker.size, spec.marker.at)}
            )
    return specs
