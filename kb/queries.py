"""SPARQL queries over plans: read-only checking, safe parameters, and result tables (DESIGN.md, "Plans").

A query file (``.rq``) opens with a comment block: its first line is the question the query answers,
and each parameter it takes is declared on a line of the form::

    # param tool (class): the tool's ontology class, e.g. Knife; any tool if not given

A parameter binds the SPARQL variable of the same name.  Its kind says how the user's text becomes an
RDF term: ``plan`` (a plan id or IRI), ``class``/``term`` (a sous term's local name, ``sous:X`` or
``<IRI>``), ``iri``, ``string``, ``integer``, ``decimal``.  Values are bound by injecting a ``VALUES``
block whose terms are rdflib terms written with their proper N3 escaping, never by pasting text.
"""

from __future__ import annotations

import csv
import io
import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation
from pathlib import Path

from rdflib import XSD, BNode, Literal, URIRef, Variable
from rdflib.term import Node as RDFNode

from kb.rdf import PLAN_BASE, PlanRDFError, plan_iri
from ontology.namespace import SOUS_IRI

__all__ = [
    "PREFIXES",
    "QueryError",
    "QueryParameter",
    "QuerySpec",
    "QueryResult",
    "parse_spec",
    "check_read_only",
    "bind_parameters",
    "format_result",
]

PREFIXES = {
    "sous": SOUS_IRI,
    "plan": PLAN_BASE,
    "rdf": "http://www.w3.org/1999/02/22-rdf-syntax-ns#",
    "rdfs": "http://www.w3.org/2000/01/rdf-schema#",
    "owl": "http://www.w3.org/2002/07/owl#",
    "xsd": "http://www.w3.org/2001/XMLSchema#",
    "skos": "http://www.w3.org/2004/02/skos/core#",
}
"""Prefixes used to shorten IRIs in tables and to read ``prefix:name`` parameter values."""

KINDS = ("plan", "class", "term", "iri", "string", "integer", "decimal")

_PARAM_RE = re.compile(r"^#\s*param\s+([A-Za-z_][A-Za-z0-9_]*)\s*\(([a-z]+)\)\s*:\s*(.*)$")
_LOCAL_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_IRI_BAD = re.compile(r'[\x00-\x20<>"{}|^`\\]')


class QueryError(ValueError):
    """A query the user gave cannot run: malformed, an update, an unknown parameter or a bad value."""


@dataclass(frozen=True)
class QueryParameter:
    """One declared parameter: ``name`` binds ``?name``; ``kind`` says how its text becomes a term."""

    name: str
    kind: str
    description: str


@dataclass(frozen=True)
class QuerySpec:
    """A query text with its documented question and parameters."""

    name: str
    text: str
    question: str
    parameters: tuple[QueryParameter, ...] = ()

    def parameter(self, name: str) -> QueryParameter:
        for p in self.parameters:
            if p.name == name:
                return p
        known = ", ".join(p.name for p in self.parameters) or "none"
        raise QueryError(f"query {self.name!r} takes no parameter {name!r} (its parameters: {known})")


def parse_spec(text: str, name: str = "<query>") -> QuerySpec:
    """Read the question and parameter declarations from the query's leading comment block."""
    question = ""
    params: list[QueryParameter] = []
    for number, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line:
            continue
        if not line.startswith("#"):
            break
        m = _PARAM_RE.match(line)
        if m:
            pname, kind, desc = m.groups()
            if kind not in KINDS:
                raise QueryError(
                    f"{name}:{number}: parameter {pname!r} has kind {kind!r}; expected one of {', '.join(KINDS)}"
                )
            params.append(QueryParameter(pname, kind, desc.strip()))
        elif not question:
            question = line.lstrip("#").strip()
    return QuerySpec(name, text, question, tuple(params))


def check_read_only(text: str, name: str = "<query>") -> str:
    """The query form (``SELECT``, ``ASK``, ``CONSTRUCT``, ``DESCRIBE``) of ``text``.

    Raises QueryError when ``text`` is a SPARQL UPDATE (query mode is read-only), or when it does not
    parse, with the parser's line and column.
    """
    from pyparsing import ParseException
    from rdflib.plugins.sparql.parser import parseQuery, parseUpdate

    try:
        parsed = parseQuery(text)
    except ParseException as query_error:
        try:
            parseUpdate(text)
        except ParseException:
            raise QueryError(
                f"{name}:{query_error.lineno}:{query_error.col}: malformed SPARQL query: "
                f"{query_error.msg}, found {_found(query_error)}"
            ) from None
        raise QueryError(
            f"{name} is a SPARQL UPDATE (INSERT/DELETE/LOAD/CLEAR/DROP...); sous query is "
            "read-only: use 'sous kb add' to change a store"
        ) from None
    form = parsed[1].name
    return {
        "SelectQuery": "SELECT",
        "AskQuery": "ASK",
        "ConstructQuery": "CONSTRUCT",
        "DescribeQuery": "DESCRIBE",
    }.get(form, form)


