"""The functional-unit library: main-motion and sub-motion databases as answer-set files.

Seed 000, 3.2.1: "functional units with arguments" stored in a main-motion DB and a sub-motion DB.
Each unit is one ``.lp`` file that opens with a comment documenting its predicates; the library
that ships lives in ``kb/units/{main,sub}`` and a domain expert adds directories of their own
(``sous plan --units DIR``) without touching Python.  A file in an added directory replaces the
shipped file of the same name, and the shipped unit of each motion it declares it replaces
(``replaces(M).``).
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import clingo
import clingo.ast

from reasoner.clingo_messages import located

__all__ = ["UnitFile", "UnitLibrary", "UnitLibraryError", "head_name", "load_library"]

# Predicates the planning encoding owns; a unit file that defines them would change how planning
# works rather than what a motion is, so it is refused.
_RESERVED = {"occ", "holds", "busy", "used", "query", "shares", "keyed", "moved", "unset", "bounded"}
# The predicates through which units speak to the planning encoding (planning.lp's "Expects"); every
# other predicate a unit file defines is its own helper, and two files may not share one
_INTERFACE = {"main_motion", "default_needs", "pre", "effect", "duration", "support_hand", "handless", "realised_as",
              "establishes", "unfit", "instrument", "replaces", "action", "motion", "acting", "support", "add", "del",
              "uses", "prepares"}
_MAIN_MOTION = re.compile(r"^\s*main_motion\(\s*([a-z][A-Za-z0-9_]*)\s*\)\s*\.", re.MULTILINE)
_REPLACES = re.compile(r"^\s*replaces\(\s*([a-z][A-Za-z0-9_]*)\s*\)\s*\.", re.MULTILINE)


class UnitLibraryError(ValueError):
    """A unit file is malformed; the message names the file and line."""


@dataclass(frozen=True)
class UnitFile:
    """One functional unit with arguments: its file, database (main/sub), text and motions."""

    path: str
    kind: str
    text: str
    motions: tuple[str, ...]
    helpers: tuple[tuple[str, int], ...] = ()
    """(predicate, line): what the file defines beside the planning interface, where first."""
    replaces: tuple[str, ...] = ()
    """Motions whose shipped unit this file replaces (``replaces(cool).``)."""

    @property
    def summary(self) -> str:
        first = self.text.lstrip().splitlines()[0] if self.text.strip() else ""
        return first.lstrip("% ").strip()


@dataclass(frozen=True)
class UnitLibrary:
    files: tuple[UnitFile, ...]

    @property
    def main_motions(self) -> frozenset[str]:
        """Snake-case names of the main motions that have a unit (``cut``, ``stir_fry``)."""
        return frozenset(m for f in self.files for m in f.motions)

    def program(self) -> list[tuple[str, str]]:
        """(path, text) of every unit file, in a stable order."""
        return [(f.path, f.text) for f in self.files]


def head_name(rule: clingo.ast.AST) -> str | None:
    """The predicate a rule's head defines when the head is a plain atom (else None)."""
    atom = getattr(rule.head, "atom", None)
    symbol = getattr(atom, "symbol", None)
    return getattr(symbol, "name", None)


def _check_syntax(path: str, text: str) -> tuple[tuple[str, int], ...]:
    """Raise UnitLibraryError for a file clingo cannot parse or that defines what the encoding owns;
    return the helper predicates it defines, each with its first line."""
    messages: list[str] = []

    def logger(code: clingo.MessageCode, message: str) -> None:
        messages.append(message.strip())

    heads: list[tuple[str, int]] = []
    helpers: dict[str, int] = {}

    def visit(stm: clingo.ast.AST) -> None:
        if stm.ast_type == clingo.ast.ASTType.Rule:
            name = head_name(stm)
            if name in _RESERVED:
                heads.append((name, stm.location.begin.line))
            elif name is not None and name not in _INTERFACE:
                helpers.setdefault(name, stm.location.begin.line)

    try:
        clingo.ast.parse_string(text, visit, logger=logger)
    except RuntimeError:
        detail = next((m for m in messages if "error" in m), messages[0] if messages else "syntax error")
        raise UnitLibraryError(located([detail], path) or f"{path}: {detail}") from None
    for name, line in heads:
        raise UnitLibraryError(
            f"{path}:{line}: a unit may not define '{name}', which the planning encoding owns; "
            "write pre/2, effect/2, add/2 and del/2 instead")
    return tuple(helpers.items())


@functools.lru_cache(maxsize=512)
def _read_unit(path: str, kind: str, text: str) -> UnitFile:
    """One unit file checked and read (once per path and text: a library is loaded for every plan)."""
    if not text.lstrip().startswith("%"):
        raise UnitLibraryError(
            f"{path}:1: a unit file starts with a comment block saying what motion it defines "
            "and documenting its roles and predicates")
    helpers = _check_syntax(path, text)
    _check_safety(path, text)
    return UnitFile(path, kind, text, tuple(_MAIN_MOTION.findall(text)), helpers, tuple(_REPLACES.findall(text)))


