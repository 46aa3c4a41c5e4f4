"""Target system descriptions: what the mapping of a macro operator to a robot needs to know (seed 002, V).

One YAML file per robot under ``kb/targets/`` states, explicitly and beforehand:

- the *structure* of the robot's task description (``hierarchical``: Flexible Programs);
- the *EO mapping table* (IV.B): each elementary operator to a leaf or a subtree, prefixes for
  operator kinds (a mobile robot drives before it approaches), the generic subtree for segments
  without elementary operators, and the grasp mapping (demonstrated grasp type -> robot grasp);
- the *tree-manipulation rule set* (IV.C): names of rule files in ``kb/program_rules/`` and the
  settings they read;
- the declared *parallelisms* (IV.D);
- the *resources*: physical components (exclusive or shared), manipulators, which manipulator does
  what each demonstrating hand did, and the components each leaf command uses;
- the transformation from the demonstration frame into the robot's frame, and command durations
  (for the symbolic robot).

Files are validated on load; a :class:`TargetError` names the file and the key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

__all__ = [
    "TargetError",
    "Component",
    "Manipulator",
    "CommandSpec",
    "MappingEntry",
    "Parallelism",
    "Target",
    "load_target",
    "target_names",
    "rule_names",
    "rule_file",
]

STRUCTURES = ("hierarchical",)
PARALLEL_WITH = ("any", "topic")


class TargetError(ValueError):
    """A target system description is invalid; the message names the file, the key and what was expected."""


@dataclass(frozen=True)
class Component:
    """A physical component of the robot, organised as a resource (seed 002, IV.C).

    exclusive: when True it must be allocated to one program part before use and two parallel
    actions may not share it; a fixed camera or a loudspeaker can be shared.
    """

    name: str
    type: str
    exclusive: bool = True
    dof: int | None = None


@dataclass(frozen=True)
class Manipulator:
    """An arm with its hand; ``name`` is the robot's hand name used in conditions (``holding(right, cup)``)."""

    name: str
    arm: str
    hand: str


@dataclass(frozen=True)
class CommandSpec:
    """A leaf command: the components it uses (``$arm``/``$hand`` resolve to the node's manipulator)
    and its duration in seconds (``per_metre`` extra per metre of path, for arm moves)."""

    name: str
    uses: tuple[str, ...] = ()
    duration: float = 0.1
    per_metre: float = 0.0


@dataclass(frozen=True)
class MappingEntry:
    """One row of the EO mapping table (seed 002, IV.B): a leaf (``command``) or a ``subtree``.

    kind: the kind the generated node gets (default: the operator's kind for a leaf, the command
    for subtree leaves); params: command parameters, values may be ``$object``, ``$target``,
    ``$hand`` (filled from the operator).
    """

    command: str | None = None
    kind: str | None = None
    params: tuple[tuple[str, str], ...] = ()
    subtree: tuple[MappingEntry, ...] = ()


@dataclass(frozen=True)
class Parallelism:
    """A declared parallelism (seed 002, IV.D): a node of ``kind`` may run beside ``with_``
    (a node kind, ``any``, or ``topic``: the node it comments)."""

    kind: str
    with_: str


@dataclass(frozen=True)
class Target:
    """A target system description (seed 002, V); see the module docstring for its parts."""

    name: str
    description: str
    structure: str
    components: dict[str, Component]
    manipulators: dict[str, Manipulator]
    hands: dict[str, str]
    commands: dict[str, CommandSpec]
    elementary: dict[str, MappingEntry]
    operators: dict[str, tuple[MappingEntry, ...]]
    segment: MappingEntry | None
    grasps: dict[str, str]
    rules: tuple[str, ...]
    settings: dict[str, tuple[str, ...]]
    parallelisms: tuple[Parallelism, ...]
    translation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    yaw: float = 0.0
    robot: str | None = None
    arms: int | None = None
    mobile: bool = False
    source: str = ""
    rule_paths: dict[str, Path] = field(default_factory=dict, compare=False)

    def manipulator_for(self, demo_hand: str | None) -> Manipulator:
        """The manipulator that does what a demonstrating hand did (the first one when unknown)."""
        name = self.hands.get(demo_hand or "", None) or next(iter(self.manipulators))
        return self.manipulators[name]

    def resources_of(self, command: str, manipulator: Manipulator | None) -> tuple[str, ...]:
        """The components a command uses, ``$arm``/``$hand`` resolved for the manipulator."""
        spec = self.commands.get(command)
        if spec is None:
            return ()
        out = []
        for use in spec.uses:
            if use == "$arm":
                if manipulator is not None:
                    out.append(manipulator.arm)
            elif use == "$hand":
                if manipulator is not None:
                    out.append(manipulator.hand)
            else:
                out.append(use)
        return tuple(out)

    @property
    def exclusive(self) -> frozenset[str]:
        return frozenset(c.name for c in self.components.values() if c.exclusive)

    def to_frame(self, point: tuple[float, float, float]) -> tuple[float, float, float]:
        """A point of the demonstration frame in the robot's frame (rotation about z, then translation)."""
        a = math.radians(self.yaw)
        x, y, z = point
        tx, ty, tz = self.translation
        return (
            math.cos(a) * x - math.sin(a) * y + tx,
            math.sin(a) * x + math.cos(a) * y + ty,
            z + tz,
        )

    def duration(self, command: str, length: float = 0.0) -> float:
        spec = self.commands.get(command)
        if spec is None:
            return 0.1
        return spec.duration + spec.per_metre * max(0.0, length)


