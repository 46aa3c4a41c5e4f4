"""``sous plan``: a recipe (or a FOON subgraph) to an optimal two-hand plan (seed 000, 3.2-3.3).

Prints the schedule, one line per functional unit; ``--out DIR`` writes ``plan.json``,
``plan.ttl``, the task graph (``graph.svg``, ``graph.png``) and the Gantt chart
(``schedule.png``), and for a FOON graph planned in the scene generated for it, that scene
(``scene.yaml``, which ``sous run`` then uses); ``--json`` prints the plan JSON.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from kb.model import ObjectNode, Plan
from kb.scene import Scene

__all__ = ["register", "format_schedule", "write_plan_dir", "SCENE_FILE"]

SCENE_FILE = "scene.yaml"
"""Beside a plan's files: the scene generated for it (a FOON graph's), which ``sous run`` reads."""


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plan", help="plan a recipe for a one- or two-armed robot",
                       description="Read a recipe, insert the actions it leaves unsaid, give each to a hand "
                                   "and schedule both hands (seed 000).")
    p.add_argument("recipe", nargs="?", help="recipe text, or a file holding it")
    p.add_argument("--foon", metavar="FILE", help="plan a FOON subgraph file instead of text")
    p.add_argument("--scene", default=None, help="scene name or YAML file (default: kitchen)")
    p.add_argument("--robot", default=None, help="robot name or YAML file (default: the scene's)")
    p.add_argument("--hands", type=int, default=None, help="use only this many hands (1: a one-armed robot)")
    p.add_argument("--units", action="append", default=[], metavar="DIR",
                   help="a directory of extra unit files (.lp) and ontology labels (.ttl); repeatable")
    p.add_argument("--time-limit", type=float, default=20.0, metavar="S",
                   help="seconds the solver may search (default 20); the best plan so far is kept")
    p.add_argument("--out", metavar="DIR", help="write plan.json, plan.ttl, graph.svg/png, schedule.png here")
    p.add_argument("--json", action="store_true", help="print the plan as JSON")
    p.add_argument("--partial", action="store_true",
                   help="plan the instructions that can be planned and list the others with the reason "
                        "(words the reader cannot read, motions no unit does, objects the scene lacks)")
    p.add_argument("--stock", action="store_true",
                   help="put into the scene's storage one object of each class the recipe names that the "
                        "scene lacks (written as scene.yaml beside the plan)")
    p.set_defaults(func=run)


def _recipe_text(arg: str) -> str:
    path = Path(arg)
    if len(arg) < 4096 and "\n" not in arg and path.suffix in (".txt", ".md", "") and path.is_file():
        return path.read_text(encoding="utf-8")
    return arg


def run(args: argparse.Namespace) -> int:
    from reasoner import SolveOptions
    from reasoner.plan import plan_recipe

    options = SolveOptions(time_limit=args.time_limit)
    scene = None  # a scene generated for the plan, saved beside it
    if args.foon:
        from kb.foon import read_foon
        from reasoner.foon_plan import plan_foon, planned_scene

        graph = read_foon(args.foon)
        plan = plan_foon(graph, args.scene, args.robot, units=args.units, hands=args.hands, options=options)
        if args.scene is None:
            scene = planned_scene(graph, plan)
    else:
        if not args.recipe:
            raise ValueError("give a recipe (text or a file), or --foon FILE")
        if args.partial or args.stock:
            from reasoner.partial import plan_text

            plan, scene = plan_text(_recipe_text(args.recipe), args.scene or "kitchen", args.robot,
                                    units=args.units, hands=args.hands, options=options, partial=args.partial,
                                    stock=args.stock, progress=lambda line: print(line, file=sys.stderr))
        else:
            plan = plan_recipe(_recipe_text(args.recipe), args.scene or "kitchen", args.robot, units=args.units,
                               hands=args.hands, options=options)
    if args.out:
        written = write_plan_dir(plan, Path(args.out), scene)
        print(f"wrote {', '.join(str(p) for p in written)}", file=sys.stderr)
    if args.json:
        print(json.dumps(plan.to_json(), indent=2))
    else:
        print(format_schedule(plan))
    return 0


def _move(unit_inputs, unit_outputs) -> str:
    before = {n.name: n for n in unit_inputs if isinstance(n, ObjectNode)}
    for node in unit_outputs:
        if isinstance(node, ObjectNode) and node.name in before and before[node.name].place != node.place:
            return f"{node.name}: {before[node.name].place} -> {node.place}"
    return ""


def format_schedule(plan: Plan) -> str:
    """The plan as a readable schedule: one line per unit (start-end, hand, motion, objects, and
    for inserted units the input they satisfy)."""
    status = "optimal" if plan.optimal else f"not proven optimal; lower bound {plan.lower_bound:g} s"
    main, sub = len(plan.main_units), len(plan.sub_units)
    lines = [
        f"plan for {plan.recipe.strip()!r}" if plan.recipe else "plan",
        f"scene {plan.scene}, hands {'+'.join(plan.hands)}: makespan {plan.makespan:g} s ({status}), "
        f"{len(plan.units)} units ({main} main, {sub} inserted)",
        "",
        f"{'start':>6} {'end':>6}  {'hand':<11} {'unit':<5} {'motion':<16} objects / inserted for",
    ]
    for u in plan.units:
        hand = "+".join(u.occupied) or "no hand"  # a wait: the food cools, rests
        what = _move(u.inputs, u.outputs) or ", ".join(u.objects)
        lines.append(f"{u.start:6g} {u.end:6g}  {hand:<11} {u.id:<5} {u.motion.label:<16} {what}")
        if u.inserted_for is not None:
            lines.append(f"{'':42}<- for {u.inserted_for.unit}: {u.inserted_for.reason}")
        elif u.source is not None:
            lines.append(f"{'':42}<- text {u.source.start}-{u.source.end}: {u.source.text!r}")
    skipped = plan.stats.get("skipped") or []
    if skipped:
        read = plan.stats.get("instructions_read")
        found = f"; the reader found {read} instructions" if read else ""
        lines += ["", f"left out ({len(skipped)} pieces of the text{found}):"]
        for piece in skipped:
            lines.append(f"  text {piece['span'][0]}-{piece['span'][1]} {piece['text']!r}: {piece['reason']}")
    return "\n".join(lines)


def _atomic_write(path: Path, data: bytes) -> None:
    """Write a file so that readers see the old one or the new one, never half of it."""
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_plan_dir(plan: Plan, out: Path, scene: Scene | None = None) -> list[Path]:
    """Write the plan's files into ``out`` (created if missing); each file is replaced atomically.
    A ``scene`` generated for the plan (a FOON graph's) is written as ``scene.yaml``, which
    ``sous run`` takes for the plan's scene."""
    from kb.rdf import plan_to_graph
    from kb.render import render_schedule, render_task_graph
    from kb.scene import scene_to_yaml

    out.mkdir(parents=True, exist_ok=True)
    written = []
    if scene is not None:
        target = out / SCENE_FILE
        _atomic_write(target, scene_to_yaml(scene).encode())
        written.append(target)
    target = out / "plan.json"
    _atomic_write(target, (json.dumps(plan.to_json(), indent=2) + "\n").encode())
    written.append(target)
    target = out / "plan.ttl"
    _atomic_write(target, plan_to_graph(plan).serialize(format="turtle").encode())
    written.append(target)
    for name, render in (("graph.svg", render_task_graph), ("graph.png", render_task_graph),
                         ("schedule.png", render_schedule)):
        target = out / name
        with tempfile.TemporaryDirectory(dir=out) as tmp:
            drawn = render(plan, Path(tmp) / name)
            os.replace(drawn, target)
        written.append(target)
    return written
