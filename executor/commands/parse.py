"""``sous parse TEXT|FILE [--json]``: show what the recipe reader reads (seed 000, 3.2.2).

TEXT is recipe text, or the path of a file holding it. Prints each instruction (motion, verb, objects,
tool, target, parameters) and every word it could not read, never stopping at the first problem; with
``--json`` prints ``{"instructions": [...], "unrecognized": [...]}``. Exits 0 when at least one
instruction was read, 2 with a message when nothing at all could be read.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from kb.recipe import Instruction, Mention, RecipeError, read_recipe

__all__ = ["register", "run"]


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "parse",
        help="read a recipe into main-motion instructions",
        description="Read recipe text (or a file of it) into main-motion instructions (seed 000, 3.2.2).",
    )
    parser.add_argument("source", metavar="TEXT|FILE", help="recipe text, or a path to a file holding it")
    parser.add_argument("--json", action="store_true", help="print the reading as JSON")
    parser.set_defaults(func=run)


def _source_text(source: str) -> tuple[str, str]:
    """The recipe text and a name for messages: the file's content if ``source`` names a file."""
    if "\n" not in source and len(source) < 4096:
        path = Path(source)
        try:
            if path.is_file():
                return path.read_text(encoding="utf-8"), str(path)
        except OSError:
            pass
    return source, "text"


def _mention(m: Mention | None) -> str:
    if m is None:
        return "-"
    words = m.text if m.text else "(implicit)"
    parts = [f"{words} [{m.cls or '?'}]"]
    if m.quantity:
        parts.append(f"qty={m.quantity}")
    if m.refers_to is not None:
        parts.append(f"-> #{m.refers_to} {m.head}")
    return " ".join(parts)


def _line(ins: Instruction) -> str:
    objects = "; ".join(_mention(m) for m in ins.objects) or "-"
    params = ", ".join(f"{k}={v}" for k, v in ins.params) or "-"
    return (
        f"{ins.index:>3}  {ins.motion:<12} verb={ins.verb!r} at {ins.span[0]}-{ins.span[1]}\n"
        f"     objects: {objects}\n     tool: {_mention(ins.tool)}   target: {_mention(ins.target)}\n"
        f"     params: {params}"
    )


def run(args: argparse.Namespace) -> int:
    text, name = _source_text(args.source)
    reading = read_recipe(text)
    if args.json:
        print(json.dumps(reading.to_json(), indent=2, ensure_ascii=False))
    else:
        for ins in reading.instructions:
            print(_line(ins))
        for item in reading.unrecognized:
            print(f"  ?  {item.text!r} at {item.span[0]}-{item.span[1]}: {item.reason}")
    if not reading.instructions:
        detail = f"; {reading.unrecognized[0].reason}" if reading.unrecognized else ""
        message = (
            f"{name}: no cooking instruction could be read{detail}. Expected imperative sentences "
            "such as 'Cut a potato into half.'"
        )
        if args.json:
            print(f"sous: {message}", file=sys.stderr)
            return 2
        raise RecipeError(message)
    return 0
