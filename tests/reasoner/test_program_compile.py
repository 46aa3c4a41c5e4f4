"""Compiling macro operators into Flexible Programs (seed 002, IV; Fig. 3, Figs. 4/5, Table I)."""

from __future__ import annotations

import pytest

from executor.commands.compile import example_source
from kb.program import Program, ProgramNode
from reasoner.program_compile import RuleError, compile_program, generated_macro


def _shape(node: ProgramNode):
    """A node as (name, [seat: [candidate shapes]]), leaves as their name."""
    if not node.seats:
        return node.name
    return (node.name, [[_shape(c) for c in seat.candidates] for seat in node.seats])


def _order(node: ProgramNode) -> str:
    return "".join(c.candidates[0].name for c in node.seats)


def test_fig3_partially_ordered_macro_operator_gives_the_figures_tree():
    # Fig. 3: successors a, b, c, d with precedences (a, b), (b, d), (c, d)
    program = compile_program(example_source("fig3"), "dual-panda", rules=False, parallel=False)
    v = program.root.seats[0].candidates[0]
    assert v.name == "v" and len(v.seats) == 2
    first, last = v.seats
    assert [c.name for c in last.candidates] == ["d"]  # d must occur at the end
    v1, v2 = first.candidates  # two candidates for ordering {a, b, c}
    assert v1.kind == v2.kind == "ordering"
    assert v1.seats[0].candidates[0].name == "a"  # v1: a factored out ...
    v11, v12 = v1.seats[1].candidates  # ... then two alternatives for b and c
    assert (_order(v11), _order(v12)) == ("bc", "cb")
    assert _order(v2) == "cab"  # v2: the remaining order c, a, b
    # the kept precedences: in v2, b follows a but a does not follow c
    c, a, b = (s.candidates[0] for s in v2.seats)
    assert a.id in b.follows and c.id not in a.follows


def _origins(program: Program) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {}
    for n in program.nodes():
        out.setdefault(n.origin, []).append(n.command or n.kind)
    return out


def test_fig4_approach_maps_to_a_program_with_mandatory_and_convenience_nodes():
    # Fig. 4: an approach of 4 sequential arm moves, 5 nodes; Fig. 5: its Flexible Program
    mo = generated_macro("approach", 5)
    assert mo.size == 5 and [c.kind for c in mo.children] == ["linear_move", "circular_move"] * 2
    program = compile_program(mo, "albert")
    origins = _origins(program)
    assert sorted(origins["eo_mapping"]) == ["move_arm"] * 4
    assert origins["resource_allocation"] == ["locking", "allocate", "release"]  # global switch first
    assert origins["speech_comments"] == ["say"] and origins["display_output"] == ["display"]
    root = program.root
    assert root.seats[0].candidates[0].command == "locking"  # the first tree leaf
    # the speech and display comments run in parallel with the approach they comment
    kinds = [[s.candidates[0].command or s.candidates[0].kind for s in g] for g in root.groups]
    assert kinds == [["locking"], ["allocate"], ["say", "display", "approach"], ["release"]]
    assert program.stats["rules"]["applied"] == ["resource_allocation", "speech_comments", "display_output"]


def test_rules_apply_in_dependency_order_and_one_activates_another():
    program = compile_program(generated_macro("pick", 19), "dual-panda")
    rules = program.stats["rules"]
    order = rules["order"]
    assert order.index("localise_before_grasp") < order.index("exception_handling") < order.index(
        "resource_allocation")
    # exception handling matched the localisation that localise_before_grasp added
    assert ["exception_handling", "localise_before_grasp"] in rules["consumes"]
    localise = next(n for n in program.nodes() if n.command == "localise")
    handler = next(n for n in program.nodes() if n.id == f"handler({localise.id})")
    assert handler.origin == "exception_handling" and handler.pre.inverse
    assert str(handler.pre) == "not (visible(cup))"
    assert [s.candidates[0].command for s in handler.seats] == ["say", "stop"]
    # open the hand before the approach; allocation covers the hand, arm of the pick
    pick = next(n for n in program.nodes() if n.kind == "pick")
    names = [s.candidates[0].kind for s in pick.seats]
    assert names.index("open_hand") < names.index("approach") < names.index("grasp")
    allocate = next(n for n in program.nodes() if n.command == "allocate")
    assert allocate.param("resource") == "right_arm,right_hand"


