"""Drawing plans: the task graph of seed 000, Fig. 17 and the two-hand schedule (section 4.2)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import matplotlib.image as mpimg
import networkx as nx
import pytest

from kb.model import FunctionalUnit, HandNode, InsertedFor, MotionNode, ObjectNode, Plan
from kb.render import RenderError, graph_of, node_label, render_schedule, render_task_graph
from tests.fixtures.generated_plans import generated_plan

SVG = "{http://www.w3.org/2000/svg}"


def _o(name: str, type_: str, place: str, *state: str) -> ObjectNode:
    return ObjectNode(name, type_, place, tuple(sorted(state)))


BOARD_LS = _o("cutting_board", "CuttingBoard", "left_storage")
BOARD_WS = _o("cutting_board", "CuttingBoard", "work_space")
BOWL_RS = _o("bowl", "Bowl", "right_storage")
BOWL_WS = _o("bowl", "Bowl", "work_space")
POTATO_LS = _o("potato", "Potato", "left_storage", "whole")
POTATO_CB = _o("potato", "Potato", "cutting_board", "whole")
POTATO_HALF = _o("potato", "Potato", "cutting_board", "cut_half")
POTATO_BOWL = _o("potato", "Potato", "bowl", "cut_half")
KNIFE_RS = _o("knife", "Knife", "right_storage", "clean")
KNIFE_HELD = _o("knife", "Knife", "right_hand", "clean")
KNIFE_DIRTY = _o("knife", "Knife", "right_hand", "dirty")
KNIFE_BACK = _o("knife", "Knife", "right_storage", "dirty")
LEFT, RIGHT, RIGHT_KNIFE = HandNode("left"), HandNode("right"), HandNode("right", "knife")


def _unit(uid: str, motion: MotionNode, kind: str, hand: str, start: float, end: float,
          inputs: tuple, outputs: tuple, hands: tuple[str, ...] = ()) -> FunctionalUnit:
    inserted = InsertedFor("u5", outputs[0], "needed by cut(half)") if kind == "sub" else None
    return FunctionalUnit(uid, motion, kind, hand, start, end, inputs, outputs,  # type: ignore[arg-type]
                          hands=hands or (hand,), inserted_for=inserted)


def potato_plan() -> Plan:
    """Seed 000, Fig. 17: "Cut potatoes into half and pour them into a bowl", five inserted sub-units."""
    pick = MotionNode("PickAndPlace")
    units = (
        _unit("u1", pick, "sub", "left", 0, 4, (BOARD_LS, LEFT), (BOARD_WS, LEFT)),
        _unit("u2", pick, "sub", "right", 0, 4, (BOWL_RS, RIGHT), (BOWL_WS, RIGHT)),
        _unit("u3", pick, "sub", "left", 4, 8, (POTATO_LS, BOARD_WS, LEFT), (POTATO_CB, BOARD_WS, LEFT)),
        _unit("u4", MotionNode("Grasp"), "sub", "right", 4, 6, (KNIFE_RS, RIGHT), (KNIFE_HELD, RIGHT_KNIFE)),
        _unit("u5", MotionNode("Cut", (("manner", "half"),)), "main", "right", 8, 14,
              (POTATO_CB, BOARD_WS, KNIFE_HELD, RIGHT_KNIFE), (POTATO_HALF, BOARD_WS, KNIFE_DIRTY, RIGHT_KNIFE)),
        _unit("u6", MotionNode("Pour"), "main", "left", 14, 19,
              (POTATO_HALF, BOARD_WS, BOWL_WS, LEFT), (POTATO_BOWL, BOARD_WS, BOWL_WS, LEFT)),
        _unit("u7", MotionNode("Release"), "sub", "right", 14, 16, (KNIFE_DIRTY, RIGHT_KNIFE), (KNIFE_BACK, RIGHT)),
    )
    return Plan(units, ("left", "right"), 19.0, True, 19.0,
                recipe="Cut potatoes into half and pour them into a bowl.")


def stir_fry_plan() -> Plan:
    """Seed 000, Fig. 19 in short: the right hand stir-fries while the left hand holds the pan."""
    pan = _o("frying_pan", "FryingPan", "stove")
    pork, fried = _o("pork", "Pork", "frying_pan", "raw"), _o("pork", "Pork", "frying_pan", "stir_fried")
    spatula_rs = _o("spatula", "Spatula", "right_storage", "clean")
    spatula = _o("spatula", "Spatula", "right_hand", "clean")
    spatula_dirty = _o("spatula", "Spatula", "right_hand", "dirty")
    spatula_hand = HandNode("right", "spatula")
    units = (
        _unit("u1", MotionNode("Grasp"), "sub", "right", 0, 2, (spatula_rs, RIGHT), (spatula, spatula_hand)),
        _unit("u2", MotionNode("StirFry"), "main", "right", 2, 12,
              (pork, pan, spatula, spatula_hand, LEFT), (fried, pan, spatula_dirty, spatula_hand, LEFT),
              hands=("right", "left")),
    )
    return Plan(units, ("left", "right"), 12.0, False, 10.0, recipe="Fry pork.")


def test_node_labels_are_the_papers_fig3_text() -> None:
    assert node_label(POTATO_HALF) == "potato\n[cutting_board]\n(cut_half)"
    assert node_label(BOWL_WS) == "bowl\n[work_space]"
    assert node_label(RIGHT_KNIFE) == "right hand\nholding knife"
    assert node_label(RIGHT) == "right hand\nempty"


def test_fig17_graph_has_the_papers_nodes() -> None:
    graph = graph_of(potato_plan())
    kinds = Counter(data["kind"] for _, data in graph.nodes(data=True))
    # 12 object configurations; hands: left empty, right empty, right holding knife, and right empty
    # again after the release (a value that comes back after changing is a new node: the graph is a DAG).
    assert kinds == {"object": 12, "hand": 4, "motion": 7}
    objects = {data["node"] for _, data in graph.nodes(data=True) if data["kind"] == "object"}
    assert objects == {BOARD_LS, BOARD_WS, BOWL_RS, BOWL_WS, POTATO_LS, POTATO_CB, POTATO_HALF, POTATO_BOWL,
                       KNIFE_RS, KNIFE_HELD, KNIFE_DIRTY, KNIFE_BACK}
    assert nx.is_directed_acyclic_graph(graph)
    motions = {key[1]: data["label"] for key, data in graph.nodes(data=True) if data["kind"] == "motion"}
    assert motions["u5"] == "Cut(half)\nu5 · right"
    assert sorted(motions) == [f"u{i}" for i in range(1, 8)]


def test_units_connect_through_shared_nodes() -> None:
    graph = graph_of(potato_plan())
    cut = ("motion", "u5")
    preds = {graph.nodes[p]["node"]: p for p in graph.predecessors(cut)}
    assert set(preds) == {POTATO_CB, BOARD_WS, KNIFE_HELD, RIGHT_KNIFE}
    # The knife in the right hand that Cut(half) uses is the node Grasp (u4) produced.
    assert graph.nodes[preds[RIGHT_KNIFE]]["produced_by"] == "u4"
    assert graph.has_edge(("motion", "u4"), preds[RIGHT_KNIFE])
    assert graph.has_edge(("motion", "u4"), preds[KNIFE_HELD])
    # The board on the work space comes from u1 and is kept (input and output) by u3, u5 and u6.
    board = preds[BOARD_WS]
    assert graph.nodes[board]["produced_by"] == "u1"
    assert sorted(m[1] for m in graph.successors(board)) == ["u3", "u5", "u6"]
    assert all(graph.edges[board, m]["kept"] for m in graph.successors(board))
    # Pour takes the halves Cut(half) made.
    half = next(n for n in graph.nodes if graph.nodes[n].get("node") == POTATO_HALF)
    assert list(graph.predecessors(half)) == [cut]
    assert list(graph.successors(half)) == [("motion", "u6")]


def test_render_task_graph_png_and_svg(tmp_path: Path) -> None:
    plan = potato_plan()
    png = render_task_graph(plan, tmp_path / "graph.png")
    assert png == tmp_path / "graph.png"
    image = mpimg.imread(png)
    height, width = image.shape[:2]
    assert width > 200 and height > 200
    assert width > height  # layered left to right in time
    svg = render_task_graph(plan, tmp_path / "graph.svg")
    texts = "\n".join(t for t, _ in _svg_texts(svg))
    for label in ("Cut(half)", "Pour", "Grasp", "Release", "PickAndPlace", "holding knife", "(cut_half)",
                  "main motion", "sub-motion"):
        assert label in texts


def _svg_texts(path: Path) -> list[tuple[str, float]]:
    """Every text of an SVG drawing with its y position (matplotlib writes one <text> per line)."""
    out = []
    for t in ET.parse(path).getroot().iter(f"{SVG}text"):
        match = re.search(r"translate\(([-\d.]+) ([-\d.]+)\)", t.get("transform", ""))
        out.append(("".join(t.itertext()), float(match.group(2)) if match else float("nan")))
    return out


def _svg_width(path: Path) -> float:
    return float(ET.parse(path).getroot().get("width", "0").removesuffix("pt"))


def test_render_task_graph_of_sixty_units_scales(tmp_path: Path) -> None:
    plan = generated_plan(60, seed=1)
    small = render_task_graph(potato_plan(), tmp_path / "small.svg")
    big = render_task_graph(plan, tmp_path / "big.svg")
    assert _svg_width(big) > 4 * _svg_width(small)  # the figure grows, the text does not shrink
    texts = {t for t, _ in _svg_texts(big)}
    assert {f"{u.id} · {'+'.join(u.hands)}" for u in plan.units} <= texts


def test_render_schedule_draws_both_hands(tmp_path: Path) -> None:
    plan = potato_plan()
    texts = _svg_texts(render_schedule(plan, tmp_path / "schedule.svg"))
    lines = [t for t, _ in texts]
    row_of: dict[str, float] = {}
    for unit in plan.units:
        # Each bar's label: motion label, main object, unit id, one line each.
        i = lines.index(unit.id)
        assert lines[i - 2:i] == [unit.motion.label, unit.objects[0]]
        row_of[unit.id] = round(texts[i][1])
    left = {row_of[u.id] for u in plan.units if u.hand == "left"}
    right = {row_of[u.id] for u in plan.units if u.hand == "right"}
    assert len(left) == 1 and len(right) == 1 and left != right  # one row per hand
    joined = "\n".join(lines)
    assert "left hand" in joined and "right hand" in joined
    assert "makespan 19 s" in joined and "optimal" in joined
    image = mpimg.imread(render_schedule(plan, tmp_path / "schedule.png"))
    assert image.shape[1] > 200 and image.shape[0] > 200


def test_render_schedule_two_hand_unit_on_both_rows(tmp_path: Path) -> None:
    svg = render_schedule(stir_fry_plan(), tmp_path / "fry.svg")
    texts = _svg_texts(svg)
    joined = "\n".join(t for t, _ in texts)
    support = next(y for t, y in texts if t == "(holds for u2)")
    main = next(y for t, y in texts if t == "u2")
    assert abs(support - main) > 20  # the left hand's hatched support bar is on the other row
    assert "holds for u2" in joined  # the left hand's hatched support bar
    assert joined.count("StirFry") == 2
    assert "not proven optimal, lower bound 10 s" in joined


def test_unknown_suffix_is_a_user_error(tmp_path: Path) -> None:
    with pytest.raises(RenderError, match=r"\.gif"):
        render_task_graph(potato_plan(), tmp_path / "graph.gif")
