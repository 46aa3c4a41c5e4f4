"""The hand bound (reasoner.hand_bounds): work only one hand can do, and the hand-overs that would
let the other hand help (seed 000, 3.3 and E-1).  A bound must never exceed a real plan's makespan,
and it must count where the one-object bound does not."""

from __future__ import annotations

import clingo

from reasoner import plan_recipe
from reasoner.bounds import Landmarks, ObjectLoad, object_loads, resource_lower_bounds
from reasoner.hand_bounds import Relaxation, _least_makespan, forced_work, hand_lower_bound, tool_sequence
from reasoner.search import GroundAtoms
from tests.reasoner.test_landmarks import _grounded, _problems

# Two cuts with a knife that only the right arm reaches where the scene has it: the left hand can
# hold it only after a hand-over, and cannot put it back.
_PROBLEM = """
hand(left). hand(right). object(knife). object(potato). object(board).
place_type(right_storage,storage). place_type(work_space,work_space).
origin(knife,right_storage). init(at(knife,right_storage)). init(at(potato,board)).
init(at(board,work_space)). out_of_reach(left,knife).
action(grasp(knife,H)) :- hand(H).
acting(grasp(knife,H),H) :- hand(H).
pre(grasp(knife,H),free(H)) :- hand(H).
pre(grasp(knife,H),loose(knife)) :- hand(H).
add(grasp(knife,H),at(knife,H)) :- hand(H).
duration(grasp(knife,H),2) :- hand(H).
action(release(knife,H)) :- hand(H).
acting(release(knife,H),H) :- hand(H).
pre(release(knife,H),at(knife,H)) :- hand(H).
add(release(knife,H),at(knife,right_storage)) :- hand(H).
duration(release(knife,H),2) :- hand(H).
unreachable(release(knife,left)).
action(hand_over(knife,H1,H2)) :- hand(H1), hand(H2), H1 != H2.
acting(hand_over(knife,H1,H2),H2) :- action(hand_over(knife,H1,H2)).
support(hand_over(knife,H1,H2),H1) :- action(hand_over(knife,H1,H2)).
uses(hand_over(knife,H1,H2),H1) :- action(hand_over(knife,H1,H2)).
pre(hand_over(knife,H1,H2),at(knife,H1)) :- action(hand_over(knife,H1,H2)).
pre(hand_over(knife,H1,H2),free(H2)) :- action(hand_over(knife,H1,H2)).
add(hand_over(knife,H1,H2),at(knife,H2)) :- action(hand_over(knife,H1,H2)).
duration(hand_over(knife,H1,H2),3) :- action(hand_over(knife,H1,H2)).
text(0). text(1). duration(0,10). duration(1,10).
action(main(I,H,none)) :- text(I), hand(H).
main_of(main(I,H,none),I) :- action(main(I,H,none)).
acting(main(I,H,none),H) :- action(main(I,H,none)).
pre(main(I,H,none),at(knife,H)) :- action(main(I,H,none)).
uses(main(I,H,none),potato) :- action(main(I,H,none)).
uses(main(I,H,none),board) :- action(main(I,H,none)).
duration(main(I,H,none),10) :- action(main(I,H,none)).
role(I,object,potato) :- text(I). role(I,tool,knife) :- text(I).
uses(A,knife) :- action(A), not main_of(A,_).
uses(A,H) :- acting(A,H).
"""


def _ground() -> GroundAtoms:
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], _PROBLEM)
    ctl.ground([("base", [])])
    return GroundAtoms(ctl)


def test_without_a_hand_over_the_right_hand_does_both_cuts_and_takes_and_returns_the_knife() -> None:
    ground = _ground()
    relax, marks = Relaxation(ground), Landmarks(ground)
    hand_overs = frozenset({"hand_over(knife,left,right)", "hand_over(knife,right,left)"})
    # the left hand never takes the knife where the scene has it: it cuts only after a hand-over
    fired, _, done = relax.run(frozenset())
    assert done and "grasp(knife,left)" not in fired and "main(0,left,none)" in fired
    fired, _, done = relax.run(hand_overs)
    assert done and "main(0,left,none)" not in fired and "main(0,right,none)" in fired
    # every plan: the right hand grasps the knife and puts it back (2 + 2 s)
    assert forced_work(relax, marks, frozenset(), True) == {"right": 4, "left": 0}
    # no hand-over: both cuts too
    assert forced_work(relax, marks, hand_overs, True) == {"right": 24, "left": 0}
    # the cuts wait for the knife (2 s): then 20 s of cuts and the release
    assert tool_sequence(relax, marks, lambda unit: 2.0 if unit.startswith("main") else 0.0,
                         hand_overs, True) == {"right": 24, "left": 0}


def test_a_hand_over_costs_the_busiest_object_both_ways() -> None:
    ground = _ground()
    marks = Landmarks(ground)
    def board(seconds: int) -> dict[str, ObjectLoad]:
        return {"board": ObjectLoad(frozenset(), (), seconds, 0)}

    # the left cannot put the knife back, so a knife handed over is handed back: 2 x 3 s
    assert hand_lower_bound(ground, marks, board(16), True) == 22
    assert hand_lower_bound(ground, marks, board(20), True) == 24  # the right does it all
    assert hand_lower_bound(ground, marks, board(4), True) == 10


