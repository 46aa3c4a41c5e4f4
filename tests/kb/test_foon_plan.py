"""FOON subgraphs planned for two hands (seed 000, 3.1-3.3): the FOON units become main units, the
planner inserts the sub-units, gives work to both hands and reaches FOON's goal states."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from executor.cli import main
from kb.foon import foon_unit_dir, read_foon, scene_for, translate
from kb.model import ObjectNode
from reasoner.facts import snake
from reasoner.library import load_library
from reasoner.solve import SolveOptions

DATA = Path(__file__).resolve().parents[2] / "../shared/data/foon" / "FOON-111"
FILES = ["0017-garfield_garlic_bread.txt", "0014-grilled_shrimp.txt"]


def _graph(name: str):
    path = DATA / name
    if not path.exists():
        pytest.skip(f"FOON-111 file not found: {path}")
    return read_foon(path, strict=False)


def _unit_motion(cls: str, library) -> str:
    from ontology.vocabulary import Vocabulary

    vocabulary = Vocabulary.default()
    for c in (cls, *vocabulary.superclasses(cls)):
        if snake(c) in library.main_motions:
            return snake(c)
    raise AssertionError(f"no unit for {cls}")


_REALISED_AS = {"fry": {"stir_fry"}, "place": {"pour", "season"}}
"""The motions a unit's instruction may be carried out as (realised_as/2 of fry.lp and place.lp:
frying in a pan is stir-frying; a liquid put into a container is poured, a seasoning sprinkled)."""


@pytest.fixture(scope="module", params=FILES)
def planned(request):
    from reasoner.foon_plan import plan_foon

    graph = _graph(request.param)
    return graph, translate(graph), plan_foon(graph, options=SolveOptions(time_limit=4))


def test_main_units_are_the_foon_units(planned) -> None:
    graph, translation, plan = planned
    library = load_library([foon_unit_dir()])
    by_instruction = {u.source.instruction: u for u in plan.main_units if u.source is not None}
    assert sorted(by_instruction) == list(range(len(translation.instructions)))
    lines = {u.line: u for u in graph.units}
    for ins in translation.instructions:
        unit = by_instruction[ins.index]
        # the FOON unit it came from has this motion label, and the plan runs the unit of its class
        assert lines[translation.unit_of[ins.index]].motion.label.rstrip("*").strip() == ins.verb
        own = _unit_motion(ins.motion, library)
        assert snake(unit.motion.motion) in {own, snake(ins.motion), *_REALISED_AS.get(own, ())}
    # every FOON unit is an instruction or dropped with a reason
    covered = set(translation.unit_of) | {d.line for d in translation.dropped}
    assert covered == set(lines)
    assert all(d.reason for d in translation.dropped)


def test_sub_units_inserted_and_both_hands_work(planned) -> None:
    _, _, plan = planned
    assert plan.sub_units, "nothing was inserted"
    assert {u.kind for u in plan.sub_units} == {"sub"}
    assert {u.hand for u in plan.units} == {"left", "right"}
    # the two hands overlap somewhere: the plan is shorter than its work done one unit at a time
    assert plan.makespan < sum(u.end - u.start for u in plan.units)


def test_final_states_hold_the_foon_results(planned) -> None:
    _, translation, plan = planned
    final = {n.name: n for n in plan.final}
    checked = 0
    by_instruction = {u.source.instruction: u for u in plan.main_units if u.source is not None}
    for ins in translation.instructions:
        results = {v for k, v in ins.params if k == "result"}
        if not results or not ins.objects:
            continue
        unit = by_instruction[ins.index]
        changed = [n for n in unit.outputs if isinstance(n, ObjectNode) and results & set(n.state)]
        assert changed, (ins, unit.outputs)
        for node in changed:  # the state is still there at the end unless a later unit replaced it
            later = [u for u in plan.units if u.start >= unit.end and node.name in u.objects]
            if not later:
                assert results & set(final[node.name].state)
        checked += 1
    # the shipped units' own effects (chopped, mixed, fried) change the foods as FOON's units do
    grown = [u for u in plan.main_units
             if {s for n in u.outputs if isinstance(n, ObjectNode) for s in n.state}
             - {s for n in u.inputs if isinstance(n, ObjectNode) for s in n.state}]
    assert checked or grown


def test_scene_holds_every_object_an_instruction_names() -> None:
    from ontology.vocabulary import Vocabulary

    vocabulary = Vocabulary.default()
    for name in FILES:
        graph = _graph(name)
        scene = scene_for(graph)
        translation = translate(graph)
        for ins in translation.instructions:
            for m in (*ins.objects, ins.tool, ins.target):
                if m is not None and m.refers_to is None:
                    assert any(vocabulary.is_a(o.type, m.cls) for o in scene.objects), (name, m)
        for obj in scene.objects:
            assert obj.place in scene.places or obj.place in {o.name for o in scene.objects}


def test_cli_plan_foon_json(capsys: pytest.CaptureFixture) -> None:
    graph = _graph(FILES[0])
    code = main(["plan", "--foon", graph.source, "--json", "--time-limit", "4", "--units", str(foon_unit_dir())])
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    translation = translate(graph)
    main_units = [u for u in data["units"] if u["kind"] == "main" and u.get("source")]
    assert len(main_units) == len(translation.instructions)
    assert any(u["kind"] == "sub" for u in data["units"])
    assert {u["hand"] for u in data["units"]} == {"left", "right"}
    assert data["makespan"] > 0


def test_cli_plan_foon_out_writes_the_plan_as_rdf_too(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    # FOON's states the ontology lacks (empty) are declared in the plan's RDF, not an error after
    # plan.json was written
    graph = _graph("0001-whipped_cream.txt")
    assert main(["plan", "--foon", graph.source, "--out", str(tmp_path), "--time-limit", "1"]) == 0
    capsys.readouterr()
    data = json.loads((tmp_path / "plan.json").read_text())
    assert {"name": "empty", "iri": "https://w3id.org/sous/foon-extension#Empty", "parent": "ObjectState"} in (
        data["extension"])
    assert "foon-extension#Empty" in (tmp_path / "plan.ttl").read_text()
    # the scene it was planned in is saved beside it, and sous run takes it for the plan's scene
    from dataclasses import replace

    from executor.commands.run import load_plan_file, scene_beside
    from kb.scene import load_scene

    saved = load_scene(tmp_path / "scene.yaml")
    generated = scene_for(graph)
    assert replace(saved, source="") == replace(generated, source="")
    assert [o.props for o in saved.objects] == [o.props for o in generated.objects]
    plan = load_plan_file(tmp_path / "plan.json")
    assert saved.name == plan.scene and scene_beside(tmp_path / "plan.json", plan) == tmp_path / "scene.yaml"


HEAT_SKILLET = "//\nO\tskillet\nS\tempty\nO\tstove\nS\ton\nM\theat\nO\tskillet\nS\thot\nS\tin\t[stove]\n//\n"


def test_heating_a_vessel_on_the_stove_heats_the_vessel_itself() -> None:
    from kb.foon import parse_foon
    from reasoner.foon_plan import plan_foon

    graph = parse_foon(HEAT_SKILLET)
    translation = translate(graph)
    [ins] = translation.instructions
    # the stove FOON names as the skillet's place is the heater, not a vessel the skillet goes in
    assert (ins.motion, ins.objects[0].text, ins.target) == ("Heat", "skillet", None)
    assert any("heater" in n for n in translation.notes)
    scene = scene_for(graph)
    # the scene holds what FOON names, nothing more
    assert sorted(o.type for o in scene.objects) == ["FryingPan", "Stove"]
    plan = plan_foon(graph, hands=2, options=SolveOptions(time_limit=4))
    final = {n.name: n for n in plan.final}
    assert "hot" in final["skillet"].state
    assert [u.motion.motion for u in plan.main_units] == ["Heat"]


def test_divide_portions_the_dish_with_a_knife() -> None:
    from kb.foon import parse_foon
    from reasoner.foon_plan import plan_foon

    graph = parse_foon("//\nO\tsandwich\nS\twhole\nS\tin\t[cutting board]\nO\tcutting board\nO\tknife\nM\tdivide\n"
                       "O\tsandwich\nS\tportioned\nS\tin\t[cutting board]\n//\n")
    translation = translate(graph)
    assert translation.dropped == ()
    [ins] = translation.instructions
    assert (ins.motion, ins.objects[0].text, ins.tool.text, ins.target.text) == (
        "Divide", "sandwich", "knife", "cutting board")
    plan = plan_foon(graph, hands=2, options=SolveOptions(time_limit=4))
    assert [u.motion.motion for u in plan.main_units] == ["Divide"]
    # FOON's "portioned" is the ontology's state divided (its altLabel)
    assert "divided" in {n.name: n for n in plan.final}["sandwich"].state


# -- translation cases found in FOON-111 and the course FOON (each a kind of input, planned for real) --

def _foon(*units: str) -> str:
    """FOON text from units written one line per node: ``O label | state | in [x]`` ... ``M motion``."""
    lines = ["//"]
    for unit in units:
        for part in unit.strip().splitlines():
            head, *states = [p.strip() for p in part.split("|")]
            kind, label = head.split(" ", 1)
            label, _, times = label.partition(" @")  # M pour @0:39-0:55: the video's times
            lines.append("\t".join([kind, label, *times.split("-")]) if times else f"{kind}\t{label}")
            for st in states:
                word, _, extra = st.partition(" ")
                lines.append(f"S\t{word}\t{extra}" if extra else f"S\t{word}")
        lines.append("//")
    return "\n".join(lines) + "\n"


def _plan(text: str):
    from kb.foon import parse_foon
    from reasoner.foon_plan import plan_foon

    graph = parse_foon(text)
    return graph, translate(graph), plan_foon(graph, hands=2, options=SolveOptions(time_limit=6))


def _final(plan) -> dict[str, ObjectNode]:
    return {n.name: n for n in plan.final if isinstance(n, ObjectNode)}


def test_units_written_after_the_unit_that_uses_their_output_come_first() -> None:
    """FOON-111 lists the scooping of the basil into the spoon after the spoon is emptied into the
    bowl; the translation puts a unit after the units that make its inputs when the video's times
    show that unit begin before the other ends."""
    from kb.foon import dependency_order, parse_foon

    text = _foon(
        """O bowl | empty
        O spoon | contains {basil}
        O basil | dried | in [spoon]
        M pour @0:39-0:55
        O bowl | contains {basil}
        O basil | dried | in [bowl]""",
        """O jar | contains {basil}
        O basil | dried | in [jar]
        O spoon | empty
        M scoop @0:46-0:47
        O spoon | contains {basil}
        O basil | dried | in [spoon]""")
    graph = parse_foon(text)
    assert [u.motion.label for u in dependency_order(graph).units] == ["scoop", "pour"]
    # without the video's times (the course dialect, a retrieved task tree) the written order stands
    untimed = parse_foon(re.sub(r"\t\d+:\d+\t\d+:\d+", "", text))
    assert dependency_order(untimed) is untimed
    _, translation, plan = _plan(text)
    assert [(i.verb, i.target.text) for i in translation.instructions] == [("scoop", "spoon"), ("pour", "bowl")]
    # the basil starts in its jar (not in the spoon FOON's first unit shows) and ends in the bowl
    assert {o.name: o.place for o in scene_for(graph).objects}["basil"] == "jar"
    assert [u.motion.motion for u in plan.main_units] == ["Scoop", "Place"]
    assert _final(plan)["basil"].place == "bowl"


def test_the_same_key_made_later_in_the_video_is_another_node() -> None:
    """Two bowls under one label: a unit is not moved after a later one the video shows afterwards."""
    from kb.foon import dependency_order, parse_foon

    graph = parse_foon("//\nO\tbowl\nS\tcontains\t{salt}\nO\tsalt\nS\tin\t[bowl]\nO\tpot\nS\tempty\n"
                       "M\tpour\t0:10\t0:12\nO\tpot\nS\tcontains\t{salt}\nO\tsalt\nS\tin\t[pot]\n//\n"
                       "O\tshaker\nS\tcontains\t{salt}\nO\tsalt\nS\tin\t[shaker]\nO\tbowl\nS\tempty\n"
                       "M\tpour\t2:00\t2:05\nO\tbowl\nS\tcontains\t{salt}\nO\tsalt\nS\tin\t[bowl]\n//\n")
    assert dependency_order(graph) is graph


def test_a_product_stands_for_the_food_it_was_made_from() -> None:
    """The meat mix of ground beef and poured sauce is the beef: shaped and cooked on the grill, it
    is the beef a hand carries there, not the hot sauce (FOON-111 0057's flip of the patty)."""
    _, translation, plan = _plan(_foon(
        """O bottle | contains {hot sauce}
        O hot sauce | in [bottle]
        O bowl | contains {ground beef}
        M pour
        O bowl | contains {ground beef,hot sauce}
        O hot sauce | in [bowl]""",
        """O bowl | contains {ground beef,hot sauce}
        O hot sauce | in [bowl]
        O ground beef | raw | in [bowl]
        M mix
        O bowl | contains {meat mix}
        O meat mix | in [bowl]""",
        """O grill | on
        O meat mix | in [bowl]
        O turner
        M flip
        O meat mix | flipped | on [grill]"""))
    mix = translation.instructions[1]
    assert [m.text for m in mix.objects] == ["ground beef", "hot sauce"]  # the food first, the poured sauce last
    assert mix.target.text == "bowl"  # where the meat mix is made
    flip = plan.main_units[-1]
    assert flip.motion.motion == "Flip" and "ground_beef" in flip.objects
    final = _final(plan)
    assert final["ground_beef"].place == "grill" and "flipped" in final["ground_beef"].state
    assert final["hot_sauce"].place == "bowl"


def test_a_unit_that_changes_only_the_hand_is_dropped_with_its_reason() -> None:
    graph, translation, plan = _plan(_foon(
        """O container | contains {water}
        O water | in [container]
        O hand | clean
        M dip
        O hand | wet""",
        """O bowl | contains {rice}
        O rice | cooked | in [bowl]
        M shape
        O rice | shaped | in [bowl]"""))
    [dropped] = translation.dropped
    assert dropped.motion == "dip" and "only the hand" in dropped.reason
    assert [u.motion.motion for u in plan.main_units] == ["Shape"]
    assert "shaped" in _final(plan)["rice"].state


def test_objects_named_like_a_class_stay_apart_from_their_instances() -> None:
    """FOON's generic "container" beside a bowl: the scene names it container_1, so that a stage
    that does not use it still knows the bowl is a container."""
    graph, _, plan = _plan(_foon(
        """O container | contains {flour}
        O flour | in [container]
        O bowl | empty
        M pour
        O bowl | contains {flour}
        O flour | in [bowl]"""))
    names = {o.name: o.type for o in scene_for(graph).objects}
    assert names["container_1"] == "Container" and names["bowl"] == "Bowl" and "container" not in names
    assert _final(plan)["flour"].place == "bowl"


def test_cracking_an_egg_into_a_bowl_acts_on_the_egg() -> None:
    """FOON-111's crack: the egg disappears and its white and yolk are in the bowl (FOON also says
    the bowl is under the mixer); the egg is cracked into the bowl and then beaten there."""
    _, translation, plan = _plan(_foon(
        """O bowl | contains {sugar}
        O egg | uncracked
        M crack
        O bowl | contains {sugar,egg white and yolk} | in [mixer]
        O egg white and yolk | in [bowl]""",
        """O bowl | contains {sugar,egg white and yolk}
        O egg white and yolk | in [bowl]
        O whisk
        M beat
        O egg white and yolk | beaten | in [bowl]"""))
    crack, beat = translation.instructions
    assert (crack.objects[0].text, crack.target.text) == ("egg", "bowl")
    assert beat.objects[0].refers_to == 0 and beat.target.text == "bowl"
    assert [u.motion.motion for u in plan.main_units][0] == "Crack"
    final = _final(plan)
    assert final["egg"].place == "bowl" and "beaten" in final["egg"].state
    assert "egg_white_and_yolk" not in final  # what the cracking makes is no starting object


def test_labels_foon_writes_short_or_in_the_plural_are_the_nodes_they_name() -> None:
    """``in [muff]`` is the muffin pan, ``in [pan]`` the cooking pan, ``{ribs}`` the node "rib"."""
    graph, translation, plan = _plan(_foon(
        """O muffin pan | empty
        O bowl | contains {batter}
        O batter | in [bowl]
        M pour
        O batter | in [muff]
        O muffin pan | contains {batter}""",
        """O tray | contains {ribs}
        O rib | raw | in [tray]
        O bowl | contains {salt}
        O salt | in [bowl]
        M sprinkle
        O rib | raw | contains {salt} | in [tray]
        O salt | in [ribs]"""))
    assert translation.instructions[0].target.text == "muffin pan"
    assert any("'muff' read as 'muffin pan'" in n for n in translation.notes)
    assert any("'ribs' read as 'rib'" in n for n in translation.notes)
    assert "muff" not in {o.name for o in scene_for(graph).objects}
    final = _final(plan)
    assert final["batter"].place == "muffin_pan"
    assert final["salt"].place == "tray"  # the salt sprinkled on the rib lands with it on the tray


def test_food_put_on_another_food_and_poured_from_a_spoon() -> None:
    """``on {pizza dough}`` (FOON-111's braces) is where the sauce goes; the sauce scooped into a
    serving spoon is put there from the spoon, not poured from the bowl FOON's node still names."""
    _, translation, plan = _plan(_foon(
        """O bowl | contains {pizza sauce}
        O pizza sauce | in [bowl]
        O serving spoon | empty
        M scoop
        O serving spoon | contains {pizza sauce}""",
        """O pizza pan | contains {pizza dough}
        O pizza dough | flattened | on [pizza pan]
        O serving spoon | contains {pizza sauce}
        O pizza sauce | in [bowl]
        M pour
        O pizza dough | contains {pizza sauce} | on [pizza pan]
        O pizza sauce | on {pizza dough}"""))
    scoop, put = translation.instructions
    assert put.motion == "Place" and dict(put.params)["variant"] == "pour"
    assert put.objects[0].refers_to == 0 and put.target.text == "pizza pan"
    assert _final(plan)["pizza_sauce"].place == "pizza_pan"


def test_foon_cracks_an_egg_where_it_is_when_it_names_no_container() -> None:
    """FOON's crack with no container (ACT-0010's brownie: a pour follows) is FOON's unit, which
    replaces the shipped one (that cracks into a bowl, and the scene's one bowl is full)."""
    _, translation, plan = _plan(_foon(
        """O egg | uncracked
        M crack
        O egg | cracked"""))
    [crack] = translation.instructions
    assert crack.motion == "Crack" and crack.target is None
    assert [u.motion.motion for u in plan.main_units] == ["Crack"]
    assert "cracked" in _final(plan)["egg"].state


def test_shaking_a_spice_out_of_its_shaker_pours_it() -> None:
    """FOON's shake moves the paprika out of its shaker into the mortar: a transfer (Pour), not a
    mix in place (the ontology's Shake is a kind of Mix)."""
    _, translation, plan = _plan(_foon(
        """O mortar | contains {curry paste}
        O shaker | contains {paprika}
        O paprika | ground | in [shaker]
        M shake
        O paprika | ground | in [mortar]
        O mortar | contains {curry paste,paprika}"""))
    [ins] = translation.instructions
    assert ins.motion == "Pour" and dict(ins.params)["variant"] == "shake"
    assert [u.motion.motion for u in plan.main_units] == ["Pour"]
    assert _final(plan)["paprika"].place == "mortar"


def test_seasoning_sprinkled_into_a_dish_lands_in_it() -> None:
    """The salt sprinkled into the salad bowl is in it afterwards (FOON's output node says so), and
    FOON's pick-and-place of the diced tomato into the bowl is left to the planner, which inserts it."""
    _, translation, plan = _plan(_foon(
        """O cutting board | contains {tomato}
        O tomato | diced | on [cutting board]
        O bowl | empty
        M pick-and-place
        O bowl | contains {tomato}
        O tomato | diced | in [bowl]""",
        """O shaker | contains {salt}
        O salt | in [shaker]
        O bowl | contains {tomato}
        M sprinkle
        O salt | in [bowl]
        O bowl | contains {tomato,salt}""",
        """O bowl | contains {tomato,salt}
        O tomato | diced | in [bowl]
        O salt | in [bowl]
        O spoon
        M mix
        O bowl | contains {salad}
        O salad | in [bowl]"""))
    assert [d.motion for d in translation.dropped] == ["pick-and-place"]
    assert [u.motion.motion for u in plan.main_units] == ["Season", "Mix"]  # no pour: the salt is there
    assert "PickAndPlace" in {u.motion.motion for u in plan.sub_units}
    final = _final(plan)
    assert final["tomato"].place == "bowl" and final["salt"].place == "bowl"
    assert "seasoned" in final["bowl"].state and "mixed" in final["salt"].state


def test_a_unit_the_text_asks_for_is_not_counted_again_as_a_landmark() -> None:
    """The roux (FOON-111 0081): stirring the butter in the skillet needs the butter poured in --
    by the text's own pour, whose time the bound already counts.  Counted twice, the bound rose
    above plans that exist and the search stopped at a longer plan it called optimal."""
    from reasoner.foon_plan import plan_foon

    plan = plan_foon(_graph("0081-roux_recipe.txt"), hands=2, options=SolveOptions(time_limit=10))
    assert plan.lower_bound <= plan.makespan
    assert plan.optimal and plan.makespan == plan.lower_bound == 36


def test_stages_of_three_instructions_release_a_tool_into_the_box_it_came_from() -> None:
    """FOON-111 0047 with time for stages of three instructions: the stage that wraps, cooks and
    unwraps the beans starts with the foil in a hand; releasing it puts it back into its box,
    which the stage must know although no instruction of it names the box."""
    from reasoner.foon_plan import plan_foon

    graph = _graph("0047-seasoned_green_beans.txt")
    plan = plan_foon(graph, hands=2, options=SolveOptions(time_limit=2.5))
    assert len(plan.main_units) >= len(translate(graph).instructions)
    assert not [node.name for node in plan.final if node.place.endswith("_hand")]
    released = [u for u in plan.units if u.motion.motion == "Release" and u.inputs[0].name == "aluminium_foil"]
    assert released and released[0].outputs[0].place == "box"


def test_an_object_the_ontology_lacks_is_of_its_own_class_not_any_of_its_parent() -> None:
    """FOON-111 0047 puts the beans, the spices and the oil "on [sheet]", a label the ontology lacks
    and no node of the graph has: the import adds the class Sheet (under Container, by its role),
    and every unit the text sends to the sheet works on the sheet -- not on any container, or (as
    when the sheet was a mere Food) on the sweet pepper."""
    from reasoner.foon_plan import plan_foon

    graph = _graph("0047-seasoned_green_beans.txt")
    sheet = next(o for o in scene_for(graph).objects if o.props.get("foon_label") == "sheet")
    assert sheet.type == "Sheet"
    plan = plan_foon(graph, hands=2, options=SolveOptions(time_limit=2.5))
    onto = [u for u in plan.main_units if u.source is not None and "sheet" in u.source.text]
    assert len(onto) >= 7
    for unit in onto:
        assert sheet.name in {getattr(o, "name", None) for o in unit.inputs}, unit
    moved = {o.name: o.place for u in onto for o in u.outputs[:1]}
    assert {"onion", "salt", "black_pepper", "water"} <= {name for name, at in moved.items() if at == sheet.name}
    assert "coarse_classes" not in plan.stats


def test_a_graph_that_has_no_plan_with_its_added_classes_is_planned_with_their_parents() -> None:
    """0078 beats the eggs with an "egg beater" given as an object of the beating (not its tool).
    Named so that the ontology does not know it (a "zapper") and left wet, not dirty (dirty would
    make it a utensil, a Tool), it is of the added class Zapper under PhysicalObject, and that
    object cannot be beaten.  The graph is then planned with the added classes' parents, and the
    plan says which labels it took so coarsely."""
    from kb.foon import map_to_ontology, parse_foon
    from kb.model import PlanningError
    from reasoner.foon_plan import foon_reading, plan_foon
    from reasoner.plan import plan_reading

    path = DATA / "0078-crispy_onion_ring.txt"
    if not path.exists():
        pytest.skip(f"FOON-111 file not found: {path}")
    text = re.sub(r"egg beater(\t0\r?\n)S38\tdirty", r"zapper\1S38\twet", path.read_text())
    graph = parse_foon(text.replace("egg beater", "zapper"), "zapper.txt", strict=False)
    precise = map_to_ontology(graph)
    assert precise.object_class("zapper") == "Zapper" and precise.ontology_class("zapper") == "PhysicalObject"
    with pytest.raises(PlanningError, match="Zapper"):
        plan_reading(foon_reading(graph, precise), scene_for(graph, precise), units=[foon_unit_dir()],
                     vocabulary=precise.vocabulary, options=SolveOptions(time_limit=1))
    plan = plan_foon(graph, hands=2, options=SolveOptions(time_limit=1))
    assert "zapper" in plan.stats["coarse_classes"]
    done = {u.source.instruction for u in plan.main_units if u.source is not None}
    assert len(done) == len(translate(graph).instructions)


def test_an_unknown_object_a_unit_leaves_dirty_is_a_utensil_and_the_units_tool() -> None:
    """The same renamed egg beater, dirty after the beating as in FOON: a Tool, the beating's tool,
    and the graph plans with every object of its own class."""
    from kb.foon import map_to_ontology, parse_foon
    from reasoner.foon_plan import plan_foon

    path = DATA / "0078-crispy_onion_ring.txt"
    if not path.exists():
        pytest.skip(f"FOON-111 file not found: {path}")
    graph = parse_foon(path.read_text().replace("egg beater", "zapper"), "zapper.txt", strict=False)
    assert map_to_ontology(graph).ontology_class("zapper") == "Tool"
    beat = [ins for ins in translate(graph).instructions if ins.verb == "beat"]
    assert beat and all(ins.tool is not None and ins.tool.text == "zapper" for ins in beat)
    plan = plan_foon(graph, hands=2, options=SolveOptions(time_limit=1))
    assert "coarse_classes" not in plan.stats
    assert any(getattr(o, "name", None) == "zapper" for u in plan.main_units for o in u.inputs)


def test_a_long_recipe_past_its_time_limit_still_gets_a_whole_plan_built_stage_by_stage() -> None:
    """Far too little time for 21 instructions: every stage still finds its first plan (it only
    skips improving it), so the plan is whole, valid and said not to be optimal."""
    from reasoner.foon_plan import plan_foon

    graph = _graph("0031-easy_pancakes.txt")
    plan = plan_foon(graph, hands=2, options=SolveOptions(time_limit=0.05))
    texts = {u.source for u in plan.main_units if u.source is not None}
    assert len(texts) == len(translate(graph).instructions)
    assert not plan.optimal and plan.stats["strategy"] == "stages"
    assert plan.lower_bound <= plan.makespan
    assert not [node.name for node in plan.final if node.place.endswith("_hand")]
    for unit in plan.units:  # one hand never does two things at once
        overlapping = [v for v in plan.units if v is not unit and v.hand == unit.hand
                       and v.start < unit.end and unit.start < v.end]
        assert not overlapping, (unit.id, [v.id for v in overlapping])


def test_a_fold_of_a_mixed_filling_is_done_in_the_pot_it_was_mixed_in() -> None:
    """0070 folds the gyoza filling, named by a pronoun of the mix before it; no vessel is named.
    A stage starts from the pot that holds everything mixed so far: that pot still fits (a vessel
    the text does not name may not hold what the scene put in it and is none of the ingredients)."""
    from reasoner.foon_plan import plan_foon

    path = DATA / "0070-gyoza.txt"
    if not path.exists():
        pytest.skip(f"FOON-111 file not found: {path}")
    plan = plan_foon(read_foon(path, strict=False), hands=2, options=SolveOptions(time_limit=1))
    [fold] = [u for u in plan.main_units if u.source is not None and u.source.text.startswith("fold")]
    assert "pot" in fold.objects
