"""Draw a plan: its task graph (seed 000, 3.1 and Figs. 3, 17, 19) and its two-hand schedule (4.2).

The task graph joins object nodes and hand nodes through motion nodes: every functional unit draws
edges from its input nodes to its motion node and from the motion node to its output nodes, and units
connect through the nodes they share (the knife that unit ``u4`` puts in the right hand is the knife
unit ``u5`` cuts with).  :func:`graph_of` builds that graph as a ``networkx.DiGraph``;
:func:`render_task_graph` draws it left to right by time and :func:`render_schedule` draws the
schedule as a Gantt chart with one row per hand.

Drawing uses ``matplotlib.figure.Figure`` with the Agg and SVG canvases directly (no pyplot, no
global backend switch, no graphviz); the suffix of the output path chooses the format.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib
import networkx as nx
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Patch

from kb.model import FunctionalUnit, HandNode, Node, ObjectNode, Plan

__all__ = [
    "RenderError",
    "FORMATS",
    "graph_of",
    "node_label",
    "render_task_graph",
    "render_schedule",
]

FORMATS = ("png", "svg", "pdf")
"""Output formats, chosen by the suffix of the path."""

# Colours: object nodes yellow, hand nodes green, motion nodes orange (main filled, sub outlined),
# after the paper's Figs. 3 and 17.
_OBJECT = {"face": "#fff2cc", "edge": "#b58b00"}
_HAND = {"face": "#d5e8d4", "edge": "#5b8c47"}
_MAIN = {"face": "#e8743b", "edge": "#a8461a", "text": "white"}
_SUB = {"face": "white", "edge": "#e8743b", "text": "#7a2e0c"}
_EDGE = "#555555"
_KEPT = "#9a9a9a"

_FONT = 8.0  # points: node text in the task graph
_CHAR_W = 0.60 * _FONT / 72  # inches per character (DejaVu Sans, average)
_LINE_H = 1.30 * _FONT / 72  # inches per line
_PAD = 0.08  # inches around node text
_COL_GAP = 0.55  # inches between layers
_ROW_GAP = 0.22  # inches between nodes of one layer
_MARGIN = 0.45  # inches around the drawing
_MAX_PIXELS = 20000  # PNG side limit: the dpi drops for very large plans, the layout does not
_LONG_EDGE = 6  # layers: a longer edge is drawn to a repeat of its node beside the motion instead


class RenderError(ValueError):
    """A plan cannot be drawn to the path asked for (unknown format, unwritable place)."""


# --------------------------------------------------------------------------------------------------
# The task graph
# --------------------------------------------------------------------------------------------------


def node_label(node: Node) -> str:
    """The text the paper writes in a node (seed 000, Fig. 3).

    >>> node_label(ObjectNode("potato", "Potato", "cutting_board", ("cut_half",)))
    'potato\\n[cutting_board]\\n(cut_half)'
    >>> node_label(HandNode("right", "knife"))
    'right hand\\nholding knife'
    """
    if isinstance(node, HandNode):
        holding = f"holding {node.holding}" if node.holding else "empty"
        return f"{node.hand} hand\n{holding}"
    lines = [node.name, f"[{node.place}]"]
    if node.state:
        lines.append(f"({', '.join(node.state)})")
    return "\n".join(lines)


def _motion_label(unit: FunctionalUnit) -> str:
    hands = "+".join(unit.occupied) or "no hand"  # a wait: the food cools or rests by itself
    return f"{unit.motion.label}\n{unit.id} · {hands}"


def _kind(node: Node) -> str:
    return "object" if isinstance(node, ObjectNode) else "hand"


def graph_of(plan: Plan) -> nx.DiGraph:
    """The task graph of ``plan`` (seed 000, 3.1): object, hand and motion nodes joined by edges.

    Each functional unit adds the edges *input node -> motion node -> output node*.  Equal object or
    hand nodes are one graph node, so a unit's output is the next unit's input: the graph node of a
    value is the one the latest earlier unit produced (or, if none did, the value as it is at the
    start of the plan).  A node a unit both takes and gives back unchanged (the cutting board under
    the potato, the hand that stays empty) is not produced again: its one edge to the motion node is
    marked ``kept=True``.  A value that comes back after it changed (the right hand empty again after
    the knife is released) is a new graph node, so the graph is acyclic and reads in time order.

    Graph node keys are ``("motion", unit_id)`` and ``(kind, node, k)`` with ``k`` counting the
    times the value was produced.  Node attributes: ``kind`` (``object``, ``hand`` or ``motion``),
    ``label`` (the drawn text); motion nodes also have ``unit`` (the FunctionalUnit), ``unit_kind``
    (``main``/``sub``) and ``hand``; object and hand nodes have ``node`` (the model node) and
    ``produced_by`` (unit id, or None at the start).  Edge attributes: ``role`` (``input`` or
    ``output``) and ``kept``.  Units are taken in plan order (start time, then position).

    >>> from kb.model import FunctionalUnit, MotionNode
    >>> knife = ObjectNode("knife", "Knife", "right_storage")
    >>> held = ObjectNode("knife", "Knife", "right_hand")
    >>> grasp = FunctionalUnit("u1", MotionNode("Grasp"), "sub", "right", 0, 2,
    ...                        (knife, HandNode("right")), (held, HandNode("right", "knife")))
    >>> g = graph_of(Plan((grasp,), ("right",), 2.0, True, 2.0))
    >>> sorted(d["kind"] for _, d in g.nodes(data=True))
    ['hand', 'hand', 'motion', 'object', 'object']
    """
    graph = nx.DiGraph(makespan=plan.makespan, optimal=plan.optimal)
    current: dict[Node, tuple[str, Node, int]] = {}
    produced: dict[Node, int] = defaultdict(int)
    order = sorted(enumerate(plan.units), key=lambda iu: (iu[1].start, iu[0]))
    for _, unit in order:
        motion = ("motion", unit.id)
        if motion in graph:
            raise RenderError(f"plan has two units with id {unit.id!r}; unit ids must be unique")
        graph.add_node(motion, kind="motion", label=_motion_label(unit), unit=unit,
                       unit_kind=unit.kind, hand=unit.hand)
        inputs = set(unit.inputs)
        for node in dict.fromkeys(unit.inputs):
            key = current.get(node)
            if key is None:
                key = (_kind(node), node, 0)
                current[node] = key
                graph.add_node(key, kind=_kind(node), label=node_label(node), node=node, produced_by=None)
            graph.add_edge(key, motion, role="input", kept=node in unit.outputs)
        for node in dict.fromkeys(unit.outputs):
            if node in inputs:
                continue
            produced[node] += 1
            key = (_kind(node), node, produced[node])
            current[node] = key
            graph.add_node(key, kind=_kind(node), label=node_label(node), node=node, produced_by=unit.id)
            graph.add_edge(motion, key, role="output", kept=False)
    return graph


@dataclass
class _Box:
    key: Any
    label: str
    kind: str
    main: bool
    repeat: bool
    w: float
    h: float
    layer: int = 0
    x: float = 0.0
    y: float = 0.0


def _box(key: Any, data: dict[str, Any]) -> _Box:
    lines = data["label"].split("\n")
    w = max(len(line) for line in lines) * _CHAR_W + 2 * _PAD
    h = len(lines) * _LINE_H + 2 * _PAD
    return _Box(key, data["label"], data["kind"], data.get("unit_kind") == "main", "repeat_of" in data, w, h)


def _layers(graph: nx.DiGraph, plan: Plan) -> dict[Any, int]:
    """Layer of each node: motion nodes after their inputs and after the hand's previous motion."""
    layer: dict[Any, int] = {}
    last_on_hand: dict[str, int] = {}
    motions = [n for n in nx.topological_sort(graph) if graph.nodes[n]["kind"] == "motion"]
    position = {u.id: i for i, u in enumerate(plan.units)}
    motions.sort(key=lambda n: (graph.nodes[n]["unit"].start, position[n[1]]))
    for m in motions:
        unit: FunctionalUnit = graph.nodes[m]["unit"]
        preds = [layer[p] + 1 for p in graph.predecessors(m) if p in layer]
        after_hand = [last_on_hand[h] + 2 for h in unit.occupied if h in last_on_hand]
        layer[m] = max([1, *preds, *after_hand])
        for h in unit.occupied:
            last_on_hand[h] = layer[m]
        for s in graph.successors(m):
            layer[s] = layer[m] + 1
    for n in graph.nodes:
        if n not in layer:  # a node at the start of the plan: just before its first use
            layer[n] = min((layer[s] for s in graph.successors(n)), default=1) - 1
    used = sorted(set(layer.values()))
    column = {v: i for i, v in enumerate(used)}
    return {n: column[v] for n, v in layer.items()}