@pytest.mark.parametrize("kind,nodes", [("approach", 4), ("transport", 5), ("retreat", 9), ("pick", 19),
                                        ("place", 21), ("pick and place", 38), ("lay table", 136),
                                        ("lay table", 228)])
def test_table_i_macro_operators_have_the_papers_node_counts(kind, nodes):
    mo = generated_macro(kind, nodes, objects=6 if nodes == 228 else 3 if nodes > 100 else None)
    assert mo.size == nodes
    program = compile_program(mo, "albert")
    assert program.stats["mo_nodes"] == nodes and program.size == program.stats["fp_nodes"] > nodes


def test_two_pick_and_places_in_parallel_on_two_arms_serialised_on_one():
    mo = generated_macro("lay table", 40, hands=("left", "right"), objects=2)
    assert [c.kind for c in mo.children] == ["branch", "branch"] and mo.parallel == ((0, 1),)
    dual = compile_program(mo, "dual-panda")
    single = compile_program(mo, "panda")
    task_dual = next(n for n in dual.nodes() if n.kind == "task")
    task_single = next(n for n in single.nodes() if n.kind == "task")
    assert [[s.candidates[0].kind for s in g] for g in task_dual.groups] == [["branch", "branch"]]
    assert [[s.candidates[0].kind for s in g] for g in task_single.groups] == [["branch"], ["branch"]]
    arms = [frozenset(r for r in s.candidates[0].resource_set() if r.endswith("arm")) for s in task_dual.seats]
    assert arms == [frozenset({"left_arm"}), frozenset({"right_arm"})]


def test_the_mobile_robot_drives_before_it_carries_the_object_not_after():
    """drive_before_transport (albert's rule set): the EO mapping begins a place's approach with a drive
    (approach@place), so the arm reached for the setting from where it had picked the object, then
    folded and drove.  In a segment the transport now begins with the drive, after the fold that
    safe_arm_before_drive adds for it, and the place's approach drives no more; a place on its own
    keeps the mapping's drive."""
    program = compile_program(example_source("table-setting"), "albert")
    rules = program.stats["rules"]
    assert rules["removed"]["drive_before_transport"] == 3 == rules["added"]["drive_before_transport"]
    assert ["safe_arm_before_drive", "drive_before_transport"] in rules["consumes"]
    assert rules["order"].index("drive_before_transport") < rules["order"].index("safe_arm_before_drive")
    segments = [n for n in program.nodes() if n.kind == "segment"]
    assert len(segments) == 3
    targets = []
    for segment in segments:
        inside = {n.kind: n for n in segment.walk() if n.kind in ("transport", "place")}
        first = [s.candidates[0] for s in inside["transport"].seats]
        assert [n.command for n in first] == ["move_arm", "drive", "move_arm"]
        fold, drive, carry = first
        assert fold.param("goal") == "safe" and fold.origin == "safe_arm_before_drive"
        target = carry.param("goal").removeprefix("above:")
        assert drive.origin == "drive_before_transport" and drive.param("to") == target
        assert drive.reads == (("to", f"pose_{target}"),) and "platform" in drive.resource_set()
        assert not any(n.command == "drive" for n in inside["place"].walk())
        targets.append(target)
    assert sorted(targets) == ["saucer", "setting", "setting"]  # the cup goes on the saucer
    alone = compile_program(generated_macro("place", 21), "albert")
    assert "drive_before_transport" not in alone.stats["rules"]["applied"]
    place = next(n for n in alone.nodes() if n.kind == "place")
    assert [n.origin for n in place.walk() if n.command == "drive"] == ["eo_mapping"]


def test_drop_idle_moves_removes_nodes():
    from dataclasses import replace

    mo = generated_macro("approach", 5)
    tiny = replace(mo.children[1], params=(("length", "0.002"),))
    mo = replace(mo, children=(mo.children[0], tiny, *mo.children[2:]))
    program = compile_program(mo, "dual-panda")
    assert program.stats["rules"]["removed"] == {"drop_idle_moves": 1}
    assert sum(1 for n in program.nodes() if n.command == "move_arm") == 3