def _found(exc: Exception) -> str:
    line = getattr(exc, "line", "") or ""
    col = getattr(exc, "col", 1) or 1
    rest = line[col - 1 : col + 19].strip()
    return repr(rest) if rest else "the end of the text"


def parameter_term(param: QueryParameter, value: str) -> RDFNode:
    """The RDF term the user's ``value`` means for ``param`` (validated; never raw text in a query)."""
    kind = param.kind
    where = f"--param {param.name}={value!r}"
    if kind == "string":
        return Literal(value)
    if kind == "integer":
        try:
            return Literal(int(value), datatype=XSD.integer)
        except ValueError:
            raise QueryError(f"{where}: expected an integer") from None
    if kind == "decimal":
        try:
            return Literal(Decimal(value), datatype=XSD.decimal)
        except InvalidOperation:
            raise QueryError(f"{where}: expected a decimal number") from None
    if value.startswith("<") and value.endswith(">"):
        return _iri(value[1:-1], where)
    if kind == "plan":
        if "://" in value:
            return _iri(value, where)
        try:
            return plan_iri(value)
        except PlanRDFError as exc:
            raise QueryError(f"{where}: {exc}") from None
    if ":" in value and not value.startswith("http"):
        prefix, local = value.split(":", 1)
        if prefix in PREFIXES and _LOCAL_RE.match(local):
            return URIRef(PREFIXES[prefix] + local)
        raise QueryError(f"{where}: unknown prefix {prefix!r} (known: {', '.join(sorted(PREFIXES))})")
    if kind in ("class", "term") and _LOCAL_RE.match(value):
        return URIRef(SOUS_IRI + value)
    if kind == "iri" or "://" in value:
        return _iri(value, where)
    raise QueryError(f"{where}: expected a sous term's name (Knife), sous:Name or <IRI>")


def _iri(text: str, where: str) -> URIRef:
    if not text or _IRI_BAD.search(text) or ":" not in text:
        raise QueryError(f"{where}: {text!r} is not an absolute IRI")
    return URIRef(text)


def bind_parameters(spec: QuerySpec, values: Mapping[str, str]) -> str:
    """``spec.text`` with ``VALUES`` for each given parameter injected at the top of its WHERE block.

    Unknown parameter names raise QueryError listing the declared ones; undeclared-but-given is an error
    so that a misspelt parameter never silently widens a query.
    """
    if not values:
        return spec.text
    terms = {name: parameter_term(spec.parameter(name), value) for name, value in values.items()}
    top = _where_brace(spec.text)
    if top is None:
        raise QueryError(f"{spec.name}: cannot find the WHERE block to bind parameters into")
    # a variable that a sub-select projects is bound inside it (the same answers, far less work)
    inserts: dict[int, list[str]] = {}
    groups = _select_groups(spec.text)
    for name, term in terms.items():
        inner = [pos for names, pos in groups if name in names and pos > top]
        inserts.setdefault(inner[-1] if inner else top, []).append(f"VALUES ?{name} {{ {term.n3()} }}")
    text = spec.text
    for pos in sorted(inserts, reverse=True):
        text = text[: pos + 1] + " " + " ".join(inserts[pos]) + " " + text[pos + 1 :]
    return text


def _select_groups(text: str) -> list[tuple[set[str], int]]:
    """For each SELECT in ``text``: the variables it projects and the index of its WHERE group's ``{``."""
    out: list[tuple[set[str], int]] = []
    for m in re.finditer(r"\bSELECT\b", text, flags=re.IGNORECASE):
        brace = text.find("{", m.end())
        if brace < 0:
            continue
        head = re.sub(r"#[^\n]*", "", text[m.end() : brace])
        out.append(({v[1:] for v in re.findall(r"[?$][A-Za-z_][A-Za-z0-9_]*", head)}, brace))
    return out


def _where_brace(text: str) -> int | None:
    """Index of the ``{`` opening the query's top-level WHERE group (skipping comments, strings, IRIs)."""
    i, n, depth = 0, len(text), 0
    last_word = ""
    form = ""
    while i < n:
        c = text[i]
        if c == "#":
            j = text.find("\n", i)
            i = n if j < 0 else j + 1
            continue
        if c in "\"'":
            quote = text[i : i + 3] if text[i : i + 3] in ('"""', "'''") else c
            j = i + len(quote)
            while j < n and text[j : j + len(quote)] != quote:
                j += 2 if text[j] == "\\" else 1
            i = j + len(quote)
            continue
        if c == "<" and depth == 0 and not form:
            j = text.find(">", i)
            i = n if j < 0 else j + 1
            continue
        if c.isalpha():
            j = i
            while j < n and (text[j].isalnum() or text[j] in "_-"):
                j += 1
            word = text[i:j].upper()
            if depth == 0 and word in ("SELECT", "ASK", "CONSTRUCT", "DESCRIBE") and not form:
                form = word
            last_word = word
            i = j
            continue
        if c == "{":
            if depth == 0 and (last_word == "WHERE" or form in ("SELECT", "ASK", "DESCRIBE")):
                return i
            depth += 1
        elif c == "}":
            depth -= 1
        elif not c.isspace():
            last_word = ""
        i += 1
    return None


