"""Moving a plan's units earlier or to the other hand (reasoner.reorder): a unit that a stage
brought in late, when its hand was busy, runs where that hand waits."""

from __future__ import annotations

import clingo

from kb.recipe import read_recipe
from kb.scene import load_robot, load_scene
from reasoner.facts import instruction_facts, scene_facts
from reasoner.library import load_library
from reasoner.plan import _superclasses_of, instructions_from_reading, vocabulary_for
from reasoner.reorder import improve_by_moves, plan_in_order
from reasoner.search import Search, all_implied, implied_instructions, makespan_of, schedule, used_by_step


def _search(text: str) -> tuple[Search, list[clingo.Symbol]]:
    """The kitchen's full program for ``text``, and a plan of it with the fewest units, the
    shortest of them."""
    vocabulary = vocabulary_for()
    library = load_library()
    instructions, _ = instructions_from_reading(read_recipe(text, vocabulary), library, vocabulary)
    scene = load_scene("kitchen")
    facts = scene_facts(scene, load_robot(scene.robot), _superclasses_of(vocabulary)) + instruction_facts(instructions)
    facts += all_implied(implied_instructions(library, facts))
    search = Search(library, facts, time_limit=30)
    search.ground_base()
    search.settle("filled")
    while True:
        search.add_step()
        status, atoms, _ = search.solve(search.assumptions("done"))
        if atoms is not None:
            break
    search.settle("done")
    while True:
        search.set_bound(makespan_of(atoms) - 1)
        status, better, _ = search.solve()
        if better is None:
            return search, atoms
        atoms = better


def test_a_container_brought_out_late_is_brought_out_while_its_hand_waits() -> None:
    search, plan = _search("Cut the tomato. Put it in the bowl.")
    steps, _ = schedule(plan)
    used = dict(zip(steps, used_by_step(plan).values(), strict=True))
    [bowl] = [a for a in steps if a.name == "pick_and_place" and str(a.arguments[0]) == "bowl"]
    [tomato] = [a for a in steps if a.name == "pick_and_place" and str(a.arguments[0]) == "tomato"]
    # the bowl brought out after the tomato by the same hand: valid, but the knife waits for it
    late = [a for a in steps if a != bowl]
    late.insert(late.index(tomato) + 1, bowl)
    slow = plan_in_order(search, late, used, 5.0)
    assert slow is not None and makespan_of(slow) > makespan_of(plan)
    hands = tuple(sorted({clingo.Function("left"), clingo.Function("right")}, key=str))
    better = improve_by_moves(search, slow, 0, hands)
    assert makespan_of(better) < makespan_of(slow)
    moved, _ = schedule(better)
    assert moved.index(bowl) < moved.index(tomato)  # the bowl comes out while the board is put down
    assert sorted(map(str, moved)) == sorted(map(str, late))  # the same units, in another order
    assert makespan_of(better) == makespan_of(plan)