def test_a_rule_file_with_an_error_names_file_and_line(tmp_path):
    from kb.targets import load_target, rule_file

    target = load_target("dual-panda")
    files = {r: rule_file(r) for r in target.rules}
    broken = tmp_path / "speech_comments.lp"
    good = "new_kind(say(N), say) :- activated(speech_comments, N)."
    broken.write_text(rule_file("speech_comments").read_text().replace(good, good.replace(", N)", " N)")))
    files["speech_comments"] = broken
    with pytest.raises(RuleError, match=rf"{broken}:\d+:\d+: .*syntax error"):
        compile_program(generated_macro("approach", 5), target, rule_files=files)
    unsafe = tmp_path / "display_output.lp"  # a head variable the body does not bind: clingo's note names it
    unsafe.write_text(rule_file("display_output").read_text().replace(
        "activated(display_output, N) :- mo_root(N).", "activated(display_output, N) :- mo_root(M)."))
    files = {r: rule_file(r) for r in target.rules} | {"display_output": unsafe}
    line = 1 + unsafe.read_text().splitlines().index("activated(display_output, N) :- mo_root(M).")
    said = rf"^{unsafe}:{line}:1: error: unsafe variables \('N' is unsafe\): every variable"
    with pytest.raises(RuleError, match=said):
        compile_program(generated_macro("approach", 5), target, rule_files=files)
    sneaky = tmp_path / "resource_allocation.lp"
    sneaky.write_text(rule_file("resource_allocation").read_text().replace(
        "depends_on(resource_allocation, open_hand_before_grasp).\n", ""))
    files = {r: rule_file(r) for r in target.rules} | {"resource_allocation": sneaky}
    with pytest.raises(RuleError, match="declare depends_on\\(resource_allocation, open_hand_before_grasp\\)"):
        compile_program(generated_macro("pick", 19), target, rule_files=files)


def test_cli_compile_reports_rule_file_errors_with_exit_2(tmp_path, capsys):
    from executor.cli import main

    (tmp_path / "display_output.lp").write_text("% broken\nrule(display_output, convenience).\nfoo(X) :- .\n")
    code = main(["compile", "approach", "--robot", "dual-panda", "--rules", str(tmp_path),
                 "--out", str(tmp_path), "--no-image"])
    assert code == 2
    assert f"{tmp_path / 'display_output.lp'}:3:" in capsys.readouterr().err
    code = main(["compile", "fig3", "--robot", "panda", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 0 and "(1/2) p2 [ordering]: order from a" in out
    assert (tmp_path / "fig3-panda.png").stat().st_size > 1000
    assert Program.from_json(__import__("json").loads((tmp_path / "fig3-panda.json").read_text())).robot == "panda"


def test_model_atoms_split_into_their_arguments():
    # the model's atoms are read from their printed form: strings with commas, quotes and
    # parentheses, nested terms, negative numbers and tuples keep their arguments whole
    import clingo

    from reasoner.program_compile import _term_args

    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], 'a(p1, f(g(h, "q,\\"(")), -3, "line\\nbreak", ("cup",)). b. c("ü").')
    ctl.ground([("base", [])])
    models: list = []
    ctl.solve(on_model=lambda m: models.append([str(s) for s in m.symbols(shown=True)]))
    (printed,) = models
    a = next(t for t in printed if t.startswith("a("))
    assert _term_args(a) == ("a", ["p1", 'f(g(h,"q,\\"("))', "-3", '"line\\nbreak"', '("cup",)'])
    assert _term_args("b") == ("b", [])
    assert _term_args('c("ü")') == ("c", ['"ü"'])


def test_dependency_order_keeps_the_targets_order_between_independent_rules():
    from reasoner.program_compile import _dependency_order

    assert _dependency_order(("c", "b", "a"), (("c", "a"),)) == ("b", "a", "c")
    # a after d and c, b after d: c and d first (in the listed order), then a before b
    assert _dependency_order(("a", "b", "c", "d"), (("a", "d"), ("b", "d"), ("a", "c"))) == ("c", "d", "a", "b")


def test_term_splitting_matches_a_character_by_character_reading():
    # the model's atoms are split at top-level commas with string operations and fast paths;
    # checked against the plain reading of every character on generated terms (quotes, nesting)
    import random

    from reasoner.program_compile import _term_args

    def reference(text):
        name, _, body = text[:-1].partition("(")
        args, cur, depth, quoted, escaped = [], "", 0, False, False
        for ch in body:
            if quoted:
                escaped, quoted = (False, quoted) if escaped else (ch == "\\", ch != '"')
            elif ch == '"':
                quoted = True
            elif ch in "()":
                depth += 1 if ch == "(" else -1
            elif ch == "," and depth == 0:
                args.append(cur)
                cur = ""
                continue
            cur += ch
        return name, args + [cur] if cur else args

    rng = random.Random(7)

    def term(depth):
        r = rng.random()
        if depth > 3 or r < 0.4:
            return rng.choice(["a", "p1", "-42", '"x,y"', '"q(\\")"', "b_c", '"a\\\\"'])
        inner = ",".join(term(depth + 1) for _ in range(rng.randint(2 if r < 0.55 else 1, 3)))
        return f"({inner})" if r < 0.55 else f"{rng.choice(['f', 'say', 'handler'])}({inner})"

    for _ in range(3000):
        text = f"{rng.choice(['insert', 'new_kind'])}({','.join(term(0) for _ in range(rng.randint(1, 5)))})"
        assert _term_args(text) == reference(text), text