def _names(folder: str, suffix: str) -> list[str]:
    return sorted(
        p.name.removesuffix(suffix) for p in resources.files("kb").joinpath(folder).iterdir()
        if p.name.endswith(suffix)
    )


def target_names() -> list[str]:
    """Names of the target system descriptions that ship with sous (``kb/targets``)."""
    return _names("targets", ".yaml")


def rule_names() -> list[str]:
    """Names of the tree-manipulation rule files that ship with sous (``kb/program_rules``)."""
    return _names("program_rules", ".lp")


def rule_file(name: str, folder: Path | None = None) -> Path:
    """The path of a rule file by name, in ``folder`` first, then in ``kb/program_rules``."""
    if folder is not None and (folder / f"{name}.lp").is_file():
        return folder / f"{name}.lp"
    resource = resources.files("kb").joinpath("program_rules", f"{name}.lp")
    return Path(str(resource))


def _need(data: dict[str, Any], key: str, kind: type | tuple[type, ...], where: str, what: str) -> Any:
    if key not in data:
        raise TargetError(f"{where}: missing key {key!r} ({what})")
    value = data[key]
    if not isinstance(value, kind):
        raise TargetError(f"{where}.{key}: expected {what}, got {value!r}")
    return value


def _params(value: Any, where: str) -> tuple[tuple[str, str], ...]:
    if value is None:
        return ()
    if not isinstance(value, dict):
        raise TargetError(f"{where}: expected a mapping of parameter names to values, got {value!r}")
    return tuple(sorted((str(k), str(v)) for k, v in value.items()))


def _entry(value: Any, where: str, commands: dict[str, CommandSpec]) -> MappingEntry:
    if not isinstance(value, dict):
        raise TargetError(f"{where}: expected {{command: NAME, params: {{...}}}} or {{subtree: [...]}}")
    unknown = set(value) - {"command", "kind", "params", "subtree"}
    if unknown:
        raise TargetError(f"{where}: unknown key {sorted(unknown)[0]!r} (expected command, kind, params, subtree)")
    if "subtree" in value:
        items = value["subtree"]
        if not isinstance(items, list) or not items:
            raise TargetError(f"{where}.subtree: expected a non-empty list of leaves")
        return MappingEntry(
            kind=value.get("kind"),
            subtree=tuple(_entry(v, f"{where}.subtree[{i}]", commands) for i, v in enumerate(items)),
        )
    command = value.get("command")
    if not isinstance(command, str):
        raise TargetError(f"{where}: missing key 'command' (a leaf command such as move_arm)")
    if command not in commands:
        raise TargetError(f"{where}.command: {command!r} is not a command of this robot "
                          f"(known: {', '.join(sorted(commands))})")
    kind = value.get("kind")
    if kind is not None and not isinstance(kind, str):
        raise TargetError(f"{where}.kind: expected a kind name, got {kind!r}")
    return MappingEntry(command, kind, _params(value.get("params"), f"{where}.params"))


_CACHE: dict[tuple[str, float], Target] = {}
_PACKAGED: dict[str, tuple[Path, str]] = {}  # a packaged target's name: its file and resolved path


