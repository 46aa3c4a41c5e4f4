"""Stocking a scene with the objects a recipe names (kb.stocking)."""

from __future__ import annotations

import itertools

from kb.props import prop_for
from kb.recipe import read_recipe
from kb.scene import load_scene
from kb.stocking import named_classes, stock_scene
from ontology.vocabulary import Vocabulary

TEXT = ("Preheat the oven to 350 F. Melt the butter in a frying pan. Whisk the flour and the milk in a bowl. "
        "Pour it into the frying pan. Add the ingredients.")


def test_named_classes_are_the_instructions_objects_not_their_products() -> None:
    classes = named_classes(read_recipe(TEXT))
    assert classes[:2] == ["Oven", "Butter"]
    assert {"Flour", "Milk", "Bowl", "FryingPan"} <= set(classes)
    assert classes.count("FryingPan") == 1  # each once


def test_stocking_puts_in_what_the_kitchen_lacks() -> None:
    vocabulary = Vocabulary.default()
    kitchen = load_scene("kitchen")
    scene, added = stock_scene(kitchen, named_classes(read_recipe(TEXT)), vocabulary)
    by_name = {o.name: o for o in scene.objects}
    assert scene.name == "kitchen+stocked"
    assert sorted(o.type for o in added) == ["Butter", "Cup", "Flour", "Milk", "Oven"]
    # the kitchen's own objects are all still there as they were; the shipped kitchen is laid out for
    # planning only (its objects overlap), so its storage is laid out anew with the new objects
    def what(o):
        return o.name, o.type, o.place, o.state

    assert [what(o) for o in scene.objects[:len(kitchen.objects)]] == [what(o) for o in kitchen.objects]
    assert by_name["stove_burner"].at == kitchen.object("stove_burner").at
    assert by_name["potato"].at != kitchen.object("potato").at
    assert by_name["oven"].place == "stove"
    assert by_name["butter"].place in ("left_storage", "right_storage")
    # a liquid stands in a cup of its own, which pours it; a solid food stands on its own
    cup = by_name[by_name["milk"].place]
    assert cup.type == "Cup" and cup.place in ("left_storage", "right_storage")
    assert prop_for(by_name["milk"]).kind == "liquid"
    assert by_name["flour"].place in ("left_storage", "right_storage")
    # nothing generic ("the ingredients") and nothing the kitchen has (its bowls, its frying pan)
    assert not any(o.type in ("Food", "Bowl", "FryingPan") for o in added)
    # what stands in storage stands apart (the new objects clear of the kitchen's), each at its own spot in
    # its (grown) place
    standing = [o for o in scene.objects if o.place in ("left_storage", "right_storage")]
    assert all(o.at is not None for o in standing)
    for a, b in itertools.combinations(standing, 2):
        assert (a.at[0] - b.at[0]) ** 2 + (a.at[1] - b.at[1]) ** 2 > 0.03 ** 2, (a.name, b.name)
    for obj in (o for o in added if o.place in ("left_storage", "right_storage")):
        place = scene.places[obj.place]
        assert abs(obj.at[0] - place.center[0]) <= place.size[0] / 2 + 1e-9
        assert abs(obj.at[1] - place.center[1]) <= place.size[1] / 2 + 1e-9


def test_a_scene_that_has_everything_is_left_as_it_is_or_only_laid_out_for_the_simulation() -> None:
    potato = load_scene("paper-potato")
    scene, added = stock_scene(potato, ["Potato", "Knife", "Bowl", "Food"], Vocabulary.default())
    assert scene is potato and added == []
    # the shipped kitchen is laid out for planning only: stocked with nothing, its storage is laid out
    # anew all the same, so that the stocked scene loads in the simulation
    kitchen = load_scene("kitchen")
    scene, added = stock_scene(kitchen, ["Potato", "Knife", "Bowl"], Vocabulary.default())
    assert added == [] and scene.name == "kitchen+stocked"
    assert [(o.name, o.type, o.place) for o in scene.objects] == [(o.name, o.type, o.place) for o in kitchen.objects]
    standing = [o for o in scene.objects if o.place in ("left_storage", "right_storage") and o.at is not None]
    for a, b in itertools.combinations(standing, 2):
        assert (a.at[0] - b.at[0]) ** 2 + (a.at[1] - b.at[1]) ** 2 > 0.03 ** 2, (a.name, b.name)


def test_a_scene_laid_out_apart_keeps_its_layout() -> None:
    potato = load_scene("paper-potato")
    scene, added = stock_scene(potato, ["Butter", "Milk"], Vocabulary.default())
    assert [o.type for o in added] == ["Butter", "Cup", "Milk"]
    assert [(o, o.at) for o in scene.objects[:len(potato.objects)]] == [(o, o.at) for o in potato.objects]
    from kb.layout import table_box

    boxes = {o.name: table_box(prop_for(o).footprint(), o) for o in scene.objects if o.at is not None}
    for new in ("butter", "milk_cup"):
        for name, box in boxes.items():
            if name != new:
                a = boxes[new]
                assert not (a[0] < box[1] and box[0] < a[1] and a[2] < box[3] and box[2] < a[3]), (new, name)
