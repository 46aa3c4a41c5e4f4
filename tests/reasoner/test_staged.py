"""Stage-by-stage planning (seed 000, Fig. 9's loop as answer-set stages): what a stage is told."""

from __future__ import annotations

import clingo
import pytest

from reasoner.staged import _closure, _Facts, _improvement_share


def _symbols(*names: str) -> frozenset[clingo.Symbol]:
    return frozenset(clingo.Function(n) for n in names)


def test_a_stage_keeps_the_facts_of_its_objects_even_when_a_class_is_named_like_an_object() -> None:
    objects = _symbols("bowl", "container", "rice")
    facts = _Facts(["object(bowl).", "isa(bowl,container).", "isa(bowl,bowl).", "object(container).",
                    "isa(container,container).", "origin(rice,container).", "role(3,container,bowl).",
                    "place(left_storage)."], objects)
    kept = facts.about(set(_symbols("bowl")))
    assert kept == ["object(bowl).", "isa(bowl,container).", "isa(bowl,bowl).", "role(3,container,bowl).",
                    "place(left_storage)."]
    # rice lies in the object called container: a fact about both needs both
    assert "origin(rice,container)." not in kept
    assert "origin(rice,container)." in facts.about(set(_symbols("rice", "container")))


def _at(obj: str, where: str) -> clingo.Symbol:
    return clingo.Function("at", [clingo.Function(obj), clingo.Function(where)])


def _lying(**where: str) -> dict[clingo.Symbol, set[clingo.Symbol]]:
    """The fluents of objects that each lie on or in one place, object or hand."""
    return {clingo.Function(obj): {_at(obj, x)} for obj, x in where.items()}


def test_a_stage_knows_what_lies_on_or_in_its_objects_what_they_lie_on_and_what_a_hand_holds() -> None:
    fluents = _lying(rice="bowl", bowl="tray", tray="work_space", knife="left", pot="stove")
    kept = _closure(set(_symbols("bowl")), fluents, set(_symbols("left", "right")), {})
    assert kept == set(_symbols("rice", "bowl", "tray", "knife"))


def test_a_stage_knows_where_a_held_tool_goes_back_to() -> None:
    """FOON-111 0047: the foil a hand still holds from the stage before goes back into its box
    when released; a stage that did not know the box could never free that hand."""
    fluents = _lying(foil="left", box="shelf", shelf="left_storage", bean="plate", plate="work_space")
    homes = {clingo.Function("foil"): clingo.Function("box"), clingo.Function("bean"): clingo.Function("plate")}
    kept = _closure(set(_symbols("bean")), fluents, set(_symbols("left", "right")), homes)
    assert kept == set(_symbols("foil", "box", "shelf", "bean", "plate"))
    # no object in the hand: the box is nobody's home in the stage
    fluents[clingo.Function("foil")] = {_at("foil", "box")}
    kept = _closure(set(_symbols("bean")), fluents, set(_symbols("left", "right")), homes)
    assert kept == set(_symbols("bean", "plate"))



def _where(fluents: dict[clingo.Symbol, set[clingo.Symbol]]) -> dict[clingo.Symbol, clingo.Symbol]:
    return {o: f.arguments[1] for o, found in fluents.items() for f in found if f.name == "at"}


def test_a_container_role_knows_only_the_candidates_that_already_hold_what_it_must_hold() -> None:
    """Pour's source, mix's bowl: of the containers that could serve, a stage knows those that hold
    the unit's ingredients already -- all of them when none holds them all (filling one first)."""
    from reasoner.staged import Relevance

    mix = clingo.Number(4)
    bowls = _symbols("bowl", "pot", "cup")
    relevance = Relevance(
        objects=bowls | _symbols("egg", "flour", "whisk"),
        of_instruction={mix: _symbols("whisk")},
        initial={},
        containers={mix: ((bowls, (_symbols("egg"), _symbols("flour"))),)},
    )
    together = {clingo.Function("egg"): {_at("egg", "pot")}, clingo.Function("flour"): {_at("flour", "pot")}}
    assert relevance.seed([mix], _where(together)) == set(_symbols("pot", "egg", "flour", "whisk"))
    apart = {clingo.Function("egg"): {_at("egg", "pot")}, clingo.Function("flour"): {_at("flour", "cup")}}
    assert relevance.seed([mix], _where(apart)) == set(bowls | _symbols("egg", "flour", "whisk"))


