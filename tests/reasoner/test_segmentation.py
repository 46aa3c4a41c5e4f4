"""Segmentation of recorded traces against the scripted demonstrator's own record (seed 001, III-IV)."""

from __future__ import annotations

import itertools

import pytest

from kb.demonstration import demonstrate_pouring, demonstrate_table_setting, write_trace
from kb.macro import Condition
from reasoner.precedence import integrate, learn_precedence_graph
from reasoner.segmentation import segment_trace

ORDERS = [("plate", "saucer", "cup"), ("saucer", "plate", "cup"), ("saucer", "cup", "plate")]


def _check_against_record(trace, record):
    result = segment_trace(trace)
    found = [(k.hand, k.kind, k.object) for k in result.key_points]
    assert found == [(e.hand, e.kind, e.object) for e in record.events]
    for k, e in zip(result.key_points, record.events, strict=True):
        assert abs(k.time - e.time) <= 0.1
    # two hands may start their segments at the same moment: compare as sets
    assert sorted((s.label, s.object, s.target, s.hand) for s in result.macro.segments) == sorted(
        (r.label, r.object, r.target, r.hand) for r in record.segments
    )
    return result


@pytest.mark.parametrize(
    ("order", "seed", "two_hands"), list(itertools.product(ORDERS, (0, 1), (False, True)))
)
def test_table_setting_grasps_releases_and_segments_are_recovered(order, seed, two_hands):
    trace, record = demonstrate_table_setting(
        order, seed=seed, hands={"saucer": "left"} if two_hands else None
    )
    result = _check_against_record(trace, record)
    cup = next(s for s in result.macro.segments if s.object == "cup")
    # the cup's segment needs the saucer in place (release EO pre) and puts the cup on it (Fig. 3)
    assert Condition("at", ("saucer", "setting")) in cup.pre
    assert Condition("on", ("cup", "saucer")) in cup.post
    assert [e.kind for e in (cup.pick.grasp, cup.place.release)] == ["grasp", "release"]
    assert cup.pick.approach and cup.pick.disapproach and cup.place.approach and cup.place.disapproach


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_pouring_is_detected_as_an_interaction_during_the_grasp(seed):
    trace, record = demonstrate_pouring(seed=seed)
    result = _check_against_record(trace, record)
    (segment,) = result.macro.segments
    (pour,) = [e for e in segment.operations if e.kind == "pour"]
    (t0, t1, obj, target) = record.pours[0]
    assert (pour.object, pour.target) == (obj, target)
    assert abs(pour.start - t0) < 0.5 and abs(pour.end - t1) < 0.5
    assert Condition("in", ("water", "glass")) in result.macro.post
    assert Condition("in", ("water", "bottle")) in result.macro.pre
    assert segment.kind == "tool"


def test_moves_are_split_into_the_demonstrators_linear_and_circular_moves():
    trace, record = demonstrate_table_setting(ORDERS[0], seed=5)
    result = segment_trace(trace)
    moves = [e for e in result.operators if e.kind.endswith("_move")]
    for m in record.moves:
        overlapping = [e for e in moves if e.hand == m.hand and min(e.end, m.end) - max(e.start, m.start) > 0]
        best = max(overlapping, key=lambda e: min(e.end, m.end) - max(e.start, m.start))
        assert best.kind == m.kind, (m, best)


def test_fig4_from_recorded_traces_gives_saucer_before_cup_only(tmp_path):
    macros = []
    for i, order in enumerate(ORDERS):
        trace, _ = demonstrate_table_setting(order, seed=10 + i)
        path = tmp_path / f"demo{i + 1}.jsonl"
        write_trace(trace, path)
        from reasoner.segmentation import load_macro_operator

        macros.append(load_macro_operator(path, "set table"))
    assert learn_precedence_graph(macros).reduced == [("place_saucer_at_setting", "place_cup_onto_saucer")]
    from kb.macro import TaskLibrary

    library = TaskLibrary()
    assert [integrate(library, m).kind for m in macros] == ["new_task", "alternative", "alternative"]


def test_two_hand_demonstration_is_serialised_with_separate_pick_and_place():
    """Seed 001, VI: with both hands at once the closed segments overlap; picks and places do not."""
    trace, record = demonstrate_table_setting(ORDERS[0], seed=3, hands={"saucer": "left"})
    result = _check_against_record(trace, record)
    saucer, cup = "place_saucer_at_setting", "place_cup_onto_saucer"
    whole = learn_precedence_graph([result.macro])
    assert (saucer, cup) not in whole.precedences
    split = learn_precedence_graph([result.macro], granularity="pick_place")
    assert (f"{saucer}/place", f"{cup}/place") in split.precedences
    assert (f"{cup}/pick", f"{cup}/place") in split.precedences