def _check_safety(path: str, text: str) -> None:
    """Raise UnitLibraryError for a rule with an unsafe variable (one no positive body literal binds).

    clingo finds unsafe rules only when it grounds them, deep inside planning; the file is grounded
    here on its own, without facts (safety is a property of each rule), so that the error names the
    file and line when the library is loaded (all the shipped units: 15 ms, once a process).
    """
    messages: list[str] = []
    ctl = clingo.Control(["--warn=none"], logger=lambda code, message: messages.append(message))
    try:
        ctl.add("base", [], text)
        ctl.ground([("base", [])])
    except RuntimeError:
        first = messages[0].strip() if messages else "error"
        raise UnitLibraryError(located(messages, path) or f"{path}: clingo cannot ground it ({first})") from None


def _check_helpers(files: tuple[UnitFile, ...]) -> None:
    """Two unit files that define the same helper predicate merge into one predicate: the rules of
    one motion then apply to the other ("fries in oil" would make a boiling need a frying pan)."""
    first: dict[str, tuple[str, int]] = {}
    for unit in files:
        for name, line in unit.helpers:
            if name in first and first[name][0] != unit.path:
                other, other_line = first[name]
                raise UnitLibraryError(
                    f"{unit.path}:{line}: '{name}' is defined here and in {other}:{other_line}; the rules of "
                    "one unit would apply to the other's instructions. Name a unit's own predicates after "
                    f"its motion (e.g. '{Path(unit.path).stem}_{name}')")
            first.setdefault(name, (unit.path, line))


def _check_motions(files: tuple[UnitFile, ...]) -> None:
    """One unit per main motion: two files that give the same motion a unit both apply to its
    instructions, and their durations and effects contradict each other (the plan then fails for
    no reason the text shows).  A file of the same name as a shipped one replaces it instead."""
    first: dict[str, str] = {}
    for unit in files:
        for motion in unit.motions:
            if motion in first and first[motion] != unit.path:
                line = next(k for k, text in enumerate(unit.text.splitlines(), start=1)
                            if re.match(rf"\s*main_motion\(\s*{motion}\s*\)", text))
                raise UnitLibraryError(
                    f"{unit.path}:{line}: main motion '{motion}' already has a unit in {first[motion]}; "
                    f"name the file {Path(first[motion]).name} to replace that unit, or give the motion "
                    "one file")
            first.setdefault(motion, unit.path)


def _replaced(files: tuple[UnitFile, ...], shipped: set[str]) -> tuple[UnitFile, ...]:
    """The library without the shipped units an added file replaces (``replaces(M).`` for a motion
    ``M`` the shipped file gives: FOON's waits, which a hand does, replace the shipped ones); raise
    UnitLibraryError when the shipped file gives a motion no added file gives (it would be lost)."""
    given = {m for f in files if f.path not in shipped for m in f.motions}
    out = []
    for unit in files:
        by = next((f for f in files if f.path not in shipped and set(f.replaces) & set(unit.motions)), None)
        if unit.path not in shipped or by is None:
            out.append(unit)
            continue
        lost = sorted(set(unit.motions) - given)
        if lost:
            line = next(k for k, text in enumerate(by.text.splitlines(), start=1)
                        if (found := _REPLACES.match(text)) and found.group(1) in unit.motions)
            raise UnitLibraryError(
                f"{by.path}:{line}: it replaces {unit.path}, which also gives {', '.join(lost)}; give "
                f"{'them' if len(lost) > 1 else 'it'} a unit too, or replace that file by its name")
    return tuple(out)


def _shipped() -> dict[str, tuple[str, str, str]]:
    units: dict[str, tuple[str, str, str]] = {}
    root = resources.files("kb") / "units"
    for kind in ("main", "sub"):
        for entry in sorted(root.joinpath(kind).iterdir(), key=lambda e: e.name):
            if entry.name.endswith(".lp"):
                units[entry.name] = (f"kb/units/{kind}/{entry.name}", kind, entry.read_text(encoding="utf-8"))
    return units


def load_library(extra_dirs: tuple[str | Path, ...] | list[str | Path] = ()) -> UnitLibrary:
    """Load the shipped unit library plus the given directories (each with ``.lp`` files, or with
    ``main/`` and ``sub/`` subdirectories); raise UnitLibraryError naming file and line."""
    units = _shipped()
    shipped = {path for path, _, _ in units.values()}
    for directory in extra_dirs:
        root = Path(directory)
        if not root.is_dir():
            raise UnitLibraryError(f"{root}: not a directory of unit files (.lp)")
        found = False
        for kind, folder in (("main", root / "main"), ("sub", root / "sub"), ("main", root)):
            if not folder.is_dir():
                continue
            for path in sorted(folder.glob("*.lp")):
                found = True
                try:
                    text = path.read_text(encoding="utf-8")
                except (OSError, UnicodeDecodeError) as exc:
                    raise UnitLibraryError(f"{path}: cannot read ({exc})") from None
                units[path.name] = (str(path), kind, text)
        if not found:
            raise UnitLibraryError(f"{root}: no unit files (.lp) in it, nor in main/ or sub/")
    files = _replaced(tuple(_read_unit(path, kind, text) for path, kind, text in units.values()), shipped)
    _check_motions(files)
    _check_helpers(files)
    return UnitLibrary(files)