def _with_repeats(graph: nx.DiGraph, layer: dict[Any, int]) -> nx.DiGraph:
    """The drawing's graph: a node used far to the right of where it stands is drawn again there.

    Long edges across a big plan (the hand that stays empty through thirty units) would cross the
    whole drawing; each is replaced by a faded repeat of the node just before the motion that uses it.
    Adds to ``layer`` in place.
    """
    drawn = graph.copy()
    for a, b, data in list(graph.edges(data=True)):
        if layer[b] - layer[a] <= _LONG_EDGE or graph.nodes[b]["kind"] != "motion":
            continue
        repeat = ("repeat", a, b)
        drawn.add_node(repeat, **{**graph.nodes[a], "repeat_of": a})
        drawn.remove_edge(a, b)
        drawn.add_edge(repeat, b, **data)
        layer[repeat] = layer[b] - 1
    return drawn


def _order_layers(graph: nx.DiGraph, columns: list[list[_Box]]) -> None:
    """Order the nodes of each layer by the mean place of their neighbours (barycentre heuristic)."""
    rank: dict[Any, float] = {}

    def hand_rank(box: _Box) -> float:
        data = graph.nodes[box.key]
        if data["kind"] == "motion":
            return 0.0 if data["hand"] == "left" else 1.0
        node = data["node"]
        return 0.0 if isinstance(node, HandNode) and node.hand == "left" else 0.5

    for col in columns:
        col.sort(key=lambda b: (hand_rank(b), b.label))
        for i, b in enumerate(col):
            rank[b.key] = i / max(len(col) - 1, 1)

    def sweep(cols: list[list[_Box]], neighbours: Any) -> None:
        for col in cols:
            def centre(b: _Box) -> float:
                near = [rank[n] for n in neighbours(b.key) if n in rank]
                return sum(near) / len(near) if near else rank[b.key]

            col.sort(key=lambda b: (centre(b), hand_rank(b)))
            for i, b in enumerate(col):
                rank[b.key] = i / max(len(col) - 1, 1)

    for _ in range(2):
        sweep(columns[1:], graph.predecessors)
        sweep(list(reversed(columns[:-1])), graph.successors)
    sweep(columns[1:], graph.predecessors)