def load_target(name_or_path: str | Path) -> Target:
    """Read (once per file version) and validate a target description by name or path (seed 002, V).

    Raises TargetError naming the file and the key for a missing or malformed entry, an unknown
    component, manipulator, command or rule file.
    """
    path = Path(name_or_path)
    resolved: str | None = None
    if not (path.suffix in (".yaml", ".yml") or path.exists()):
        found = _PACKAGED.get(str(name_or_path))
        if found is None or not found[0].is_file():
            resource = resources.files("kb").joinpath("targets", f"{name_or_path}.yaml")
            if not resource.is_file():
                raise TargetError(
                    f"no target robot named {str(name_or_path)!r}; known: {', '.join(target_names())} "
                    "(or give a .yaml file)"
                )
            found = _PACKAGED[str(name_or_path)] = (Path(str(resource)), str(Path(str(resource)).resolve()))
        path, resolved = found
    src = str(path)
    try:
        key = (resolved or str(path.resolve()), path.stat().st_mtime)
    except OSError as exc:
        raise TargetError(f"{src}: cannot read ({exc.strerror or exc})") from None
    if key in _CACHE:
        return _CACHE[key]
    target = _read_target(path, src)
    _CACHE[key] = target
    return target


def _read_target(path: Path, src: str) -> Target:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise TargetError(f"{src}: cannot read ({exc.strerror or exc})") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"{src}:{mark.line + 1}:{mark.column + 1}" if mark else src
        raise TargetError(f"{where}: not valid YAML ({getattr(exc, 'problem', exc)})") from None
    if not isinstance(data, dict):
        raise TargetError(f"{src}: expected a mapping with keys name, structure, components, ...")
    name = str(data.get("name", path.stem))
    structure = str(data.get("structure", "hierarchical"))
    if structure not in STRUCTURES:
        raise TargetError(f"{src}: structure: {structure!r} has no mapping strategy (known: {', '.join(STRUCTURES)})")

    comps_raw = _need(data, "components", dict, src, "a mapping of component names to {type: ...}")
    components: dict[str, Component] = {}
    for cname, spec in comps_raw.items():
        where = f"{src}: components.{cname}"
        if not isinstance(spec, dict) or not isinstance(spec.get("type"), str):
            raise TargetError(f"{where}: expected {{type: arm|hand|camera|platform|speaker|display}}")
        exclusive = spec.get("exclusive", True)
        if not isinstance(exclusive, bool):
            raise TargetError(f"{where}.exclusive: expected true or false, got {exclusive!r}")
        dof = spec.get("dof")
        if dof is not None and not isinstance(dof, int):
            raise TargetError(f"{where}.dof: expected an integer, got {dof!r}")
        components[str(cname)] = Component(str(cname), spec["type"], exclusive, dof)

    mans_raw = _need(data, "manipulators", dict, src, "a mapping of hand names to {arm: C, hand: C}")
    manipulators: dict[str, Manipulator] = {}
    for mname, spec in mans_raw.items():
        where = f"{src}: manipulators.{mname}"
        if not isinstance(spec, dict):
            raise TargetError(f"{where}: expected {{arm: COMPONENT, hand: COMPONENT}}")
        for key in ("arm", "hand"):
            if spec.get(key) not in components:
                raise TargetError(f"{where}.{key}: {spec.get(key)!r} is not a component "
                                  f"(known: {', '.join(components)})")
        manipulators[str(mname)] = Manipulator(str(mname), spec["arm"], spec["hand"])
    if not manipulators:
        raise TargetError(f"{src}: manipulators: a robot needs at least one manipulator")

    hands_raw = _need(data, "hands", dict, src, "a mapping of demonstrating hands to manipulators")
    for demo_hand, man in hands_raw.items():
        if man not in manipulators:
            raise TargetError(f"{src}: hands.{demo_hand}: {man!r} is not a manipulator "
                              f"(known: {', '.join(manipulators)})")
    hands = {str(k): str(v) for k, v in hands_raw.items()}

    cmds_raw = _need(data, "commands", dict, src, "a mapping of leaf commands to {uses, duration}")
    commands: dict[str, CommandSpec] = {}
    for cname, spec in cmds_raw.items():
        where = f"{src}: commands.{cname}"
        if not isinstance(spec, dict):
            raise TargetError(f"{where}: expected {{uses: [...], duration: SECONDS}}")
        uses = spec.get("uses", [])
        if not isinstance(uses, list):
            raise TargetError(f"{where}.uses: expected a list of components")
        for use in uses:
            if use not in ("$arm", "$hand") and use not in components:
                raise TargetError(f"{where}.uses: {use!r} is not a component, $arm or $hand")
        for key in ("duration", "per_metre"):
            value = spec.get(key, 0.0)
            if not isinstance(value, int | float) or value < 0:
                raise TargetError(f"{where}.{key}: expected seconds >= 0, got {value!r}")
        commands[str(cname)] = CommandSpec(str(cname), tuple(uses), float(spec.get("duration", 0.1)),
                                           float(spec.get("per_metre", 0.0)))

    mapping = _need(data, "mapping", dict, src, "the EO mapping table {elementary: {...}}")
    elem_raw = _need(mapping, "elementary", dict, f"{src}: mapping", "a mapping of EO kinds to entries")
    elementary = {str(k): _entry(v, f"{src}: mapping.elementary.{k}", commands) for k, v in elem_raw.items()}
    ops_raw = mapping.get("operators") or {}
    if not isinstance(ops_raw, dict):
        raise TargetError(f"{src}: mapping.operators: expected a mapping of operator kinds to leaf lists")
    operators: dict[str, tuple[MappingEntry, ...]] = {}
    for k, v in ops_raw.items():
        if not isinstance(v, list):
            raise TargetError(f"{src}: mapping.operators.{k}: expected a list of leaves to put first")
        operators[str(k)] = tuple(_entry(e, f"{src}: mapping.operators.{k}[{i}]", commands)
                                  for i, e in enumerate(v))
    segment = _entry(mapping["segment"], f"{src}: mapping.segment", commands) if "segment" in mapping else None
    grasps_raw = mapping.get("grasps") or {}
    if not isinstance(grasps_raw, dict):
        raise TargetError(f"{src}: mapping.grasps: expected a mapping of grasp types to robot grasps")
    grasps = {str(k): str(v) for k, v in grasps_raw.items()}

    rules_raw = _need(data, "rules", list, src, "a list of rule names (files kb/program_rules/NAME.lp)")
    folder = path.parent.parent / "program_rules" if path.parent.name == "targets" else path.parent
    rule_paths: dict[str, Path] = {}
    for i, rule in enumerate(rules_raw):
        file = rule_file(str(rule), folder)
        if not file.is_file():
            raise TargetError(f"{src}: rules[{i}]: no rule file {rule}.lp (known: {', '.join(rule_names())})")
        rule_paths[str(rule)] = file
    settings_raw = data.get("settings") or {}
    if not isinstance(settings_raw, dict):
        raise TargetError(f"{src}: settings: expected a mapping of setting names to values or lists")
    settings: dict[str, tuple[str, ...]] = {}
    for k, v in settings_raw.items():
        values = v if isinstance(v, list) else [v]
        if not all(isinstance(x, str | int) for x in values):
            raise TargetError(f"{src}: settings.{k}: expected a word, a number or a list of them")
        settings[str(k)] = tuple(str(x) for x in values)

    par_raw = data.get("parallelisms") or []
    if not isinstance(par_raw, list):
        raise TargetError(f"{src}: parallelisms: expected a list of {{kind: K, with: K|any|topic}}")
    parallelisms = []
    for i, spec in enumerate(par_raw):
        if not isinstance(spec, dict) or not isinstance(spec.get("kind"), str) or not isinstance(
            spec.get("with"), str
        ):
            raise TargetError(f"{src}: parallelisms[{i}]: expected {{kind: K, with: K|any|topic}}")
        parallelisms.append(Parallelism(spec["kind"], spec["with"]))

    frame = data.get("frame") or {}
    if not isinstance(frame, dict):
        raise TargetError(f"{src}: frame: expected {{translation: [x, y, z], yaw: DEGREES}}")
    translation = frame.get("translation", [0.0, 0.0, 0.0])
    if (not isinstance(translation, list) or len(translation) != 3
            or not all(isinstance(v, int | float) for v in translation)):
        raise TargetError(f"{src}: frame.translation: expected [x, y, z], got {translation!r}")
    yaw = frame.get("yaw", 0.0)
    if not isinstance(yaw, int | float):
        raise TargetError(f"{src}: frame.yaw: expected degrees, got {yaw!r}")
    arms = data.get("arms")
    if arms is not None and (not isinstance(arms, int) or arms < 1):
        raise TargetError(f"{src}: arms: expected a positive number of arms, got {arms!r}")
    mobile = data.get("mobile", False)
    if not isinstance(mobile, bool):
        raise TargetError(f"{src}: mobile: expected true or false, got {mobile!r}")
    if mobile and "drive" not in commands:
        raise TargetError(f"{src}: commands: a mobile robot needs a 'drive' command")
    return Target(
        name=name,
        description=str(data.get("description", "")),
        structure=structure,
        components=components,
        manipulators=manipulators,
        hands=hands,
        commands=commands,
        elementary=elementary,
        operators=operators,
        segment=segment,
        grasps=grasps,
        rules=tuple(rule_paths),
        settings=settings,
        parallelisms=tuple(parallelisms),
        translation=(float(translation[0]), float(translation[1]), float(translation[2])),
        yaw=float(yaw),
        robot=data.get("robot"),
        arms=arms,
        mobile=mobile,
        source=src,
        rule_paths=rule_paths,
    )
