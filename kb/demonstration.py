"""Demonstrations of manipulation tasks, as data (seed 001, section III).

Two kinds of demonstration are first-class:

(a) **Recorded traces** — what a training center with data gloves, magnetic trackers and cameras
    (seed 001, III) records: time series of hand poses, grasp aperture and tactile force, and object
    poses.  Format ``sous.trace/1``, JSON lines (one JSON object per line, UTF-8):

    - line 1, the header::

        {"format": "sous.trace/1", "rate_hz": 100, "task": "set table",
         "hands": ["left", "right"],
         "objects": {"cup": {"type": "Cup", "size": [0.08, 0.08, 0.09]},
                     "bottle": {"type": "Bottle", "size": [...], "contains": "water"}},
         "places": {"storage": {"center": [0.5, 0.35], "size": [0.3, 0.5]}, ...}}

      Units: metres, seconds, newtons; quaternions ``[x, y, z, w]``; an object's position is its
      bottom centre; the table top is ``z = 0``.  ``size`` is the bounding box (x, y, z extents).
      Optional object keys: ``contains`` (the content a container holds), ``role`` (``tool``,
      ``container``).
    - every further line, one frame, in time order, naming every hand and object of the header::

        {"t": 0.01,
         "hands": {"right": {"pos": [x, y, z], "aperture": 0.09, "force": 0.0}, ...},
         "objects": {"cup": {"pos": [x, y, z], "quat": [0, 0, 0, 1]}, ...}}

      ``aperture`` is the thumb-index distance (m), ``force`` the summed tactile force (N).

    Traces become elementary operators in :mod:`reasoner.segmentation`.

(b) **Segment lists** — an already segmented demonstration, as the 50 Salads and Breakfast datasets
    give: a TSV file with header ``label start_frame end_frame``, one row per segment, 0-based
    inclusive frames, in time order.  A *label map* (``kb/labels/<dataset>.yaml``) says which labels
    are background (``SIL``, ``action_start``, ``action_end``), the frame rate, and what the words of
    a label mean; labels are parsed generically (:func:`parse_label`): verb first, then the object,
    then an optional preposition and target (``place_tomato_into_bowl``), with per-dataset
    overrides for odd labels in the YAML file, never in code.

This module also holds a scripted demonstrator (:func:`demonstrate_table_setting`,
:func:`demonstrate_pouring`): pure-numpy kinematics of a human-like demonstrator with variability in
order, speed and path, which writes traces in format (a) and keeps its own record of what it did,
so segmentation can be checked against it.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from kb.macro import Condition, MacroOperator, ManipulationSegment

__all__ = [
    "TRACE_FORMAT",
    "DemonstrationError",
    "LabelMap",
    "SegmentLabel",
    "SegmentRecord",
    "HandTrack",
    "ObjectTrack",
    "PlaceRegion",
    "Trace",
    "DemonstratorEvent",
    "DemonstratorMove",
    "DemonstratorSegment",
    "DemonstratorRecord",
    "load_label_map",
    "label_map_for",
    "label_map_names",
    "parse_label",
    "read_segment_list",
    "segment_list_macro",
    "read_trace",
    "write_trace",
    "is_trace_file",
    "demonstrate_table_setting",
    "demonstrate_pouring",
]

TRACE_FORMAT = "sous.trace/1"


class DemonstrationError(ValueError):
    """A demonstration file is malformed; the message gives the file, the line and what was expected."""

    def __init__(self, path: Path | str, line: int | None, message: str) -> None:
        where = f"{path}:{line}" if line is not None else f"{path}"
        super().__init__(f"{where}: {message}")
        self.path = Path(path)
        self.line = line


# --- label maps and label parsing -------------------------------------------------------------


@dataclass(frozen=True)
class LabelMap:
    """What a dataset's segment labels mean (see ``kb/labels/default.yaml`` for the keys)."""

    dataset: str
    fps: float
    background: frozenset[str]
    relations: Mapping[str, str]
    states: Mapping[str, str]
    classes: Mapping[str, str]
    overrides: Mapping[str, Mapping[str, str]] = field(default_factory=dict)


def label_map_names() -> list[str]:
    """Names of the label maps shipped in ``kb/labels``."""
    folder = resources.files("kb").joinpath("labels")
    return sorted(p.name.removesuffix(".yaml") for p in folder.iterdir() if p.name.endswith(".yaml"))


