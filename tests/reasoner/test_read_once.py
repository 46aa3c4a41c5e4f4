"""The bounds (reasoner.bounds) and the plan read back (reasoner.extract) convert each clingo
symbol once into Python values (seed 000, 3.2.2-3.3): what they read must be what the atoms say,
names that are strings (quotes, commas) included."""

from __future__ import annotations

import clingo

from reasoner.bounds import Landmarks, resource_lower_bound, temporal_lower_bound, unit_lower_bound, unreachable_inputs
from reasoner.extract import _index, _World
from reasoner.search import GroundAtoms

_PROBLEM = """
action(grasp(knife,left)). action(pick(potato,left)). action(main(0,left,none)).
duration(grasp(knife,left),2). duration(pick(potato,left),5). duration(main(0,left,none),10). duration(0,10).
add(grasp(knife,left),at(knife,left)). add(pick(potato,left),at(potato,work_space)).
uses(grasp(knife,left),knife). uses(pick(potato,left),potato).
uses(main(0,left,none),knife). uses(main(0,left,none),potato).
pre(main(0,left,none),at(knife,left)). pre(main(0,left,none),accessible(potato)).
place_type(work_space,work_space). place_type(storage,storage).
init(at(knife,storage)). init(at(potato,storage)).
object(knife). object(potato). hand(left).
text(0). main_of(main(0,left,none),0). role(0,object,potato). role(0,tool,knife).
"""


def _ground(extra: str = "") -> GroundAtoms:
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], _PROBLEM + extra)
    ctl.ground([("base", [])])
    return GroundAtoms(ctl)


def test_the_landmarks_of_a_cut_are_the_knife_in_hand_and_the_potato_out_of_storage() -> None:
    ground = _ground()
    marks = Landmarks(ground)
    # accessible(potato): the unit that puts the potato on the work space (not a storage place)
    assert marks.needed(clingo.Number(0)) == {"at(knife,left)": {"grasp(knife,left)"},
                                              "accessible(potato)": {"pick(potato,left)"}}
    assert marks.needed(clingo.Number(0)) is not marks.needed(clingo.Number(0))  # a copy each time
    assert unit_lower_bound(marks) == 3
    # the potato comes out at 5 s, the cut takes 10 s
    assert temporal_lower_bound(ground) == 15
    assert resource_lower_bound(marks, True) == 15
    assert unreachable_inputs(ground, clingo.Number(0)) == []


def test_an_input_no_unit_makes_is_unreachable_and_leaves_no_temporal_bound() -> None:
    ground = _ground("pre(main(0,left,none),state(potato,peeled)).")
    peeled = clingo.Function("state", [clingo.Function("potato"), clingo.Function("peeled")])
    assert unreachable_inputs(ground, clingo.Number(0)) == [peeled]
    assert temporal_lower_bound(ground) == 0


def _holds(fluent: clingo.Symbol, t: int) -> clingo.Symbol:
    return clingo.Function("holds", [fluent, clingo.Number(t)])


def test_the_plan_reads_objects_whose_names_are_strings_with_commas() -> None:
    beater = clingo.String('egg "beater", hand')
    at_left = clingo.Function("at", [beater, clingo.Function("left")])
    clean = clingo.Function("state", [beater, clingo.Function("clean")])
    atoms = [_holds(clingo.Function("at", [beater, clingo.Function("drawer")]), 0), _holds(at_left, 2),
             _holds(clean, 2), clingo.Function("occ", [clingo.Function("grasp"), clingo.Number(2)])]
    world = _World(_index(atoms), ("left", "right"), {'egg "beater", hand': "EggBeater"})
    node = world.object_node('egg "beater", hand', 3)
    assert (node.place, node.state) == ("left_hand", ("clean",))
    assert world.object_node('egg "beater", hand', 1).place == "drawer"
    assert world.holds_at(at_left, 3) and not world.holds_at(at_left, 1)
    assert world.hand_node("left", 2).holding == 'egg "beater", hand'
