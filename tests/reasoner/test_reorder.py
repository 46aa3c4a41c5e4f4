"""Moving a plan's units earlier or to the other hand (reasoner.reorder): a unit that a stage
brought in late, when its hand was busy, runs where that hand waits."""

from __future__ import annotations

import clingo

from kb.recipe import read_recipe
from kb.scene import load_robot, load_scene
from reasoner.facts import instruction_facts, scene_facts
from reasoner.library import load_library
from reasoner.plan import instructions_from_reading, superclasses_of, vocabulary_for
from reasoner.reorder import improve_by_moves, plan_in_order
from reasoner.search import Search, all_implied, implied_instructions, makespan_of, schedule, used_by_step


def _search(text: str) -> tuple[Search, list[clingo.Symbol]]:
    """The kitchen's full program for ``text``, and a plan of it with the fewest units, the
    shortest of them."""
    vocabulary = vocabulary_for()
    library = load_library()
    instructions, _ = instructions_from_reading(read_recipe(text, vocabulary), library, vocabulary)
    scene = load_scene("kitchen")
    facts = scene_facts(scene, load_robot(scene.robot), superclasses_of(vocabulary)) + instruction_facts(instructions)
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


def test_a_tool_put_down_to_fetch_something_is_kept_in_hand_once_that_is_fetched_first() -> None:
    # the right hand alone reaches the cucumber and the peeler: it puts the peeler down between
    # the two peels to set the cucumber on the board, and takes it up again
    search, plan = _search("Peel the potato. Peel the cucumber.")
    steps, _ = schedule(plan)
    used = dict(zip(steps, used_by_step(plan).values(), strict=True))
    by_name = {str(a): a for a in search.actions}
    interrupted = [by_name[name] for name in (
        "pick_and_place(cutting_board,work_space,left)", "pick_and_place(potato,cutting_board,left)",
        "grasp(peeler,right)", "main(0,right,none)", "release(peeler,right)",
        "pick_and_place(cucumber,cutting_board,right)", "grasp(peeler,right)", "main(1,right,none)",
        "release(peeler,right)")]
    search.add_step(len(interrupted) - search.horizon)
    slow = plan_in_order(search, interrupted, used, 5.0)
    assert slow is not None and makespan_of(slow) == makespan_of(plan) + 4
    hands = tuple(sorted({clingo.Function("left"), clingo.Function("right")}, key=str))
    better = improve_by_moves(search, slow, 0, hands)
    moved, _ = schedule(better)
    assert makespan_of(better) == makespan_of(plan)
    assert [str(a) for a in moved].count("grasp(peeler,right)") == 1  # one stay of the peeler
    assert len(moved) == len(interrupted) - 2
    assert moved.index(by_name["pick_and_place(cucumber,cutting_board,right)"]) < moved.index(
        by_name["grasp(peeler,right)"])


def test_units_keep_their_order_only_where_one_changes_what_the_other_needs() -> None:
    from reasoner.interference import Interference

    search, plan = _search("Peel the potato. Peel the cucumber.")
    steps, _ = schedule(plan)
    used = dict(zip(steps, used_by_step(plan).values(), strict=True))
    by_name = {str(a): a for a in steps}
    interference = Interference(search, {"left", "right"})
    peel_potato, peel_cucumber = by_name["main(0,right,none)"], by_name["main(1,right,none)"]
    # two peels on one board with one peeler: either may come first (the text's order does not bind)
    assert not interference.ordered(peel_potato, peel_cucumber, used)
    # the potato is peeled only once it is on the board, and the board is set out first
    assert interference.ordered(by_name["pick_and_place(potato,cutting_board,left)"], peel_potato, used)
    assert interference.ordered(by_name["pick_and_place(cutting_board,work_space,left)"],
                                by_name["pick_and_place(potato,cutting_board,left)"], used)
    # the hands: the left arm does not reach the peeler where the scene has it, nor is a hand that
    # holds the peeler free to set out the board
    grasp_left = next(a for a in search.actions if str(a) == "grasp(peeler,left)")
    assert not interference.feasible([grasp_left])
    assert interference.feasible(steps)
    board_by_right = next(a for a in search.actions if str(a) == "pick_and_place(cutting_board,work_space,right)")
    assert not interference.feasible([by_name["grasp(peeler,right)"], board_by_right])


