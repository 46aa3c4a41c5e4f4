"""Which statements of a program can ever apply, given the predicates its facts define.

Clingo spends some 20 microseconds on every non-ground statement of a ground call, whether or
not the statement can fire (measured: 600 rules over predicates without facts, 12 ms).  A stage
of a long recipe (seed 000, Fig. 9: one main motion at a time) grounds the whole planning
encoding and unit library for a handful of facts, and some of its statements have bodies that
need a predicate nothing defines there (the rules of a motion the stage does not ask for,
pronouns when the text has none, hints when there is no earlier plan: about one statement in
ten).  This module finds those statements from the parsed program, so that the driver does not
add them.

The analysis is a forward closure over predicate names: a statement is live when every atom of
its positive body (plain literals, not conditions, aggregates or negated literals, which can hold
with nothing defined) has a name that the facts or a live statement's head define.  It is sound
for any program: a dead statement has a body no answer set satisfies.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence

import clingo
import clingo.ast
from clingo.ast import ASTType, Sign

__all__ = ["Reach", "defined_names", "fact_names"]

_WITH_BODY = (ASTType.Rule, ASTType.External, ASTType.ShowTerm, ASTType.Minimize, ASTType.Heuristic)


def _name(atom: clingo.ast.AST) -> str | None:
    """The predicate name of a symbolic atom's term (None for classical negation, a pool of several
    predicates, ...); a pool of one predicate's atoms (``cut_word(half;slices)``) is that predicate."""
    term = atom.symbol
    if term.ast_type == ASTType.Pool:
        names = {t.name if t.ast_type == ASTType.Function else None for t in term.arguments}
        return names.pop() if len(names) == 1 else None
    if term.ast_type == ASTType.Function:
        return term.name
    if term.ast_type == ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function:
        return term.symbol.name
    return None


def defined_names(stm: clingo.ast.AST) -> frozenset[str] | None:
    """The names a statement's head can make true; None when they cannot be told (then every
    name counts as defined)."""
    if stm.ast_type == ASTType.External:
        name = _name(stm.atom)
        return None if name is None else frozenset((name,))
    if stm.ast_type != ASTType.Rule:
        return frozenset()
    head = stm.head
    if head.ast_type == ASTType.Literal:
        if head.atom.ast_type == ASTType.SymbolicAtom:
            name = _name(head.atom)
            return None if name is None or head.sign != Sign.NoSign else frozenset((name,))
        return frozenset()  # a constraint (#false) or a theory atom: no predicate
    if head.ast_type in (ASTType.Aggregate, ASTType.Disjunction):
        names = set()
        for element in head.elements:
            literal = element.literal
            if literal.ast_type != ASTType.Literal or literal.atom.ast_type != ASTType.SymbolicAtom:
                return None
            name = _name(literal.atom)
            if name is None:
                return None
            names.add(name)
        return frozenset(names)
    if head.ast_type == ASTType.TheoryAtom:
        return frozenset()
    return None


def _needed(stm: clingo.ast.AST) -> frozenset[str]:
    """The names a statement's body needs defined: its plain positive literals' predicates."""
    if stm.ast_type not in _WITH_BODY:
        return frozenset()
    names = set()
    for literal in stm.body:
        if (literal.ast_type == ASTType.Literal and literal.sign == Sign.NoSign
                and literal.atom.ast_type == ASTType.SymbolicAtom):
            name = _name(literal.atom)
            if name is not None:
                names.add(name)
    return frozenset(names)


class Reach:
    """What each statement of a program needs and defines, read once."""

    def __init__(self, statements: Sequence[clingo.ast.AST]) -> None:
        self.statements = tuple(statements)
        self.needed = tuple(_needed(s) for s in self.statements)
        self.defined = tuple(defined_names(s) for s in self.statements)

    def live(self, given: Iterable[str], excluded: Callable[[int], bool] = lambda k: False) -> frozenset[int]:
        """The positions of the statements that can apply when the facts define the predicate
        names ``given`` (statements without a body, ``#program`` and ``#const`` ones included, are
        kept), less those that ``excluded`` (by position) leaves out whatever the facts."""
        dropped = [excluded(k) for k in range(len(self.statements))]
        if any(d is None for d in self.defined):
            return frozenset(k for k, out in enumerate(dropped) if not out)
        known = set(given)
        alive = [not n and not out for n, out in zip(self.needed, dropped, strict=True)]
        for k, is_alive in enumerate(alive):
            if is_alive:
                known |= self.defined[k]
        changed = True
        while changed:
            changed = False
            for k, needed in enumerate(self.needed):
                if not alive[k] and not dropped[k] and needed <= known:
                    alive[k] = True
                    known |= self.defined[k]
                    changed = True
        return frozenset(k for k, is_alive in enumerate(alive) if is_alive)


_FACT_NAME = re.compile(r"(?:^|(?<=\.))\s*(_*[a-z][A-Za-z0-9_']*)")


def fact_names(facts: Iterable[str]) -> frozenset[str]:
    """The predicate names that facts written as text define (every name that starts a fact; a
    name read where none starts, inside a string, only keeps more statements alive)."""
    return frozenset(name for f in facts for name in _FACT_NAME.findall(f))
