"""``sous plan`` from the command line: the paper's usage, a domain expert's new unit, bad input."""

from __future__ import annotations

import json
import re
import textwrap
from pathlib import Path

import pytest
import yaml

from executor.cli import main
from reasoner import SolveOptions
from reasoner.plan import plan_recipe

POTATO = "Cut a potato into half, and pour it into a bowl."


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_plan_prints_schedule_and_writes_files(capsys, tmp_path: Path) -> None:
    code, out, err = run(capsys, "plan", POTATO, "--scene", "paper-potato", "--out", str(tmp_path / "potato"))
    assert code == 0
    assert "makespan 19 s (optimal)" in out
    assert "<- for u5: Cut needs knife in the right hand" in out  # why the grasp was inserted
    files = {p.name for p in (tmp_path / "potato").iterdir()}
    assert files == {"plan.json", "plan.ttl", "graph.svg", "graph.png", "schedule.png"}
    data = json.loads((tmp_path / "potato" / "plan.json").read_text())
    assert data["optimal"] is True and data["makespan"] == 19 and len(data["units"]) == 7
    assert "Cut(half)" in (tmp_path / "potato" / "graph.svg").read_text()


def test_plan_json_and_one_hand(capsys, tmp_path: Path) -> None:
    recipe = tmp_path / "recipe.txt"
    recipe.write_text("1. Heat oil in a frying pan over high heat.\n2. Fry pork.\n")
    code, out, _ = run(capsys, "plan", str(recipe), "--scene", "paper-fry", "--hands", "1", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["hands"] == ["right"]
    assert {u["hand"] for u in data["units"]} == {"right"}
    assert sorted(u["motion"] for u in data["units"] if u["kind"] == "main") == ["Heat", "Pour", "StirFry", "TurnOn"]


TORCH_TTL = """\
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
@prefix skos: <http://www.w3.org/2004/02/skos/core#> .
@prefix sous: <https://w3id.org/sous/ontology#> .
sous:Torch a owl:Class ; rdfs:subClassOf sous:MainMotion ;
    rdfs:label "torch"@en ; skos:altLabel "blowtorch"@en .
sous:Blowtorch a owl:Class ; rdfs:subClassOf sous:Tool ; rdfs:label "blowtorch"@en ;
    skos:altLabel "kitchen torch"@en .
"""

TORCH_LP = """\
% Main motion Torch: the acting hand holds a blowtorch over food that lies on a plate out of
% storage; the food's surface becomes charred.
% Roles: object (the food), tool (a blowtorch), target (a plate).
main_motion(torch).
default_needs(I,object,food) :- instruction(I,torch).
default_needs(I,tool,blowtorch) :- instruction(I,torch).
default_needs(I,target,plate) :- instruction(I,torch).
pre(I,held(tool)) :- instruction(I,torch).
pre(I,on(object,target)) :- instruction(I,torch).
pre(I,accessible(target)) :- instruction(I,torch).
effect(I,state(object,charred)) :- instruction(I,torch).
duration(I,8) :- instruction(I,torch).
"""


def test_domain_expert_adds_a_main_motion_without_python(capsys, tmp_path: Path) -> None:
    units = tmp_path / "units"
    (units / "main").mkdir(parents=True)
    (units / "torch.ttl").write_text(TORCH_TTL)
    (units / "main" / "torch.lp").write_text(TORCH_LP)
    kitchen = yaml.safe_load((Path(__file__).parents[2] / "kb" / "scenes" / "kitchen.yaml").read_text())
    kitchen["name"] = "kitchen-with-blowtorch"
    kitchen["objects"]["blowtorch"] = {"type": "Blowtorch", "place": "right_storage", "at": [0.56, 0.70]}
    scene = tmp_path / "scene.yaml"
    scene.write_text(yaml.safe_dump(kitchen))

    code, out, err = run(capsys, "plan", "Torch the tomato.", "--scene", str(scene), "--units", str(units),
                         "--json")
    assert code == 0, err
    data = json.loads(out)
    (main_unit,) = [u for u in data["units"] if u["kind"] == "main"]
    assert main_unit["motion"] == "Torch"
    subs = sorted((u["motion"], u["inputs"][0]["name"]) for u in data["units"] if u["kind"] == "sub")
    assert subs == [("Grasp", "blowtorch"), ("PickAndPlace", "plate"), ("PickAndPlace", "tomato"),
                    ("Release", "blowtorch")]
    tomato = next(n for n in main_unit["outputs"] if n.get("name") == "tomato")
    assert tomato["place"] == "plate" and "charred" in tomato["state"]

    # without the directory the verb is unknown
    code, _, err = run(capsys, "plan", "Torch the tomato.", "--scene", str(scene))
    assert code == 2 and "torch" in err.lower()


@pytest.mark.parametrize("argv,needle", [
    (["plan", "qwzx plorb zzt"], "unknown verb 'qwzx'"),
    (["plan", "Blorp the potato.", "--scene", "paper-potato"], "nearest known"),
    (["plan", "Cut the pork.", "--scene", "paper-fry"], "Cut(Pork) needs a Knife as its tool; the scene has none"),
    (["plan", "Heat the potato in the bowl.", "--scene", "paper-potato"], "needs a Stove as its heater"),
    (["plan", POTATO, "--scene", "no-such-scene"], "no scene named 'no-such-scene'; known:"),
    (["plan", POTATO, "--hands", "3", "--scene", "paper-potato"], "has 2 hands; cannot use 3"),
])
def test_bad_input_is_a_clear_error_with_exit_code_2(capsys, argv: list[str], needle: str) -> None:
    code, _, err = run(capsys, *argv)
    assert code == 2
    assert needle.lower() in err.lower()
    assert "Traceback" not in err


def test_unreadable_scene_and_malformed_unit_file_name_file_and_line(capsys, tmp_path: Path) -> None:
    bad_scene = tmp_path / "bad.yaml"
    bad_scene.write_text("name: broken\nplaces: [\n")
    code, _, err = run(capsys, "plan", POTATO, "--scene", str(bad_scene))
    assert code == 2 and f"{bad_scene}:3:1: not valid YAML" in err

    units = tmp_path / "units" / "main"
    units.mkdir(parents=True)
    (units / "grate.lp").write_text("% Main motion Grate.\nmain_motion(grate).\ngrated(I :- instruction(I,grate).\n")
    code, _, err = run(capsys, "plan", POTATO, "--scene", "paper-potato", "--units", str(tmp_path / "units"))
    assert code == 2 and f"{units / 'grate.lp'}:3:" in err and "syntax error" in err

    (units / "grate.lp").write_text("main_motion(grate).\n")
    code, _, err = run(capsys, "plan", POTATO, "--scene", "paper-potato", "--units", str(tmp_path / "units"))
    assert code == 2 and "grate.lp:1: a unit file starts with a comment block" in err

    # an unsafe rule parses; clingo finds it only when grounding, and the load reports it, not the planner
    unsafe = "% Main motion Grate.\nmain_motion(grate).\nduration(I,3) :- instruction(J,grate).\n"
    (units / "grate.lp").write_text(unsafe)
    code, _, err = run(capsys, "plan", POTATO, "--scene", "paper-potato", "--units", str(tmp_path / "units"))
    assert code == 2 and "Traceback" not in err
    assert f"{units / 'grate.lp'}:3:1: error: unsafe variables ('I' is unsafe): every variable" in err


def test_two_unit_files_may_not_share_a_helper_predicate(capsys, tmp_path: Path) -> None:
    """A unit's own predicates are its own: had a new unit named its helper as stir_fry.lp names
    fries_in/1, its rules would apply to every fry instruction too."""
    units = tmp_path / "units" / "main"
    units.mkdir(parents=True)
    (units / "deep_fry.lp").write_text(
        "% Main motion DeepFry.\nmain_motion(deep_fry).\nfries_in(I) :- instruction(I,deep_fry).\n"
        "duration(I,20) :- fries_in(I).\n")
    code, _, err = run(capsys, "plan", POTATO, "--scene", "paper-potato", "--units", str(tmp_path / "units"))
    assert code == 2 and "Traceback" not in err
    assert f"{units / 'deep_fry.lp'}:3: 'fries_in' is defined here and in kb/units/main/stir_fry.lp:" in err


def test_a_unit_file_that_says_it_replaces_a_shipped_unit_replaces_it(tmp_path: Path) -> None:
    """``replaces(M).``: the shipped file of motion M is left out -- and only when every motion it gives
    still has a unit (rest.lp gives rest and cool)."""
    from reasoner.library import UnitLibraryError, load_library

    units = tmp_path / "units" / "main"
    units.mkdir(parents=True)
    (units / "slow_cut.lp").write_text(
        "% Main motion Cut, slower.\nmain_motion(cut).\nreplaces(cut).\ndefault_needs(I,object,food) :- "
        "instruction(I,cut).\npre(I,free_hand) :- instruction(I,cut).\neffect(I,state(object,cut_half)) :- "
        "instruction(I,cut).\nduration(I,30) :- instruction(I,cut).\n")
    library = load_library([tmp_path / "units"])
    assert [f.path for f in library.files if "cut" in f.motions] == [str(units / "slow_cut.lp")]
    plan = plan_recipe("Cut the potato.", "kitchen", units=[str(tmp_path / "units")],
                       options=SolveOptions(time_limit=5))
    assert [(u.motion.motion, u.duration) for u in plan.main_units] == [("Cut", 30.0)]
    (units / "still.lp").write_text("% Resting, by hand.\nmain_motion(rest).\n\nreplaces(rest).\n"
                                    "duration(I,1) :- instruction(I,rest).\n")
    with pytest.raises(UnitLibraryError, match=rf"{re.escape(str(units / 'still.lp'))}:4: it replaces "
                                               r"kb/units/main/rest.lp, which also gives cool; give it a unit too"):
        load_library([tmp_path / "units"])


def test_two_unit_files_may_not_give_one_motion_a_unit(capsys, tmp_path: Path) -> None:
    """Both would apply to every cut, with durations that contradict: a file of the shipped one's
    name replaces it, another file for the same motion is refused."""
    units = tmp_path / "units" / "main"
    units.mkdir(parents=True)
    (units / "slice.lp").write_text(
        "% Main motion Cut, slower.\n\nmain_motion(cut).\nduration(I,30) :- instruction(I,cut).\n")
    code, _, err = run(capsys, "plan", POTATO, "--scene", "paper-potato", "--units", str(tmp_path / "units"))
    assert code == 2 and "Traceback" not in err
    assert f"{units / 'slice.lp'}:3: main motion 'cut' already has a unit in kb/units/main/cut.lp" in err
    (units / "slice.lp").rename(units / "cut.lp")  # the shipped unit replaced: no clash
    code, out, err = run(capsys, "plan", POTATO, "--scene", "paper-potato", "--units", str(tmp_path / "units"))
    assert code == 0, err


def test_scene_file_errors_name_the_key(capsys, tmp_path: Path) -> None:
    scene = tmp_path / "scene.yaml"
    scene.write_text(textwrap.dedent("""\
        name: s
        places: {work_space: {center: [0, 0.3]}}
        objects: {knife: {type: Knife, place: drawer}}
    """))
    code, _, err = run(capsys, "plan", POTATO, "--scene", str(scene))
    assert code == 2 and "objects.knife.place: 'drawer' is neither a place" in err


def test_plan_partial_in_a_stocked_kitchen(capsys, tmp_path: Path) -> None:
    recipe = tmp_path / "recipe.txt"
    recipe.write_text("Melt the butter in a frying pan over medium heat. Taste the chicken on a plate.\n"
                      "Cut the tomato into slices.\n")
    code, _, err = run(capsys, "plan", str(recipe), "--time-limit", "5")
    assert code == 2 and "no functional unit for motion Taste" in err and "Traceback" not in err
    out_dir = tmp_path / "plan"
    code, out, err = run(capsys, "plan", str(recipe), "--partial", "--stock", "--time-limit", "5",
                         "--out", str(out_dir))
    assert code == 0, err
    assert "scene kitchen+stocked" in out
    assert "Heat(medium)     butter, frying_pan, stove_burner" in out
    assert "left out (1 pieces of the text; the reader found 3 instructions):" in out
    assert ("text 50-78 'Taste the chicken on a plate': no functional unit does Taste (verb 'taste')"
            in out)
    # the stocked scene is written beside the plan, for `sous run`
    scene = yaml.safe_load((out_dir / "scene.yaml").read_text())
    assert scene["objects"]["butter"]["type"] == "Butter"
    data = json.loads((out_dir / "plan.json").read_text())
    assert data["stats"]["skipped"] == [{"text": "Taste the chicken on a plate", "span": [50, 78],
                                         "reason": "no functional unit does Taste (verb 'taste')",
                                         "instruction": 1}]
