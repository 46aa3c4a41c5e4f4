"""Clingo symbols read once (reasoner.symbols): what a cached read gives is what clingo says of
the symbol, for the terms a plan is made of (seed 000, 3.1.4: units, fluents, objects)."""

from __future__ import annotations

import clingo

from reasoner import symbols


def test_equal_symbols_share_one_read_whoever_built_them() -> None:
    parsed = clingo.parse_term("at(knife,left)")
    built = clingo.Function("at", [clingo.Function("knife"), clingo.Function("left")])
    assert symbols.read(parsed) is symbols.read(built)
    assert symbols.parts(built) == ("at", (clingo.Function("knife"), clingo.Function("left")))


def test_a_read_says_what_clingo_says() -> None:
    for term in ('holds(at(egg,"egg, beater \\"bowl\\""),3)', "f(-3,(a,b),(c,),x)", "-g(a)", "h", '"s"', "()", "7"):
        symbol = clingo.parse_term(term)
        found = symbols.read(symbol)
        assert found.type == symbol.type
        if symbol.type == clingo.SymbolType.Function:
            assert (found.name, list(found.arguments), found.positive) == (symbol.name, symbol.arguments,
                                                                           symbol.positive)
            for argument in found.arguments:  # a text written from parts read before
                symbols.read(argument)
        elif symbol.type == clingo.SymbolType.Number:
            assert found.number == symbol.number
        else:
            assert found.string == symbol.string
        assert symbols.text(symbol) == str(symbol)


def test_a_built_symbol_is_written_as_clingo_writes_it() -> None:
    step = symbols.function("holds", (clingo.String("egg, beater"), symbols.number(12)))
    assert symbols.text(step) == str(step) == 'holds("egg, beater",12)'
    assert symbols.arguments(step) == tuple(step.arguments)
    assert symbols.parse("at(knife,left).") == clingo.parse_term("at(knife,left)")
