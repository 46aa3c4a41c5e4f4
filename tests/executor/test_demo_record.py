"""Demonstrations recorded in the PyBullet world segment into the demonstrator's hierarchy (seed 001, III-IV)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from executor.cli import main
from executor.demo_record import record_pouring, record_table_setting
from kb.demonstration import read_trace, write_trace
from kb.macro import Condition
from reasoner.precedence import learn_precedence_graph
from reasoner.segmentation import load_macro_operator, segment_trace

ORDERS = [("plate", "saucer", "cup"), ("saucer", "plate", "cup"), ("saucer", "cup", "plate")]


@pytest.fixture(scope="module")
def recordings():
    """One recorded table setting per order (seeds 0, 1, 2)."""
    return {order: record_table_setting(order, seed=seed) for seed, order in enumerate(ORDERS)}


@pytest.fixture(scope="module")
def table_recording(recordings):
    return recordings[ORDERS[0]]


@pytest.fixture(scope="module")
def pour_recording():
    return record_pouring(seed=0)


def _check_against_record(trace, record):
    """Every grasp/release within 0.1 s of the record; every segment's label, object, target right."""
    result = segment_trace(trace)
    assert [(k.hand, k.kind, k.object) for k in result.key_points] == [
        (e.hand, e.kind, e.object) for e in record.events
    ]
    for k, e in zip(result.key_points, record.events, strict=True):
        assert abs(k.time - e.time) <= 0.1, (k, e)
    segments = result.macro.segments
    assert [(s.label, s.object, s.target, s.hand) for s in segments] == [
        (r.label, r.object, r.target, r.hand) for r in record.segments
    ]
    for s, r in zip(segments, record.segments, strict=True):
        # the hierarchy of section IV: pick (approach, grasp, dis-approach) ... place (.., release, ..)
        assert s.pick.grasp.kind == "grasp" and s.place.release.kind == "release"
        assert s.pick.approach and s.pick.disapproach and s.place.approach and s.place.disapproach
        grasp, release = (e for e in record.events if e.object == s.object)
        assert abs(s.pick.grasp.start - grasp.time) <= 0.1 and abs(s.place.release.end - release.time) <= 0.1
        assert r.start - 0.3 <= s.start and s.end <= r.end + 0.3
    return result


def test_recorded_table_setting_segments_into_the_demonstrators_hierarchy(table_recording):
    trace, record = table_recording
    assert trace.rate == 60.0 and set(trace.objects) == {"plate", "saucer", "cup"}
    result = _check_against_record(trace, record)
    cup = next(s for s in result.macro.segments if s.object == "cup")
    assert Condition("at", ("saucer", "setting")) in cup.pre
    assert Condition("on", ("cup", "saucer")) in cup.post


@pytest.mark.parametrize("order", ORDERS[1:])
def test_other_orders_and_seeds_segment_right_after_a_file_round_trip(order, recordings, tmp_path):
    trace, record = recordings[order]
    path = tmp_path / "demo.jsonl"
    write_trace(trace, path)
    again = read_trace(path)
    assert len(again.times) == len(trace.times)
    result = _check_against_record(again, record)
    assert [s.object for s in result.macro.segments] == list(order)


def test_fig4_from_recorded_demonstrations_gives_saucer_before_cup_only(recordings, tmp_path):
    """Seed 001, Fig. 4: three recorded orders leave only the saucer-before-cup precedence."""
    macros = []
    for i, order in enumerate(ORDERS):
        path = tmp_path / f"demo{i + 1}.jsonl"
        write_trace(recordings[order][0], path)
        macros.append(load_macro_operator(path, "set table"))
    assert learn_precedence_graph(macros).reduced == [("place_saucer_at_setting", "place_cup_onto_saucer")]


