"""Segmentation of recorded demonstrations into elementary operators (seed 001, section III).

It lives in the reasoner, not in kb, because it *infers*: from thresholds and background knowledge
about objects (Table I) it forms hypotheses of grasps, moves and interactions that the raw data do
not state.  Three phases, as in the paper:

- **grasp segmentation**: grasp and release key points from the glove's tactile force (with the
  aperture closing onto an object), hysteresis-free threshold crossings interpolated between frames;
- **trajectory segmentation**: for each grasp and release an approach and a dis-approach (the hand
  moves inside ``approach_radius`` of the grasp/release point), and every hand path split into
  elementary ``linear_move`` / ``circular_move`` operators (recursive line-then-circle fitting);
- **interaction ("statistic") segmentation**: during a grasp, pouring (the held object tilted past
  ``tilt_threshold`` with its mouth over a container) and tool use (a held ``role: tool`` object
  inside another object's volume).

:func:`segment_trace` then builds the hierarchy of section IV (pick, place, manipulation segment,
macro operator) with conditions observed in the scene and propagated from the EOs upward.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kb.demonstration import (
    LabelMap,
    Trace,
    is_trace_file,
    read_trace,
    segment_list_macro,
)
from kb.macro import Condition, ElementaryOperator, MacroOperator, ManipulationSegment, Pick, Place

__all__ = [
    "SegmentationError",
    "SegmentationParameters",
    "KeyPoint",
    "Segmentation",
    "grasp_key_points",
    "elementary_moves",
    "segment_trace",
    "load_macro_operator",
]


class SegmentationError(ValueError):
    """A trace cannot be segmented (a grasp with no object at hand, a release without a grasp)."""


@dataclass(frozen=True)
class SegmentationParameters:
    """Thresholds of the segmentation (seed 001, Table I: TCP velocity, forces, object model)."""

    force_threshold: float = 1.0  # N: fingers touch an object above this summed tactile force
    min_grasp: float = 0.15  # s: shorter force peaks are bumps, not grasps
    stop_speed: float = 0.03  # m/s: the hand is at rest below this speed
    approach_radius: float = 0.16  # m: approach / dis-approach happen within this distance
    line_tolerance: float = 0.008  # m: largest deviation of a linear move from its chord
    circle_tolerance: float = 0.008  # m: largest deviation of a circular move from its circle
    min_arc_degrees: float = 15.0  # a circle fit spanning less is called linear
    grasp_reach: float = 0.2  # m: the grasped object's centre lies within this of the hand
    tilt_threshold: float = 60.0  # degrees: a held container tilted past this pours
    pour_radius: float = 0.12  # m: its mouth is within this (x, y) of the container poured into
    min_interaction: float = 0.3  # s: shorter tilts or tool contacts are not interactions


@dataclass(frozen=True)
class KeyPoint:
    """A key point of grasp segmentation: a grasp or release by a hand, of an object, at a time."""

    time: float
    hand: str
    kind: str  # "grasp" | "release"
    object: str
    index: int  # frame index at (or just after) the key point


@dataclass(frozen=True)
class Segmentation:
    """Everything segmentation found: key points, all EOs, and the resulting macro operator."""

    key_points: tuple[KeyPoint, ...]
    operators: tuple[ElementaryOperator, ...]
    macro: MacroOperator


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Half-open index runs [i, j) where mask is True."""
    padded = np.concatenate(([False], mask, [False])).astype(np.int8)
    edges = np.flatnonzero(np.diff(padded))
    return list(zip(edges[0::2].tolist(), edges[1::2].tolist(), strict=True))


def _crossing(times: np.ndarray, values: np.ndarray, i: int, level: float) -> float:
    """Time where values crosses level between frames i-1 and i (linear interpolation)."""
    if i <= 0 or i >= len(times):
        return float(times[min(max(i, 0), len(times) - 1)])
    v0, v1 = values[i - 1], values[i]
    if v1 == v0:
        return float(times[i])
    s = (level - v0) / (v1 - v0)
    return float(times[i - 1] + np.clip(s, 0.0, 1.0) * (times[i] - times[i - 1]))


