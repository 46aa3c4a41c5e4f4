"""FOON subgraphs planned for two hands (seed 000, 3.1-3.3): the FOON units become main units, the
planner inserts the sub-units, gives work to both hands and reaches FOON's goal states."""

from __future__ import annotations

import json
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
        realised = "stir_fry" if _unit_motion(ins.motion, library) == "fry" else _unit_motion(ins.motion, library)
        assert snake(unit.motion.motion) in (realised, snake(ins.motion))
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
    assert "portioned" in {n.name: n for n in plan.final}["sandwich"].state