def _path(path: str | Path) -> tuple[Path, str]:
    out = Path(path)
    fmt = out.suffix.lower().lstrip(".")
    if fmt not in FORMATS:
        raise RenderError(f"{out}: cannot draw to a {out.suffix or 'suffix-less'} file; "
                          f"use one of {', '.join('.' + f for f in FORMATS)}")
    return out, fmt


def _save(fig: Figure, out: Path, fmt: str) -> Path:
    width, height = fig.get_size_inches()
    dpi = min(110.0, _MAX_PIXELS / max(width, height, 1.0))
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        # SVG keeps text as text, so the labels can be searched and read by tools.
        with matplotlib.rc_context({"svg.fonttype": "none", "svg.hashsalt": "sous"}):
            fig.savefig(out, format=fmt, dpi=dpi, facecolor="white")
    except OSError as exc:
        raise RenderError(f"{out}: cannot write the drawing: {exc.strerror or exc}") from exc
    return out


def render_task_graph(plan: Plan, path: str | Path) -> Path:
    """Draw the task graph of ``plan`` (seed 000, 3.1; the drawing of Figs. 17 and 19) to ``path``.

    Object nodes are yellow rounded boxes (name, ``[place]``, ``(state)``), hand nodes green pills
    (``right hand / holding knife``), motion nodes orange boxes with the motion label, the unit id
    and the hands: filled for main motions (from the recipe text), outlined and dashed for inserted
    sub-motions.  Layers go left to right in time: a motion node stands after its inputs and after
    the previous motion of its hand.  A grey two-headed edge is a node the unit keeps unchanged.
    The figure grows with the plan so that text keeps its size.  Returns the path written; raises
    :class:`RenderError` for an unknown suffix (use .png, .svg or .pdf) or an unwritable path.
    """
    out, fmt = _path(path)
    graph = graph_of(plan)
    layer = _layers(graph, plan)
    graph = _with_repeats(graph, layer)
    boxes = {n: _box(n, d) for n, d in graph.nodes(data=True)}
    n_cols = max(layer.values(), default=0) + 1
    columns: list[list[_Box]] = [[] for _ in range(n_cols)]
    for n, b in boxes.items():
        b.layer = layer[n]
        columns[b.layer].append(b)
    _order_layers(graph, columns)

    col_w = [max((b.w for b in col), default=0.5) for col in columns]
    col_h = [sum(b.h for b in col) + _ROW_GAP * max(len(col) - 1, 0) for col in columns]
    legend_h = 0.9
    title_h = 0.5
    width = max(sum(col_w) + _COL_GAP * (n_cols - 1) + 2 * _MARGIN, 6.0)
    body_h = max(col_h, default=1.0)
    height = max(body_h + 2 * _MARGIN + legend_h + title_h, 3.0)
    x = _MARGIN
    for c, col in enumerate(columns):
        y = legend_h + _MARGIN + (body_h + col_h[c]) / 2  # columns centred vertically
        for b in col:
            b.x = x + col_w[c] / 2
            b.y = y - b.h / 2
            y -= b.h + _ROW_GAP
        x += col_w[c] + _COL_GAP

    fig = Figure(figsize=(width, height))
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(0, width)
    ax.set_ylim(0, height)
    ax.set_axis_off()

    for a, b, data in graph.edges(data=True):
        src, dst = boxes[a], boxes[b]
        kept = data["kept"]
        start = (src.x + src.w / 2, src.y)
        end = (dst.x - dst.w / 2, dst.y)
        span = dst.layer - src.layer
        ax.add_patch(FancyArrowPatch(
            start, end, arrowstyle="<|-|>" if kept else "-|>", mutation_scale=9,
            color=_KEPT if kept else _EDGE, linewidth=0.7 if kept else 0.9,
            linestyle=(0, (3, 2)) if kept else "solid",
            connectionstyle=f"arc3,rad={0.12 if span > 1 else 0.0}", shrinkA=0, shrinkB=0, zorder=1,
        ))

    for b in boxes.values():
        if b.kind == "motion":
            style = _MAIN if b.main else _SUB
            boxstyle, face, edge, text = "square,pad=0", style["face"], style["edge"], style["text"]
            lw, ls = (1.4, "solid") if b.main else (1.4, (0, (4, 2)))
        elif b.kind == "hand":
            boxstyle, face, edge, text = f"round,pad=0,rounding_size={b.h / 2:.3f}", *_HAND.values(), "black"
            lw, ls = 1.0, "solid"
        else:
            boxstyle, face, edge, text = "round,pad=0,rounding_size=0.08", *_OBJECT.values(), "black"
            lw, ls = 1.0, "solid"
        if b.repeat:
            ls, text = (0, (1, 1.5)), "#555555"
        ax.add_patch(FancyBboxPatch((b.x - b.w / 2, b.y - b.h / 2), b.w, b.h, boxstyle=boxstyle,
                                    facecolor=face, edgecolor=edge, linewidth=lw, linestyle=ls, zorder=2,
                                    alpha=0.55 if b.repeat else 1.0))
        ax.text(b.x, b.y, b.label, ha="center", va="center", fontsize=_FONT, color=text,
                fontweight="bold" if b.kind == "motion" and b.main else "normal",
                linespacing=1.15, zorder=3)

    handles = [
        Patch(facecolor=_OBJECT["face"], edgecolor=_OBJECT["edge"], label="object node: name [place] (state)"),
        Patch(facecolor=_HAND["face"], edgecolor=_HAND["edge"], label="hand node"),
        Patch(facecolor=_MAIN["face"], edgecolor=_MAIN["edge"], label="main motion (recipe text)"),
        Patch(facecolor=_SUB["face"], edgecolor=_SUB["edge"], linestyle="--", label="sub-motion (inserted)"),
        Line2D([], [], color=_KEPT, linestyle="--", marker=">", markersize=4, label="kept unchanged"),
    ]
    if any(b.repeat for b in boxes.values()):
        handles.append(Patch(facecolor=_OBJECT["face"], edgecolor=_OBJECT["edge"], alpha=0.55, linestyle=":",
                             label="node repeated beside a later use"))
    ax.legend(handles=handles, loc="lower left", ncols=len(handles), fontsize=_FONT, frameon=False,
              bbox_to_anchor=(_MARGIN / width, 0.15 / height))
    ax.text(_MARGIN, height - title_h / 2 - 0.1, _title(plan, "task graph"), ha="left", va="center",
            fontsize=_FONT + 3)
    return _save(fig, out, fmt)


