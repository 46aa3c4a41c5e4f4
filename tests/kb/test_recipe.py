"""The recipe reader (seed 000, 3.2.2: parse a sentence for the relation between object and motion)."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

from executor.cli import main
from kb.recipe import RecipeError, read_recipe, require_plannable
from ontology.vocabulary import Lemmatizer, Vocabulary

DATA = Path(__file__).resolve().parents[2] / ".." / "shared" / "data" / "recipes"


def word(text: str, span: tuple[int, int]) -> str:
    return text[span[0] : span[1]]


def test_paper_recipe_cut_potato_into_half_and_pour_into_bowl() -> None:
    """Seed 000, Figure 17: "Cut potatoes into half and pour them into a bowl"."""
    text = "Cut a potato into half, and pour it into a bowl."
    cut, pour = read_recipe(text).instructions
    assert (cut.index, cut.motion, cut.verb, word(text, cut.span)) == (0, "Cut", "cut", "Cut")
    assert [(m.cls, m.head, m.text) for m in cut.objects] == [("Potato", "potato", "a potato")]
    assert cut.params == (("manner", "half"),)
    assert cut.target is None and cut.tool is None
    assert (pour.motion, pour.verb, word(text, pour.span)) == ("Pour", "pour", "pour")
    (it,) = pour.objects
    assert (it.text, it.cls, it.head, it.refers_to, word(text, it.span)) == (
        "it",
        "Potato",
        "potato",
        0,
        "it",
    )
    assert (pour.target.cls, pour.target.text) == ("Bowl", "a bowl")
    assert pour.params == ()


def test_paper_recipe_plural_wording() -> None:
    text = "Cut potatoes into half and pour them into a bowl"
    cut, pour = read_recipe(text).instructions
    assert [m.cls for m in cut.objects] == ["Potato"] and cut.params == (("manner", "half"),)
    assert [(m.text, m.cls, m.refers_to) for m in pour.objects] == [("them", "Potato", 0)]
    assert pour.target.cls == "Bowl"


def test_paper_recipe_heat_oil_and_fry_pork() -> None:
    """Seed 000, Figure 19: "Heat oil in a frying pan over high heat and fry pork"."""
    text = "Heat oil in a frying pan over high heat, and fry pork."
    heat, fry = read_recipe(text).instructions
    assert (heat.motion, heat.verb, word(text, heat.span)) == ("Heat", "heat", "Heat")
    assert [m.cls for m in heat.objects] == ["Oil"]
    assert (heat.target.cls, heat.target.text) == ("FryingPan", "a frying pan")
    assert heat.params == (("heat", "high"),)
    assert (fry.motion, fry.verb, word(text, fry.span)) == ("Fry", "fry", "fry")
    assert [m.cls for m in fry.objects] == ["Pork"]
    assert fry.target is None  # the reasoner carries the pan over; the reader invents nothing


def test_dice_is_cut_with_manner_and_put_is_place() -> None:
    text = "Dice the onion and put it in the pan."
    dice, put = read_recipe(text).instructions
    assert (dice.motion, dice.verb, dice.params) == ("Cut", "dice", (("manner", "diced"),))
    assert [m.cls for m in dice.objects] == ["Onion"]
    assert (put.motion, put.verb) == ("Place", "put")
    assert [(m.text, m.cls, m.refers_to) for m in put.objects] == [("it", "Onion", 0)]
    assert put.target.cls == "FryingPan"


def test_leading_phrase_before_the_verb() -> None:
    text = "In a large bowl, whisk the eggs."
    (whisk,) = read_recipe(text).instructions
    assert (whisk.motion, whisk.verb, word(text, whisk.span)) == ("Mix", "whisk", "whisk")
    assert [m.cls for m in whisk.objects] == ["Egg"]
    assert (whisk.target.cls, whisk.target.text) == ("Bowl", "a large bowl")


def test_whisk_together_coordinated_objects() -> None:
    text = "In a large bowl, whisk together flour and salt."
    (whisk,) = read_recipe(text).instructions
    assert whisk.motion == "Mix"
    assert [(m.cls, m.text) for m in whisk.objects] == [("Flour", "flour"), ("Salt", "salt")]
    assert whisk.target.cls == "Bowl"


def test_using_a_tool_and_implicit_object() -> None:
    text = "Using a knife, cut the onion. Add to the pan."
    cut, add = read_recipe(text).instructions
    assert (cut.motion, cut.tool.cls, cut.tool.text) == ("Cut", "Knife", "a knife")
    assert (add.motion, add.verb) == ("Place", "add")
    (implicit,) = add.objects
    assert (implicit.text, implicit.cls, implicit.head, implicit.refers_to) == ("", "Onion", "onion", 0)
    assert implicit.span[0] == implicit.span[1] == add.span[1]
    assert add.target.cls == "FryingPan"


def test_numbered_steps_and_quantities() -> None:
    text = "1. Peel 2 potatoes.\n2. Cut them into cubes with a knife.\n3. Boil for 10 minutes."
    peel, cut, boil = read_recipe(text).instructions
    assert [i.index for i in (peel, cut, boil)] == [0, 1, 2]
    assert [(m.cls, m.quantity) for m in peel.objects] == [("Potato", "2")]
    assert (cut.tool.cls, cut.params) == ("Knife", (("manner", "cubes"),))
    assert [(m.cls, m.refers_to) for m in cut.objects] == [("Potato", 0)]
    assert boil.params == (("duration", "10 min"),)
    assert [(m.cls, m.refers_to) for m in boil.objects] == [("Potato", 1)]
    assert word(text, peel.sentence) == "Peel 2 potatoes"


def test_quantities_units_and_partitives() -> None:
    text = "Whisk together the 2 cups flour, 1/2 teaspoon baking powder, and 1/4 teaspoon salt."
    (whisk,) = read_recipe(text).instructions
    assert [(m.cls, m.quantity) for m in whisk.objects] == [
        ("Flour", "2 cups"),
        ("BakingPowder", "1/2 teaspoon"),
        ("Salt", "1/4 teaspoon"),
    ]
    for m in whisk.objects:
        assert word(text, m.span) == m.text


def test_a_hedged_amount_after_a_preposition_stays_in_its_phrase() -> None:
    """"with about an inch of water": "about" hedges the amount and starts no phrase of its own; shapes
    ("into 12 balls", "into portions") are a manner, and "among"/"between" name a target."""
    (fill,) = read_recipe("Fill a medium pot with about an inch of water.").instructions
    assert [(m.cls, m.quantity) for m in fill.objects] == [("Pot", "a"), ("Water", "an inch")]
    assert fill.params == ()
    (roll,) = read_recipe("Roll the dough into 12 small balls.").instructions
    assert roll.target is None and roll.params == (("manner", "12 small balls"),)
    (divide,) = read_recipe("Divide the kale between two bowls.").instructions
    assert divide.target is not None and divide.target.cls == "Bowl"
    (wrap,) = read_recipe("Wrap the foil around the pan.").instructions
    assert wrap.params == (("around", "the pan"),)  # a place, not an amount


def test_a_particle_that_heads_the_phrase_after_it_stays_a_preposition() -> None:
    """"take the pan off the heat" is Remove (take off) from the heat, not a pan-off-the-heat; "take the
    cookies out of the oven" takes them from the oven, while "spread them out" keeps its particle."""
    (take,) = read_recipe("Take the pan off the heat.").instructions
    assert take.motion == "Remove" and [m.cls for m in take.objects] == ["FryingPan"]
    assert take.params == (("from", "the heat"),)
    (out,) = read_recipe("Take the cookies out of the oven.").instructions
    assert [m.text for m in out.objects] == ["the cookies"] and out.params == (("from", "the oven"),)
    (spread,) = read_recipe("Spread them out onto a baking sheet.").instructions
    assert ("manner", "out") in spread.params and spread.target.cls == "BakingSheet"