def test_physics_objects_are_lifted_by_the_grasp_and_settle_when_released(table_recording):
    trace, record = table_recording
    times, force = trace.times, trace.hands["right"].force
    supports = {"plate": 0.0, "saucer": 0.0, "cup": trace.objects["saucer"].size[2]}
    for obj, support in supports.items():
        grasp, release = (e for e in record.events if e.object == obj)
        z = trace.objects[obj].positions[:, 2]
        before, during = times < grasp.time - 0.05, (times > grasp.time + 0.6) & (times < release.time - 0.6)
        after = times > release.time + 0.3
        # resting on the table before the grasp, carried well above it while held
        assert np.all(np.abs(z[before] - z[0]) < 0.003)
        assert np.all(z[during] > z[0] + 0.05)
        # released a few millimetres above its support, it falls onto it and stays there, upright
        i = int(np.searchsorted(times, release.time))
        assert z[i - 2] > z[-1] + 0.002
        assert np.all(np.abs(z[after] - support) < 0.003)
        assert np.ptp(trace.objects[obj].positions[after], axis=0).max() < 0.003
        assert np.abs(trace.objects[obj].quaternions[-1, 3]) > 0.999
        # tactile force (contact points of the fingers) only while touching
        assert np.all(force[(times > grasp.time + 0.05) & (times < release.time - 0.05)] > 1.0)
    holds = [(g.time, r.time) for g, r in zip(record.events[::2], record.events[1::2], strict=True)]
    free = np.ones(len(times), dtype=bool)
    for t0, t1 in holds:
        free &= (times < t0 - 0.02) | (times > t1 + 0.02)
    assert np.all(force[free] == 0.0)


def test_recorded_pouring_is_a_pour_segment_with_the_tilt_over_the_glass(pour_recording):
    trace, record = pour_recording
    result = _check_against_record(trace, record)
    (segment,) = result.macro.segments
    (pour,) = [e for e in segment.operations if e.kind == "pour"]
    t0, t1, obj, target = record.pours[0]
    assert (pour.object, pour.target) == (obj, target) == ("bottle", "glass")
    assert abs(pour.start - t0) < 0.6 and abs(pour.end - t1) < 0.6
    assert Condition("in", ("water", "glass")) in result.macro.post
    assert segment.kind == "tool"
    # the bottle is put back where it stood, upright; the glass never moved
    bottle, glass = trace.objects["bottle"], trace.objects["glass"]
    assert np.linalg.norm(bottle.positions[-1][:2] - bottle.positions[0][:2]) < 0.01
    assert np.abs(bottle.quaternions[-1, 3]) > 0.999
    assert np.ptp(glass.positions, axis=0).max() < 0.003


@pytest.mark.parametrize("which", ["table", "pour"])
def test_paths_split_into_the_demonstrators_linear_and_circular_moves(which, table_recording, pour_recording):
    trace, record = table_recording if which == "table" else pour_recording
    moves = [e for e in segment_trace(trace).operators if e.kind.endswith("_move")]
    assert {m.kind for m in record.moves} == {"linear_move", "circular_move"}
    for m in record.moves:
        overlap = {e: min(e.end, m.end) - max(e.start, m.start) for e in moves if e.hand == m.hand}
        best = max(overlap, key=lambda e: overlap[e])
        assert overlap[best] > 0 and best.kind == m.kind, (m, best)


def test_cup_before_saucer_is_refused():
    with pytest.raises(ValueError, match="saucer must be placed before the cup"):
        record_table_setting(("cup", "saucer", "plate"))


def test_cli_records_and_segments_a_pouring_demonstration(tmp_path, capsys):
    out, truth = tmp_path / "pour.jsonl", tmp_path / "truth.json"
    assert main(["demo", "record", "pour", "--out", str(out), "--seed", "3", "--truth", str(truth)]) == 0
    frames = len(out.read_text(encoding="utf-8").splitlines()) - 1
    assert f"{frames} frames at 60 Hz, 1 segments, 2 grasp/release events" in capsys.readouterr().out
    record = json.loads(truth.read_text(encoding="utf-8"))
    assert [s["label"] for s in record["segments"]] == ["pour_bottle_into_glass"]
    assert main(["demo", "segment", str(out), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [s["label"] for s in data["segments"]] == ["pour_bottle_into_glass"]
    for k, e in zip(data["key_points"], record["events"], strict=True):
        assert (k["kind"], k["object"]) == (e["kind"], e["object"]) and abs(k["time"] - e["time"]) <= 0.1
