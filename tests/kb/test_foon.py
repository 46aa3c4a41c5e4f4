"""FOON interoperability (seed 000, 3.1 extends FOON): reading, writing, mapping, planner bridges."""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

import pytest

from executor.cli import main
from kb.foon import (
    FoonError,
    FoonObject,
    instruction_text,
    map_to_ontology,
    parse_foon,
    plan_to_foon,
    read_foon,
    scene_for,
    to_instructions,
    translate,
    write_foon,
)
from kb.model import FunctionalUnit, HandNode, MotionNode, ObjectNode, Plan

DATA = Path(__file__).resolve().parents[2] / "../shared/data/foon"
FOON111 = sorted((DATA / "FOON-111").glob("*.txt"))


def _need_data() -> None:
    if not FOON111:
        pytest.skip(f"FOON-111 data not found under {DATA}")


# -- reading and writing --------------------------------------------------------------------------


@pytest.mark.parametrize("path", FOON111, ids=[p.stem for p in FOON111])
def test_foon111_round_trip_is_identity(path: Path) -> None:
    """Every FOON-111 file -> our units -> FOON text -> our units gives equal objects, states, motions."""
    try:
        graph = read_foon(path)
    except FoonError as exc:  # a real defect of the file: the lenient reader records the same line
        graph = read_foon(path, strict=False)
        assert [p.line for p in graph.problems if p.reason.endswith("unit skipped")] == [exc.line]
    again = parse_foon(write_foon(graph), str(path))
    assert again.units == graph.units
    assert again.comments == graph.comments
    assert [o.states for o in again.objects] == [o.states for o in graph.objects]
    assert [(m.label, m.start, m.end, m.id) for m in again.motions] == [
        (m.label, m.start, m.end, m.id) for m in graph.motions
    ]
    if not graph.problems:  # every O and M line of a clean file became a record
        lines = path.read_text(encoding="utf-8").splitlines()
        assert len(graph.objects) == sum(line.startswith("O") for line in lines)
        assert len(graph.units) == sum(line.startswith("M") for line in lines)
        assert len(graph.goals) == sum(len(line.split("\t")) == 4 for line in lines if line.startswith("O"))


def test_foon111_dialect_fields() -> None:
    """0001-whipped_cream: ids, motion flags, related objects, ingredient sets, times, dish marker."""
    _need_data()
    graph = read_foon(DATA / "FOON-111" / "0001-whipped_cream.txt")
    first = graph.units[0]
    bowl = first.inputs[0]
    assert (bowl.id, bowl.label, bowl.in_motion, bowl.states[0].label) == (278, "mixing bowl", True, "empty")
    assert first.motion.label == "attach" and first.motion.times == ("Assumed", "Assumed")
    cream = graph.units[2].inputs[1]
    assert cream.label == "heavy cream" and cream.container == "carton"
    carton = graph.units[2].inputs[0]
    assert carton.ingredients == ("heavy cream",)
    assert graph.units[1].motion.times == ("1:10", "1:11")
    assert [g.label for g in graph.goals] == ["whipped cream"]
    assert graph.comments[0].strip().startswith("Source:")


def test_course_dialect_round_trip() -> None:
    path = DATA / "course" / "FOON.txt"
    if not path.exists():
        pytest.skip(f"course FOON not found under {DATA}")
    graph = read_foon(path)
    assert all(o.id is None and o.in_motion is None for o in graph.objects[:50])
    assert parse_foon(write_foon(graph)).units == graph.units
    assert sum(1 for line in path.read_text().splitlines() if line.startswith("M")) == len(graph.units)


def test_object_key_and_json_form() -> None:
    text = "O\tbowl\nS\tempty\nO\tonion\nS\tchopped\nS\tin\t[cup]\nM\tpour\nO\tbowl\nS\tcontains\t{onion, salt}\n"
    unit = parse_foon(text).units[0]
    onion = unit.inputs[1]
    assert onion.key == ("onion", ("chopped",), (), "cup")
    assert unit.outputs[0].ingredients == ("onion", "salt")  # spaces after commas are not part of names
    assert FoonObject.make(**onion.to_json()).key == onion.key