def test_participle_clause_is_a_mix_instruction() -> None:
    text = "Add the two eggs one at a time, mixing well after each addition."
    add, mix = read_recipe(text).instructions
    assert (add.motion, [m.cls for m in add.objects]) == ("Place", ["Egg"])
    assert ("manner", "one at a time") in add.params
    assert (mix.motion, mix.verb, word(text, mix.span)) == ("Mix", "mix", "mixing")
    assert ("manner", "well") in mix.params
    assert [(m.cls, m.refers_to) for m in mix.objects] == [("Egg", 0)]


def test_temperature_duration_heat_and_until() -> None:
    r = read_recipe(
        "Preheat the oven to 350°F. Bake for 12-14 minutes until golden brown. "
        "Microwave the plate, covered, on high for 1.5 minutes."
    )
    preheat, bake, micro = r.instructions
    assert (preheat.motion, preheat.objects[0].cls, preheat.params) == (
        "Preheat",
        "Oven",
        (("temperature", "350 F"),),
    )
    assert bake.motion == "Bake" and Vocabulary.default().is_a("Bake", "Heat")
    assert bake.params == (("duration", "12-14 min"), ("until", "golden brown"))
    assert micro.param("duration") == "1.5 min" and micro.param("heat") == "high"
    assert micro.objects[0].cls == "Plate"