def test_a_stay_of_the_knife_is_handed_to_the_other_hand_for_its_last_cuts() -> None:
    from reasoner.interference import Interference
    from reasoner.reorder import _handed_stays

    # the right arm alone reaches the knife; the left may cut with it once it is handed over, and
    # hands it back to be put back where the scene had it
    search, plan = _search("Cut the tomato. Cut the cucumber.")
    steps, times = schedule(plan)
    used = dict(zip(steps, used_by_step(plan).values(), strict=True))
    seconds = {a: times[t][1] - times[t][0] for t, a in zip(sorted(times), steps, strict=True)}
    assert [str(a) for a in steps if a.name in ("grasp", "release", "main")][0] == "grasp(knife,right)"
    hands = tuple(sorted({clingo.Function("left"), clingo.Function("right")}, key=str))
    last = clingo.Number(search.horizon)
    known = {a for a in search.actions if search.ctl.symbolic_atoms[clingo.Function("occ", [a, last])] is not None}
    interference = Interference(search, {"left", "right"})
    handed = _handed_stays(steps, used, seconds, hands, known, interference)
    assert len(handed) == 2  # the left cuts both, or the second only
    for order in handed:
        names = [str(a) for a in order]
        over, back = names.index("hand_over(knife,right,left)"), names.index("hand_over(knife,left,right)")
        assert over < back < names.index("release(knife,right)")
        assert all(a.arguments[1].name == "left" for a in order[over:back] if a.name == "main")
        assert interference.feasible(order)
        checked = plan_in_order(search, order, used, 5.0)
        assert checked is not None  # the planning program agrees: a valid plan
        assert makespan_of(checked) == makespan_of(plan) + 6  # the two hand-overs, on one board


def test_a_serial_schedule_generation_starts_each_unit_as_early_as_its_predecessors_and_hands_allow() -> None:
    from reasoner.interference import Interference, Precedence, compacted
    from reasoner.search import earliest_times

    search, plan = _search("Cut the tomato. Put it in the bowl.")
    steps, times = schedule(plan)
    used = dict(zip(steps, used_by_step(plan).values(), strict=True))
    seconds = {a: times[t][1] - times[t][0] for t, a in zip(sorted(times), steps, strict=True)}
    [bowl] = [a for a in steps if a.name == "pick_and_place" and str(a.arguments[0]) == "bowl"]
    [tomato] = [a for a in steps if a.name == "pick_and_place" and str(a.arguments[0]) == "tomato"]
    # the bowl set out after the tomato by the same hand: valid, but the knife waits for it
    late = [a for a in steps if a != bowl]
    late.insert(late.index(tomato) + 1, bowl)
    interference = Interference(search, {"left", "right"})
    assert interference.feasible(late)

    def span(order: list[clingo.Symbol]) -> int:
        return max(end for _, end in earliest_times([(seconds[a], used[a]) for a in order]))

    assert span(late) == makespan_of(plan) + 4
    precede = Precedence(interference, used)(late)
    put = next(k for k, a in enumerate(late) if a.name == "main" and a.arguments[0].number == 1)
    assert late.index(bowl) in precede[put]  # "Put it in the bowl" waits for the bowl
    assert late.index(tomato) not in precede[late.index(bowl)]  # the bowl need not wait for the tomato
    order = compacted(late, seconds, used, precede, interference)
    assert order is not None and sorted(map(str, order)) == sorted(map(str, late))
    assert order.index(bowl) < order.index(tomato)
    assert span(order) == makespan_of(plan)
    checked = plan_in_order(search, order, used, 5.0)
    assert checked is not None and makespan_of(checked) == makespan_of(plan)


def test_the_text_orders_two_instructions_only_where_the_plans_roles_make_them_share_an_object() -> None:
    from reasoner.interference import Interference

    # a shaker's salt could be poured from any container, the pot too: after(0,1) is ground, not
    # a fact; in this plan the seasoning shares nothing with the pot, and either may come first
    search, plan = _search("Put the cucumber in the pot. Season the carrot with salt.")
    steps, _ = schedule(plan)
    used = dict(zip(steps, used_by_step(plan).values(), strict=True))
    after = {str(a.symbol): a.is_fact for a in search.ctl.symbolic_atoms.by_signature("after", 2)}
    assert after["after(0,1)"] is False
    put, season = sorted((a for a in steps if a.name == "main"), key=lambda a: a.arguments[0].number)
    assert not (used[put] & used[season]) - {"left", "right"}
    assert not Interference(search, {"left", "right"}).ordered(put, season, used)