MALFORMED = [
    ("O\tonion\nX\twhat\nM\tchop\nO\tonion\n", 2, "cannot read"),
    ("S\twhole\nO\tonion\nM\tchop\nO\tonion\n", 1, "before any object"),
    ("O1\tonion\tyes\nM\tchop\nO\tonion\n", 1, "motion flag"),
    ("O\tonion\nS\twhole\n//\nO\tbowl\n", 1, "no motion line"),
    ("O\tonion\nM\tchop\nM\tcut\nO\tonion\n", 3, "second motion"),
    ("O\tonion\nS\tin\tcup\nM\tchop\nO\tonion\n", 2, "brackets"),
    ("//\nM\tchop\nO\tonion\n", 2, "no input objects"),
    ("O\tonion\nM\tchop\t1:00\nO\tonion\n", 2, "start and an end"),
]


@pytest.mark.parametrize(("text", "line", "words"), MALFORMED)
def test_malformed_foon_names_file_and_line(text: str, line: int, words: str) -> None:
    with pytest.raises(FoonError) as caught:
        parse_foon(text, "bad.txt")
    assert caught.value.line == line
    assert str(caught.value).startswith(f"bad.txt:{line}: ")
    assert words in str(caught.value)


def test_lenient_reader_skips_and_records() -> None:
    text = "O\tonion\nX\twhat\n//\nO\tonion\nS\twhole\nM\tchop\nO\tonion\nS\tchopped\n//\n"
    graph = parse_foon(text, "bad.txt", strict=False)
    assert [u.motion.label for u in graph.units] == ["chop"]
    assert [(p.line, p.reason.split(":")[0]) for p in graph.problems] == [(2, "cannot read 'X\\twhat'")]


