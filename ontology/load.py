"""Load the sous ontology from package data and check it with an OWL reasoner (DESIGN.md, "Ontology").

The ontology is every ``*.ttl`` file of the ``ontology`` package (``sous.ttl`` and whatever other files add
terms to it, such as the recipe reader's ``lexicon.ttl``) except the alignment files ``*-alignment.ttl``,
which are loaded only on request. Nothing is read at import time.

Consistency is checked with HermiT through owlready2 (seed 000, 3.1: the task graph's nodes and units are
individuals of this ontology, so a plan that breaks it, e.g. a hand holding two objects, is inconsistent).
"""

from __future__ import annotations

import functools
import os
import shutil
import tempfile
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from importlib import resources
from importlib.resources.abc import Traversable

from rdflib import Graph, URIRef
from rdflib.namespace import OWL, RDF, RDFS

from ontology.namespace import bind_prefixes

__all__ = [
    "ALIGNMENT_SUFFIX",
    "ConsistencyReport",
    "ReasonerFailedError",
    "ReasonerUnavailableError",
    "check_consistency",
    "explain_clashes",
    "load_graph",
    "ontology_files",
    "subclasses_closure",
    "superclasses",
]

ALIGNMENT_SUFFIX = "-alignment.ttl"
"""Files of the package whose name ends so hold alignment axioms (SOMA/DUL) and load only on request."""

_REASONERS = ("hermit", "pellet")


class ReasonerUnavailableError(RuntimeError):
    """The OWL reasoner cannot run here (no Java on PATH, or an unknown reasoner name)."""


class ReasonerFailedError(RuntimeError):
    """The reasoner ran but stopped with an error (e.g. a datatype or construct it does not support)."""


@dataclass(frozen=True)
class ConsistencyReport:
    """What the reasoner said about the ontology plus any extra graphs.

    consistent: False when the reasoner found the ABox+TBox to have no model.
    inconsistent_classes: IRIs of unsatisfiable classes (equivalent to owl:Nothing), sorted; only known
        when the ontology is consistent (an inconsistent ontology makes every class unsatisfiable).
    explanation: a short human-readable reason: the clashes found by a structural scan of the graph
        (individuals in disjoint classes, functional properties with two distinct values), else the
        reasoner's message.
    seconds: wall-clock time of the reasoner run (Java start included).
    """

    consistent: bool
    inconsistent_classes: list[str] = field(default_factory=list)
    explanation: str = ""
    seconds: float = 0.0

    @property
    def coherent(self) -> bool:
        """Consistent and without unsatisfiable classes."""
        return self.consistent and not self.inconsistent_classes


def ontology_files(include_alignment: bool = False) -> list[Traversable]:
    """The ontology's Turtle files in the ``ontology`` package: ``sous.ttl`` first, the rest by name.

    Alignment files (``*-alignment.ttl``) are included only if ``include_alignment`` is true.
    """
    root = resources.files("ontology")
    files = [f for f in root.iterdir() if f.is_file() and f.name.endswith(".ttl")]
    if not include_alignment:
        files = [f for f in files if not f.name.endswith(ALIGNMENT_SUFFIX)]
    return sorted(files, key=lambda f: (f.name != "sous.ttl", f.name))


@functools.lru_cache(maxsize=2)
def _cached_graph(include_alignment: bool) -> Graph:
    graph = bind_prefixes(Graph())
    for f in ontology_files(include_alignment):
        graph.parse(data=f.read_text(encoding="utf-8"), format="turtle", publicID=f.name)
    return graph


def load_graph(include_alignment: bool = False) -> Graph:
    """The merged ontology graph (see :func:`ontology_files`), as a fresh copy the caller may change.

    Files are parsed once per process; each call copies the cached triples (a few thousand).
    """
    graph = bind_prefixes(Graph())
    graph += _cached_graph(include_alignment)
    return graph


def subclasses_closure(graph: Graph, cls_iri: URIRef) -> set[URIRef]:
    """``cls_iri`` and every named class below it by ``rdfs:subClassOf`` (told, transitive)."""
    return {c for c in graph.transitive_subjects(RDFS.subClassOf, cls_iri) if isinstance(c, URIRef)}


def superclasses(graph: Graph, cls_iri: URIRef) -> set[URIRef]:
    """``cls_iri`` and every named class above it by ``rdfs:subClassOf`` (told, transitive)."""
    return {c for c in graph.transitive_objects(cls_iri, RDFS.subClassOf) if isinstance(c, URIRef)}