def test_control_verbs_and_phrasal_verbs() -> None:
    cases = {
        "Continue to microwave for 30 more seconds": ("Microwave", "microwave"),
        "Let the coffee drain into the mug": ("Drain", "drain"),
        "Use the knife to scoop jelly from the jar": ("Scoop", "scoop"),
        "Turn on the stove": ("TurnOn", "turn"),
        "Turn the heat down to medium": ("AdjustHeat", "turn"),
        "Bring the water to a boil": ("Boil", "bring"),
        "Slowly pour the milk over the cereal": ("Pour", "pour"),
        "When the oil is hot, add the onion": ("Place", "add"),
    }
    for text, (motion, verb) in cases.items():
        first = read_recipe(text).instructions[0]
        assert (first.motion, first.verb) == (motion, verb), text


def test_verbless_ingredient_steps() -> None:
    add = read_recipe("1/2 tsp salt to the pan").instructions[0]
    assert (add.motion, add.verb, add.span[0] == add.span[1]) == ("Place", "add", True)
    assert ([m.cls for m in add.objects], add.target.cls) == (["Salt"], "FryingPan")
    season = read_recipe("pepper to taste").instructions[0]
    assert (season.motion, season.verb, season.params) == ("Season", "season", (("amount", "to taste"),))


def test_unknown_verb_is_reported_with_nearest_words() -> None:
    reading = read_recipe("Blorp the potato.")
    assert reading.instructions == ()
    (item,) = reading.unrecognized
    assert (item.text, item.span) == ("Blorp", (0, 5))
    assert item.reason.startswith("unknown verb 'blorp' (nearest: ")
    with pytest.raises(RecipeError) as err:
        require_plannable(reading)
    message = str(err.value)
    assert "unknown verb 'blorp' at 0-5; nearest known:" in message and "ontology/lexicon.ttl" in message
    assert isinstance(err.value, ValueError) and err.value.word == "blorp"


def test_an_unknown_object_is_never_its_own_nearest_word() -> None:
    """'powder' is a word of labels ("curry powder"), no label itself: those labels are nearest."""
    (item,) = read_recipe("Mix the matcha powder with the water.").unrecognized[:1]
    assert item.reason == "unknown object 'powder' (nearest: chile powder, cocoa powder, curry powder)"
    with pytest.raises(RecipeError, match="nearest known: worcestershire sauce[.]"):
        require_plannable(read_recipe("Stir in the Worcestershire."))


def test_a_food_named_after_with_that_is_no_english_word_is_reported() -> None:
    """"sprinkle with gochugaru" seasons with a food the ontology lacks: reported, not read as a manner
    (the planner would season with whatever seasoning the scene has); "with care" stays a manner."""
    reading = read_recipe("Sprinkle the chicken with gochugaru.")
    assert [u.reason for u in reading.unrecognized] == ["unknown object 'gochugaru' (nearest: none)"]
    careful = read_recipe("Stir the soup with care.")
    assert careful.unrecognized == () and careful.instructions[0].params == (("with", "care"),)


def test_a_verb_that_names_a_motion_only_in_a_phrase_is_reported_alone() -> None:
    """'power' is a motion only as 'power on' / 'power off': alone it is reported, never read as a motion."""
    reading = read_recipe("Power the stove.")
    assert reading.instructions == ()
    (item,) = reading.unrecognized
    assert (item.text, item.span) == ("Power", (0, 5))
    assert "'power on'" in item.reason and "'power off'" in item.reason
    with pytest.raises(RecipeError, match="write the whole phrase"):
        require_plannable(reading)
    (on,) = read_recipe("Power on the stove.").instructions
    assert (on.motion, [m.cls for m in on.objects]) == ("TurnOn", ["Stove"])
    (split,) = read_recipe("Switch the stove on.").instructions
    assert split.motion == "TurnOn"
    # after "to", or as a participle after a comma, it says what the instruction is for: skipped
    for text in ("Cover the pan to keep it warm.", "Slice the greens, keeping them separate."):
        reading = read_recipe(text)
        require_plannable(reading)
        (only,) = reading.instructions
        assert only.target is None and [m.text for m in only.objects] in (["the pan"], ["the greens"])


