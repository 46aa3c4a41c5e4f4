"""``sous learn DEMO... --task NAME``: learn a task precedence graph from demonstrations (seed 001, V).

DEMO files are recorded traces (``sous.trace/1`` JSON lines) or segment lists (TSV with header
``label start_frame end_frame``); a segment list's segments are named by their labels, background
labels (``SIL``, ``action_start``, ``action_end``) dropped.  The demonstrations given are taken as
demonstrations of task NAME and learned into one precedence graph (missing segments do not vote);
with ``--by-conditions`` each is instead integrated by the paper's rule (same conditions and
segments: alternative; same conditions: second graph; otherwise a new task).  Prints the
transitively reduced graph, an execution order chosen by ``--criterion`` and the demonstrated
alternatives for each of its steps (Table II), and writes the graph image to ``--out``.
``--kb DIR`` loads and saves the task library (one Turtle file per task).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

__all__ = ["register", "run_learn"]


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "learn",
        help="learn a task precedence graph and its alternatives from "
        "demonstrations (traces or segment lists)",
    )
    parser.add_argument(
        "demos", metavar="DEMO", nargs="+", help="trace (.jsonl) or segment list (.tsv) files"
    )
    parser.add_argument("--task", required=True, metavar="NAME", help="the task the demonstrations show")
    parser.add_argument("--kb", metavar="DIR", help="task library directory to load and save (Turtle files)")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    parser.add_argument(
        "--out", metavar="DIR", default=".", help="where to write the graph image (default .)"
    )
    parser.add_argument("--format", choices=("png", "svg"), default="png", help="graph image format")
    parser.add_argument(
        "--labels",
        metavar="MAP",
        help="label map name (50salads, breakfast, default) or "
        "YAML file; default: by the files' dataset folder",
    )
    parser.add_argument(
        "--criterion",
        choices=("alternatives", "time", "path"),
        default="alternatives",
        help="what the execution order optimises (default alternatives)",
    )
    parser.add_argument(
        "--occurrences",
        choices=("type", "indexed"),
        default="type",
        help="nodes are segment types, or occurrence-indexed segments (cut_tomato#2)",
    )
    parser.add_argument(
        "--rule",
        choices=("completion", "all"),
        default="completion",
        help="when a demonstration respects a precedence (see reasoner.precedence)",
    )
    parser.add_argument(
        "--by-conditions",
        action="store_true",
        help="integrate each demonstration by its pre/post-conditions (seed 001, V)",
    )
    parser.add_argument(
        "--time-limit",
        type=float,
        default=5.0,
        metavar="S",
        help="seconds for choosing the execution order (default 5)",
    )
    parser.set_defaults(func=lambda args: run_learn(args))


def run_learn(args: argparse.Namespace) -> int:
    from kb.demonstration import load_label_map
    from kb.macro import TaskGraph, TaskLibrary
    from reasoner.precedence import choose_order, draw_precedence_graph, integrate, learn_precedence_graph
    from reasoner.segmentation import load_macro_operator

    label_map = load_label_map(args.labels) if args.labels else None
    macros = [load_macro_operator(path, args.task, label_map) for path in args.demos]
    library = TaskLibrary.load(args.kb) if args.kb else TaskLibrary()
    decisions = []
    if args.by_conditions:
        for macro in macros:
            result = integrate(library, macro, task=args.task)
            decisions.append(
                {"demo": macro.demo, "kind": result.kind, "task": result.task, "graph": result.graph}
            )
        task_graph = library.tasks[decisions[0]["task"]].graphs[decisions[0]["graph"]]
        task_name = decisions[0]["task"]
    else:
        task = library.task(args.task)
        if not task.graphs:
            task.graphs.append(TaskGraph(macros[0].context, macros[0].effect))
        task_graph = task.graphs[0]
        task_graph.macros.extend(macros)
        task_name = args.task
    graph = learn_precedence_graph(
        task_graph.macros, task=task_name, occurrences=args.occurrences, rule=args.rule
    )
    task_graph.precedences = sorted(graph.precedences)
    order = choose_order(graph, args.criterion, time_limit=args.time_limit)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    image = draw_precedence_graph(graph, out / f"{_slug(task_name)}.{args.format}")
    if args.kb:
        library.save(args.kb)
    steps = [
        {
            "step": k,
            "segment": s.node,
            "demos": [i.demo for i in s.alternatives],
            "chosen": s.chosen.demo if s.chosen else None,
        }
        for k, s in enumerate(order.steps, start=1)
    ]
    if args.json:
        data = {
            "task": task_name,
            "nodes": list(graph.nodes),
            "precedences": [list(p) for p in graph.reduced],
            "kept": len(graph.precedences),
            "order": list(order.order),
            "criterion": order.criterion,
            "optimal": order.optimal,
            "alternatives": steps,
            "demos": list(graph.demos),
            "image": str(image),
        }
        if decisions:
            data["integration"] = decisions
        print(json.dumps(data, indent=2))
        return 0
    for d in decisions:
        print(f"{d['demo']}: {d['kind'].replace('_', ' ')} -> task {d['task']!r}, graph {d['graph'] + 1}")
    print(
        f"task {task_name!r}: {len(graph.demos)} demonstrations, {len(graph.nodes)} segments, "
        f"{len(graph.precedences)} precedences kept ({len(graph.reduced)} after transitive reduction)"
    )
    for before, after in graph.reduced:
        print(f"  {before} -> {after}")
    independent = [n for n in graph.nodes if not any(n in p for p in graph.precedences)]
    if independent:
        print(f"  independent: {', '.join(independent)}")
    print(f"execution order ({order.criterion}{'' if order.optimal else ', not proven optimal'}):")
    for step in steps:
        alts = ", ".join(step["demos"]) or "none fits"
        print(f"  {step['step']}. {step['segment']}  alternatives: {alts}  imitate: {step['chosen']}")
    print(f"graph image: {image}")
    return 0


def _slug(name: str) -> str:
    import re

    return re.sub(r"[^A-Za-z0-9]+", "-", name).strip("-").lower() or "task"
