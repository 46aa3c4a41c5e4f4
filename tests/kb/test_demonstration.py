"""Demonstrations as data (seed 001, III): label parsing, segment lists, traces, the task library."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kb.demonstration import (
    DemonstrationError,
    SegmentLabel,
    demonstrate_pouring,
    label_map_for,
    load_label_map,
    parse_label,
    read_segment_list,
    read_trace,
    segment_list_macro,
    write_trace,
)
from kb.macro import (
    Condition,
    MacroOperator,
    ManipulationSegment,
    TaskGraph,
    TaskLibrary,
    propagate_conditions,
)

DATA = Path(__file__).resolve().parents[2] / "../shared/data"


def _tsv(tmp_path: Path, rows: list[str], name: str = "demo.tsv") -> Path:
    path = tmp_path / name
    path.write_text("\n".join(["label\tstart_frame\tend_frame", *rows]) + "\n", encoding="utf-8")
    return path


@pytest.mark.parametrize(
    ("label", "dataset", "expected"),
    [
        ("cut_tomato", "50salads", SegmentLabel("cut", "tomato")),
        ("place_tomato_into_bowl", "50salads", SegmentLabel("place", "tomato", "bowl", "in")),
        ("serve_salad_onto_plate", "50salads", SegmentLabel("serve", "salad", "plate", "on")),
        ("add_oil", "50salads", SegmentLabel("add", "oil")),
        ("take_plate", "breakfast", SegmentLabel("take", "plate")),
        ("pour_milk", "breakfast", SegmentLabel("pour", "milk")),
        ("put_egg2plate", "breakfast", SegmentLabel("put", "egg", "plate", "in")),
        ("pour_dough2pan", "breakfast", SegmentLabel("pour", "dough", "pan", "in")),
        # odd labels come from the dataset's override map (kb/labels/breakfast.yaml), not from code
        ("put_toppingOnTop", "breakfast", SegmentLabel("put", "topping", "bun", "on")),
        ("add_saltnpepper", "breakfast", SegmentLabel("add", "salt_and_pepper")),
    ],
)
def test_labels_parse_verb_object_preposition_target(label, dataset, expected):
    assert parse_label(label, load_label_map(dataset)) == expected


def test_label_map_is_found_from_the_dataset_folder(tmp_path):
    assert label_map_for(tmp_path / "breakfast" / "coffee" / "P03.tsv").fps == 15
    assert label_map_for(tmp_path / "50salads" / "rgb-01-1.tsv").dataset == "50salads"
    assert label_map_for(tmp_path / "elsewhere.tsv").dataset == "default"


def test_segment_list_drops_background_and_converts_frames_to_seconds(tmp_path):
    path = _tsv(tmp_path, ["SIL\t0\t29", "take_cup\t30\t89", "pour_coffee\t90\t149", "SIL\t150\t200"])
    macro = segment_list_macro(path, "coffee")
    assert [s.label for s in macro.segments] == ["take_cup", "pour_coffee"]
    assert (macro.segments[0].start, macro.segments[0].end) == (
        1.0,
        3.0,
    )  # default map: 30 fps, end inclusive
    assert macro.segments[1].post == (Condition("done", ("pour", "coffee")),)
    assert macro.pre == (Condition("available", ("coffee",)), Condition("available", ("cup",)))


def test_real_50salads_file_reads_with_its_label_map():
    path = DATA / "50salads" / "rgb-01-1.tsv"
    if not path.exists():
        pytest.skip(f"real data not present at {path}")
    rows = read_segment_list(path)
    macro = segment_list_macro(path, "salad")
    assert len(macro.segments) == len([r for r in rows if r.label not in ("action_start", "action_end")])
    assert macro.segments[0].start == rows[1].start_frame / 30
    assert Condition("in", ("tomato", "bowl")) in macro.post
    assert Condition("state", ("tomato", "cut")) in macro.post


@pytest.mark.parametrize(
    ("rows", "line", "words"),
    [
        (["cut_tomato\t0"], 2, "expected 3 fields"),
        (["cut_tomato\t0\tten"], 2, "frames must be integers"),
        (["cut_tomato\t10\t5"], 2, r"ends \(frame 5\) before it starts"),
        (["cut_tomato\t0\t10", "place_tomato_into_bowl\t5\t20"], 3, "time order"),
    ],
)
def test_malformed_segment_lists_name_file_and_line(tmp_path, rows, line, words):
    path = _tsv(tmp_path, rows)
    with pytest.raises(DemonstrationError, match=words) as info:
        read_segment_list(path)
    assert info.value.line == line
    assert str(info.value).startswith(f"{path}:{line}:")


def test_wrong_header_and_unknown_label(tmp_path):
    bad = tmp_path / "bad.tsv"
    bad.write_text("name\tfrom\tto\ncut\t0\t1\n", encoding="utf-8")
    with pytest.raises(DemonstrationError, match=r"bad.tsv:1: expected the header"):
        read_segment_list(bad)
    (tmp_path / "labels.txt").write_text("1 cut_tomato\n2 SIL\n", encoding="utf-8")
    path = _tsv(tmp_path, ["SIL\t0\t3", "cut_potato\t4\t9"])
    with pytest.raises(DemonstrationError, match=r"demo.tsv:3: label 'cut_potato' is not in the dataset"):
        read_segment_list(path)


def test_cli_reports_malformed_demonstration_with_exit_2(tmp_path, capsys):
    from executor.cli import main

    path = _tsv(tmp_path, ["cut_tomato\t0\t10", "cut_tomato\t5\t20"])
    assert main(["learn", str(path), "--task", "salad", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"sous: {path}:3:")


def test_trace_round_trip_and_line_errors(tmp_path):
    trace, _ = demonstrate_pouring(seed=4)
    path = tmp_path / "pour.jsonl"
    write_trace(trace, path)
    back = read_trace(path)
    assert len(back.times) == len(trace.times)
    assert np.abs(back.hands["right"].positions - trace.hands["right"].positions).max() < 1e-4
    assert back.objects["bottle"].props["contains"] == "water"
    assert back.places["storage"].size == (0.3, 0.5)
    lines = path.read_text(encoding="utf-8").splitlines()
    lines[5] = lines[5].replace('"force"', '"forse"')
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    with pytest.raises(DemonstrationError, match=r"pour.jsonl:6: hand \w+ force must be a number"):
        read_trace(path)


def _segment(label: str, obj: str, start: float, pre: list[str], post: list[str]) -> ManipulationSegment:
    return ManipulationSegment(
        label,
        "place",
        obj,
        None,
        "transport",
        start,
        start + 1.0,
        pre=tuple(Condition.parse(c) for c in pre),
        post=tuple(Condition.parse(c) for c in post),
    )


def test_conditions_propagate_from_segments_to_the_macro_operator():
    """Seed 001, IV: context = pre-conditions no earlier segment established; effect = net change."""
    saucer = _segment(
        "place_saucer",
        "saucer",
        0,
        ["at(saucer, storage)"],
        ["at(saucer, setting)", "not at(saucer, storage)"],
    )
    cup = _segment(
        "place_cup",
        "cup",
        1,
        ["at(cup, storage)", "at(saucer, setting)"],
        ["on(cup, saucer)", "not at(cup, storage)"],
    )
    pre, post = propagate_conditions([cup, saucer])
    assert [str(c) for c in pre] == ["at(cup, storage)", "at(saucer, storage)"]
    assert sorted(str(c) for c in post) == [
        "at(saucer, setting)",
        "not at(cup, storage)",
        "not at(saucer, storage)",
        "on(cup, saucer)",
    ]
    macro = MacroOperator.from_segments("set table", "d", [cup, saucer], {"cup": "Cup", "saucer": "Saucer"})
    assert Condition("on", ("Cup", "Saucer")) in macro.effect


def test_task_library_round_trips_through_turtle_atomically(tmp_path):
    seg = _segment("place_saucer", "saucer", 0.5, ["at(saucer, storage)"], ["at(saucer, setting)"])
    macro = MacroOperator.from_segments("set table", "demo 1", [seg], {"saucer": "Saucer"})
    library = TaskLibrary(tmp_path / "kb")
    library.task("set table").graphs.append(
        TaskGraph(macro.context, macro.effect, [macro], [("place_saucer", "place_cup")])
    )
    written = library.save()
    assert [p.name for p in written] == ["set-table.ttl"]
    assert sorted(p.name for p in (tmp_path / "kb").iterdir()) == ["set-table.ttl"]  # no temp file left
    back = TaskLibrary.load(tmp_path / "kb").tasks["set table"].graphs[0]
    assert back.macros == [macro]
    assert back.precedences == [("place_saucer", "place_cup")]
    assert back.pre == macro.context and back.post == macro.effect