def test_cli_malformed_foon_exits_2_without_traceback(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    bad = tmp_path / "bad.txt"
    bad.write_text("O\tonion\nS\twhole\nM\tchop\t0:01\nO\tonion\n", encoding="utf-8")
    assert main(["foon", "import", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"sous: {bad}:3: ") and "Traceback" not in err


# -- mapping onto the ontology ----------------------------------------------------------------------


def test_mapping_keeps_every_label_and_extends_the_ontology() -> None:
    _need_data()
    from rdflib import RDFS, Graph, Literal, URIRef

    from kb.foon import FOONX_IRI

    graph = read_foon(DATA / "FOON-111" / "0001-whipped_cream.txt")
    mapping = map_to_ontology(graph)
    assert mapping.motions["pour"] == "Pour" and mapping.motions["turn on"] == "TurnOn"
    assert mapping.objects["mixing bowl"] == "Bowl" and mapping.objects["spatula"] == "Spatula"
    added = {(e.kind, e.label) for e in mapping.added}
    for label in {o.label for o in graph.objects}:
        assert (label in mapping.objects) != (("object", label) in added)
    for label in {m.label for m in graph.motions}:
        assert (label in mapping.motions) != (("motion", label) in added)
    turtle = mapping.extension_turtle()
    reread = Graph().parse(data=turtle, format="turtle")
    assert len(reread) == len(mapping.extension)
    for ext in mapping.added:
        iri = URIRef(FOONX_IRI + ext.name)
        assert (iri, RDFS.label, Literal(ext.label, lang="en")) in reread
        if ext.kind != "state":
            assert (iri, RDFS.subClassOf, URIRef("https://w3id.org/sous/ontology#" + ext.parent)) in reread
    sugar = next(e for e in mapping.added if e.label == "refined sugar")
    assert sugar.parent == mapping.ontology_class("refined sugar") == "Sugar"


def test_objects_only_named_in_a_state_are_mapped_and_of_their_own_class() -> None:
    # 0047 lays the beans "on [sheet]" and grinds from a "shaker": labels of no node
    _need_data()
    mapping = map_to_ontology(read_foon(DATA / "FOON-111" / "0047-seasoned_green_beans.txt"))
    sheet = next(e for e in mapping.added if e.label == "sheet")
    assert (sheet.kind, sheet.name, sheet.parent, sheet.node) == ("object", "Sheet", "Container", False)
    assert mapping.object_class("sheet") == "Sheet" and mapping.ontology_class("sheet") is None
    assert mapping.named["pepper"] == "Pepper" and "pepper" not in mapping.objects
    grinder = next(e for e in mapping.added if e.label == "grinder")  # a node's label
    assert grinder.node and mapping.object_class("grinder") == "Grinder"
    assert mapping.ontology_class("grinder") == "Container"
    assert mapping.vocabulary.is_a("Sheet", "Container") and mapping.vocabulary.is_a("Grinder", "PhysicalObject")


def test_an_added_class_never_takes_the_name_of_an_ontology_class() -> None:
    # a tortilla "wrap" is a food the ontology lacks; Wrap is its motion (sous:Wrap)
    text = "O1\twrap\t1\nS1\tflat\nO2\tlettuce\t1\nS2\twhole\nM1\twrap\t0:01\t0:05\nO1\twrap\t1\nS3\trolled\n//\n"
    from ontology.vocabulary import Vocabulary

    mapping = map_to_ontology(parse_foon(text))
    food = next(e for e in mapping.added if e.kind == "object" and e.label == "wrap")
    assert food.name == "WrapObject" and mapping.motions["wrap"] == "Wrap"
    # so the motion keeps its own superclasses in the planner's vocabulary (it is no Food)
    assert mapping.vocabulary.superclasses("Wrap") == Vocabulary.default().superclasses("Wrap")


def test_cli_import_reports_and_writes_extension(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    _need_data()
    import json

    path = DATA / "FOON-111" / "0001-whipped_cream.txt"
    assert main(["foon", "import", str(path), "--out", str(tmp_path), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["mapped"]["motions"]["pour"] == "Pour"
    assert (tmp_path / "foon-extension.ttl").read_text().count("owl:Class") >= len(
        [a for a in report["added"] if a["kind"] != "state"]
    )
    assert json.loads((tmp_path / "foon-mapping.json").read_text())["added"] == report["added"]


# -- plans as FOON ------------------------------------------------------------------------------------


def _potato_plan() -> Plan:
    """Seed 000, Fig. 3 / Fig. 4: grasp the knife, then cut the potato in half on the board."""
    knife_store = ObjectNode("knife", "Knife", "right_storage", ("clean",))
    knife_held = ObjectNode("knife", "Knife", "right_hand", ("clean",))
    grasp = FunctionalUnit(
        "u1",
        MotionNode("Grasp"),
        "sub",
        "right",
        0.0,
        2.0,
        (knife_store, HandNode("right")),
        (knife_held, HandNode("right", "knife")),
    )
    cut = FunctionalUnit(
        "u2",
        MotionNode("Cut", (("manner", "half"),)),
        "main",
        "right",
        2.0,
        5.5,
        (ObjectNode("potato", "Potato", "cutting_board", ("whole",)), knife_held, HandNode("right", "knife")),
        (
            ObjectNode("potato", "Potato", "cutting_board", ("cut_half",)),
            ObjectNode("knife", "Knife", "right_hand", ("dirty",)),
            HandNode("right", "knife"),
        ),
    )
    return Plan((grasp, cut), ("left", "right"), 5.5, True, 5.5, recipe="Cut a potato into half.", scene="paper-potato")


def test_plan_to_foon_has_hand_nodes_and_reads_back() -> None:
    plan = _potato_plan()
    graph = parse_foon(plan_to_foon(plan))
    assert len(graph.units) == len(plan.units)
    grasp, cut = graph.units
    hands_in = [o for o in grasp.inputs if o.label == "right hand"]
    hands_out = [o for o in grasp.outputs if o.label == "right hand"]
    assert [s.text for s in hands_in[0].states] == ["empty"]
    assert [s.text for s in hands_out[0].states] == ["holding [knife]"]
    assert hands_in[0].in_motion is True
    knife_out = next(o for o in grasp.outputs if o.label == "knife")
    assert knife_out.container == "right hand"
    assert (grasp.motion.start, grasp.motion.end) == ("0:00", "0:02")
    potato_out = next(o for o in cut.outputs if o.label == "potato")
    assert potato_out.container == "cutting board"
    mapping = map_to_ontology(graph)
    assert mapping.ontology_class(grasp.motion.label, "motion") == "Grasp"
    assert mapping.ontology_class(cut.motion.label, "motion") == "Cut"
    assert mapping.ontology_class("right hand") == "Hand"
    assert mapping.states.get(potato_out.state_labels[0]) == "cut_half"


# -- bridges to the planner ------------------------------------------------------------------------

ONION = """//
O\tonion\t1
S\twhole
O\tknife\t1
O\tcutting board\t0
M\tchop\t0:01\t0:05
O\tonion\t0
S\tchopped
S\ton\t[cutting board]
O\tknife\t0
//
O\tonion\t1
S\tchopped
S\ton\t[cutting board]
O\tbowl\t0
S\tempty
M\tpour\t0:06\t0:08
O\tbowl\t0
S\tcontains\t{onion}
O\tonion\t0
S\tchopped
S\tin\t[bowl]
//
"""


def test_to_instructions_one_per_main_motion() -> None:
    pytest.importorskip("kb.recipe")
    from ontology.vocabulary import Vocabulary

    graph = parse_foon(ONION, "onion.txt")
    instructions = to_instructions(graph)
    text = instruction_text(graph)
    vocabulary = Vocabulary.default()
    chop, pour = instructions
    assert chop.motion == vocabulary.reported_motion(vocabulary.lookup_motion("chop"))[0]
    assert [m.text for m in chop.objects] == ["onion"] and chop.tool.text == "knife"
    assert pour.motion == "Pour" and pour.target.text == "bowl" and pour.objects[0].refers_to == 0
    for ins in instructions:
        assert text[ins.span[0] : ins.span[1]] == ins.verb
        for m in (*ins.objects, ins.tool, ins.target):
            if m is not None:
                assert text[m.span[0] : m.span[1]] == m.text


def test_scene_for_places_starting_objects() -> None:
    _need_data()
    graph = read_foon(DATA / "FOON-111" / "0001-whipped_cream.txt")
    scene = scene_for(graph)
    vocabulary = map_to_ontology(graph).vocabulary  # the ontology's classes and the import's
    labels = {o.label for o in graph.starting_objects}
    assert labels <= {o.props.get("foon_label") for o in scene.objects}
    extra = {o.props.get("foon_label"): o.type for o in scene.objects} .items() - {(lb, None) for lb in labels}
    assert ("whisk", "Whisk") in extra and ("stove", "Stove") in extra  # mix's default tool, a stove
    assert {"left_storage", "right_storage", "work_space", "stove"} <= set(scene.places)
    stored = [o for o in scene.objects if o.place in ("left_storage", "right_storage")]
    assert len({o.at for o in stored}) == len(stored)
    sides = [o.place for o in stored]
    assert abs(sides.count("left_storage") - sides.count("right_storage")) <= 1
    cream = next(o for o in scene.objects if o.props.get("foon_label") == "heavy cream")
    assert cream.place == next(o.name for o in scene.objects if o.props.get("foon_label") == "carton")
    # refined sugar, a label the ontology lacks, is of its own class, a kind of sugar
    sugar = next(o for o in scene.objects if o.props.get("foon_label") == "refined sugar")
    assert sugar.type == "RefinedSugar" and vocabulary.superclasses("RefinedSugar")[0] == "Sugar"
    for obj in scene.objects:
        assert vocabulary.is_a(obj.type, "PhysicalObject"), obj
        x, y = scene.position(obj.name)
        place = scene.places[obj.place] if obj.place in scene.places else None
        if place is not None:
            assert abs(x - place.center[0]) <= place.size[0] / 2
            assert abs(y - place.center[1]) <= place.size[1] / 2
    assert all(re.fullmatch(r"[a-z0-9_]+", o.name) for o in scene.objects)


def test_scene_for_serves_the_translation_that_is_planned() -> None:
    """The scene holds what the planned translation needs; the default is the graph's own translation."""
    _need_data()
    graph = read_foon(DATA / "FOON-111" / "0001-whipped_cream.txt")
    mapping = map_to_ontology(graph)
    planned = translate(graph, mapping)
    assert scene_for(graph, mapping, planned).objects == scene_for(graph).objects
    needing = replace(planned, needed=(*planned.needed, FoonObject("strainer")))
    held = {o.props.get("foon_label"): o.type for o in scene_for(graph, mapping, needing).objects}
    assert held["strainer"] == "Sieve" and "strainer" not in {
        o.props.get("foon_label") for o in scene_for(graph).objects}


def test_foon_hand_is_the_robots_own_hand() -> None:
    """FOON names the hand as an object ("garlic in [hand]"): the translation and the scene leave it
    to the planner's free hand instead of fetching a "hand" from storage."""
    text = ("//\nO\thand\nO\tgarlic\nS\twhole\nS\tin\t[hand]\nM\tpress\nO\tgarlic\nS\tcrushed\nS\tin\t[hand]\n//\n"
            "//\nO\tjar\nS\topen\nM\tclose\nO\tjar\nS\tclosed\n//\n")
    graph = parse_foon(text)
    press, close = translate(graph).instructions
    assert (press.motion, [m.text for m in press.objects]) == ("Press", ["garlic"])
    assert press.tool is None and press.target is None
    assert dict(press.params)["result"] == "crushed"
    # closing, a kind of covering, acts on what FOON closes
    assert [m.text for m in close.objects] == ["jar"]
    assert "hand" not in {o.name for o in scene_for(graph).objects}


def test_a_liquid_foon_puts_in_no_container_starts_in_a_cup_of_its_own() -> None:
    """FOON's bread toast names milk and sugar in no container: each starts in a cup that stands in a
    storage space (a liquid on the bare table could not be poured)."""
    _need_data()
    graph = read_foon(DATA / "FOON-111" / "0077-bread_toast.txt")
    scene = scene_for(graph)
    for food in ("milk", "sugar"):
        obj = next(o for o in scene.objects if o.props.get("foon_label") == food)
        cup = scene.object(obj.place)
        assert (cup.name, cup.type, cup.at is None) == (f"{obj.name}_cup", "Cup", False)
        assert cup.place in ("left_storage", "right_storage") and obj.at is None
    bread = next(o for o in scene.objects if o.props.get("foon_label") == "bread")
    assert bread.place not in [o.name for o in scene.objects if o.type == "Cup"]  # a solid food is not


def test_cookers_beside_the_stove_stand_on_it_side_by_side() -> None:
    """FOON's grilled ribs names an oven and a grill: with the stove (added) they stand on the stove
    place, the stove at its centre and the two on its top apart (they were both at the centre)."""
    _need_data()
    from kb.props import prop_for

    graph = read_foon(DATA / "FOON-111" / "0003-grilled_barbecued_ribs.txt")
    mapping = map_to_ontology(graph)
    scene = scene_for(graph, mapping)
    on_stove = {o.type: o for o in scene.objects if o.place == "stove"}
    assert set(on_stove) == {"Stove", "Oven", "BarbecueGrill"}
    assert on_stove["Stove"].at == scene.places["stove"].center
    boxes = []
    for cls in ("Oven", "BarbecueGrill"):
        o = on_stove[cls]
        x0, x1, y0, y1 = prop_for(o, mapping.parents).footprint()
        boxes.append((o.at[0] + x0, o.at[0] + x1, o.at[1] + y0, o.at[1] + y1))
    (a, b) = boxes
    assert min(a[1], b[1]) <= max(a[0], b[0]) or min(a[3], b[3]) <= max(a[2], b[2])  # apart