def _centre(trace: Trace, name: str, i: int) -> np.ndarray:
    obj = trace.objects[name]
    return obj.positions[i] + _rotation(obj.quaternions[i]) @ np.array([0.0, 0.0, obj.size[2] / 2])


def _rotation(q: np.ndarray) -> np.ndarray:
    x, y, z, w = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def grasp_key_points(trace: Trace, params: SegmentationParameters | None = None) -> list[KeyPoint]:
    """Grasp segmentation (seed 001, III): grasp and release key points of every hand, in time order.

    A grasp is a run of tactile force above ``force_threshold`` lasting ``min_grasp`` or longer; its
    key points are the interpolated up- and down-crossings.  The grasped object is the one whose
    centre is nearest the hand at the grasp (within ``grasp_reach``), else SegmentationError.
    """
    p = params or SegmentationParameters()
    points: list[KeyPoint] = []
    times = trace.times
    for hand, track in trace.hands.items():
        for i, j in _runs(track.force > p.force_threshold):
            t_on = _crossing(times, track.force, i, p.force_threshold)
            t_off = (
                _crossing(times, track.force, j, p.force_threshold) if j < len(times) else float(times[-1])
            )
            if t_off - t_on < p.min_grasp:
                continue
            distances = {
                o: float(np.linalg.norm(_centre(trace, o, i) - track.positions[i])) for o in trace.objects
            }
            if not distances or min(distances.values()) > p.grasp_reach:
                raise SegmentationError(
                    f"{trace.name}: {hand} hand grasps at t={t_on:.2f} s but no object is within "
                    f"{p.grasp_reach} m of it; check the object poses or raise grasp_reach"
                )
            obj = min(distances, key=lambda o: (distances[o], o))
            points.append(KeyPoint(t_on, hand, "grasp", obj, i))
            points.append(KeyPoint(t_off, hand, "release", obj, min(j, len(times) - 1)))
    return sorted(points, key=lambda k: (k.time, k.hand))


def _speed(trace: Trace, hand: str, half_window: float = 0.05) -> np.ndarray:
    """Hand speed by central differences over +-half_window seconds (robust to tracker noise)."""
    pos = trace.hands[hand].positions
    k = max(1, int(round(half_window * trace.rate)))
    ahead = np.concatenate((pos[k:], np.repeat(pos[-1:], k, axis=0)))
    behind = np.concatenate((np.repeat(pos[:1], k, axis=0), pos[:-k]))
    t = trace.times
    t_ahead = np.concatenate((t[k:], np.repeat(t[-1:], k)))
    t_behind = np.concatenate((np.repeat(t[:1], k), t[:-k]))
    return np.linalg.norm(ahead - behind, axis=1) / np.maximum(t_ahead - t_behind, 1e-9)


def _fit_circle(points: np.ndarray) -> tuple[np.ndarray, float, float, float] | None:
    """Best circle through 3-D points: (centre, radius, max deviation, arc angle in degrees)."""
    mean = points.mean(axis=0)
    _, _, vt = np.linalg.svd(points - mean)
    u, v = vt[0], vt[1]
    xy = np.stack([(points - mean) @ u, (points - mean) @ v], axis=1)
    a = np.column_stack([2 * xy, np.ones(len(xy))])
    b = (xy**2).sum(axis=1)
    try:
        sol, *_ = np.linalg.lstsq(a, b, rcond=None)
    except np.linalg.LinAlgError:
        return None
    cx, cy = sol[0], sol[1]
    radius2 = sol[2] + cx * cx + cy * cy
    if radius2 <= 0:
        return None
    radius = math.sqrt(radius2)
    planar = np.linalg.norm(xy - [cx, cy], axis=1) - radius
    off_plane = (points - mean) @ vt[2]
    deviation = float(np.max(np.hypot(planar, off_plane)))
    angles = np.unwrap(np.arctan2(xy[:, 1] - cy, xy[:, 0] - cx))
    arc = float(np.degrees(abs(angles[-1] - angles[0])))
    centre = mean + cx * u + cy * v
    return centre, radius, deviation, arc