def test_a_stage_takes_the_implied_units_over_its_objects_but_none_that_puts_an_object_where_it_lies() -> None:
    from reasoner.staged import _implied_within

    facts = ["instruction(implied(pour,oil,pan),pour).", "given(implied(pour,oil,pan),object,oil).",
             "given(implied(pour,oil,pan),target,pan).",
             "instruction(implied(pour,oil,bowl),pour).", "given(implied(pour,oil,bowl),object,oil).",
             "given(implied(pour,oil,bowl),target,bowl).",
             "instruction(implied(pour,oil,pot),pour).", "given(implied(pour,oil,pot),object,oil).",
             "given(implied(pour,oil,pot),target,pot).",
             "instruction(implied(turn_on,stove),turn_on).", "given(implied(turn_on,stove),object,stove)."]
    keep = set(_symbols("oil", "pan", "bowl", "stove"))  # the stage does not know the pot
    where = {clingo.Function("oil"): clingo.Function("bowl")}
    kept, names = _implied_within(facts, keep, where)
    assert [str(n) for n in names] == ["implied(pour,oil,pan)", "implied(turn_on,stove)"]
    assert kept == [f for f in facts if "(pour,oil,pan)" in f or "turn_on" in f]
    # when an earlier instruction of the stage may move the oil, the pour into the bowl stays
    _, names = _implied_within(facts, keep, {})
    assert [str(n) for n in names] == ["implied(pour,oil,bowl)", "implied(pour,oil,pan)", "implied(turn_on,stove)"]


def test_the_plan_read_back_works_on_the_objects_the_solver_chose(monkeypatch) -> None:
    """A role with several candidates is part of every model, and the plan's atoms read back for
    the best model keep its choice (the steps alone do not fix it: the same steps with another
    bowl are another plan)."""
    from reasoner import plan_recipe
    from reasoner.search import Search

    reads: list[tuple[set[str], set[str]]] = []
    full_atoms = Search.full_atoms

    def recording(self, shown):
        full = full_atoms(self, shown)
        reads.append(({str(s) for s in shown if s.name == "role"}, {str(s) for s in full if s.name == "role"}))
        return full

    monkeypatch.setattr(Search, "full_atoms", recording)
    plan = plan_recipe("Pour the oil into a bowl.", "kitchen")
    (chosen, read_back), = reads
    assert any(",target," in r for r in chosen)  # the kitchen has several bowls: the model says which
    assert chosen <= read_back
    bowl = next(r for r in chosen if ",target," in r).split(",")[-1].rstrip(")")
    pour = next(u for u in plan.main_units if u.motion.motion == "Pour")
    assert bowl in [n.name for n in pour.inputs if hasattr(n, "name")]


def test_an_object_a_stage_did_not_know_is_where_it_was_last_recorded() -> None:
    """A plan built stage by stage records an object only at the steps of the stages that know
    it (and at the start); in between it is as it was (extract._World)."""
    from reasoner.extract import _index, _World

    def holds(fluent: clingo.Symbol, t: int) -> clingo.Symbol:
        return clingo.Function("holds", [fluent, clingo.Number(t)])

    potato_on_board = _at("potato", "board")
    atoms = [holds(potato_on_board, 0), holds(clingo.Function("state", [clingo.Function("potato"),
                                                                         clingo.Function("whole")]), 0),
             holds(_at("potato", "left"), 3)]
    atoms += [holds(_at("knife", "right"), t) for t in range(4)]
    world = _World(_index(atoms), ("left", "right"), {"potato": "Potato", "knife": "Knife"})
    assert world.object_node("potato", 2).place == "board"
    assert world.object_node("potato", 2).state == ("whole",)
    assert world.object_node("potato", 3).place == "left_hand" and world.object_node("potato", 3).state == ()
    assert world.holds_at(potato_on_board, 2) and not world.holds_at(potato_on_board, 3)
    assert world.hand_node("right", 1).holding == "knife"


def test_a_stage_improves_only_within_what_the_later_first_plans_leave():
    # 1 s left, three stages to go after this one, first plans of 0.1 s so far: 0.3 s stays for
    # theirs, and the 0.7 s that remain are shared by the four stages
    assert _improvement_share(1.0, [0.1, 0.1], 3) == pytest.approx(0.175)
    # the last stage has all that is left
    assert _improvement_share(0.4, [0.2], 0) == pytest.approx(0.4)
    # when the later first plans will need more than is left, nothing is spent on improving
    assert _improvement_share(0.2, [0.1, 0.3], 2) == 0.0
