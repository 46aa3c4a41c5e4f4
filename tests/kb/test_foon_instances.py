"""Objects FOON writes with one label told apart (kb/foon_instances.py)."""

from __future__ import annotations

from pathlib import Path

import pytest

from kb.foon import map_to_ontology, parse_foon, scene_for, translate
from kb.foon_instances import distinct_instances, instance_base, instance_label, split_labels
from kb.model import ObjectNode
from reasoner.solve import SolveOptions

DATA = Path(__file__).resolve().parents[2] / "../shared/data/foon" / "FOON-111"

# FOON-111's omelette in small: the egg is cracked into a bowl and poured from it into another
# bowl; FOON lists the pour's outputs as a bowl holding the egg and a dirty bowl.  O lines carry
# FOON's motion flag (1: the object moves in the unit).
POUR = """//
O46\tbowl\t0
S41\tempty
O157\tegg\t1
S134\tuncracked
M19\tcrack\tAssumed\tAssumed
O46\tbowl\t0
S23\tcontains\t{egg white and yolk}
O163\tegg white and yolk\t0
S65\tin\t[bowl]
//
O46\tbowl\t1
S23\tcontains\t{egg white and yolk}
O163\tegg white and yolk\t1
S65\tin\t[bowl]
O46\tbowl\t0
S41\tempty
M54\tpour\t0:00:50\t0:03
O46\tbowl\t1
S23\tcontains\t{egg white and yolk}
O46\tbowl\t0
S38\tdirty
//
"""


def _nodes(side) -> list[tuple[str, tuple[str, ...], tuple[str, ...], str | None]]:
    return [(o.label, o.state_labels, o.ingredients, o.container) for o in side]


def test_the_two_bowls_of_a_pour_are_two_objects_and_the_egg_moves_between_them() -> None:
    graph = parse_foon(POUR)
    assert split_labels(graph) == {"bowl"}
    crack, pour = distinct_instances(graph).units
    # the crack has one bowl: the first keeps FOON's label
    assert _nodes(crack.outputs) == [("bowl", (), ("egg white and yolk",), None),
                                     ("egg white and yolk", (), (), "bowl")]
    # the pour takes the egg from that bowl into an empty one, which now holds it; the first is dirty
    assert _nodes(pour.inputs) == [("bowl", (), ("egg white and yolk",), None),
                                   ("egg white and yolk", (), (), "bowl"),
                                   ("second bowl", ("empty",), (), None)]
    assert _nodes(pour.outputs) == [("second bowl", (), ("egg white and yolk",), None),
                                    ("bowl", ("dirty",), (), None)]


def test_the_pour_reads_from_one_bowl_into_the_other_and_the_scene_holds_both() -> None:
    graph = parse_foon(POUR)
    translation = translate(graph)
    crack, pour = translation.instructions
    assert (crack.objects[0].text, crack.target.text) == ("egg", "bowl")
    assert (pour.motion, pour.objects[0].text, pour.target.text) == ("Pour", "egg white and yolk", "second bowl")
    assert pour.target.cls == "Bowl" and pour.target.head == "bowl"
    assert any("'bowl': 2 objects" in note for note in translation.notes)
    scene = scene_for(graph)
    bowls = sorted(o.name for o in scene.objects if o.type == "Bowl")
    assert len(bowls) == 2 and "second_bowl" in bowls
    # the egg white and yolk is made by the crack: no starting object, though the pour writes it in a bowl
    assert not any(o.props.get("foon_label") == "egg white and yolk" for o in scene.objects)


def test_the_bowl_that_moves_is_the_source_and_the_one_that_stays_holds_the_mixture() -> None:
    # the salt's bowl is moved (flag 1) over the egg's bowl (flag 0): the mixture is in the egg's
    text = """//
O46\tbowl\t1
S23\tcontains\t{salt}
O376\tsalt\t1
S65\tin\t[bowl]
O46\tbowl\t0
S23\tcontains\t{egg}
M83\tsprinkle\tAssumed\tAssumed
O46\tbowl\t0
S23\tcontains\t{egg,salt}
//
"""
    (unit,) = distinct_instances(parse_foon(text)).units
    assert _nodes(unit.inputs) == [("bowl", (), ("salt",), None), ("salt", (), (), "bowl"),
                                   ("second bowl", (), ("egg",), None)]
    assert _nodes(unit.outputs) == [("second bowl", (), ("egg", "salt"), None)]


def test_an_empty_bowl_is_one_that_holds_nothing_else_a_further_bowl() -> None:
    """FOON asks for an "empty" bowl: the dirty one the egg was poured out of holds nothing and takes
    the salt; asked again, when both bowls hold something, it is a third bowl."""
    sprinkle = """O396\tshaker\t1
S23\tcontains\t{{{food}}}
O376\t{food}\t1
S65\tin\t[shaker]
O46\tbowl\t0
S41\tempty
M83\tsprinkle\tAssumed\tAssumed
O46\tbowl\t0
S23\tcontains\t{{{food}}}
//
"""
    text = POUR + sprinkle.format(food="salt") + sprinkle.format(food="pepper")
    *_, salt, pepper = distinct_instances(parse_foon(text)).units
    assert [(o.label, o.ingredients) for o in salt.outputs if "bowl" in o.label] == [("bowl", ("salt",))]
    # the egg is in the second bowl and the salt in the first: the pepper goes into a third
    assert [(o.label, o.ingredients) for o in pepper.outputs if "bowl" in o.label] == [("third bowl", ("pepper",))]