def _line_deviation(points: np.ndarray) -> tuple[float, int]:
    chord = points[-1] - points[0]
    length = float(np.linalg.norm(chord))
    rel = points - points[0]
    if length < 1e-9:
        d = np.linalg.norm(rel, axis=1)
    else:
        d = np.linalg.norm(np.cross(rel, chord / length), axis=1)
    k = int(np.argmax(d))
    return float(d[k]), k


def _fit_moves(
    points: np.ndarray,
    offset: int,
    p: SegmentationParameters,
    out: list[tuple[int, int, str, float]],
    depth: int = 0,
) -> None:
    deviation, k = _line_deviation(points)
    if deviation <= p.line_tolerance or len(points) < 8 or depth > 12:
        out.append((offset, offset + len(points) - 1, "linear_move", 0.0))
        return
    circle = _fit_circle(points)
    if circle is not None and circle[2] <= p.circle_tolerance and circle[3] >= p.min_arc_degrees:
        out.append((offset, offset + len(points) - 1, "circular_move", circle[1]))
        return
    k = min(max(k, 3), len(points) - 4)
    _fit_moves(points[: k + 1], offset, p, out, depth + 1)
    _fit_moves(points[k:], offset + k, p, out, depth + 1)


def elementary_moves(
    trace: Trace,
    hand: str,
    params: SegmentationParameters | None = None,
    held: Sequence[tuple[float, float, str]] = (),
) -> list[ElementaryOperator]:
    """Trajectory segmentation (seed 001, III): the hand's path as linear and circular moves.

    The path is cut at rest (speed below ``stop_speed``); each moving stretch is fitted by a line
    (largest deviation from the chord within ``line_tolerance``), else a circle (within
    ``circle_tolerance``, spanning ``min_arc_degrees`` or more), else split at the point farthest from
    the chord and fitted again.  ``held`` gives (start, end, object) grasp intervals, so each move
    names the object it carries.
    """
    p = params or SegmentationParameters()
    times, pos = trace.times, trace.hands[hand].positions
    moves: list[ElementaryOperator] = []
    for i, j in _runs(_speed(trace, hand) > p.stop_speed):
        if times[j - 1] - times[i] < 0.1:
            continue
        pieces: list[tuple[int, int, str, float]] = []
        _fit_moves(pos[i:j], i, p, pieces)
        for a, b, kind, radius in pieces:
            t0, t1 = float(times[a]), float(times[b])
            mid = (t0 + t1) / 2
            obj = next((o for s, e, o in held if s <= mid <= e), None)
            length = float(np.linalg.norm(np.diff(pos[a : b + 1], axis=0), axis=1).sum())
            params_ = [("length", f"{length:.3f}")]
            if kind == "circular_move":
                params_.append(("radius", f"{radius:.3f}"))
            moves.append(ElementaryOperator(kind, hand, t0, t1, obj, params=tuple(params_)))  # type: ignore[arg-type]
    return moves


# --- scene relations: the conditions observed (section IV) --------------------------------------------


def _relations(trace: Trace, i: int, contents: dict[str, str], held: set[str]) -> set[Condition]:
    """Symbolic relations at frame i: on(a, b), at(a, place), in(content, container)."""
    facts: set[Condition] = set()
    for name, obj in trace.objects.items():
        if name in held:
            continue
        x, y, z = obj.positions[i]
        support = None
        for other, below in trace.objects.items():
            if other == name or other in held:
                continue
            bx, by, bz = below.positions[i]
            top = bz + below.size[2]
            if (
                abs(z - top) < 0.015
                and abs(x - bx) <= below.size[0] / 2 + 0.02
                and abs(y - by) <= below.size[1] / 2 + 0.02
            ):
                support = other
        if support is not None:
            facts.add(Condition("on", (name, support)))
        elif z < 0.01:
            for place in trace.places.values():
                if place.contains(float(x), float(y)):
                    facts.add(Condition("at", (name, place.name)))
    for content, container in contents.items():
        facts.add(Condition("in", (content, container)))
    return facts