def test_a_bare_verb_before_one_on_its_product_takes_the_earlier_product() -> None:
    """ "Drain and set aside": the pasta is drained; set aside takes what was drained, not itself."""
    cook, drain, aside = read_recipe("Cook the pasta, then drain and set aside.").instructions
    assert [m.cls for m in cook.objects] == ["Pasta"]
    assert [(m.cls, m.refers_to) for m in drain.objects] == [("Pasta", 0)]
    assert [(m.cls, m.refers_to) for m in aside.objects] == [("Pasta", 1)]
    # named objects are still shared: "Peel and dice the onion"
    peel, dice = read_recipe("Peel and dice the onion.").instructions
    assert [m.text for m in peel.objects] == [m.text for m in dice.objects] == ["the onion"]


def test_a_bare_verb_shares_the_next_verbs_phrases_not_what_its_word_means() -> None:
    """ "Peel and dice the onion": dicing is cutting into dice, which the peeling is not; "over high
    heat" and "into halves" are phrases of the text, shared by both verbs."""
    peel, dice = read_recipe("Peel and dice the onion.").instructions
    assert peel.params == () and dice.params == (("manner", "diced"),)
    peel, cut = read_recipe("Peel and cut the potato into halves.").instructions
    assert peel.params == cut.params == (("manner", "half"),)


def test_the_product_of_seasoning_is_the_food_seasoned() -> None:
    """ "Season the pork with pepper, then fry it": it is the pork; the pepper stays in its shaker."""
    _, fry = read_recipe("Season the pork with pepper, then fry it.").instructions
    assert [(m.cls, m.refers_to) for m in fry.objects] == [("Pork", 0)]
    _, cut = read_recipe("Sprinkle pepper over the tomato, then cut it.").instructions
    assert [(m.cls, m.refers_to) for m in cut.objects] == [("Tomato", 0)]
    # a mixture is all that was mixed
    _, pour = read_recipe("Mix the egg with salt, then pour it into the frying pan.").instructions
    assert [m.cls for m in pour.objects] == ["Egg", "Salt"]


def test_a_pronoun_target_is_the_product_of_the_step_before() -> None:
    """ "Heat the oil, then fry the onion in it": the frying is in the oil (it was a parameter)."""
    _, fry = read_recipe("Heat the oil, then fry the onion in it.").instructions
    assert fry.target is not None and (fry.target.cls, fry.target.refers_to) == ("Oil", 0)
    assert fry.params == ()
    (alone,) = read_recipe("Fry the onion in it.").instructions
    assert alone.target is None and alone.params == (("in", "it"),)


def test_what_a_step_made_is_named_by_what_it_is() -> None:
    """ "Put the slices on the plate" after slicing the tomato puts the tomato there; "the mixture"
    after a mix is all that was mixed (they were unknown objects, or a Mixture the scene lacks)."""
    *_, put = read_recipe("Cut the tomato into slices. Put the slices on the plate.").instructions
    assert [(m.cls, m.refers_to) for m in put.objects] == [("Tomato", 0)]
    *_, pour = read_recipe("Mix the egg with salt. Pour the mixture into the frying pan.").instructions
    assert [(m.cls, m.refers_to) for m in pour.objects] == [("Egg", 0), ("Salt", 0)]
    (alone,) = read_recipe("Pour the mixture into the frying pan.").instructions
    assert [m.cls for m in alone.objects] == ["Mixture"]


def test_add_with_no_target_adds_to_the_vessel_of_the_step_before() -> None:
    """ "Heat the frying pan. Add the oil." adds the oil to the pan (the planner put it into a bowl)."""
    _, add = read_recipe("Heat the frying pan over medium heat. Add the oil and the onion.").instructions
    assert add.target is not None and (add.target.cls, add.target.refers_to, add.target.text) == ("FryingPan", 0, "")
    *_, add = read_recipe("Pour the water into the pot. Add the potato.").instructions
    assert (add.target.cls, add.target.refers_to) == ("Pot", 0)
    (alone,) = read_recipe("Add the potato.").instructions
    assert alone.target is None


