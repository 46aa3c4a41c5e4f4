"""Stage-by-stage planning (seed 000, Fig. 9's loop as answer-set stages): what a stage is told."""

from __future__ import annotations

import clingo

from reasoner.staged import _closure, _Facts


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


def test_a_stage_knows_what_lies_on_or_in_its_objects_what_they_lie_on_and_what_a_hand_holds() -> None:
    at = clingo.Function
    fluents = {
        clingo.Function("rice"): {at("at", [clingo.Function("rice"), clingo.Function("bowl")])},
        clingo.Function("bowl"): {at("at", [clingo.Function("bowl"), clingo.Function("tray")])},
        clingo.Function("tray"): {at("at", [clingo.Function("tray"), clingo.Function("work_space")])},
        clingo.Function("knife"): {at("at", [clingo.Function("knife"), clingo.Function("left")])},
        clingo.Function("pot"): {at("at", [clingo.Function("pot"), clingo.Function("stove")])},
    }
    kept = _closure(set(_symbols("bowl")), fluents, set(_symbols("left", "right")))
    assert kept == set(_symbols("rice", "bowl", "tray", "knife"))