def test_two_tools_in_one_hand_are_changed_between_their_units(monkeypatch) -> None:
    # the right hand alone reaches the peeler and the knife: between the peel and the chop it puts
    # one back and takes the other, while the board waits -- the one-object bound misses that
    plan = None

    def run():
        nonlocal plan
        plan = plan_recipe("Peel the potato. Chop the potato.", "kitchen")

    (library, facts, kwargs), *_ = _problems(monkeypatch, run)
    ground = GroundAtoms(_grounded(library, facts, kwargs).ctl)
    marks = Landmarks(ground)
    per_object = resource_lower_bounds(marks, True)
    bound = hand_lower_bound(ground, marks, object_loads(marks, True), True)
    assert max(per_object.values()) < bound == plan.makespan
    assert plan.optimal and plan.lower_bound == plan.makespan == 34
    # the plan's statistics say which bound proved it
    assert plan.stats["bounds"]["hand"] == 34 and plan.stats["bounds"]["object"] == max(per_object.values())
    peel, chop = (u for u in plan.main_units)
    between = [u.motion.motion for u in plan.sub_units if peel.end <= u.start and u.end <= chop.start]
    assert sorted(between) == ["Grasp", "Release"]


def test_the_hand_bound_never_exceeds_an_optimal_plan(monkeypatch) -> None:
    import reasoner.solve as solve

    for text in ("Peel the garlic. Peel the potato.", "Cut the tomato. Put the tomato in the bowl.",
                 "Peel the potato. Peel the onion."):
        with monkeypatch.context() as patch:
            patch.setattr(solve, "hand_lower_bound", lambda *args: 0)
            unbounded = plan_recipe(text, "kitchen")
        assert unbounded.optimal
        found: list[int] = []

        def recorded(*args, found=found):
            found.append(hand_lower_bound(*args))
            return found[-1]

        with monkeypatch.context() as patch:
            patch.setattr(solve, "hand_lower_bound", recorded)
            bounded = plan_recipe(text, "kitchen")
        assert found and found[0] <= unbounded.makespan, text
        assert bounded.makespan == unbounded.makespan, text


_SESSIONS = [  # the right hand peels the potato, chops it and peels the garlic, on the board
    "unit(peel_potato,peeler,10,1).", "unit(chop_potato,knife,10,1).", "unit(peel_garlic,peeler,10,1).",
    "before(peel_potato,chop_potato).", "take(peeler,2). let_go(peeler,2).", "take(knife,2). let_go(knife,2).",
    "sessions(3).", "hands_free.", "text_tail(2).", "late(0).",
    # the left hand sets the garlic on the board, before its peel
    "filler(garlic,4).", "needs(garlic,peel_garlic).",
]


def test_the_board_waits_while_the_hand_changes_tools_unless_the_other_hand_fills_the_change() -> None:
    # board, potato, garlic (4 s each) and three 10 s units: 42 s of work.  Either the garlic comes
    # first, and the board waits 4 s for the change to the knife; or it fills that change, and the
    # hand changes back to the peeler for it -- 4 s again.  Then the knife is put back (2 s).
    assert _least_makespan([*_SESSIONS, "work(42)."], 40, 60, 5.0) == 48
    assert _least_makespan([*_SESSIONS, "work(42)."], 50, 60, 5.0) == 50  # nothing above 48 is refuted
    # the peel of the garlic needs no garlic brought (it lies there): no change can be filled
    facts = [f for f in _SESSIONS if not f.startswith(("filler", "needs"))]
    assert _least_makespan([*facts, "work(38)."], 30, 60, 5.0) == 44
    # a hand that must change tools once more than it has tools works 4 s more: 40 s of own work
    # in every plan (one change per tool counted) is 48 s with a third session, 44 s with two
    assert _least_makespan([*_SESSIONS, "work(42).", "change(4).", "hand_base(36)."], 40, 60, 5.0) == 48
    assert _least_makespan([*_SESSIONS, "work(20).", "change(4).", "hand_base(36)."], 20, 60, 5.0) == 44
    # all refuted up to the last tried: the bound is one more
    assert _least_makespan([*_SESSIONS, "work(42)."], 40, 45, 5.0) == 46


def test_a_change_of_tools_the_other_hand_cannot_fill_proves_a_plan_optimal() -> None:
    # only the right hand takes the peeler and the knife, and only it reaches the cucumber: the
    # board waits 4 s while it changes tools, whichever the order (the left hand has nothing to
    # set on the board then that is not needed before); the one-object bound misses those 4 s
    plan = plan_recipe("Peel the potato. Chop the potato. Peel the cucumber. Peel the garlic.", "kitchen")
    bounds = plan.stats["bounds"]
    assert bounds["hand"] == bounds["object"] + 4 == plan.makespan == 62
    assert plan.optimal
    changes = [u for u in plan.sub_units if u.motion.motion in ("Grasp", "Release") and u.hand == "right"]
    assert len(changes) >= 4  # each tool taken up and put back
