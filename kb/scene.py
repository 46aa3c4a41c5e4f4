"""Scenes and robots: the kitchen a plan starts from, as validated YAML files.

A scene is the single description of the world (seed 000, Fig. 15: objects start in the left or
right storage space, a work space between them): the planner's initial object nodes and the
simulator's bodies both come from it.  A robot file names the hands and where each arm stands,
which is what the hand-choice costs of seed 000, 3.3 (Fig. 13) are computed from.

Coordinates are metres in the table frame: x to the robot's right, y away from the robot,
z up, origin at the table's front edge midpoint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from kb.model import ObjectNode

__all__ = [
    "SceneError",
    "Place",
    "SceneObject",
    "Scene",
    "Arm",
    "Platform",
    "Robot",
    "load_scene",
    "load_robot",
    "scene_names",
    "robot_names",
    "hand_costs",
    "out_of_reach",
]


class SceneError(ValueError):
    """A scene or robot file is unreadable or invalid; the message names the file and the key."""


@dataclass(frozen=True)
class Place:
    """A named region of the table (``left_storage``, ``work_space``, ``stove``).

    type: its ontology class (``StorageSpace``, ``WorkSpace``, ``StoveArea``); when the file does
    not say, the reasoner reads it off the name.
    """

    name: str
    center: tuple[float, float]
    size: tuple[float, float]
    type: str | None = None


@dataclass(frozen=True)
class SceneObject:
    """One object of the scene.

    name: unique name (``potato``); type: ontology class (``Potato``); place: a place of the
    scene or another object's name (``cutting_board``); state: initial states.
    at: optional (x, y) position on the table; when absent the object stands in its place.
    yaw: heading in degrees.  props: any further keys (shape, size, mass, marker, grasps),
    which the executor reads and validates.
    """

    name: str
    type: str
    place: str
    state: tuple[str, ...] = ()
    at: tuple[float, float] | None = None
    yaw: float = 0.0
    props: dict[str, Any] = field(default_factory=dict, compare=False, hash=False)

    @property
    def node(self) -> ObjectNode:
        return ObjectNode(self.name, self.type, self.place, tuple(sorted(self.state)))


@dataclass(frozen=True)
class Scene:
    name: str
    robot: str
    places: dict[str, Place]
    objects: tuple[SceneObject, ...]
    source: str = ""

    def object(self, name: str) -> SceneObject:
        for obj in self.objects:
            if obj.name == name:
                return obj
        raise KeyError(name)

    def moved(self, dx: float) -> Scene:
        """The same layout ``dx`` metres along the table's front edge (x): every place and every object
        with a position of its own moves by it (what stands in or on another moves with that)."""
        places = {n: replace(p, center=(p.center[0] + dx, p.center[1])) for n, p in self.places.items()}
        objects = tuple(replace(o, at=(o.at[0] + dx, o.at[1])) if o.at is not None else o for o in self.objects)
        return replace(self, name=f"{self.name}{dx:+.2f}", places=places, objects=objects)

    def position(self, name: str) -> tuple[float, float]:
        """Where an object or place is on the table: its own ``at``, else that of what holds it."""
        seen: set[str] = set()
        while name not in self.places:
            if name in seen:
                raise SceneError(f"{self.source}: objects {sorted(seen)} are placed on each other in a cycle")
            seen.add(name)
            obj = self.object(name)
            if obj.at is not None:
                return obj.at
            name = obj.place
        return self.places[name].center

    @property
    def initial_nodes(self) -> tuple[ObjectNode, ...]:
        return tuple(o.node for o in self.objects)


@dataclass(frozen=True)
class Arm:
    """One arm of a robot: its hand's name, where its base stands on the table, and how far from
    the base (in the table plane) its hand reaches (:func:`out_of_reach`)."""

    hand: str
    base: tuple[float, float, float]
    model: str = "franka_panda/panda.urdf"
    reach: float = 0.85


@dataclass(frozen=True)
class Platform:
    """A mobile platform that carries the robot's arms along the table's front edge (seed 002, V:
    the paper's robot drives to where its arm must go).

    ``rail``: the x range (table frame, metres) the platform's centre (the mean of its arm bases'
    x) may stand at; ``speed``: how fast it drives (m/s); ``standoff``: how far (in the table
    plane) from the arms' centre what it drives to then lies, if the rail allows (an arm reaches
    worse right in front of its base than at arm's length); ``head``: the camera head on the platform,
    its eye and the point it looks at (table frame; x relative to the platform's centre), or None.
    """

    rail: tuple[float, float]
    speed: float = 0.3
    standoff: float = 0.55
    head: tuple[tuple[float, float, float], tuple[float, float, float]] | None = None


@dataclass(frozen=True)
class Robot:
    name: str
    arms: tuple[Arm, ...]
    source: str = ""
    platform: Platform | None = None  # None: the arms stand on fixed bases

    @property
    def hands(self) -> tuple[str, ...]:
        return tuple(a.hand for a in self.arms)

    def arm(self, hand: str) -> Arm:
        for a in self.arms:
            if a.hand == hand:
                return a
        raise KeyError(hand)

    def with_hands(self, count: int) -> Robot:
        """The same robot using only its first ``count`` arms (``--hands 1``: a one-armed robot)."""
        if not 1 <= count <= len(self.arms):
            raise SceneError(f"robot {self.name} has {len(self.arms)} hands; cannot use {count}")
        # The right arm is the one a one-armed robot keeps: order arms right first.
        ordered = sorted(self.arms, key=lambda a: a.hand != "right")
        return Robot(self.name if count == len(self.arms) else f"{self.name}-{count}",
                     tuple(ordered[:count]), self.source, self.platform)


def _read_yaml(path: Path) -> dict[str, Any]:
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise SceneError(f"{path}: cannot read ({exc.strerror or exc})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark else str(path)
        raise SceneError(f"{where}: not valid YAML ({getattr(exc, 'problem', exc)})") from None
    if not isinstance(data, dict):
        raise SceneError(f"{path}: expected a mapping with keys name, robot, places, objects")
    return data


def _pair(value: Any, where: str) -> tuple[float, float]:
    if (not isinstance(value, list | tuple) or len(value) != 2
            or not all(isinstance(v, int | float) for v in value)):
        raise SceneError(f"{where}: expected two numbers [x, y], got {value!r}")
    return (float(value[0]), float(value[1]))


def _data_file(kind: str, name: str) -> Path:
    path = Path(name)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return path
    resource = resources.files("kb") / kind / f"{name}.yaml"
    if not resource.is_file():
        known = ", ".join(_names(kind)) or "none"
        raise SceneError(f"no {kind[:-1]} named {name!r}; known: {known} (or give a .yaml file)")
    return Path(str(resource))


def _names(kind: str) -> list[str]:
    return sorted(p.name.removesuffix(".yaml") for p in resources.files("kb").joinpath(kind).iterdir()
                  if p.name.endswith(".yaml"))


def scene_names() -> list[str]:
    """Names of the scenes that ship with sous."""
    return _names("scenes")


def robot_names() -> list[str]:
    """Names of the robots that ship with sous."""
    return _names("robots")


def scene_to_yaml(scene: Scene) -> str:
    """The scene as the YAML :func:`load_scene` reads back to an equal scene (a generated scene,
    such as a FOON graph's, saved beside its plan)."""
    places = {p.name: {"center": list(p.center), "size": list(p.size), **({"type": p.type} if p.type else {})}
              for p in scene.places.values()}
    objects = {}
    for o in scene.objects:
        spec: dict[str, Any] = {"type": o.type, "place": o.place}
        if o.state:
            spec["state"] = list(o.state)
        if o.at is not None:
            spec["at"] = list(o.at)
        if o.yaw:
            spec["yaw"] = o.yaw
        objects[o.name] = {**spec, **o.props}
    return yaml.safe_dump({"name": scene.name, "robot": scene.robot, "places": places, "objects": objects},
                          sort_keys=False, allow_unicode=True)


def load_scene(name_or_path: str | Path) -> Scene:
    """Read and validate a scene by name (``paper-potato``) or path; raise SceneError naming the key."""
    path = _data_file("scenes", str(name_or_path))
    data = _read_yaml(path)
    src = str(path)
    for key in ("name", "places", "objects"):
        if key not in data:
            raise SceneError(f"{src}: missing key {key!r} (a scene has name, robot, places, objects)")
    places_raw = data["places"]
    if not isinstance(places_raw, dict) or not places_raw:
        raise SceneError(f"{src}: 'places' must map place names to {{center: [x, y], size: [w, d]}}")
    places: dict[str, Place] = {}
    for pname, spec in places_raw.items():
        where = f"{src}: places.{pname}"
        if not isinstance(spec, dict) or "center" not in spec:
            raise SceneError(f"{where}: expected {{center: [x, y], size: [w, d]}}")
        ptype = spec.get("type")
        if ptype is not None and not isinstance(ptype, str):
            raise SceneError(f"{where}.type: expected a place class such as StorageSpace, got {ptype!r}")
        places[pname] = Place(pname, _pair(spec["center"], f"{where}.center"),
                              _pair(spec.get("size", [0.3, 0.3]), f"{where}.size"), ptype)
    objs_raw = data["objects"]
    if not isinstance(objs_raw, dict) or not objs_raw:
        raise SceneError(f"{src}: 'objects' must map object names to {{type: Class, place: where}}")
    objects: list[SceneObject] = []
    for oname, spec in objs_raw.items():
        where = f"{src}: objects.{oname}"
        if not isinstance(spec, dict):
            raise SceneError(f"{where}: expected a mapping with type and place")
        for key in ("type", "place"):
            if not isinstance(spec.get(key), str):
                raise SceneError(f"{where}: missing or non-text key {key!r}")
        state = spec.get("state", [])
        if isinstance(state, str):
            state = [state]
        if not isinstance(state, list) or not all(isinstance(s, str) for s in state):
            raise SceneError(f"{where}.state: expected a list of state names")
        at = _pair(spec["at"], f"{where}.at") if "at" in spec else None
        yaw = spec.get("yaw", 0.0)
        if not isinstance(yaw, int | float):
            raise SceneError(f"{where}.yaw: expected degrees as a number, got {yaw!r}")
        props = {k: v for k, v in spec.items() if k not in ("type", "place", "state", "at", "yaw")}
        objects.append(SceneObject(str(oname), spec["type"], spec["place"], tuple(state), at,
                                   float(yaw), props))
    names = {o.name for o in objects}
    for obj in objects:
        if obj.place not in places and obj.place not in names:
            raise SceneError(f"{src}: objects.{obj.name}.place: {obj.place!r} is neither a place "
                             f"({', '.join(places)}) nor an object of the scene")
    scene = Scene(str(data["name"]), str(data.get("robot", "dual-panda")), places, tuple(objects), src)
    for obj in objects:
        scene.position(obj.name)  # rejects cycles
    return scene


def load_robot(name_or_path: str | Path) -> Robot:
    """Read and validate a robot description by name (``dual-panda``) or path."""
    path = _data_file("robots", str(name_or_path))
    data = _read_yaml(path)
    src = str(path)
    arms_raw = data.get("arms")
    if not isinstance(arms_raw, dict) or not arms_raw:
        raise SceneError(f"{src}: 'arms' must map hand names to {{base: [x, y, z]}}")
    arms = []
    for hand, spec in arms_raw.items():
        where = f"{src}: arms.{hand}"
        base = spec.get("base") if isinstance(spec, dict) else None
        if not isinstance(base, list) or len(base) != 3:
            raise SceneError(f"{where}.base: expected [x, y, z]")
        arms.append(Arm(str(hand), (float(base[0]), float(base[1]), float(base[2])),
                        str(spec.get("model", "franka_panda/panda.urdf")), float(spec.get("reach", 0.85))))
    return Robot(str(data.get("name", path.stem)), tuple(arms), src, _platform(data.get("platform"), src))


def _platform(spec: Any, src: str) -> Platform | None:
    """A robot description's ``platform: {rail: [x_min, x_max], speed: m/s, standoff: m, head: {eye: [x, y, z],
    target: [x, y, z]}}`` (absent: fixed bases; ``head`` optional)."""
    if spec is None:
        return None
    if not isinstance(spec, dict):
        raise SceneError(f"{src}: platform: expected a mapping with rail: [x_min, x_max] and speed (m/s)")
    unknown = sorted(set(spec) - {"rail", "speed", "standoff", "head"})
    if unknown:
        raise SceneError(f"{src}: platform.{unknown[0]}: unknown key; a platform has rail, speed, standoff and head")
    rail = spec.get("rail")
    if (not isinstance(rail, list) or len(rail) != 2 or not all(isinstance(v, (int, float)) for v in rail)
            or rail[0] > rail[1]):
        raise SceneError(f"{src}: platform.rail: expected [x_min, x_max] in metres, x_min <= x_max; got {rail!r}")
    numbers = {}
    for key in ("speed", "standoff"):  # absent: Platform's defaults
        if key not in spec:
            continue
        value = spec[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value <= 0:
            unit = "m/s" if key == "speed" else "metres"
            raise SceneError(f"{src}: platform.{key}: expected a positive number ({unit}); got {value!r}")
        numbers[key] = float(value)
    head = spec.get("head")
    if head is not None:
        def point(key: str) -> tuple[float, float, float]:
            v = head.get(key)
            if (not isinstance(v, list) or len(v) != 3
                    or not all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in v)):
                raise SceneError(f"{src}: platform.head.{key}: expected [x, y, z] in metres (x relative to the "
                                 f"platform's centre); got {v!r}")
            return float(v[0]), float(v[1]), float(v[2])

        if not isinstance(head, dict) or set(head) != {"eye", "target"}:
            raise SceneError(f"{src}: platform.head: expected {{eye: [x, y, z], target: [x, y, z]}}; got {head!r}")
        head = (point("eye"), point("target"))
    return Platform((float(rail[0]), float(rail[1])), **numbers, head=head)


def _distances(scene: Scene, robot: Robot) -> dict[tuple[str, str], float]:
    """Planar distance (metres) from each arm's base to each object where the scene has it and
    to each place's centre, by (hand, object or place)."""
    targets = [o.name for o in scene.objects] + list(scene.places)
    out: dict[tuple[str, str], float] = {}
    for arm in robot.arms:
        for target in targets:
            x, y = scene.position(target)
            out[(arm.hand, target)] = math.hypot(x - arm.base[0], y - arm.base[1])
    return out


def out_of_reach(scene: Scene, robot: Robot) -> set[tuple[str, str]]:
    """The (hand, object or place) pairs beyond that hand's reach which another arm reaches.

    Distances are planar, from the arm's base (:attr:`Arm.reach`): an object's position in the
    scene, a place's centre.  The paper gives an object to the hand nearer to it (seed 000, 3.3,
    Fig. 13).  The planner must not give it to a hand that cannot reach it at all, only because
    that shortens the schedule.  What no arm reaches is left to the executor to report: a robot's
    only arm (``--hands 1``) is taken to reach its whole table.
    """
    reach = {arm.hand: arm.reach for arm in robot.arms}
    distances = _distances(scene, robot)
    reached = {target for (hand, target), d in distances.items() if d <= reach[hand]}
    return {(hand, target) for (hand, target), d in distances.items() if d > reach[hand] and target in reached}


def hand_costs(scene: Scene, robot: Robot) -> dict[tuple[str, str], int]:
    """Cost for each (hand, object or place): planar distance from the arm base, in centimetres.

    Seed 000, 3.3 (Fig. 13): an object is grasped by the hand nearer to it; the cost is what the
    reasoner minimises after makespan and unit count.
    """
    return {key: round(100 * d) for key, d in _distances(scene, robot).items()}