@dataclass
class QueryResult:
    """Rows of a SELECT (or the one boolean of an ASK) as rdflib terms; None where a variable is unbound."""

    variables: list[str]
    rows: list[tuple[RDFNode | None, ...]] = field(default_factory=list)
    boolean: bool | None = None

    def values(self) -> list[tuple[object, ...]]:
        """Rows as Python values: IRIs as ``prefix:name`` text, literals as their Python value."""
        return [tuple(_python(t) for t in row) for row in self.rows]

    def column(self, name: str) -> list[RDFNode | None]:
        k = self.variables.index(name)
        return [row[k] for row in self.rows]


def normalise(term: RDFNode | None) -> RDFNode | None:
    """One form for equal terms from different engines (``xsd:string`` literals are plain)."""
    if isinstance(term, Literal) and term.datatype == XSD.string and not term.language:
        return Literal(str(term))
    return term


def _python(term: RDFNode | None) -> object:
    if term is None:
        return None
    if isinstance(term, URIRef):
        return shorten(term)
    if isinstance(term, Literal):
        value = term.toPython()
        return value if not isinstance(value, Literal) else str(value)
    return str(term)


def shorten(iri: URIRef) -> str:
    """``sous:Knife`` for a sous IRI, ``plan:paper-potato`` for a plan, the full IRI otherwise."""
    text = str(iri)
    best = ""
    for prefix, ns in PREFIXES.items():
        if text.startswith(ns) and len(ns) > len(PREFIXES.get(best, "")):
            local = text[len(ns) :]
            if local and "#" not in local:
                best = prefix
    return f"{best}:{text[len(PREFIXES[best]) :]}" if best else text


def _cell(term: RDFNode | None) -> str:
    if term is None:
        return ""
    if isinstance(term, URIRef):
        return shorten(term)
    if isinstance(term, BNode):
        return "_:" + str(term)
    return str(term)


def format_result(result: QueryResult, fmt: str = "table") -> str:
    """The result as an aligned text ``table``, ``csv`` (SPARQL CSV: full IRIs) or ``json`` (SPARQL JSON)."""
    if fmt == "json":
        return json.dumps(_sparql_json(result), indent=2, ensure_ascii=False) + "\n"
    if result.boolean is not None:
        return ("true" if result.boolean else "false") + "\n"
    if fmt == "csv":
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(result.variables)
        for row in result.rows:
            writer.writerow(["" if t is None else str(t) for t in row])
        return out.getvalue()
    if fmt != "table":
        raise QueryError(f"unknown format {fmt!r}; expected table, csv or json")
    cells = [[_cell(t) for t in row] for row in result.rows]
    widths = [max([len(v)] + [len(r[k]) for r in cells]) for k, v in enumerate(result.variables)]
    lines = [
        "  ".join(v.ljust(w) for v, w in zip(result.variables, widths, strict=True)).rstrip(),
        "  ".join("-" * w for w in widths),
    ]
    lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in cells]
    lines.append(f"({len(cells)} row{'s' if len(cells) != 1 else ''})")
    return "\n".join(lines) + "\n"


def _sparql_json(result: QueryResult) -> dict:
    if result.boolean is not None:
        return {"head": {}, "boolean": result.boolean}
    bindings = []
    for row in result.rows:
        b = {}
        for var, term in zip(result.variables, row, strict=True):
            if term is None:
                continue
            if isinstance(term, URIRef):
                b[var] = {"type": "uri", "value": str(term)}
            elif isinstance(term, BNode):
                b[var] = {"type": "bnode", "value": str(term)}
            else:
                lit: dict[str, str] = {"type": "literal", "value": str(term)}
                if term.language:
                    lit["xml:lang"] = term.language
                elif term.datatype:
                    lit["datatype"] = str(term.datatype)
                b[var] = lit
        bindings.append(b)
    return {"head": {"vars": result.variables}, "results": {"bindings": bindings}}


def result_from_sparql_json(data: dict) -> QueryResult:
    """Read a SPARQL 1.1 JSON results document (from an endpoint) into a QueryResult."""
    if "boolean" in data:
        return QueryResult([], [], bool(data["boolean"]))
    variables = list(data.get("head", {}).get("vars", []))
    rows = []
    for b in data.get("results", {}).get("bindings", []):
        row: list[RDFNode | None] = []
        for var in variables:
            cell = b.get(var)
            if cell is None:
                row.append(None)
            elif cell["type"] == "uri":
                row.append(URIRef(cell["value"]))
            elif cell["type"] == "bnode":
                row.append(BNode(cell["value"]))
            else:
                row.append(normalise(Literal(cell["value"], lang=cell.get("xml:lang"), datatype=cell.get("datatype"))))
        rows.append(tuple(row))
    return QueryResult(variables, rows)


def read_query_file(path: str | Path) -> QuerySpec:
    """A query from a file of the user's; its name in messages is the path."""
    path = Path(path)
    return parse_spec(path.read_text(encoding="utf-8"), str(path))


def variables_of(names: Sequence[Variable | str]) -> list[str]:
    return [str(v) for v in names]