def _title(plan: Plan, what: str) -> str:
    name = (plan.recipe or plan.scene or "plan").strip().rstrip(".")
    if len(name) > 90:
        name = name[:89].rstrip() + "…"
    name = f"“{name}”" if plan.recipe else name
    if plan.optimal:
        proof = "optimal"
    else:
        proof = f"not proven optimal, lower bound {plan.lower_bound:g} s"
    main, sub = len(plan.main_units), len(plan.sub_units)
    return f"{name} — {what} ({main} main + {sub} sub units; makespan {plan.makespan:g} s, {proof})"


# --------------------------------------------------------------------------------------------------
# The schedule
# --------------------------------------------------------------------------------------------------


def _main_object(unit: FunctionalUnit) -> str:
    return unit.objects[0] if unit.objects else ""


def render_schedule(plan: Plan, path: str | Path) -> Path:
    """Draw the two-hand schedule of ``plan`` as a Gantt chart (seed 000, 4.2) to ``path``.

    One row per hand of ``plan.hands``; one bar per unit from its start to its end, labelled with
    the motion label, the main object and the unit id; main units orange, sub-units blue.  A unit
    that occupies two hands (stir-frying holds the pan with the other hand) draws a bar on both
    rows, the supporting hand's bar hatched; units that take no hand (the food cools or rests)
    are drawn on a row of their own, below the hands'.  The x axis is seconds; a red line marks the makespan;
    the title gives the makespan and whether it is proven optimal.  Returns the path written;
    raises :class:`RenderError` for an unknown suffix, an unwritable path, or a unit on a hand the
    plan does not have.
    """
    out, fmt = _path(path)
    hands = list(plan.hands) or sorted({h for u in plan.units for h in u.occupied})
    row = {h: i for i, h in enumerate(hands)}
    waits = any(not u.occupied for u in plan.units)
    rows = [f"{h} hand" for h in hands] + (["waits"] if waits else [])
    end = max([plan.makespan, *(u.end for u in plan.units)], default=1.0) or 1.0
    durations = [u.duration for u in plan.units if u.duration > 0]
    # Scale time so the shortest bar is about an inch wide, within sensible figure widths (a wait
    # of minutes beside units of seconds would otherwise make it metres wide).
    per_second = min(max(0.9 / min(durations, default=1.0), 8.0 / end), 40.0 / end)
    left_in, right_in, bottom_in, top_in = 1.1, 1.0, 1.3, 0.8
    row_h = 1.0
    width = end * 1.02 * per_second + left_in + right_in
    height = len(rows) * row_h + bottom_in + top_in

    fig = Figure(figsize=(width, height))
    ax = fig.add_axes((left_in / width, bottom_in / height, 1 - (left_in + right_in) / width,
                       1 - (bottom_in + top_in) / height))
    colours = {"main": ("#e8743b", "#a8461a"), "sub": ("#6fa8dc", "#2f5f8a")}
    for unit in plan.units:
        for i, hand in enumerate(unit.occupied or (None,)):  # None: the row of the waits
            if hand is not None and hand not in row:
                raise RenderError(f"unit {unit.id} uses hand {hand!r}, which the plan does not have "
                                  f"(hands: {', '.join(hands)})")
            face, edge = colours[unit.kind]
            support = i > 0
            y = len(hands) if hand is None else row[hand]
            ax.barh(y, unit.duration, left=unit.start, height=0.7,
                    color="white" if support else face, edgecolor=edge,
                    hatch="///" if support else None, linewidth=1.0)
            if support:
                label = f"{unit.motion.label}\n(holds for {unit.id})"
            else:
                label = f"{unit.motion.label}\n{_main_object(unit)}\n{unit.id}"
            bar_in = unit.duration * per_second
            text_in = max(len(s) for s in label.split("\n")) * 0.6 * 7 / 72
            ax.text(unit.start + unit.duration / 2, y, label, ha="center", va="center",
                    fontsize=7, rotation=90 if text_in > bar_in else 0, clip_on=False,
                    bbox={"facecolor": "white", "alpha": 0.7, "edgecolor": "none", "pad": 0.5}
                    if support else None)
    ax.axvline(plan.makespan, color="#c00000", linewidth=1.2, linestyle="--")
    ax.text(plan.makespan, -0.62, f"makespan {plan.makespan:g} s", color="#c00000", fontsize=8,
            va="bottom", ha="center", clip_on=False)
    ax.set_yticks(range(len(rows)), rows)
    ax.set_ylim(len(rows) - 0.4, -0.6)
    ax.set_xlim(0, end * 1.02)
    ax.set_xlabel("time [s]")
    ax.grid(axis="x", color="#dddddd", linewidth=0.6)
    ax.set_axisbelow(True)
    fig.legend(handles=[
        Patch(facecolor=colours["main"][0], edgecolor=colours["main"][1], label="main unit"),
        Patch(facecolor=colours["sub"][0], edgecolor=colours["sub"][1], label="sub unit (inserted)"),
        Patch(facecolor="white", edgecolor="#555555", hatch="///", label="other hand holds (support)"),
    ], loc="lower left", bbox_to_anchor=(left_in / width, 0.05), ncols=3, fontsize=8, frameon=False)
    fig.text(left_in / width, 1 - 0.3 / height, _title(plan, "schedule"), fontsize=10, ha="left", va="center")
    return _save(fig, out, fmt)
