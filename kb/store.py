"""Where plans live as RDF: plan files, a local Oxigraph store, or a remote SPARQL 1.1 endpoint.

DESIGN.md, "Representations": rdflib is the RDF API; a faster store (pyoxigraph) or a remote endpoint may
sit behind it.  All three kinds answer the same :meth:`query` with a :class:`kb.queries.QueryResult`, so
a named query runs unchanged over plan files, a store directory or a server.  Each plan is one named graph
(its plan IRI); the ontology is the graph :data:`kb.rdf.ONTOLOGY_GRAPH`, so queries can use its classes.

Writes are atomic: :meth:`PlanStore.add` and :meth:`SparqlEndpoint.add` send every plan of one call in a
single transaction (one Oxigraph load or update, one SPARQL Update request), so a failed or killed add
leaves the store as it was.
"""

from __future__ import annotations

import json
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Protocol

from rdflib import RDF, BNode, Dataset, Graph, Literal, URIRef

from kb.model import Plan
from kb.queries import QueryError, QueryResult, check_read_only, normalise, result_from_sparql_json
from kb.rdf import (
    ONTOLOGY_GRAPH,
    PLAN_BASE,
    add_graph,
    add_ontology,
    graph_to_plan,
    plan_iri,
    read_plan_file,
)
from ontology.namespace import SOUS, bind_prefixes

__all__ = [
    "StoreError",
    "EndpointError",
    "KnowledgeBase",
    "PlanFiles",
    "PlanStore",
    "SparqlEndpoint",
    "open_knowledge_base",
]


class StoreError(ValueError):
    """A local store cannot be opened or written (missing, locked by another process, damaged)."""


class EndpointError(ConnectionError):
    """A SPARQL endpoint cannot be reached or refused a request; the message names the endpoint."""


class KnowledgeBase(Protocol):
    """Anything plans can be asked of with SPARQL."""

    def query(self, text: str) -> QueryResult: ...

    def plan_ids(self) -> list[str]: ...

    def plan_graph(self, pid: str) -> Graph: ...


_PLAN_GRAPHS = f"""
SELECT DISTINCT ?g WHERE {{ GRAPH ?g {{ ?g a <{SOUS.Plan}> }} }} ORDER BY ?g
"""


def _ids(result: QueryResult) -> list[str]:
    return [str(g)[len(PLAN_BASE) :] for g in result.column("g") if str(g).startswith(PLAN_BASE)]


def _nquads(graphs: Iterable[Graph]) -> str:
    """N-Quads text of named graphs (each triple line of N-Triples with its graph name appended)."""
    parts: list[str] = []
    for graph in graphs:
        name = f"<{graph.identifier}>"
        nt = graph.serialize(format="nt", encoding="utf-8").decode("utf-8")
        parts.extend(line[:-1] + name + " .\n" for line in nt.splitlines() if line.endswith(" ."))
    return "".join(parts)


def _ontology_graph() -> Graph:
    from ontology.load import load_graph

    graph = Graph(identifier=ONTOLOGY_GRAPH)
    graph += load_graph()
    return graph


# ---------------------------------------------------------------------------------------------- files


class PlanFiles:
    """Plans read from ``plan.json`` / ``plan.ttl`` files into an in-memory rdflib dataset."""

    def __init__(self, paths: Sequence[str | Path] = (), plans: Iterable[tuple[str | None, Plan]] = ()) -> None:
        from kb.rdf import plan_to_graph

        self.dataset = bind_prefixes(Dataset())
        add_ontology(self.dataset)
        self._ids: list[str] = []
        for path in paths:
            pid, _plan, graph = read_plan_file(path)
            add_graph(self.dataset, graph)
            self._ids.append(pid)
        for given, plan in plans:
            graph = plan_to_graph(plan, given)
            add_graph(self.dataset, graph)
            self._ids.append(str(graph.identifier)[len(PLAN_BASE) :])

    def query(self, text: str) -> QueryResult:
        check_read_only(text)
        result = self.dataset.query(text)
        if result.type == "ASK":
            return QueryResult([], [], bool(result.askAnswer))
        if result.type in ("CONSTRUCT", "DESCRIBE"):
            return QueryResult(["subject", "predicate", "object"], sorted(result.graph))
        variables = [str(v) for v in result.vars]
        return QueryResult(variables, [tuple(normalise(t) for t in row) for row in result])

    def plan_ids(self) -> list[str]:
        return sorted(set(self._ids))

    def plan_graph(self, pid: str) -> Graph:
        graph = Graph(identifier=plan_iri(pid))
        graph += self.dataset.graph(plan_iri(pid))
        return graph


# ---------------------------------------------------------------------------------------------- oxigraph


def _ox():
    try:
        import pyoxigraph
    except ImportError as exc:  # pragma: no cover - a declared dependency
        raise StoreError("the local plan store needs pyoxigraph: pip install pyoxigraph") from exc
    return pyoxigraph


