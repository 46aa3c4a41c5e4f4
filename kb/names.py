"""How an ontology class is named in the unit library: snake case for answer-set constants.

``CuttingBoard`` in the ontology is ``cutting_board`` in a unit file (seed 000, 3.2.1: functional
units with arguments read like the domain); both directions live here, below every layer that
needs them.
"""

from __future__ import annotations

import re

__all__ = ["snake", "camel"]

_BOUNDARY = re.compile(r"(?<=[a-z0-9])([A-Z])")


def snake(name: str) -> str:
    """``CuttingBoard`` -> ``cutting_board``; ``StirFry`` -> ``stir_fry``."""
    return _BOUNDARY.sub(r"_\1", name).lower()


def camel(name: str) -> str:
    """``cutting_board`` -> ``CuttingBoard``: the inverse of :func:`snake`."""
    return "".join(part[:1].upper() + part[1:] for part in name.split("_"))
