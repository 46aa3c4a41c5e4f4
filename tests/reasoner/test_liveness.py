"""Which statements can apply given the facts' predicates (reasoner.liveness)."""

from __future__ import annotations

import clingo
import clingo.ast

from reasoner.liveness import Reach, fact_names


def _statements(text: str) -> list[clingo.ast.AST]:
    found: list[clingo.ast.AST] = []
    clingo.ast.parse_string(text, found.append)
    return [s for s in found if s.ast_type != clingo.ast.ASTType.Program]


def _live(text: str, given: set[str]) -> list[str]:
    reach = Reach(_statements(text))
    return [str(reach.statements[k]) for k in sorted(reach.live(given))]


def test_a_rule_whose_body_needs_an_undefined_predicate_is_dead_and_so_is_what_only_it_defines():
    text = """
        helper(X) :- hint(X).
        used(X) :- helper(X), object(X).
        seen(X) :- object(X).
    """
    assert _live(text, {"object"}) == ["seen(X) :- object(X)."]
    assert _live(text, {"object", "hint"}) == [
        "helper(X) :- hint(X).", "used(X) :- helper(X); object(X).", "seen(X) :- object(X)."]


def test_a_pooled_fact_defines_its_one_predicate():
    """cut.lp's ``cut_word(half;slices)``: a pool of one predicate's atoms defines that predicate
    only; taking it for a head that could define anything kept every statement live."""
    text = """
        word(half;slices).
        named(X) :- word(X), param(X).
        other(X) :- hint(X).
    """
    assert _live(text, {"param"}) == ["word(half;slices).", "named(X) :- word(X); param(X)."]


def test_negated_literals_conditions_and_aggregates_need_nothing_defined():
    text = """
        free(H) :- hand(H), not holding(H).
        ok(I) :- item(I), isa(I,C) : needs(I,C).
        n(N) :- N = #count{ X : cand(X) }.
    """
    assert len(_live(text, {"hand", "item"})) == 3


def test_choices_and_externals_define_their_atoms_and_constraints_define_nothing():
    text = """
        { pick(X) : cand(X) } 1 :- slot.
        #external check(X) : cand(X).
        :- pick(X), check(X), bad(X).
        good(X) :- pick(X), check(X).
    """
    live = _live(text, {"slot", "cand"})
    assert "pick(X)" in live[0] and live[1].startswith("#external check(X)")
    assert "good(X) :- pick(X); check(X)." in live
    assert not any(s.startswith(":-") for s in live)  # bad/1 has no facts and no rule


def test_fact_names_reads_every_fact_of_a_text():
    assert fact_names(["init(at(a,b)).", "hands(2). hand(left).", "plain."]) >= {"init", "hands", "hand", "plain"}


def test_planning_keeps_the_rules_of_pronouns_only_when_the_text_has_one():
    from reasoner.library import load_library
    from reasoner.search import _program_ast

    library = load_library()
    base = ["instruction(0,cut).", "text(0).", "object(potato).", "hand(left).", "hands(1)."]
    without = {str(s) for s in _program_ast(library, base)[1]}
    with_pronoun = {str(s) for s in _program_ast(library, base + ["same_object(1,object,0,object)."])[1]}
    pronoun_rule = "role(I,R,O) :- same_object(I,R,J,R2); role(J,R2,O)."
    assert pronoun_rule in with_pronoun and pronoun_rule not in without


def test_a_unit_that_names_its_motions_in_a_table_is_left_out_for_other_motions():
    """FOON's process units apply to the motions of a fact table (foon_process_motion/1): a
    problem that asks for none of them grounds none of their rules."""
    from kb.foon import foon_unit_dir
    from reasoner.library import load_library
    from reasoner.search import _program_ast

    library = load_library([foon_unit_dir()])
    base = ["text(0).", "object(jar).", "hand(left).", "hands(1).", "mention(0,tool,knife)."]
    rule = "foon_process(I) :- instruction(I,M); foon_process_motion(M)."
    users = "pre(I,held(tool)) :- foon_process(I); mention(I,tool,_)."
    pouring = {str(s) for s in _program_ast(library, base + ["instruction(0,pour)."])[1]}
    opening = {str(s) for s in _program_ast(library, base + ["instruction(0,open)."])[1]}
    assert rule in opening and users in opening
    assert rule not in pouring and users not in pouring
    # a problem whose facts add to the table may ask for any motion through it
    extended = {str(s) for s in _program_ast(library, base + ["instruction(0,pour).",
                                                              "foon_process_motion(pour)."])[1]}
    assert rule in extended