def _from_ox(term) -> URIRef | BNode | Literal | None:
    ox = _ox()
    if term is None:
        return None
    if isinstance(term, ox.NamedNode):
        return URIRef(term.value)
    if isinstance(term, ox.BlankNode):
        return BNode(term.value)
    if isinstance(term, ox.Literal):
        if term.language:
            return Literal(term.value, lang=term.language)
        return normalise(Literal(term.value, datatype=URIRef(term.datatype.value)))
    raise StoreError(f"unsupported RDF term from the store: {term!r}")


class PlanStore:
    """A persistent local plan store (Oxigraph on disk) in ``directory``.

    ``PlanStore(d, create=True)`` makes the directory; otherwise it must already hold a store.
    ``read_only`` opens it for queries alongside a writer.  Use as a context manager or call close().
    """

    def __init__(self, directory: str | Path, create: bool = False, read_only: bool = False,
                 lock_wait: float = 5.0) -> None:
        ox = _ox()
        self.directory = Path(directory)
        if not create and not (self.directory / "CURRENT").exists():
            raise StoreError(
                f"{self.directory}: no plan store here (add plans with 'sous kb add PLAN... "
                f"--store {self.directory}' first)"
            )
        self.directory.mkdir(parents=True, exist_ok=True)
        # another process may hold the store's lock for a moment (a writer finishing): wait a little
        deadline = time.monotonic() + lock_wait
        while True:
            try:
                self._store = (ox.Store.read_only(str(self.directory)) if read_only
                               else ox.Store(str(self.directory)))
                break
            except OSError as exc:
                text = str(exc)
                if "lock" not in text.lower():
                    raise StoreError(f"{self.directory}: cannot open the plan store: {text}") from exc
                if time.monotonic() >= deadline:
                    raise StoreError(f"{self.directory}: the plan store is in use by another process "
                                     f"({text})") from exc
                time.sleep(0.1)

    def __enter__(self) -> PlanStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Release the store (and its lock, so another process may write)."""
        import gc

        self._store = None
        gc.collect()  # query iterators may still reference the store

    def add(self, graphs: Sequence[Graph]) -> list[str]:
        """Store each plan graph under its name, replacing a plan of the same id, in one transaction.

        Returns the plan ids written.  The ontology graph is added with the first plans.
        """
        ox = _ox()
        graphs = list(graphs)
        for graph in graphs:
            if not str(graph.identifier).startswith(PLAN_BASE):
                raise StoreError(f"graph <{graph.identifier}> is not a plan graph (under {PLAN_BASE})")
        if not self._store.contains_named_graph(ox.NamedNode(str(ONTOLOGY_GRAPH))):
            graphs = [_ontology_graph(), *graphs]
        existing = [g for g in graphs if self._store.contains_named_graph(ox.NamedNode(str(g.identifier)))]
        try:
            if not existing:
                self._store.load(_nquads(graphs), format=ox.RdfFormat.N_QUADS)
            else:
                self._store.update(_replace_update(graphs))
            self._store.flush()
        except (OSError, SyntaxError, ValueError) as exc:
            raise StoreError(f"{self.directory}: could not add the plans (nothing was written): {exc}") from exc
        return [str(g.identifier)[len(PLAN_BASE) :] for g in graphs if g.identifier != ONTOLOGY_GRAPH]

    def query(self, text: str) -> QueryResult:
        check_read_only(text)
        ox = _ox()
        try:
            result = self._store.query(text)
        except SyntaxError as exc:
            raise QueryError(f"the store cannot parse the query: {exc}") from exc
        if isinstance(result, ox.QueryBoolean):
            return QueryResult([], [], bool(result))
        if isinstance(result, ox.QueryTriples):
            rows = [(_from_ox(t.subject), _from_ox(t.predicate), _from_ox(t.object)) for t in result]
            return QueryResult(["subject", "predicate", "object"], sorted(rows))
        variables = [v.value for v in result.variables]
        rows = [tuple(_from_ox(sol[k]) for k in range(len(variables))) for sol in result]
        return QueryResult(variables, rows)

    def plan_ids(self) -> list[str]:
        return _ids(self.query(_PLAN_GRAPHS))

    def plan_graph(self, pid: str) -> Graph:
        ox = _ox()
        iri = plan_iri(pid)
        graph = Graph(identifier=iri)
        for quad in self._store.quads_for_pattern(None, None, None, ox.NamedNode(str(iri))):
            graph.add((_from_ox(quad.subject), _from_ox(quad.predicate), _from_ox(quad.object)))
        if (iri, RDF.type, SOUS.Plan) not in graph:
            raise StoreError(f"{self.directory}: no plan {pid!r} in the store (it has {len(self.plan_ids())})")
        return graph

    def plan(self, pid: str) -> Plan:
        return graph_to_plan(self.plan_graph(pid), plan_iri(pid))


def _replace_update(graphs: Sequence[Graph]) -> str:
    """One SPARQL Update that drops and re-inserts each graph (a single request: one transaction)."""
    drops = "".join(f"DROP SILENT GRAPH <{g.identifier}> ;\n" for g in graphs)
    blocks = []
    for g in graphs:
        nt = g.serialize(format="nt", encoding="utf-8").decode("utf-8")
        blocks.append(f"GRAPH <{g.identifier}> {{\n{nt}}}\n")
    return drops + "INSERT DATA {\n" + "".join(blocks) + "}\n"


# ---------------------------------------------------------------------------------------------- endpoint


class SparqlEndpoint:
    """A remote SPARQL 1.1 endpoint (query at ``url``; updates at ``update_url``).

    By default the update URL is ``url`` with a trailing ``/query`` or ``/sparql`` replaced by
    ``/update`` (Oxigraph, Fuseki), else ``url`` itself.  Uses the SPARQL 1.1 Protocol over HTTP.
    """

    def __init__(self, url: str, update_url: str | None = None, timeout: float = 10.0) -> None:
        parsed = urllib.parse.urlparse(url)
        if parsed.scheme not in ("http", "https") or not parsed.netloc:
            raise EndpointError(f"{url!r} is not an http(s) URL of a SPARQL endpoint")
        self.url = url
        if update_url is None:
            for tail in ("/query", "/sparql"):
                if url.rstrip("/").endswith(tail):
                    update_url = url.rstrip("/")[: -len(tail)] + "/update"
                    break
            else:
                update_url = url
        self.update_url = update_url
        self.timeout = timeout

    def _post(self, url: str, body: str, content_type: str, accept: str | None = None) -> bytes:
        headers = {"Content-Type": content_type + "; charset=utf-8"}
        if accept:
            headers["Accept"] = accept
        request = urllib.request.Request(url, data=body.encode("utf-8"), headers=headers, method="POST")
        try:
            with urllib.request.urlopen(request, timeout=self.timeout) as response:  # noqa: S310 - http(s) only
                return response.read()
        except urllib.error.HTTPError as exc:
            detail = exc.read().decode("utf-8", "replace").strip().splitlines()
            raise EndpointError(
                f"SPARQL endpoint {url} answered {exc.code} {exc.reason}: {detail[0] if detail else ''}"
            ) from exc
        except (urllib.error.URLError, TimeoutError, OSError) as exc:
            reason = getattr(exc, "reason", exc)
            raise EndpointError(f"cannot reach the SPARQL endpoint {url}: {reason}") from exc

    def query(self, text: str) -> QueryResult:
        form = check_read_only(text)
        if form in ("CONSTRUCT", "DESCRIBE"):
            data = self._post(self.url, text, "application/sparql-query", "application/n-triples")
            graph = Graph()
            graph.parse(data=data.decode("utf-8"), format="nt")
            return QueryResult(["subject", "predicate", "object"], sorted(graph))
        data = self._post(self.url, text, "application/sparql-query", "application/sparql-results+json")
        try:
            return result_from_sparql_json(json.loads(data))
        except (json.JSONDecodeError, KeyError, TypeError) as exc:
            raise EndpointError(f"SPARQL endpoint {self.url} did not answer with SPARQL JSON results") from exc

    def add(self, graphs: Sequence[Graph]) -> list[str]:
        """Publish plan graphs (replacing same-named ones) in one SPARQL Update request."""
        graphs = list(graphs)
        has_ontology = self.query(f"ASK {{ GRAPH <{ONTOLOGY_GRAPH}> {{ ?s ?p ?o }} }}").boolean
        if not has_ontology:
            graphs = [_ontology_graph(), *graphs]
        self._post(self.update_url, _replace_update(graphs), "application/sparql-update")
        return [str(g.identifier)[len(PLAN_BASE) :] for g in graphs if g.identifier != ONTOLOGY_GRAPH]

    def plan_ids(self) -> list[str]:
        return _ids(self.query(_PLAN_GRAPHS))

    def plan_graph(self, pid: str) -> Graph:
        iri = plan_iri(pid)
        result = self.query(f"CONSTRUCT {{ ?s ?p ?o }} WHERE {{ GRAPH <{iri}> {{ ?s ?p ?o }} }}")
        graph = Graph(identifier=iri)
        for row in result.rows:
            graph.add(row)  # type: ignore[arg-type]
        if (iri, RDF.type, SOUS.Plan) not in graph:
            raise EndpointError(f"SPARQL endpoint {self.url} has no plan {pid!r}")
        return graph


def open_knowledge_base(
    paths: Sequence[str | Path] = (),
    store: str | Path | None = None,
    endpoint: str | None = None,
    read_only: bool = True,
) -> KnowledgeBase:
    """Plan files, a local store or an endpoint, whichever is given (exactly one kind)."""
    given = [bool(paths), store is not None, endpoint is not None]
    if sum(given) != 1:
        raise StoreError("give plan files, or --store DIR, or --endpoint URL (exactly one of them)")
    if store is not None:
        return PlanStore(store, read_only=read_only)
    if endpoint is not None:
        return SparqlEndpoint(endpoint)
    return PlanFiles(paths)