def check_consistency(
    extra_graphs: Sequence[Graph] = (),
    reasoner: str = "hermit",
    include_alignment: bool = False,
) -> ConsistencyReport:
    """Run an OWL reasoner (HermiT by default) on the ontology plus ``extra_graphs``.

    A fresh ``owlready2.World`` is used per call, so checks do not share state. owlready2 does not
    parse Turtle, so the merged graph is written as N-Triples to a temporary file first; ``owl:imports``
    are dropped (everything needed is in the merged graph, and nothing may be fetched).

    Raises ReasonerUnavailableError if ``java`` is not on PATH or ``reasoner`` is unknown, and
    ReasonerFailedError if the reasoner itself fails (an inconsistent ontology is not a failure: it is
    reported with ``consistent=False``).
    """
    if reasoner not in _REASONERS:
        raise ReasonerUnavailableError(f"unknown reasoner {reasoner!r}; expected one of {_REASONERS}")
    if shutil.which("java") is None:
        raise ReasonerUnavailableError("the OWL reasoner needs Java: no 'java' on PATH")

    import owlready2  # imported here: heavy, and only needed to reason

    graph = load_graph(include_alignment)
    for extra in extra_graphs:
        graph += extra
    graph.remove((None, OWL.imports, None))

    fd, path = tempfile.mkstemp(suffix=".nt", prefix="sous-ontology-")
    os.close(fd)
    world = owlready2.World()
    try:
        graph.serialize(destination=path, format="nt", encoding="utf-8")
        onto = world.get_ontology("file://" + path).load(format="ntriples")
        run = owlready2.sync_reasoner_hermit if reasoner == "hermit" else owlready2.sync_reasoner_pellet
        start = time.perf_counter()
        try:
            run([onto], infer_property_values=False, debug=0)
        except owlready2.OwlReadyJavaError as exc:
            raise ReasonerFailedError(f"{reasoner} failed on the ontology: {exc}") from exc
        except owlready2.OwlReadyInconsistentOntologyError as exc:
            seconds = time.perf_counter() - start
            clashes = explain_clashes(graph)
            reason = str(exc).strip() or "the ontology is inconsistent"
            explanation = "; ".join(clashes) if clashes else f"{reasoner}: {reason}"
            return ConsistencyReport(False, [], explanation, seconds)
        seconds = time.perf_counter() - start
        unsatisfiable = sorted(
            c.iri for c in world.inconsistent_classes() if getattr(c, "iri", None) != str(OWL.Nothing)
        )
        explanation = f"unsatisfiable classes: {', '.join(unsatisfiable)}" if unsatisfiable else ""
        return ConsistencyReport(True, unsatisfiable, explanation, seconds)
    finally:
        world.close()
        os.unlink(path)


def explain_clashes(graph: Graph) -> list[str]:
    """Structural reasons a graph cannot be consistent, found without a reasoner (told axioms only).

    Reports individuals typed with two classes declared disjoint (through told superclasses), and
    functional properties with two values that are distinct literals, declared different, or of disjoint
    classes (a hand node holding both a knife and a potato).
    """
    disjoint = _disjoint_pairs(graph)
    types: dict[URIRef, set[URIRef]] = {}
    for ind, t in graph.subject_objects(RDF.type):
        if isinstance(ind, URIRef) and isinstance(t, URIRef):
            types.setdefault(ind, set()).update(superclasses(graph, t))

    def clash(a: set[URIRef], b: set[URIRef]) -> tuple[URIRef, URIRef] | None:
        return next(((x, y) for x, y in sorted(disjoint) if (x in a and y in b) or (y in a and x in b)), None)

    clashes: list[str] = []
    for ind in sorted(types):
        for x, y in sorted(disjoint):
            if x in types[ind] and y in types[ind]:
                clashes.append(f"{_short(graph, ind)} is both {_short(graph, x)} and {_short(graph, y)}, "
                               "which are disjoint")
    different = _different_pairs(graph)
    for prop in sorted(set(graph.subjects(RDF.type, OWL.FunctionalProperty))):
        for subj in sorted(set(graph.subjects(prop, None))):
            values = sorted(set(graph.objects(subj, prop)))
            for i, v in enumerate(values):
                for w in values[i + 1:]:
                    literals = not isinstance(v, URIRef) and not isinstance(w, URIRef)
                    pair = clash(types.get(v, set()), types.get(w, set()))
                    if literals or (v, w) in different or pair:
                        why = ""
                        if pair:
                            why = f" ({_short(graph, pair[0])} and {_short(graph, pair[1])} are disjoint)"
                        clashes.append(f"{_short(graph, subj)} has two values of functional "
                                       f"{_short(graph, prop)}: {_short(graph, v)} and "
                                       f"{_short(graph, w)}{why}")
    return clashes


def _members(graph: Graph, node) -> Iterable:
    for prop in (OWL.members, OWL.distinctMembers):
        for lst in graph.objects(node, prop):
            yield list(graph.items(lst))


def _disjoint_pairs(graph: Graph) -> set[tuple[URIRef, URIRef]]:
    pairs: set[tuple[URIRef, URIRef]] = set()
    for a, b in graph.subject_objects(OWL.disjointWith):
        pairs.add((a, b))
    for node in graph.subjects(RDF.type, OWL.AllDisjointClasses):
        for members in _members(graph, node):
            pairs.update((a, b) for i, a in enumerate(members) for b in members[i + 1:])
    return {(a, b) for a, b in pairs if isinstance(a, URIRef) and isinstance(b, URIRef)}


def _different_pairs(graph: Graph) -> set[tuple]:
    pairs: set[tuple] = set()
    for a, b in graph.subject_objects(OWL.differentFrom):
        pairs |= {(a, b), (b, a)}
    for node in graph.subjects(RDF.type, OWL.AllDifferent):
        for members in _members(graph, node):
            pairs |= {(a, b) for a in members for b in members if a != b}
    return pairs


def _short(graph: Graph, term) -> str:
    if isinstance(term, URIRef):
        try:
            return graph.namespace_manager.normalizeUri(term)
        except ValueError:
            return str(term)
    return repr(str(term))