def test_a_graph_without_a_label_twice_on_one_side_is_left_as_it_is() -> None:
    text = POUR.split("//\nO46\tbowl\t1")[0] + "//\n"
    graph = parse_foon(text)
    assert split_labels(graph) == frozenset()
    assert distinct_instances(graph) is graph


def test_instance_labels_read_back_and_map_to_the_class_of_their_label() -> None:
    assert [instance_label("bowl", k) for k in range(3)] == ["bowl", "second bowl", "third bowl"]
    assert instance_label("bowl", 11) == "12th bowl" and instance_base("12th bowl") == "bowl"
    assert [instance_label("bowl", k) for k in (20, 21, 22)] == ["21st bowl", "22nd bowl", "23rd bowl"]
    assert instance_base("22nd bowl") == "bowl"
    assert instance_base("bowl") is None and instance_base("sesame oil") is None
    graph = parse_foon(POUR.replace("bowl", "egg whirler"))
    mapping = map_to_ontology(graph)
    own = mapping.object_class("egg whirler")  # a class the import adds for a label the ontology lacks
    assert own is not None and mapping.object_class("second egg whirler") == own
    assert mapping.ontology_class("second egg whirler") == mapping.ontology_class("egg whirler")


def test_foon_omelette_pours_the_egg_from_bowl_to_bowl_and_never_picks_it_up() -> None:
    """FOON-111's omelette: before, the bowls were one and the planner moved the cracked egg into
    the pan by hand so that it could be poured from there into the bowl."""
    from kb.foon import read_foon
    from reasoner.foon_plan import plan_foon

    path = DATA / "0063-plain_omelette_mahalo.txt"
    if not path.exists():
        pytest.skip(f"FOON-111 file not found: {path}")
    plan = plan_foon(read_foon(path, strict=False), hands=2, options=SolveOptions(time_limit=4))
    pours = [u for u in plan.main_units if u.motion.motion == "Pour"]
    moved = [(n.name, n.place) for u in pours[:1] for n in (*u.inputs, *u.outputs)
             if isinstance(n, ObjectNode) and n.name == "egg"]
    assert moved[0][1] != moved[-1][1]  # from one bowl into the other
    assert {moved[0][1], moved[-1][1]} <= {n.name for n in plan.initial
                                            if isinstance(n, ObjectNode) and n.type == "Bowl"}
    assert not any(u.motion.motion == "PickAndPlace" and any(isinstance(n, ObjectNode) and n.name == "egg"
                                                             for n in u.inputs) for u in plan.units)
    bowls = {n.name for n in plan.initial if isinstance(n, ObjectNode) and n.type == "Bowl"}
    assert len(bowls) == 3
    # the whisking works the egg with the salt and pepper in its bowl: the egg mixture poured into the
    # pan, flipped and cooked there is the egg (it was the pepper while FOON's mixture listed only those)
    egg = next(n for n in plan.final if isinstance(n, ObjectNode) and n.name == "egg")
    assert egg.place == "cooking_pan" and {"cracked", "mixed", "flipped", "cooked"} <= set(egg.state)
    assert "whole" not in egg.state  # FOON's "uncracked" is whole until the crack


def test_a_mix_works_every_food_in_the_bowl_though_foon_lists_its_product_with_some() -> None:
    """FOON-111's omelette whisks the egg, salt and pepper in their bowl into an egg mixture that FOON
    says contains the salt and pepper; massaman curry paste pours the pepper into the pan where the
    cumin is and cooks them into a spice mixture: every one of those foods is the unit's object."""
    text = """//
O46	bowl	0
S23	contains	{egg,salt}
O1	egg	0
S65	in	[bowl]
O2	salt	0
S65	in	[bowl]
O3	whisk	1
M85	mix	Assumed	Assumed
O46	bowl	0
S23	contains	{egg mixture}
O4	egg mixture	0
S23	contains	{salt}
S65	in	[bowl]
//
O5	cooking pan	0
S23	contains	{cumin}
O6	cumin	0
S65	in	[cooking pan]
O7	black pepper	1
S65	in	[shaker]
O8	spatula	1
M14	cook and stir	Assumed	Assumed
O5	cooking pan	0
S23	contains	{spice mixture}
O9	spice mixture	0
S23	contains	{cumin,black pepper}
S65	in	[cooking pan]
//
"""
    mix, stir = translate(parse_foon(text)).instructions
    assert [m.text for m in mix.objects] == ["egg", "salt"] and mix.target.text == "bowl"
    assert {m.text for m in stir.objects} == {"black pepper", "cumin"} and stir.target.text == "cooking pan"


def test_a_food_a_unit_lists_in_a_container_without_bringing_it_starts_there() -> None:
    """FOON-111's tomato soup writes the refined sugar into the blender jar with no node of it among
    the unit's inputs: it starts in the jar.  The egg poured into the second bowl does not."""
    text = POUR + """O46\tbowl\t0
S23\tcontains\t{egg white and yolk}
O163\tegg white and yolk\t0
S65\tin\t[bowl]
O360\tsugar\t1
S65\tin\t[bowl]
O412\twhisk\t1
M85\tstir\tAssumed\tAssumed
O46\tbowl\t0
S23\tcontains\t{egg white and yolk,sugar}
//
"""
    scene = scene_for(parse_foon(text))
    places = {o.props.get("foon_label"): o.place for o in scene.objects}
    assert "egg white and yolk" not in places
    assert places["sugar"] == "second_bowl"  # the bowl the stir works in: the one holding the egg