def test_require_plannable_accepts_a_clean_reading_and_rejects_empty_text() -> None:
    require_plannable(read_recipe("Cut a potato into half."))
    with pytest.raises(RecipeError, match="no cooking instruction"):
        require_plannable(read_recipe("   "))


def test_to_json_document() -> None:
    doc = read_recipe("Cut a potato into half, and pour it into a bowl.").to_json()
    assert [i["motion"] for i in doc["instructions"]] == ["Cut", "Pour"]
    assert doc["instructions"][1]["objects"][0]["refers_to"] == 0
    assert doc["instructions"][0]["params"] == [["manner", "half"]]
    assert doc["unrecognized"] == []
    json.dumps(doc)


def test_vocabulary_lookups() -> None:
    v = Vocabulary.default()
    assert v.lookup_motion("dice") == "Dice" and v.reported_motion("Dice") == ("Cut", ("diced",))
    assert v.lookup_motion("turn on") == "TurnOn" and v.lookup_motion("blorp") is None
    assert v.lookup_object(["large", "cutting", "board"]) == "CuttingBoard"
    assert v.lookup_object(["extra", "virgin", "olive", "oil"]) == "ExtraVirginOliveOil"
    assert v.is_a("ExtraVirginOliveOil", "Seasoning") and "Oil" in v.superclasses("ExtraVirginOliveOil")
    assert v.labels("Dice")[0] == "dice"
    assert "blend" in v.nearest("blendd", "motion")
    assert Lemmatizer.verb("chopped")[0] == "chop" and Lemmatizer.noun("tomatoes")[0] == "tomato"


def test_cli_parse_text_file_and_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["parse", "Cut a potato into half, and pour it into a bowl."]) == 0
    out = capsys.readouterr().out
    assert "Cut" in out and "Pour" in out and "manner=half" in out
    recipe = tmp_path / "recipe.txt"
    recipe.write_text("1. Heat oil in a frying pan.\n2. Fry pork.\n3. Blorp it.\n", encoding="utf-8")
    assert main(["parse", str(recipe), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [i["motion"] for i in doc["instructions"]] == ["Heat", "Fry"]
    assert [u["text"] for u in doc["unrecognized"]] == ["Blorp"]


def test_cli_parse_nothing_readable_exits_2() -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "executor.cli", "parse", "blorp the zorg"],
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[2],
    )
    assert proc.returncode == 2
    assert proc.stderr.startswith("sous: ") and "blorp" in proc.stderr and "Traceback" not in proc.stderr


def _gold(gold: str) -> set[str]:
    vocab = Vocabulary.default()
    out = {gold.lower()}
    for w in gold.lower().replace("/", " ").split():
        if w not in ("and", "or"):
            lemmas = Lemmatizer.verb(w)
            out.add(next((lem for lem in lemmas if vocab.is_verb(lem)), lemmas[0]))
    return out


def test_real_data_thresholds() -> None:
    """CaptainCook4D main verbs >= 90%; recipe-scrapers steps with an action >= 85%."""
    tsv, jsonl = DATA / "captaincook4d_steps.tsv", DATA / "recipe_scrapers_dev.jsonl"
    if not (tsv.is_file() and jsonl.is_file()):
        pytest.skip(f"recipe data not found under {DATA}")
    rows = list(csv.DictReader(tsv.open(encoding="utf-8"), delimiter="\t"))
    hits = 0
    for row in rows:
        reading = read_recipe(row["text"])
        hits += bool(reading.instructions) and reading.instructions[0].verb in _gold(row["gold_verb"])
    assert hits / len(rows) >= 0.90
    steps = [s for line in jsonl.open(encoding="utf-8") if line.strip() for s in json.loads(line)["steps"]]
    covered = sum(bool(read_recipe(s).instructions) for s in steps)
    assert covered / len(steps) >= 0.85


def test_reader_degrades_to_suffix_rules_without_lemminflect() -> None:
    code = (
        "import sys; sys.modules['lemminflect'] = None\n"
        "from kb.recipe import read_recipe\n"
        "from ontology.vocabulary import Lemmatizer\n"
        "r = read_recipe('Dice the onions and put them in the pan.')\n"
        "rows = [(i.motion, i.verb, [m.cls for m in i.objects]) for i in r.instructions]\n"
        "print(Lemmatizer.available, rows)\n"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[2],
        check=True,
    )
    assert proc.stdout.strip() == "False [('Cut', 'dice', ['Onion']), ('Place', 'put', ['Onion'])]"
