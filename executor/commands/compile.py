"""``sous compile MO --robot NAME``: compile a macro operator into a Flexible Program (seed 002, IV).

MO is a demonstration file (a ``sous.trace/1`` trace or a segment list; it is segmented into its
macro operator first) or a built-in example: ``fig3`` (the partially ordered MO of Fig. 3),
``approach`` (the five-node approach of Fig. 4), ``table-setting`` (a two-hand demonstration of
laying the table), ``table-setting-graph`` (the precedence graph of three one-hand demonstrations),
or a Table I kind with a node count (``pick-and-place:38``, ``lay-table:228``).  Prints the program
tree (``--json``: the program), writes ``<name>-<robot>.json`` (for ``sous run``) and the
tree's image ``<name>-<robot>.png`` to ``--out``.  ``--rules DIR`` takes rule files from DIR first.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

__all__ = ["register", "run_compile", "example_names", "example_source", "render_tree", "draw_program"]

_EXAMPLES = ("fig3", "approach", "table-setting", "table-setting-graph")


def example_names() -> tuple[str, ...]:
    return _EXAMPLES


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("compile", help="compile a macro operator into a Flexible Program for a robot")
    parser.add_argument("mo", metavar="MO", help=f"demonstration file, or an example: {', '.join(_EXAMPLES)}, "
                        "or KIND:NODES (pick-and-place:38, lay-table:228)")
    parser.add_argument("--robot", default="dual-panda", metavar="NAME", help="target robot (kb/targets)")
    parser.add_argument("--json", action="store_true", help="print the program as JSON")
    parser.add_argument("--out", metavar="DIR", default=".", help="where to write the program and its image")
    parser.add_argument("--rules", metavar="DIR", help="directory with rule files that replace the built-in ones")
    parser.add_argument("--no-image", action="store_true", help="do not draw the tree")
    parser.set_defaults(func=lambda args: run_compile(args))


def example_source(name: str):
    """The source of a built-in example (an operator tree, macro operator or precedence graph)."""
    from kb.macro import Condition
    from kb.program import OperatorNode
    from reasoner.program_compile import generated_macro

    if name == "fig3":
        kids = tuple(OperatorNode(f"o{i + 1}", "segment", x, object=x, target="setting", hand="right",
                                  post=(Condition("at", (x, "setting")),)) for i, x in enumerate("abcd"))
        return OperatorNode("o0", "task", "v", kids, precedences=((0, 1), (1, 3), (2, 3)),
                            pre=tuple(Condition("at", (x, "storage")) for x in "abcd"),
                            post=tuple(Condition("at", (x, "setting")) for x in "abcd"))
    if name == "approach":
        return generated_macro("approach", 5)
    if name in ("table-setting", "table-setting-graph"):
        from kb.demonstration import demonstrate_table_setting
        from reasoner.segmentation import segment_trace

        if name == "table-setting":
            trace, _ = demonstrate_table_setting(("plate", "saucer", "cup"), seed=1,
                                                 hands={"plate": "left", "saucer": "right", "cup": "right"})
            return segment_trace(trace).macro
        from reasoner.precedence import learn_precedence_graph

        orders = [("plate", "saucer", "cup"), ("saucer", "plate", "cup"), ("saucer", "cup", "plate")]
        macros = [segment_trace(demonstrate_table_setting(o, seed=i)[0]).macro for i, o in enumerate(orders)]
        return learn_precedence_graph(macros)
    if ":" in name:
        kind, _, count = name.partition(":")
        if not count.isdigit():
            raise ValueError(f"{name}: expected KIND:NODES with a whole number of nodes")
        return generated_macro(kind.replace("-", " "), int(count))
    raise ValueError(f"{name!r} is neither a file nor an example; examples: {', '.join(_EXAMPLES)}, "
                     "or KIND:NODES (approach, transport, retreat, pick, place, pick-and-place, lay-table)")


def render_tree(program) -> str:
    """The program tree as indented text: seats with several candidates and parallel groups marked."""
    lines: list[str] = []

    def visit(node, depth: int, mark: str) -> None:
        what = node.command if node.leaf else f"[{node.kind}]"
        pre = f"  if {node.pre}" if not node.pre.nil else ""
        origin = "" if node.origin in ("structure", "eo_mapping") else f"  <- {node.origin}"
        lines.append(f"{'  ' * depth}{mark}{node.id} {what}: {node.name}{pre}{origin}")
        for group in node.groups:
            par = len(group) > 1
            for seat in group:
                for k, cand in enumerate(seat.candidates):
                    m = ("|| " if par else "") + (f"({k + 1}/{len(seat.candidates)}) " if len(seat.candidates) > 1
                                                  else "")
                    visit(cand, depth + 1, m)

    visit(program.root, 0, "")
    return "\n".join(lines)


def draw_program(program, path: Path) -> Path:
    """Draw the tree (matplotlib Figure, networkx graph; layered by depth, leaves left to right).

    Candidate relations of seats with several candidates are dashed; nodes added by rules are
    orange, by structure mapping grey, mapped operators blue.
    """
    import matplotlib

    matplotlib.use("Agg")
    import networkx as nx
    from matplotlib.figure import Figure

    g = nx.DiGraph()
    pos: dict[str, tuple[float, float]] = {}
    dashed, solid = [], []
    counter = [0]

    def place(node, depth: int) -> float:
        g.add_node(node.id, label=node.kind if not node.leaf else node.command, origin=node.origin)
        if node.leaf:
            x = float(counter[0])
            counter[0] += 1
        else:
            xs = []
            for seat in node.seats:
                for c in seat.candidates:
                    xs.append(place(c, depth + 1))
                    (dashed if len(seat.candidates) > 1 else solid).append((node.id, c.id))
            x = sum(xs) / len(xs)
        pos[node.id] = (x, -depth)
        return x

    place(program.root, 0)
    g.add_edges_from(solid + dashed)
    width = max(6.0, min(60.0, 0.35 * counter[0]))
    depth = max(1, -min(y for _, y in pos.values()))
    fig = Figure(figsize=(width, max(3.0, 1.1 * depth)))
    ax = fig.add_subplot(1, 1, 1)
    colours = {"structure": "#d9d9d9", "eo_mapping": "#cfe2f3", "parallelisation": "#ead1dc"}
    nx.draw_networkx_edges(g, pos, edgelist=solid, ax=ax, arrows=False, width=0.6)
    nx.draw_networkx_edges(g, pos, edgelist=dashed, ax=ax, arrows=False, style="dashed", width=0.6)
    nx.draw_networkx_nodes(g, pos, ax=ax, node_size=160, edgecolors="#333333", linewidths=0.5,
                           node_color=[colours.get(g.nodes[n]["origin"], "#f9cb9c") for n in g.nodes])
    if g.number_of_nodes() <= 400:
        nx.draw_networkx_labels(g, pos, ax=ax, labels={n: g.nodes[n]["label"] for n in g.nodes}, font_size=5)
    ax.set_title(f"{program.name} for {program.robot}: {program.size} nodes")
    ax.axis("off")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    return path


def _slug(text: str) -> str:
    import re

    return re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-").lower() or "program"


def run_compile(args: argparse.Namespace) -> int:
    from kb.targets import load_target, rule_file
    from reasoner.program_compile import compile_program

    path = Path(args.mo)
    if path.exists():
        from reasoner.segmentation import load_macro_operator

        source = load_macro_operator(path)
        name = path.stem
    else:
        source = example_source(args.mo)
        name = args.mo.replace(":", "-")
    target = load_target(args.robot)
    rule_files = None
    if args.rules:
        folder = Path(args.rules)
        if not folder.is_dir():
            raise ValueError(f"{folder}: --rules must be a directory of rule files")
        rule_files = {r: rule_file(r, folder) for r in target.rules}
        for extra in sorted(folder.glob("*.lp")):
            rule_files.setdefault(extra.stem, extra)
    program = compile_program(source, target, rule_files=rule_files)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    stem = f"{_slug(name)}-{target.name}"
    (out / f"{stem}.json").write_text(json.dumps(program.to_json(), indent=1), encoding="utf-8")
    image = None if args.no_image else draw_program(program, out / f"{stem}.png")
    if args.json:
        print(json.dumps(program.to_json(), indent=1))
        return 0
    print(render_tree(program))
    s = program.stats
    print(f"\n{s['mo_nodes']} macro-operator nodes -> {s['fp_nodes']} program nodes for {target.name} "
          f"in {s['seconds']['total'] * 1000:.1f} ms; rules applied: {', '.join(s['rules']['applied'])}")
    print(f"wrote {out / (stem + '.json')}" + (f" and {image}" if image else ""))
    return 0
