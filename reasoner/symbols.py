"""Clingo symbols read as Python values, each symbol once per process.

Every read of a clingo symbol (its name, its arguments, its text) crosses into clingo through
cffi, 3-5 us a read, and planning a recipe reads the same units, fluents and objects over and over:
the full problem's atoms for the bounds and the stages' relevance, every stage's model, the plan
read back (seed 000, 3.2.2-3.3 run stage by stage, :mod:`reasoner.staged`).

The reads are cached under the symbol's handle (``Symbol._rep``).  That key is sound because
clingo's symbols are hash-consed and never freed: two symbols are equal exactly when their
handles are, and a handle stands for the same symbol for the life of the process (a number's
handle is its value).  A dictionary lookup under it costs 0.03 us.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Generic, NamedTuple, TypeVar

import clingo

__all__ = ["Read", "read", "parts", "arguments", "text", "function", "number", "parse", "Converted"]

_FUNCTION = clingo.SymbolType.Function
_NUMBER = clingo.SymbolType.Number
_STRING = clingo.SymbolType.String

_LIMIT = 500_000
"""Reads kept before the caches start over (a long benchmark run reads many recipes' symbols)."""


class Read(NamedTuple):
    """What a symbol is: its type; a function's name (``""`` for a tuple), arguments and sign;
    a number's value; a string's text."""

    type: clingo.SymbolType
    name: str
    arguments: tuple[clingo.Symbol, ...]
    number: int | None
    string: str | None
    positive: bool


_READ: dict[int, Read] = {}
_TEXT: dict[int, str] = {}


def read(symbol: clingo.Symbol) -> Read:
    """The symbol's type, name, arguments, value, read once."""
    found = _READ.get(symbol._rep)  # noqa: SLF001 -- the handle is the symbol's identity (see above)
    if found is None:
        found = _read(symbol)
    return found


def parts(symbol: clingo.Symbol) -> tuple[str, tuple[clingo.Symbol, ...]]:
    """A function's name and arguments (``("at", (knife, left))``), read once."""
    found = read(symbol)
    return found.name, found.arguments


_ARGUMENTS: dict[int, tuple[clingo.Symbol, ...]] = {}


def arguments(symbol: clingo.Symbol) -> tuple[clingo.Symbol, ...]:
    """A function's arguments, read once: one read where :func:`read` takes four, for atoms that
    are mostly read just once (the full problem's ``uses/2`` and ``pre/2``)."""
    rep = symbol._rep  # noqa: SLF001
    found = _ARGUMENTS.get(rep)
    if found is None:
        parts = _READ.get(rep)
        if parts is not None:
            found = parts.arguments
        else:
            if len(_ARGUMENTS) > _LIMIT:
                _ARGUMENTS.clear()
            found = tuple(symbol.arguments)
        _ARGUMENTS[rep] = found
    return found


def _read(symbol: clingo.Symbol) -> Read:
    if len(_READ) > _LIMIT:
        _READ.clear()
    kind = symbol.type
    if kind == _FUNCTION:
        args = _ARGUMENTS.get(symbol._rep)  # noqa: SLF001
        found = Read(kind, symbol.name, tuple(symbol.arguments) if args is None else args, None, None,
                     symbol.positive)
    elif kind == _NUMBER:
        found = Read(kind, "", (), symbol.number, None, True)
    elif kind == _STRING:
        found = Read(kind, "", (), None, symbol.string, True)
    else:  # #inf, #sup
        found = Read(kind, "", (), None, None, True)
    _READ[symbol._rep] = found  # noqa: SLF001
    return found


def text(symbol: clingo.Symbol) -> str:
    """``str(symbol)``, once per symbol: a function already read is written from its parts (the
    way clingo writes it), anything else is asked of clingo."""
    rep = symbol._rep  # noqa: SLF001
    found = _TEXT.get(rep)
    if found is None:
        if len(_TEXT) > _LIMIT:
            _TEXT.clear()
        parts = _READ.get(rep)
        if parts is not None and parts.type == _FUNCTION and parts.name and parts.positive:
            found = (f"{parts.name}({','.join(map(text, parts.arguments))})" if parts.arguments
                     else parts.name)
        elif parts is not None and parts.type == _NUMBER:
            found = str(parts.number)
        else:
            found = str(symbol)
        _TEXT[rep] = found
    return found


def function(name: str, arguments: tuple[clingo.Symbol, ...]) -> clingo.Symbol:
    """``clingo.Function(name, arguments)``, its read recorded: what builds a symbol knows what
    it is made of, and need not ask clingo again."""
    symbol = clingo.Function(name, arguments)
    if symbol._rep not in _READ:  # noqa: SLF001
        _READ[symbol._rep] = Read(_FUNCTION, name, tuple(arguments), None, None, True)  # noqa: SLF001
    return symbol


@functools.cache
def number(value: int) -> clingo.Symbol:
    """``clingo.Number(value)``, built once (steps and times are the same few numbers)."""
    return clingo.Number(value)


_PARSED: dict[str, clingo.Symbol] = {}


def parse(fact: str) -> clingo.Symbol:
    """The term a fact's text (``at(knife,left).``, its full stop optional) stands for, parsed once
    (the stages take the same facts again and again)."""
    found = _PARSED.get(fact)
    if found is None:
        if len(_PARSED) > _LIMIT:
            _PARSED.clear()
        found = _PARSED[fact] = clingo.parse_term(fact.rstrip().rstrip("."))
    return found


_Value = TypeVar("_Value")


class Converted(Generic[_Value]):
    """Each clingo symbol converted once (:func:`reasoner.facts.name_of`, a fluent's key): a
    grounding or a plan names the same symbols in many atoms.  Keyed by the symbol's handle, as
    above (hashing a symbol crosses into clingo too)."""

    def __init__(self, convert: Callable[[clingo.Symbol], _Value]) -> None:
        self._convert = convert
        self._done: dict[int, _Value] = {}

    def __getitem__(self, symbol: clingo.Symbol) -> _Value:
        rep = symbol._rep  # noqa: SLF001
        try:
            return self._done[rep]
        except KeyError:
            found = self._done[rep] = self._convert(symbol)
            return found