def _about(facts: Iterable[Condition], names: set[str]) -> set[Condition]:
    return {
        c for c in facts if c.args and (c.args[0] in names or (c.predicate == "in" and c.args[1] in names))
    }


def _diff(before: set[Condition], after: set[Condition]) -> tuple[Condition, ...]:
    return tuple(sorted((after - before) | {c.negated() for c in before - after}))


def _tilt_degrees(q: np.ndarray) -> np.ndarray:
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    z = 1 - 2 * (q[:, 0] ** 2 + q[:, 1] ** 2)
    return np.degrees(np.arccos(np.clip(z, -1, 1)))


def _interactions(
    trace: Trace, hand: str, obj: str, i: int, j: int, contents: dict[str, str], p: SegmentationParameters
) -> list[ElementaryOperator]:
    """Interaction ("statistic") segmentation during one grasp [i, j): pouring and tool use."""
    times = trace.times
    held = trace.objects[obj]
    found: list[ElementaryOperator] = []
    tilt = _tilt_degrees(held.quaternions[i:j])
    for a, b in _runs(tilt > p.tilt_threshold):
        if times[i + b - 1] - times[i + a] < p.min_interaction:
            continue
        # extend to where the tilting starts and ends, for the EO's time span
        while a > 0 and tilt[a - 1] > 10:
            a -= 1
        while b < len(tilt) and tilt[b] > 10:
            b += 1
        k = i + a + int(np.argmax(tilt[a:b]))
        mouth = held.positions[k] + _rotation(held.quaternions[k]) @ np.array([0.0, 0.0, held.size[2]])
        candidates = {
            o: float(np.hypot(*(trace.objects[o].positions[k][:2] - mouth[:2])))
            for o in trace.objects
            if o != obj
        }
        target = min(candidates, key=lambda o: (candidates[o], o)) if candidates else None
        if target is None or candidates[target] > p.pour_radius:
            continue
        content = next((c for c, where in contents.items() if where == obj), None) or str(
            held.props.get("contains") or f"content_of_{obj}"
        )
        pre = (Condition("in", (content, obj)),) if contents.get(content) == obj else ()
        found.append(
            ElementaryOperator(
                "pour",
                hand,
                float(times[i + a]),
                float(times[min(i + b, len(times) - 1)]),
                obj,
                target,
                (("content", content),),
                pre,
                (Condition("in", (content, target)),),
            )
        )
    if held.props.get("role") == "tool":
        inside = np.zeros(j - i, dtype=bool)
        hits: dict[int, str] = {}
        for other, o in trace.objects.items():
            if other == obj:
                continue
            d = np.abs(held.positions[i:j, :2] - o.positions[i:j, :2])
            mask = (
                (d[:, 0] <= o.size[0] / 2)
                & (d[:, 1] <= o.size[1] / 2)
                & (held.positions[i:j, 2] <= o.positions[i:j, 2] + o.size[2] + 0.02)
            )
            for k in np.flatnonzero(mask & ~inside):
                hits[int(k)] = other
            inside |= mask
        for a, b in _runs(inside):
            if times[i + b - 1] - times[i + a] >= p.min_interaction:
                target = hits[a]
                found.append(
                    ElementaryOperator(
                        "tool_use",
                        hand,
                        float(times[i + a]),
                        float(times[i + b - 1]),
                        obj,
                        target,
                        post=(Condition("state", (target, "processed")),),
                    )
                )
    return found


def _propagate(ops: Sequence[ElementaryOperator]) -> tuple[set[Condition], dict[Condition, bool]]:
    established: dict[Condition, bool] = {}
    pre: set[Condition] = set()
    for eo in ops:
        for c in eo.pre:
            if c.atom not in established:
                pre.add(c)
        for c in eo.post:
            established[c.atom] = c.holds
    return pre, established


