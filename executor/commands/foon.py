"""``sous foon import|retrieve|export``: FOON interoperability (seed 000, 3.1 extends FOON).

- ``import FILE... [--out DIR] [--json] [--lenient]``: read FOON files, report which motions and
  objects map onto the ontology (FOON label -> class) and which were added as new subclasses; ``--out`` writes
  ``foon-extension.ttl`` and ``foon-mapping.json``.
- ``retrieve --foon FOON --kitchen KITCHEN --goal GOAL [--json] [--out FILE] [--strict] [--plan
  [--hands N] [--time-limit S]]``: FOON's task tree retrieval; GOAL is a label or a goal node as JSON
  (``goal_nodes.json``'s form); ``--plan`` completes the tree with sub-units and schedules it.
- ``export FILE [--out FILE]``: a sous plan (``plan.json``) or a FOON file as FOON text.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

__all__ = ["register", "run_import", "run_retrieve", "run_export"]


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "foon", help="read, retrieve from and write FOON (functional object-oriented networks)")
    sub = parser.add_subparsers(dest="foon_command", metavar="ACTION", required=True)
    imp = sub.add_parser("import",
                         help="map FOON files onto the ontology; report what mapped and what was added")
    imp.add_argument("files", metavar="FILE", nargs="+")
    imp.add_argument("--out", metavar="DIR", help="write foon-extension.ttl and foon-mapping.json here")
    imp.add_argument("--json", action="store_true", help="print the mapping as JSON")
    imp.add_argument("--lenient", action="store_true",
                     help="skip malformed units (reported as warnings) instead of failing")
    imp.set_defaults(func=lambda args: run_import(args))
    ret = sub.add_parser("retrieve", help="retrieve the task tree that makes a goal from a kitchen")
    ret.add_argument("--foon", required=True, metavar="FILE", nargs="+", help="universal FOON file(s)")
    ret.add_argument("--kitchen", required=True, metavar="FILE", help="available objects (kitchen.json form)")
    ret.add_argument("--goal", required=True, help="a label, or a goal node as JSON")
    ret.add_argument("--json", action="store_true", help="print the task tree as JSON")
    ret.add_argument("--out", metavar="FILE", help="write the task tree as FOON text")
    ret.add_argument("--lenient", action="store_true", help="skip malformed FOON units instead of failing")
    ret.add_argument("--strict", action="store_true",
                     help="fail instead of assuming objects the FOON only makes from themselves")
    ret.add_argument("--plan", action="store_true",
                     help="also complete and schedule the task tree for the robot (sub-units, hands)")
    ret.add_argument("--hands", type=int, choices=(1, 2), default=2, help="hands to plan for (with --plan)")
    ret.add_argument("--time-limit", type=float, default=10.0, metavar="S",
                     help="seconds the planner may search (with --plan)")
    ret.set_defaults(func=lambda args: run_retrieve(args))
    exp = sub.add_parser("export", help="write a sous plan (plan.json) or a FOON file as FOON text")
    exp.add_argument("file", metavar="FILE")
    exp.add_argument("--out", metavar="FILE", help="write here instead of standard output")
    exp.set_defaults(func=lambda args: run_export(args))


def run_import(args: argparse.Namespace) -> int:
    from kb.foon import map_to_ontology, read_foon

    graphs = [read_foon(path, strict=not args.lenient) for path in args.files]
    mapping = map_to_ontology(graphs)
    problems = [str(p) for g in graphs for p in g.problems]
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "foon-extension.ttl").write_text(mapping.extension_turtle(), encoding="utf-8")
        (out / "foon-mapping.json").write_text(json.dumps(mapping.to_json(), indent=2) + "\n",
                                               encoding="utf-8")
    if args.json:
        data = mapping.to_json()
        data["files"] = [{"file": g.source, "units": len(g.units)} for g in graphs]
        data["problems"] = problems
        print(json.dumps(data, indent=2))
        return 0
    units = sum(len(g.units) for g in graphs)
    print(f"read {len(graphs)} FOON file{'s' if len(graphs) != 1 else ''}: {units} units")
    tables = (("motions", mapping.motions), ("objects", mapping.objects), ("states", mapping.states),
              ("objects only named in a state", mapping.named))
    for kind, table in tables:
        print(f"mapped {kind} ({len(table)}):")
        for label, cls in sorted(table.items()):
            print(f"  {label} -> {cls}")
    print(f"added ({len(mapping.added)}):")
    for ext in mapping.added:
        where = "" if ext.node else ", only named in a state"
        print(f"  {ext.kind} {ext.label} -> foonx:{ext.name} (under sous:{ext.parent}, {ext.count}x{where})")
    for problem in problems:
        print(f"warning: {problem}", file=sys.stderr)
    if args.out:
        print(f"wrote {Path(args.out) / 'foon-extension.ttl'} and {Path(args.out) / 'foon-mapping.json'}")
    return 0


def _goal(text: str):
    from kb.foon import FoonError, object_from_json

    stripped = text.strip()
    if not stripped.startswith("{"):
        return stripped
    try:
        data = json.loads(stripped)
    except json.JSONDecodeError as exc:
        raise FoonError("--goal", 1, f"not valid JSON ({exc.msg} at column {exc.colno})") from None
    return object_from_json(data, "--goal")


def run_retrieve(args: argparse.Namespace) -> int:
    import time

    from kb.foon import write_foon
    from reasoner.retrieval import UniversalFoon, load_kitchen, retrieve_task_tree

    foon = UniversalFoon.load(args.foon, strict=not args.lenient)
    kitchen = load_kitchen(args.kitchen)
    goal = _goal(args.goal)
    started = time.perf_counter()
    tree = retrieve_task_tree(foon, goal, kitchen, strict=args.strict)
    seconds = time.perf_counter() - started
    text = write_foon(tree.to_graph())
    if args.out:
        Path(args.out).write_text(text, encoding="utf-8")
    plan = plan_seconds = None
    if getattr(args, "plan", False) and not tree.units:
        print(f"nothing to plan: the kitchen already has {tree.goal.label} as the goal asks", file=sys.stderr)
    elif getattr(args, "plan", False):
        from reasoner.foon_plan import plan_task_tree
        from reasoner.solve import SolveOptions

        started = time.perf_counter()
        plan = plan_task_tree(tree, hands=args.hands, options=SolveOptions(time_limit=args.time_limit))
        plan_seconds = time.perf_counter() - started
    if args.json:
        extra = {} if plan is None else {"plan": {
            "makespan": plan.makespan, "optimal": plan.optimal, "hands": list(plan.hands),
            "main_units": len(plan.main_units), "sub_units": len(plan.sub_units), "seconds": plan_seconds,
            "units": [u.to_json() for u in plan.units]}}
        print(json.dumps({
            "goal": tree.goal.to_json(),
            "units": [{"motion": u.motion.label, "inputs": [o.to_json() for o in u.inputs],
                       "outputs": [o.to_json() for o in u.outputs]} for u in tree.units],
            "used": [o.to_json() for o in tree.used],
            "assumed": [o.to_json() for o in tree.assumed],
            "seconds": seconds,
            **extra,
        }, indent=2))
        return 0
    print(f"task tree for {tree.goal.label}: {len(tree.units)} units ({seconds * 1000:.1f} ms)")
    for i, unit in enumerate(tree.units, 1):
        made = ", ".join(o.label for o in unit.outputs)
        print(f"  {i:3d}. {unit.motion.label}: {', '.join(o.label for o in unit.inputs)} -> {made}")
    for obj in tree.assumed:
        print(f"assumed (the kitchen lacks it; the FOON only makes it from itself): "
              f"{json.dumps(obj.to_json())}")
    if plan is not None:
        print(f"plan for {len(plan.hands)} hand{'s' if len(plan.hands) != 1 else ''}: "
              f"{len(plan.main_units)} main units, {len(plan.sub_units)} inserted, makespan "
              f"{plan.makespan:g} s ({'optimal' if plan.optimal else 'best found'} within "
              f"{args.time_limit:g} s; {plan_seconds:.1f} s)")
        for u in plan.units:
            print(f"  {u.start:6g}-{u.end:<6g} {u.hand or 'none':<6} {u.kind:<5} {u.motion.label} "
                  f"{', '.join(u.objects)}")
        return 0
    if args.out:
        print(f"wrote {args.out}")
    else:
        print(text, end="")
    return 0


def run_export(args: argparse.Namespace) -> int:
    from kb.foon import FoonError, plan_to_foon, read_foon, write_foon
    from kb.model import Plan

    path = Path(args.file)
    if path.suffix == ".json":
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except json.JSONDecodeError as exc:
            raise FoonError(str(path), exc.lineno, f"not valid JSON ({exc.msg})") from None
        text = plan_to_foon(Plan.from_json(data))
    else:
        text = write_foon(read_foon(path))
    if args.out:
        Path(args.out).write_text(text, encoding="utf-8")
        print(f"wrote {args.out}")
    else:
        print(text, end="")
    return 0