def test_shown_atoms_read_at_once_match_the_atom_by_atom_reading():
    # the shown atoms are printed as one tuple and cut into atoms; the rows are those the atom-by-atom
    # reading gives (strings with commas, quotes and parentheses, nesting, tuples), each predicate's sorted;
    # atoms it cannot cut cleanly (no arguments, deep nesting) are read one at a time
    import clingo

    from reasoner.program_compile import _shown_rows, _term_args

    programs = [
        'a(p1, f(g(h, "q,\\"(")), -3, "line\\nbreak", ("cup",)). a(p2, x, 1, "),b(", (1,2)). '
        'b(say(p3), "now"). b(open_hand(p4), "x\\\\"). c("ü"). c(f(g(h(i(j))))).',
        "insert(r, open_hand(p12), before, p10, 20). insert(r, safe_arm(p3, \"franka\"), before, p3, 30). "
        "mobile. new_kind(handler(p1), handler).",
        'insert(r, handler(p1), under, p1, 1).',
        # a nested term named like a shown predicate: one cut too many, read one at a time
        'new_guard(handler(new_kind(p1)), new_kind(p1)). new_kind(p1, say). insert(r, insert(p2), before, p2, 1).',
    ]
    for text in programs:
        ctl = clingo.Control(["--warn=none"])
        ctl.add("base", [], text)
        ctl.ground([("base", [])])
        with ctl.solve(yield_=True) as handle:
            symbols = next(iter(handle)).symbols(shown=True)
        expected: dict[str, list[list[str]]] = {}
        for sym in symbols:
            name, args = _term_args(str(sym))
            expected.setdefault(name, []).append(args)
        assert _shown_rows(symbols) == {k: sorted(v) for k, v in expected.items()}, text
        if "mobile" not in text:  # the names the rule program shows (#show p/n, n > 0), as apply_rules passes them
            assert _shown_rows(symbols, frozenset(expected)) == {k: sorted(v) for k, v in expected.items()}, text
    assert _shown_rows([]) == {}


def test_grounding_decides_only_stratified_programs_without_constraints():
    from clingo import ast

    from reasoner.program_compile import _decided_by_grounding

    def decided(text: str) -> bool:
        statements: list = []
        ast.parse_string(text, statements.append)
        return _decided_by_grounding(statements)

    assert decided("a :- b. b :- c, not d. d :- e. #show a/0.")
    # a variable written with a leading underscore is a variable, not a constant
    assert not decided("act(r1, N) :- n(N), not t(_X, N). t(r1, N) :- act(r1, N).")
    # negation over a rule another rule's pattern keeps apart (constants compared), as in the rule files
    assert decided("act(r1, N) :- n(N). act(r2, N) :- t(N). t(N) :- n(N), not rm(N). rm(N) :- act(r1, N).")
    assert not decided("act(r1, N) :- n(N), not t(N). t(N) :- act(r1, N).")
    for text in ("a :- not b. b :- not a.", "a. :- a.", "p :- not p.", "{a}.", "a ; b.", "-a.",
                 "x :- #count{Y: y(Y)} > 1. y(1) :- x.", "#show f : a.", "#minimize{1: a}."):
        assert not decided(text), text


def test_a_rule_set_grounding_cannot_decide_is_solved():
    # a rule file with a (never violated) constraint: the answer set is solved for, with the same program
    from kb.targets import load_target, rule_file

    target = load_target("dual-panda")
    mo = generated_macro("pick and place", 38)
    plain = compile_program(mo, target)
    files = {r: rule_file(r) for r in target.rules}
    files["speech_comments"] = rule_file("speech_comments")
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as tmp:
        constrained = Path(tmp) / "speech_comments.lp"
        constrained.write_text(rule_file("speech_comments").read_text() + ":- say(N), not tnode(N).\n")
        files["speech_comments"] = constrained
        solved = compile_program(mo, target, rule_files=files)
    assert solved.to_json()["root"] == plain.to_json()["root"]
    assert solved.stats["rules"] == plain.stats["rules"]