def segment_trace(
    trace: Trace, params: SegmentationParameters | None = None, task: str | None = None
) -> Segmentation:
    """Segment a recorded trace into EOs and build its macro operator (seed 001, III-IV).

    Each grasp-release pair of a hand gives one manipulation segment: the pick (approach moves since
    the hand's previous place, the grasp, the dis-approach lift), the basic operations while holding
    (transport moves, pouring, tool use) and the place (approach, release, dis-approach).  The
    segment is labelled ``pour_<object>_into_<target>``, ``use_<object>_on_<target>``, or, for
    transport, ``place_<object>_onto_<support>`` / ``place_<object>_at_<place>``.  Conditions are
    observed relations (on, at, in) and hand holding, set by the grasp, release and interaction EOs
    and propagated up; ``holding`` stays inside the segment (a segment is closed: hands are free at
    its start and end).
    """
    p = params or SegmentationParameters()
    times = trace.times
    points = grasp_key_points(trace, p)
    contents = {
        str(o.props["contains"]): name for name, o in trace.objects.items() if o.props.get("contains")
    }
    types = {name: o.type for name, o in trace.objects.items()}
    all_ops: list[ElementaryOperator] = []
    segments: list[ManipulationSegment] = []
    grasps: dict[str, KeyPoint] = {}
    pairs: list[tuple[KeyPoint, KeyPoint]] = []
    for kp in points:
        if kp.kind == "grasp":
            grasps[kp.hand] = kp
        else:
            pairs.append((grasps.pop(kp.hand), kp))
    held_by_hand: dict[str, list[tuple[float, float, str]]] = {h: [] for h in trace.hands}
    for g, r in pairs:
        held_by_hand[g.hand].append((g.time, r.time, g.object))
    moves = {h: elementary_moves(trace, h, p, held_by_hand[h]) for h in trace.hands}
    for h in trace.hands:
        all_ops.extend(moves[h])
    previous_end = {h: float(times[0]) for h in trace.hands}
    held_now: set[str] = set()
    # process grasps in time order so contents (what is in which container) evolve with the pours
    for g, r in sorted(pairs, key=lambda pr: pr[0].time):
        hand, obj = g.hand, g.object
        hand_moves = moves[hand]
        pos = trace.hands[hand].positions
        grasp_pos, release_pos = pos[g.index], pos[r.index]

        def near(m: ElementaryOperator, at: np.ndarray, pos: np.ndarray = pos) -> bool:
            return float(np.linalg.norm(pos[np.searchsorted(times, m.end) - 1] - at)) <= p.approach_radius

        def starts_near(m: ElementaryOperator, at: np.ndarray, pos: np.ndarray = pos) -> bool:
            return float(np.linalg.norm(pos[np.searchsorted(times, m.start)] - at)) <= p.approach_radius

        before_grasp = [m for m in hand_moves if previous_end[hand] <= m.start and m.end <= g.time + 0.05]
        holding = [m for m in hand_moves if m.start >= g.time - 0.05 and m.end <= r.time + 0.05]
        after_release = [m for m in hand_moves if m.start >= r.time - 0.05]
        disapproach = []
        for m in holding:
            if not (starts_near(m, grasp_pos) and near(m, grasp_pos)):
                break
            disapproach.append(m)
        rest = [m for m in holding if m not in disapproach]
        place_approach: list[ElementaryOperator] = []
        for m in reversed(rest):
            if near(m, release_pos) and starts_near(m, release_pos):
                place_approach.insert(0, m)
            else:
                break
        transport = [m for m in rest if m not in place_approach]
        place_disapproach = []
        for m in after_release:
            if starts_near(m, release_pos) and near(m, release_pos):
                place_disapproach.append(m)
            else:
                break
        i0 = np.searchsorted(times, g.time)
        before = _relations(trace, max(i0 - 1, 0), contents, held_now)
        grasp_eo = ElementaryOperator(
            "grasp",
            hand,
            g.time,
            disapproach[0].start if disapproach else g.time,
            obj,
            pre=tuple(sorted(_about(before, {obj}))),
            post=(
                Condition("holding", (hand, obj)),
                *(c.negated() for c in sorted(_about(before, {obj})) if c.predicate != "in"),
            ),
        )
        held_now.add(obj)
        interactions = _interactions(trace, hand, obj, g.index, r.index, contents, p)
        for eo in interactions:
            if eo.kind == "pour":
                content = dict(eo.params)["content"]
                contents[content] = eo.target or contents.get(content, obj)
        held_now.discard(obj)
        after = _relations(trace, min(r.index + 1, len(times) - 1), contents, held_now)
        support = next((c.args[1] for c in after if c.predicate == "on" and c.args[0] == obj), None)
        region = next((c.args[1] for c in after if c.predicate == "at" and c.args[0] == obj), None)
        # what the object is put on must be in place just before the release
        at_release = _relations(trace, max(r.index - 1, 0), contents, held_now | {obj})
        release_start = place_approach[-1].end if place_approach else r.time
        release_eo = ElementaryOperator(
            "release",
            hand,
            min(release_start, r.time),
            r.time,
            obj,
            pre=(
                Condition("holding", (hand, obj)),
                *sorted(_about(at_release, {support} if support else set())),
            ),
            post=(
                Condition("holding", (hand, obj)).negated(),
                *sorted(_about(after, {obj}) - {c for c in after if c.predicate == "in"}),
            ),
        )
        pick = Pick(tuple(m for m in before_grasp), grasp_eo, tuple(disapproach))
        place = Place(tuple(place_approach), release_eo, tuple(place_disapproach))
        operations = tuple(sorted([*transport, *interactions], key=lambda e: (e.start, e.end)))
        ops = sorted([*pick.operators, *operations, *place.operators], key=lambda e: (e.start, e.end))
        pre, established = _propagate(ops)
        post = {a if v else a.negated() for a, v in established.items()}
        pre = {c for c in pre if c.predicate != "holding"}
        post = {c for c in post if c.predicate != "holding"} - pre
        pour = next((e for e in interactions if e.kind == "pour"), None)
        tool = next((e for e in interactions if e.kind == "tool_use"), None)
        if pour is not None:
            label, kind, target = f"pour_{obj}_into_{pour.target}", "tool", pour.target
        elif tool is not None:
            label, kind, target = f"use_{obj}_on_{tool.target}", "tool", tool.target
        elif support is not None:
            label, kind, target = f"place_{obj}_onto_{support}", "transport", support
        elif region is not None:
            label, kind, target = f"place_{obj}_at_{region}", "transport", None
        else:
            label, kind, target = f"place_{obj}", "transport", None
        start = pick.start
        end = place.end
        path = [m for m in ops if m.kind in ("linear_move", "circular_move")]
        length = sum(float(dict(m.params).get("length", 0.0)) for m in path)
        segments.append(
            ManipulationSegment(
                label=label,
                action=label.split("_")[0],
                object=obj,
                target=target,
                kind=kind,  # type: ignore[arg-type]
                start=start,
                end=end,
                hand=hand,
                pick=pick,
                operations=operations,
                place=place,
                pre=tuple(sorted(pre)),
                post=tuple(sorted(post)),
                path_length=length,
            )
        )
        all_ops.extend([grasp_eo, *interactions, release_eo])
        previous_end[hand] = place.end
    macro = MacroOperator.from_segments(task if task is not None else trace.task, trace.name, segments, types)
    return Segmentation(tuple(points), tuple(sorted(all_ops, key=lambda e: (e.start, e.end, e.kind))), macro)


def load_macro_operator(path: Path | str, task: str = "", label_map: LabelMap | None = None) -> MacroOperator:
    """A demonstration file as a macro operator: a ``sous.trace/1`` trace is segmented, a segment
    list is read with its label map.  Raises DemonstrationError (file:line) for malformed files."""
    path = Path(path)
    if is_trace_file(path):
        return segment_trace(read_trace(path), task=task or None).macro
    return segment_list_macro(path, task, label_map)