def load_label_map(name_or_path: str | Path = "default") -> LabelMap:
    """Load a label map by name (``50salads``, ``breakfast``, ``default``) or from a YAML file."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.exists():
        text, where = path.read_text(encoding="utf-8"), str(path)
    else:
        resource = resources.files("kb").joinpath("labels", f"{name_or_path}.yaml")
        if not resource.is_file():
            raise DemonstrationError(
                name_or_path,
                None,
                f"no label map named {str(name_or_path)!r}; "
                f"known: {', '.join(label_map_names())}, or give a .yaml file",
            )
        text, where = resource.read_text(encoding="utf-8"), f"kb/labels/{name_or_path}.yaml"
    try:
        data = yaml.safe_load(text) or {}
    except yaml.YAMLError as exc:
        raise DemonstrationError(where, None, f"not valid YAML: {exc}") from exc
    if not isinstance(data, dict):
        raise DemonstrationError(where, None, "a label map must be a mapping")
    overrides = data.get("overrides") or {}
    for label, spec in overrides.items():
        if not isinstance(spec, dict) or "action" not in spec or "object" not in spec:
            raise DemonstrationError(where, None, f"override {label!r} needs keys 'action' and 'object'")
    try:
        fps = float(data.get("fps", 30))
    except (TypeError, ValueError) as exc:
        raise DemonstrationError(where, None, f"fps must be a number, got {data.get('fps')!r}") from exc
    return LabelMap(
        dataset=str(data.get("dataset", path.stem)),
        fps=fps,
        background=frozenset(str(b) for b in data.get("background", ())),
        relations={str(k): str(v) for k, v in (data.get("relations") or {}).items()},
        states={str(k): str(v) for k, v in (data.get("states") or {}).items()},
        classes={str(k): str(v) for k, v in (data.get("classes") or {}).items()},
        overrides={str(k): {kk: str(vv) for kk, vv in v.items()} for k, v in overrides.items()},
    )


def label_map_for(path: Path | str) -> LabelMap:
    """The label map of the dataset a file belongs to, by its directory names, else ``default``."""
    known = set(label_map_names())
    for part in reversed(Path(path).resolve().parts[:-1]):
        if part.lower() in known:
            return load_label_map(part.lower())
    return load_label_map("default")


@dataclass(frozen=True)
class SegmentLabel:
    """A parsed segment label: ``verb object [preposition target]``.

    relation: the relation the object gets to the target (``in`` for *into*), None without target.
    """

    action: str
    object: str
    target: str | None = None
    relation: str | None = None


_CAMEL = re.compile(r"(?<=[a-z])(?=[A-Z])")
_TO = re.compile(r"(?<=[A-Za-z])2(?=[A-Za-z])")


def parse_label(label: str, label_map: LabelMap | None = None) -> SegmentLabel:
    """Parse a dataset label into (action, object, target) (seed 001, III: the segment's operation).

    Generic rule: split at ``_``, at camelCase boundaries and at a ``2`` between letters (read as
    *to*: ``put_egg2plate``); the first word is the verb; the words up to the first preposition of the
    label map's ``relations`` are the object; the words after it the target.  The label map's
    ``overrides`` win over the rule.

    >>> parse_label("place_tomato_into_bowl")
    SegmentLabel(action='place', object='tomato', target='bowl', relation='in')
    >>> parse_label("put_egg2plate")
    SegmentLabel(action='put', object='egg', target='plate', relation='in')
    """
    label_map = label_map or load_label_map("default")
    if label in label_map.overrides:
        spec = label_map.overrides[label]
        return SegmentLabel(spec["action"], spec["object"], spec.get("target"), spec.get("relation"))
    words: list[str] = []
    for part in label.split("_"):
        part = _TO.sub(" to ", _CAMEL.sub(" ", part))
        words.extend(w.lower() for w in part.split())
    if not words:
        raise ValueError(f"label {label!r} has no words")
    verb, rest = words[0], words[1:]
    for i, word in enumerate(rest):
        if word in label_map.relations and 0 < i < len(rest) - 1:
            return SegmentLabel(verb, "_".join(rest[:i]), "_".join(rest[i + 1 :]), label_map.relations[word])
    return SegmentLabel(verb, "_".join(rest))


def _label_conditions(parsed: SegmentLabel, label_map: LabelMap) -> tuple[list[Condition], list[Condition]]:
    """Conditions of a listed segment: a segment list records no scene, so they come from its label.

    pre: ``available(object)`` (and the target's); post: ``relation(object, target)`` when the label
    has a target, ``state(object, s)`` when the label map gives the verb a resulting state, else
    ``done(verb, object)``.
    """
    pre = [Condition("available", (parsed.object,))]
    post: list[Condition] = []
    if parsed.target:
        pre.append(Condition("available", (parsed.target,)))
        if parsed.relation:
            post.append(Condition(parsed.relation, (parsed.object, parsed.target)))
    if parsed.action in label_map.states:
        post.append(Condition("state", (parsed.object, label_map.states[parsed.action])))
    if not post:
        post.append(Condition("done", (parsed.action, parsed.object)))
    return pre, post


# --- segment lists ------------------------------------------------------------------------------


@dataclass(frozen=True)
class SegmentRecord:
    """One row of a segment list: label and 0-based inclusive frames, with its line in the file."""

    label: str
    start_frame: int
    end_frame: int
    line: int


def _dataset_labels(path: Path) -> set[str] | None:
    for folder in (path.parent, path.parent.parent):
        file = folder / "labels.txt"
        if file.is_file():
            labels = set()
            for row in file.read_text(encoding="utf-8").splitlines():
                fields = row.split()
                if fields:
                    labels.add(fields[-1])
            return labels
    return None


def read_segment_list(path: Path | str, labels: set[str] | None = None) -> list[SegmentRecord]:
    """Read a segment-list TSV (header ``label start_frame end_frame``), checking every row.

    Raises DemonstrationError naming the file and line for a wrong header, a row without three
    fields, frames that are not integers, ``end < start``, rows out of time order, or a label not in
    ``labels`` (by default the dataset's ``labels.txt`` beside the file or one folder up, if any).
    """
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    lines = text.splitlines()
    if not lines or lines[0].split() != ["label", "start_frame", "end_frame"]:
        got = lines[0] if lines else "an empty file"
        raise DemonstrationError(
            path, 1, f"expected the header 'label<TAB>start_frame<TAB>end_frame', got {got!r}"
        )
    if labels is None:
        labels = _dataset_labels(path)
    records: list[SegmentRecord] = []
    for number, row in enumerate(lines[1:], start=2):
        if not row.strip():
            continue
        fields = row.split("\t") if "\t" in row else row.split()
        if len(fields) != 3:
            raise DemonstrationError(
                path, number, f"expected 3 fields (label, start_frame, end_frame), got {len(fields)}: {row!r}"
            )
        label, start_text, end_text = (f.strip() for f in fields)
        try:
            start, end = int(start_text), int(end_text)
        except ValueError:
            raise DemonstrationError(
                path, number, f"frames must be integers, got {start_text!r} and {end_text!r}"
            ) from None
        if start < 0 or end < start:
            raise DemonstrationError(
                path,
                number,
                f"segment {label!r} ends (frame {end}) before it starts "
                f"(frame {start}) or starts before frame 0",
            )
        if records and start <= records[-1].end_frame:
            raise DemonstrationError(
                path,
                number,
                f"segment {label!r} starts at frame {start}, not after the "
                f"previous segment's end frame {records[-1].end_frame}: rows must be "
                "in time order",
            )
        if labels is not None and label not in labels:
            raise DemonstrationError(path, number, f"label {label!r} is not in the dataset's labels.txt")
        records.append(SegmentRecord(label, start, end, number))
    return records


def segment_list_macro(
    path: Path | str, task: str = "", label_map: LabelMap | None = None, labels: set[str] | None = None
) -> MacroOperator:
    """A segment-list demonstration as a macro operator (seed 001, IV), background dropped.

    Each non-background row becomes a :class:`~kb.macro.ManipulationSegment` named by its label,
    with times in seconds (frames / the label map's fps; the end frame is inclusive, so a segment
    ends at ``(end_frame + 1) / fps``) and label-derived conditions.
    """
    path = Path(path)
    label_map = label_map or label_map_for(path)
    segments = []
    for record in read_segment_list(path, labels):
        if record.label in label_map.background:
            continue
        parsed = parse_label(record.label, label_map)
        pre, post = _label_conditions(parsed, label_map)
        segments.append(
            ManipulationSegment(
                label=record.label,
                action=parsed.action,
                object=parsed.object,
                target=parsed.target,
                kind=label_map.classes.get(parsed.action, "transport"),  # type: ignore[arg-type]
                start=record.start_frame / label_map.fps,
                end=(record.end_frame + 1) / label_map.fps,
                pre=tuple(sorted(set(pre))),
                post=tuple(sorted(set(post))),
            )
        )
    return MacroOperator.from_segments(task, path.name, segments)


# --- recorded traces ------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class HandTrack:
    """One hand over time: positions (N, 3) m, aperture (N,) m, tactile force (N,) N."""

    positions: np.ndarray
    aperture: np.ndarray
    force: np.ndarray


@dataclass(frozen=True, eq=False)
class ObjectTrack:
    """One object over time: type, bounding-box size, positions (N, 3), quaternions (N, 4) xyzw."""

    type: str
    size: tuple[float, float, float]
    positions: np.ndarray
    quaternions: np.ndarray
    props: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class PlaceRegion:
    """A named region of the table (``storage``, ``setting``): centre and size (x, y) in metres."""

    name: str
    center: tuple[float, float]
    size: tuple[float, float]

    def contains(self, x: float, y: float) -> bool:
        return (abs(x - self.center[0]) <= self.size[0] / 2) and (abs(y - self.center[1]) <= self.size[1] / 2)


@dataclass(frozen=True, eq=False)
class Trace:
    """A recorded demonstration (format ``sous.trace/1``)."""

    name: str
    task: str
    rate: float
    times: np.ndarray
    hands: Mapping[str, HandTrack]
    objects: Mapping[str, ObjectTrack]
    places: Mapping[str, PlaceRegion]

    def header(self) -> dict[str, Any]:
        return {
            "format": TRACE_FORMAT,
            "rate_hz": self.rate,
            "task": self.task,
            "hands": list(self.hands),
            "objects": {
                name: {"type": o.type, "size": list(o.size), **dict(o.props)}
                for name, o in self.objects.items()
            },
            "places": {
                name: {"center": list(p.center), "size": list(p.size)} for name, p in self.places.items()
            },
        }


def is_trace_file(path: Path | str) -> bool:
    """True when the file starts with a ``sous.trace`` header line (else it is a segment list)."""
    with open(path, encoding="utf-8") as handle:
        first = handle.readline().strip()
    return first.startswith("{") and TRACE_FORMAT.split("/")[0] in first


def write_trace(trace: Trace, path: Path | str) -> None:
    """Write a trace as ``sous.trace/1`` JSON lines."""
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(json.dumps(trace.header()) + "\n")
        for i, t in enumerate(trace.times):
            frame = {
                "t": round(float(t), 6),
                "hands": {
                    h: {
                        "pos": [round(float(v), 5) for v in track.positions[i]],
                        "aperture": round(float(track.aperture[i]), 5),
                        "force": round(float(track.force[i]), 4),
                    }
                    for h, track in trace.hands.items()
                },
                "objects": {
                    o: {
                        "pos": [round(float(v), 5) for v in track.positions[i]],
                        "quat": [round(float(v), 6) for v in track.quaternions[i]],
                    }
                    for o, track in trace.objects.items()
                },
            }
            handle.write(json.dumps(frame) + "\n")


def _vector(value: Any, size: int, path: Path, line: int, what: str) -> list[float]:
    if (
        not isinstance(value, list)
        or len(value) != size
        or not all(isinstance(v, int | float) for v in value)
    ):
        raise DemonstrationError(path, line, f"{what} must be a list of {size} numbers, got {value!r}")
    return [float(v) for v in value]


def _number(value: Any, path: Path, line: int, what: str) -> float:
    if not isinstance(value, int | float) or isinstance(value, bool):
        raise DemonstrationError(path, line, f"{what} must be a number, got {value!r}")
    return float(value)


def read_trace(path: Path | str) -> Trace:
    """Read a ``sous.trace/1`` file, checking every line (DemonstrationError with file:line)."""
    path = Path(path)
    with open(path, encoding="utf-8") as handle:
        lines = handle.read().splitlines()
    if not lines:
        raise DemonstrationError(path, 1, "empty file: expected a sous.trace/1 header line")
    try:
        header = json.loads(lines[0])
    except json.JSONDecodeError as exc:
        raise DemonstrationError(path, 1, f"header is not JSON: {exc.msg}") from None
    if not isinstance(header, dict) or header.get("format") != TRACE_FORMAT:
        raise DemonstrationError(path, 1, f'header must be a JSON object with "format": "{TRACE_FORMAT}"')
    hands = header.get("hands")
    objects = header.get("objects")
    if not isinstance(hands, list) or not hands or not isinstance(objects, dict):
        raise DemonstrationError(path, 1, 'header needs "hands" (a list of hand names) and "objects" (a map)')
    places = {}
    for name, spec in (header.get("places") or {}).items():
        if not isinstance(spec, dict):
            raise DemonstrationError(path, 1, f"place {name!r} must be a map with center and size")
        places[name] = PlaceRegion(
            name,
            tuple(_vector(spec.get("center"), 2, path, 1, f"place {name} center")),
            tuple(_vector(spec.get("size"), 2, path, 1, f"place {name} size")),
        )
    for name, spec in objects.items():
        if not isinstance(spec, dict) or "type" not in spec:
            raise DemonstrationError(path, 1, f'object {name!r} needs a "type"')
        _vector(spec.get("size"), 3, path, 1, f"object {name} size")
    times: list[float] = []
    hand_data: dict[str, list[list[float]]] = {h: [] for h in hands}
    object_data: dict[str, list[list[float]]] = {o: [] for o in objects}
    for number, row in enumerate(lines[1:], start=2):
        if not row.strip():
            continue
        try:
            frame = json.loads(row)
        except json.JSONDecodeError as exc:
            raise DemonstrationError(path, number, f"frame is not JSON: {exc.msg}") from None
        if not isinstance(frame, dict):
            raise DemonstrationError(path, number, "a frame must be a JSON object")
        t = _number(frame.get("t"), path, number, '"t"')
        if times and t <= times[-1]:
            raise DemonstrationError(path, number, f"time {t} is not after the previous frame's {times[-1]}")
        times.append(t)
        frame_hands, frame_objects = frame.get("hands") or {}, frame.get("objects") or {}
        for h in hands:
            if h not in frame_hands:
                raise DemonstrationError(path, number, f"frame has no hand {h!r}")
            spec = frame_hands[h]
            hand_data[h].append(
                [
                    *_vector(spec.get("pos"), 3, path, number, f"hand {h} pos"),
                    _number(spec.get("aperture"), path, number, f"hand {h} aperture"),
                    _number(spec.get("force"), path, number, f"hand {h} force"),
                ]
            )
        for o in objects:
            if o not in frame_objects:
                raise DemonstrationError(path, number, f"frame has no object {o!r}")
            spec = frame_objects[o]
            object_data[o].append(
                [
                    *_vector(spec.get("pos"), 3, path, number, f"object {o} pos"),
                    *_vector(spec.get("quat"), 4, path, number, f"object {o} quat"),
                ]
            )
    if len(times) < 2:
        raise DemonstrationError(path, len(lines), "a trace needs at least two frames")
    hand_tracks = {}
    for h, rows in hand_data.items():
        arr = np.asarray(rows)
        hand_tracks[h] = HandTrack(arr[:, :3], arr[:, 3], arr[:, 4])
    object_tracks = {}
    for o, rows in object_data.items():
        arr = np.asarray(rows)
        spec = dict(objects[o])
        typ, size = str(spec.pop("type")), tuple(float(v) for v in spec.pop("size"))
        object_tracks[o] = ObjectTrack(typ, size, arr[:, :3], arr[:, 3:], spec)  # type: ignore[arg-type]
    rate = float(header.get("rate_hz") or (len(times) - 1) / (times[-1] - times[0]))
    return Trace(
        path.name, str(header.get("task", "")), rate, np.asarray(times), hand_tracks, object_tracks, places
    )


# --- the scripted demonstrator -----------------------------------------------------------------------


@dataclass(frozen=True)
class DemonstratorEvent:
    """A grasp or release the scripted demonstrator performed (its own record)."""

    time: float
    hand: str
    kind: str  # "grasp" | "release"
    object: str


@dataclass(frozen=True)
class DemonstratorMove:
    """A hand move the demonstrator made: ``linear_move`` or ``circular_move`` from start to end."""

    hand: str
    kind: str
    start: float
    end: float


@dataclass(frozen=True)
class DemonstratorSegment:
    """A manipulation segment the demonstrator performed: label, object, target, hand and times."""

    label: str
    object: str
    target: str | None
    hand: str
    start: float
    end: float


@dataclass(frozen=True)
class DemonstratorRecord:
    """Everything the demonstrator knows it did, to check segmentation against."""

    events: tuple[DemonstratorEvent, ...]
    segments: tuple[DemonstratorSegment, ...]
    moves: tuple[DemonstratorMove, ...]
    pours: tuple[tuple[float, float, str, str], ...] = ()  # (start, end, object, target)


_OPEN = 0.09  # open hand aperture (m)
_FORCE = 6.0  # grip force when holding (N)
_LIFT = 0.12  # approach / dis-approach height (m)


def _min_jerk(s: np.ndarray) -> np.ndarray:
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def _quat_about_x(angle: float) -> np.ndarray:
    return np.array([math.sin(angle / 2), 0.0, 0.0, math.cos(angle / 2)])


def _rot_x(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


class _Script:
    """Per-hand timelines of moves, grips and tilts, sampled into a trace (the demonstrator's body)."""

    def __init__(
        self,
        rng: np.random.Generator,
        hands: Mapping[str, Sequence[float]],
        objects: dict[str, dict[str, Any]],
        places: dict[str, PlaceRegion],
    ) -> None:
        self.rng = rng
        self.objects = objects  # name -> {"type", "size", "pos", props...}
        self.places = places
        self.clock = {h: 0.3 + float(rng.uniform(0, 0.3)) for h in hands}
        self.pos = {h: np.asarray(p, float) for h, p in hands.items()}
        self.rest = {h: np.asarray(p, float) for h, p in hands.items()}
        self.moves: dict[str, list[tuple[float, float, str, np.ndarray, np.ndarray, np.ndarray | None]]] = {
            h: [] for h in hands
        }
        self.grips: dict[str, list[tuple[float, float, float, float, float, float]]] = {h: [] for h in hands}
        self.holds: list[tuple[str, str, float, float]] = []  # hand, object, grasp t, release t
        self.tilts: list[tuple[str, float, float, float, float]] = []  # object, t0, t1, a0, a1
        self.events: list[DemonstratorEvent] = []
        self.segments: list[DemonstratorSegment] = []
        self.pours: list[tuple[float, float, str, str]] = []
        self.record_moves: list[DemonstratorMove] = []
        self.speed = 0.35

    def wait(self, hand: str, seconds: float) -> None:
        self.clock[hand] += seconds

    def move(self, hand: str, goal: Sequence[float], kind: str = "linear_move", bulge: float = 0.0) -> None:
        """Move the hand to goal along a line, or a circular arc bulging up by ``bulge`` metres."""
        p0, p1 = self.pos[hand].copy(), np.asarray(goal, float)
        chord = float(np.linalg.norm(p1 - p0))
        if chord < 1e-6:
            return
        centre = None
        length = chord
        if kind == "circular_move":
            # the circle through p0, p1 and the raised mid-point, in the vertical plane of the chord
            mid = (p0 + p1) / 2 + np.array([0.0, 0.0, bulge])
            centre = _circle_centre(p0, mid, p1)
            radius = float(np.linalg.norm(p0 - centre))
            angle = 2 * math.asin(min(1.0, chord / (2 * radius)))
            length = radius * angle
        speed = self.speed * float(self.rng.uniform(0.8, 1.25))
        t0 = self.clock[hand]
        t1 = t0 + max(0.35, length / speed)
        self.moves[hand].append((t0, t1, kind, p0, p1, centre))
        self.record_moves.append(DemonstratorMove(hand, kind, t0, t1))
        self.clock[hand] = t1
        self.pos[hand] = p1

    def grip(self, hand: str, width: float, close: bool) -> float:
        """Close on (or open from) an object of ``width``; returns the contact (or release) time."""
        t0 = self.clock[hand]
        duration = float(self.rng.uniform(0.22, 0.35))
        if close:
            contact = t0 + duration * 0.8
            self.grips[hand].append((t0, contact, _OPEN, width, 0.0, _FORCE))
        else:
            contact = t0 + duration * 0.2
            self.grips[hand].append((t0, contact, width, _OPEN, _FORCE, 0.0))
        self.clock[hand] = t0 + duration
        return contact

    def pick(self, hand: str, name: str) -> tuple[float, float]:
        """Approach from above, grasp, lift (Fig. 2).  Returns (segment start, grasp time)."""
        obj = self.objects[name]
        grasp_point = np.asarray(obj["pos"]) + np.array([0, 0, min(0.6 * obj["size"][2], 0.1)])
        above = grasp_point + np.array([0, 0, _LIFT])
        start = self.clock[hand]
        kind = "circular_move" if self.rng.random() < 0.5 else "linear_move"
        self.move(hand, above, kind, bulge=float(self.rng.uniform(0.05, 0.12)))
        self.wait(hand, float(self.rng.uniform(0.05, 0.2)))
        self.move(hand, grasp_point)
        t_grasp = self.grip(hand, min(obj["size"][0], obj["size"][1], 0.08), close=True)
        self.events.append(DemonstratorEvent(t_grasp, hand, "grasp", name))
        obj["offset"] = np.asarray(obj["pos"]) - grasp_point
        obj["held"] = (hand, t_grasp)
        self.move(hand, above)
        return start, t_grasp

    def place(self, hand: str, name: str, goal: Sequence[float]) -> float:
        """Transport over the goal, lower, release, retreat.  Returns the release time."""
        obj = self.objects[name]
        grasp_point = np.asarray(goal, float) - obj["offset"]
        above = grasp_point + np.array([0, 0, _LIFT])
        kind = "circular_move" if self.rng.random() < 0.6 else "linear_move"
        self.move(hand, above, kind, bulge=float(self.rng.uniform(0.06, 0.15)))
        self.wait(hand, float(self.rng.uniform(0.05, 0.2)))
        self.move(hand, grasp_point)
        t_release = self.grip(hand, min(obj["size"][0], obj["size"][1], 0.08), close=False)
        self.events.append(DemonstratorEvent(t_release, hand, "release", name))
        self.holds.append((hand, name, obj["held"][1], t_release))
        obj["pos"] = np.asarray(goal, float)
        obj["held"] = None
        self.move(hand, above)
        return t_release

    def sample(self, name: str, task: str, rate: float) -> Trace:
        end = max(self.clock.values()) + 0.5
        times = np.arange(0.0, end, 1.0 / rate)
        hands: dict[str, HandTrack] = {}
        hand_pos: dict[str, np.ndarray] = {}
        for h in self.pos:
            pos = np.repeat(self.rest[h][None, :], len(times), axis=0)
            for t0, t1, kind, p0, p1, centre in self.moves[h]:
                pos[times >= t0] = p1
                inside = (times >= t0) & (times < t1)
                s = _min_jerk((times[inside] - t0) / (t1 - t0))
                if kind == "circular_move" and centre is not None:
                    pos[inside] = _arc_points(p0, p1, centre, s)
                else:
                    pos[inside] = p0 + s[:, None] * (p1 - p0)
            aperture = np.full(len(times), _OPEN)
            force = np.zeros(len(times))
            for t0, t1, a0, a1, f0, f1 in self.grips[h]:
                after = times >= t1
                aperture[after], force[after] = a1, f1
                inside = (times >= t0) & (times < t1)
                s = (times[inside] - t0) / (t1 - t0)
                aperture[inside] = a0 + s * (a1 - a0)
                # tactile force only while fingers touch: it ramps within 0.06 s of contact / release
                if f1 > f0:
                    ramp = np.clip((times - t1) / 0.06, 0, 1)
                    force[after] = f1 * ramp[after]
                else:
                    ramp = np.clip((t1 - times) / 0.06, 0, 1)
                    force[inside] = f0 * ramp[inside]
            noise = self.rng.normal(0, 0.0004, pos.shape)
            hand_pos[h] = pos
            hands[h] = HandTrack(pos + noise, aperture, force)
        objects: dict[str, ObjectTrack] = {}
        for o, spec in self.objects.items():
            pos = np.repeat(np.asarray(spec["start"], float)[None, :], len(times), axis=0)
            quat = np.tile(np.array([0.0, 0.0, 0.0, 1.0]), (len(times), 1))
            for hand, held, t_grasp, t_release in self.holds:
                if held != o:
                    continue
                offset = spec["offsets"][t_grasp]
                during = (times >= t_grasp) & (times < t_release)
                angles = np.zeros(len(times))
                for name, t0, t1, a0, a1 in self.tilts:
                    if name == o:
                        inside = (times >= t0) & (times < t1)
                        angles[inside] = a0 + _min_jerk((times[inside] - t0) / (t1 - t0)) * (a1 - a0)
                for i in np.flatnonzero(during):
                    pos[i] = hand_pos[hand][i] + _rot_x(angles[i]) @ offset
                    quat[i] = _quat_about_x(angles[i])
                pos[times >= t_release] = spec["goals"][t_release]
            objects[o] = ObjectTrack(
                spec["type"],
                tuple(spec["size"]),
                pos,
                quat,
                {k: v for k, v in spec.items() if k in ("contains", "role")},
            )
        return Trace(name, task, rate, times, hands, objects, dict(self.places))

    def record(self) -> DemonstratorRecord:
        return DemonstratorRecord(
            tuple(sorted(self.events, key=lambda e: e.time)),
            tuple(sorted(self.segments, key=lambda s: s.start)),
            tuple(sorted(self.record_moves, key=lambda m: m.start)),
            tuple(self.pours),
        )


def _circle_centre(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    ab, ac = b - a, c - a
    n = np.cross(ab, ac)
    denom = 2 * float(np.dot(n, n))
    return a + (np.dot(ac, ac) * np.cross(n, ab) + np.dot(ab, ab) * np.cross(ac, n)) / denom


def _arc_points(p0: np.ndarray, p1: np.ndarray, centre: np.ndarray, s: np.ndarray) -> np.ndarray:
    u, v = p0 - centre, p1 - centre
    radius = float(np.linalg.norm(u))
    angle = math.acos(float(np.clip(np.dot(u, v) / (radius * np.linalg.norm(v)), -1, 1)))
    w = v - np.dot(v, u) / np.dot(u, u) * u
    w = w / np.linalg.norm(w) * radius
    theta = s * angle
    return centre + np.cos(theta)[:, None] * u + np.sin(theta)[:, None] * w


_TABLE_PLACES = {
    "storage": PlaceRegion("storage", (0.5, 0.35), (0.3, 0.5)),
    "setting": PlaceRegion("setting", (0.0, 0.45), (0.55, 0.4)),
}


def _object(type_: str, size: Sequence[float], pos: Sequence[float], **props: Any) -> dict[str, Any]:
    return {
        "type": type_,
        "size": [float(v) for v in size],
        "pos": np.asarray(pos, float),
        "start": np.asarray(pos, float),
        "offsets": {},
        "goals": {},
        "held": None,
        **props,
    }


def _track(script: _Script, name: str, t_grasp: float, t_release: float) -> None:
    obj = script.objects[name]
    obj["offsets"][t_grasp] = obj["offset"]
    obj["goals"][t_release] = obj["pos"]


def _pick_place(
    script: _Script, hand: str, name: str, goal: Sequence[float], label: str, target: str | None
) -> None:
    start, t_grasp = script.pick(hand, name)
    t_release = script.place(hand, name, goal)
    _track(script, name, t_grasp, t_release)
    script.segments.append(DemonstratorSegment(label, name, target, hand, start, script.clock[hand]))
    script.wait(hand, float(script.rng.uniform(0.1, 0.6)))


def demonstrate_table_setting(
    order: Sequence[str] = ("plate", "saucer", "cup"),
    *,
    seed: int = 0,
    hands: Mapping[str, str] | None = None,
    rate: float = 100.0,
    name: str | None = None,
) -> tuple[Trace, DemonstratorRecord]:
    """A scripted demonstrator laying the table with a plate, a saucer and a cup on it (seed 001, V.A).

    order: the order of the pick & place segments (any permutation with the saucer before the cup).
    hands: which hand moves which object (default: all right).  When both hands are used, the
        hands work at the same time and the cup's hand waits above the saucer until it is placed
        (the two-hand demonstration of section VI).
    Variability: object start positions, hand speed per move, free-move and transport paths (linear
    or arcs of random height), pauses.  Returns the trace and the demonstrator's own record.
    """
    if list(order).index("saucer") > list(order).index("cup"):
        raise ValueError("the cup goes on the saucer: the saucer must be placed before the cup")
    rng = np.random.default_rng(seed)
    jitter = lambda: rng.uniform(-0.03, 0.03, 2)  # noqa: E731 - a one-line local
    objects = {
        "plate": _object("Plate", (0.24, 0.24, 0.02), [0.45 + jitter()[0], 0.2 + jitter()[1], 0.0]),
        "saucer": _object("Saucer", (0.14, 0.14, 0.015), [0.55 + jitter()[0], 0.42 + jitter()[1], 0.0]),
        "cup": _object("Cup", (0.08, 0.08, 0.09), [0.5 + jitter()[0], 0.55 + jitter()[1], 0.0]),
    }
    plate_goal = [-0.13 + rng.uniform(-0.02, 0.02), 0.42 + rng.uniform(-0.02, 0.02), 0.0]
    saucer_goal = [0.14 + rng.uniform(-0.02, 0.02), 0.47 + rng.uniform(-0.02, 0.02), 0.0]
    script = _Script(rng, {"left": (-0.3, 0.05, 0.25), "right": (0.3, 0.05, 0.25)}, objects, _TABLE_PLACES)
    hands = dict(hands or {})
    saucer_done: list[float] = []
    for obj in order:
        hand = hands.get(obj, "right")
        if obj == "plate":
            _pick_place(script, hand, "plate", plate_goal, "place_plate_at_setting", None)
        elif obj == "saucer":
            _pick_place(script, hand, "saucer", saucer_goal, "place_saucer_at_setting", None)
            saucer_done.append(script.clock[hand])
        elif obj == "cup":
            start, t_grasp = script.pick(hand, "cup")
            if saucer_done and script.clock[hand] < saucer_done[0]:
                script.wait(hand, saucer_done[0] - script.clock[hand] + 0.1)
            goal = [saucer_goal[0], saucer_goal[1], objects["saucer"]["size"][2]]
            t_release = script.place(hand, "cup", goal)
            _track(script, "cup", t_grasp, t_release)
            script.segments.append(
                DemonstratorSegment("place_cup_onto_saucer", "cup", "saucer", hand, start, script.clock[hand])
            )
        else:
            raise ValueError(f"unknown object {obj!r}: the table is set with plate, saucer and cup")
    trace = script.sample(name or f"set-table-{'-'.join(order)}-{seed}", "set table", rate)
    return trace, script.record()


def demonstrate_pouring(
    *, seed: int = 0, rate: float = 100.0, name: str | None = None
) -> tuple[Trace, DemonstratorRecord]:
    """A scripted demonstrator pouring a glass of water (seed 001, IV): pick the bottle, transport it,
    pour in, transport it back, place it."""
    rng = np.random.default_rng(seed)
    objects = {
        "bottle": _object(
            "Bottle", (0.07, 0.07, 0.26), [0.5 + rng.uniform(-0.03, 0.03), 0.3, 0.0], contains="water"
        ),
        "glass": _object(
            "Glass", (0.07, 0.07, 0.12), [0.05 + rng.uniform(-0.03, 0.03), 0.45, 0.0], role="container"
        ),
    }
    script = _Script(rng, {"left": (-0.3, 0.05, 0.25), "right": (0.3, 0.05, 0.25)}, objects, _TABLE_PLACES)
    hand = "right"
    home = np.asarray(objects["bottle"]["pos"]).copy()
    start, t_grasp = script.pick(hand, "bottle")
    glass = np.asarray(objects["glass"]["pos"])
    # hold the bottle beside the glass, its mouth above the glass rim once tilted
    pour_at = glass + np.array([0.0, -0.10, objects["glass"]["size"][2] + 0.12])
    script.move(hand, pour_at, "circular_move", bulge=float(rng.uniform(0.05, 0.1)))
    t0 = script.clock[hand]
    tilt_up = float(rng.uniform(0.9, 1.4))
    hold = float(rng.uniform(0.8, 1.5))
    # negative about x: the bottle mouth tips towards +y, over the glass
    angle = -math.radians(float(rng.uniform(100, 120)))
    script.tilts.append(("bottle", t0, t0 + tilt_up, 0.0, angle))
    script.tilts.append(("bottle", t0 + tilt_up, t0 + tilt_up + hold, angle, angle))
    script.tilts.append(("bottle", t0 + tilt_up + hold, t0 + 2 * tilt_up + hold, angle, 0.0))
    script.pours.append((t0, t0 + 2 * tilt_up + hold, "bottle", "glass"))
    script.wait(hand, 2 * tilt_up + hold)
    t_release = script.place(hand, "bottle", home)
    _track(script, "bottle", t_grasp, t_release)
    script.segments.append(
        DemonstratorSegment("pour_bottle_into_glass", "bottle", "glass", hand, start, script.clock[hand])
    )
    trace = script.sample(name or f"pour-{seed}", "pour a glass of water", rate)
    return trace, script.record()