def test_engine_rules_nothing_reads_are_left_out_and_the_shown_atoms_stay():
    # the engine's rules for unread predicates are not grounded (tinner/1; tcommand/2 without a drive
    # rule), rules read with constants are specialised (tparam(N, object, V)), anonymous variables of
    # positive literals are named: the shown atoms are those of the whole engine
    import clingo
    from clingo import ast

    from kb.targets import load_target
    from reasoner.program_compile import (
        _engine_path,
        _facts,
        _handover,
        _load_rules,
        _map_structure,
        _NodeFacts,
        _parsed_rules,
        _shown_rows,
        _split_facts,
        map_elementary,
    )

    for robot in ("dual-panda", "albert"):
        target = load_target(robot)
        files = dict(target.rule_paths)
        statements, keys, decided = _parsed_rules(files, lambda code, message: None)
        assert decided
        text = [str(s) for s in statements]
        assert not any(t.startswith("tinner(") for t in text)
        assert any(t.startswith("tcommand(N,drive)") for t in text) == (robot == "albert")
        assert "tparam(N,object,V) :- new_param(N,object,V)." in text
        assert not any("_," in t or "_)" in t for t in text if " not " not in t)
        mo = generated_macro("lay table", 60, objects=3)
        from kb.program import operator_tree

        tree = operator_tree(mo)
        root, first = _map_structure(tree, None, 256, tree.label)
        map_elementary(root, target, first_id=first)
        facts = _facts(root, target, keys)
        shown = []
        for program in ("sliced", "whole"):
            ctl = clingo.Control(["--warn=none"])
            if program == "sliced":
                _load_rules(ctl, statements)
            else:
                whole: list = []
                ast.parse_files([str(_engine_path()), *map(str, files.values())], whole.append)
                _load_rules(ctl, whole)
            ctl.add("base", [], facts)
            ctl.ground([("base", [])])
            with ctl.solve(yield_=True) as handle:
                shown.append(_shown_rows(next(iter(handle)).symbols(shown=True)))
        assert shown[0] == shown[1] and len(shown[0]["insert"]) > 20
        # the node facts handed over as terms (@node_facts) ground to the same answer set as their text
        text, node_facts = _split_facts(root, target, keys)
        handed = _NodeFacts(node_facts)
        ctl = clingo.Control(["--warn=none"])
        _load_rules(ctl, statements)
        ctl.add("base", [], f"{text}\n{_handover(handed)}")
        ctl.ground([("base", [])], context=handed)
        with ctl.solve(yield_=True) as handle:
            assert _shown_rows(next(iter(handle)).symbols(shown=True)) == shown[0]


def test_a_removed_node_is_not_in_the_tree_other_rules_match(tmp_path):
    # seed 002, IV.C: rules match "the tree after all rules"; the engine's t-predicates test that a
    # node was not removed themselves: a rule commenting every linear move skips the one dropped
    from dataclasses import replace

    from kb.targets import load_target, rule_file

    target = load_target("dual-panda")
    probe = tmp_path / "speech_comments.lp"
    probe.write_text(
        "% Rule speech_comments (test probe): a comment before every linear arm move of the tree.\n"
        "rule(speech_comments, convenience).\n"
        "activated(speech_comments, N) :- tkind(N, linear_move), tleaf(N).\n"
        "insert(speech_comments, say(N), before, N, 40) :- activated(speech_comments, N).\n"
        "new_command(say(N), say) :- activated(speech_comments, N).\n"
        "new_kind(say(N), say) :- activated(speech_comments, N).\n"
        'new_text(say(N), "now", N) :- activated(speech_comments, N).\n')
    files = {r: rule_file(r) for r in target.rules} | {"speech_comments": probe}
    mo = generated_macro("approach", 5)
    linear = [c.id for c in mo.children if c.kind == "linear_move"]
    tiny = replace(mo.children[0], params=(("length", "0.002"),))
    for source, kept in ((mo, linear), (replace(mo, children=(tiny, *mo.children[1:])), linear[1:])):
        program = compile_program(source, target, rule_files=files)
        moves = {n.source: n.id for n in program.nodes() if n.command == "move_arm"}
        said = sorted(n.id for n in program.nodes() if n.command == "say")
        assert said == sorted(f"say({moves[o]})" for o in kept)
