"""Named SPARQL queries over plans (DESIGN.md, "Layers": ``queries/``), shipped as package data.

Each ``NAME.rq`` file opens with a comment whose first line is the question it answers, followed by
``# param NAME (KIND): ...`` lines for the parameters it takes (see :mod:`kb.queries`).  This package holds
data only; it imports nothing from the project.
"""

from __future__ import annotations

from importlib import resources

__all__ = ["named_queries", "load_query", "UnknownQueryError"]


class UnknownQueryError(ValueError):
    """No named query has that name; the message lists the known ones."""


def named_queries() -> dict[str, str]:
    """Every named query's name and the question it answers (its first comment line), sorted by name."""
    out: dict[str, str] = {}
    for f in sorted(resources.files(__name__).iterdir(), key=lambda f: f.name):
        if f.is_file() and f.name.endswith(".rq"):
            first = next((line for line in f.read_text(encoding="utf-8").splitlines() if line.startswith("#")), "#")
            out[f.name[:-3]] = first.lstrip("#").strip()
    return out


def load_query(name: str) -> str:
    """The text of the named query ``name`` (``parallel_units``); UnknownQueryError lists the known ones."""
    f = resources.files(__name__) / f"{name}.rq"
    if "/" in name or "\\" in name or not f.is_file():
        known = ", ".join(named_queries())
        raise UnknownQueryError(f"no named query {name!r}; known queries: {known}")
    return f.read_text(encoding="utf-8")
